"""Where the data folders (envs/, routes/, agents/) are found.

In a checkout they sit beside the package at the repository root; an installed wheel carries them
inside the package as ``cogtf_bench/_data/`` (see pyproject.toml).
"""

from __future__ import annotations

from pathlib import Path

_PACKAGE_DIR = Path(__file__).resolve().parent

DATA_FOLDERS = ("envs", "routes", "agents")


def data_root() -> Path:
    """The folder that holds envs/, routes/ and agents/ (checkout first, then the wheel's copy)."""
    checkout = _PACKAGE_DIR.parent
    if all((checkout / name).is_dir() for name in DATA_FOLDERS):
        return checkout
    bundled = _PACKAGE_DIR / "_data"
    if all((bundled / name).is_dir() for name in DATA_FOLDERS):
        return bundled
    raise FileNotFoundError(
        f"cogtf-bench data folders {DATA_FOLDERS} were found neither in {checkout} nor in "
        f"{bundled}; reinstall the package (pip install cogtf-bench) or run from a checkout."
    )


def envs_dir() -> Path:
    """envs/: one folder per town plus the environment presets."""
    return data_root() / "envs"


def routes_dir() -> Path:
    """routes/: route sets (leaderboard route XML) and scenario definitions (JSON)."""
    return data_root() / "routes"


def agents_dir() -> Path:
    """agents/: one config per leaderboard row."""
    return data_root() / "agents"
