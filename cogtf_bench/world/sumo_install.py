"""Finding the SUMO installation (binaries and SUMO_HOME) that the PyPI wheels bring."""

from __future__ import annotations

import os
import shutil
from functools import lru_cache
from pathlib import Path

INSTALL_HINT = (
    "install the SUMO wheels: pip install eclipse-sumo==1.28.0 libsumo==1.28.0 sumolib==1.28.0 "
    "(they come with `pip install cogtf-bench`)"
)


class SumoNotFoundError(RuntimeError):
    """SUMO binaries or Python bindings are missing; the message names what to install."""


@lru_cache(maxsize=1)
def sumo_home() -> Path:
    """SUMO_HOME of the eclipse-sumo wheel (or of the environment variable, if valid)."""
    try:
        import sumo  # the eclipse-sumo wheel

        home = Path(sumo.SUMO_HOME)
    except ImportError:
        env_home = os.environ.get("SUMO_HOME")
        if not env_home:
            raise SumoNotFoundError(f"SUMO is not installed: {INSTALL_HINT}") from None
        home = Path(env_home)
    if not (home / "bin").is_dir():
        raise SumoNotFoundError(f"SUMO_HOME {home} has no bin/ folder: {INSTALL_HINT}")
    return home


def sumo_binary(name: str) -> str:
    """Absolute path of a SUMO tool such as ``sumo`` or ``netconvert``."""
    candidate = sumo_home() / "bin" / name
    if candidate.is_file():
        return str(candidate)
    found = shutil.which(name)
    if found:
        return found
    raise SumoNotFoundError(
        f"the SUMO binary {name!r} was not found in {candidate.parent}: {INSTALL_HINT}"
    )


def sumo_subprocess_env() -> dict[str, str]:
    """Environment for running SUMO tools: SUMO_HOME set so they find their data files."""
    env = dict(os.environ)
    env["SUMO_HOME"] = str(sumo_home())
    return env
