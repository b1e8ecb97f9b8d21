"""A small hand-made SUMO net for planning tests: a 3x3 grid, 150 m blocks, 2 lanes per direction
with sidewalks and crossings, signalised junctions n11, n10 and n21, world offset (1000, 2000)."""

from __future__ import annotations

import subprocess
from pathlib import Path

from cogtf_bench.world.sumo_install import sumo_binary, sumo_subprocess_env

ORIGIN = (1000.0, 2000.0)
SPACING = 150.0
SIGNALISED = {(1, 1), (1, 0), (2, 1)}


def build_small_net(folder: Path, netconvert_args: tuple[str, ...] = ()) -> Path:
    """Write and netconvert the grid into ``folder``; returns the .net.xml path.

    ``netconvert_args`` are added to netconvert's command line (e.g. ``--offset.x``)."""
    nodes, edges = [], []
    for i in range(3):
        for j in range(3):
            kind = "traffic_light" if (i, j) in SIGNALISED else "priority"
            x, y = ORIGIN[0] + i * SPACING, ORIGIN[1] + j * SPACING
            nodes.append(f'  <node id="n{i}{j}" x="{x}" y="{y}" type="{kind}"/>')
    for i in range(3):
        for j in range(3):
            for di, dj in ((1, 0), (0, 1)):
                a, b = (i, j), (i + di, j + dj)
                if b[0] > 2 or b[1] > 2:
                    continue
                for u, v in ((a, b), (b, a)):
                    edges.append(
                        f'  <edge id="e{u[0]}{u[1]}_{v[0]}{v[1]}" from="n{u[0]}{u[1]}" '
                        f'to="n{v[0]}{v[1]}" numLanes="2" speed="13.89" sidewalkWidth="2.0"/>'
                    )
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "grid.nod.xml").write_text("<nodes>\n" + "\n".join(nodes) + "\n</nodes>\n")
    (folder / "grid.edg.xml").write_text("<edges>\n" + "\n".join(edges) + "\n</edges>\n")
    out = folder / "grid.net.xml"
    subprocess.run(
        [
            sumo_binary("netconvert"),
            "-n",
            str(folder / "grid.nod.xml"),
            "-e",
            str(folder / "grid.edg.xml"),
            "-o",
            str(out),
            "--offset.disable-normalization",
            "true",
            "--crossings.guess",
            "true",
            "--no-warnings",
            "true",
            *netconvert_args,
        ],
        check=True,
        env=sumo_subprocess_env(),
        capture_output=True,
    )
    return out
