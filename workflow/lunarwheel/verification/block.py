"""A finite N x N x N block of cells in wheelsim, loaded slowly: its apparent moduli.

The block is :func:`lunarwheel.cells.block.block_frame` (struts wholly inside the closed
block, nodes on shared faces merged) as wheelsim beams, loaded as
:func:`lunarwheel.cells.block.apparent_modulus` loads its frame model, so the two agree
where wheelsim's beams are right, and both tend to the periodic homogenisation as N grows:

* ``uniaxial``: ``u_x = 0`` on the face x = 0, ``u_x = delta`` on x = N L_x (ramped, then
  held), rigid motions removed at two nodes of the fixed face; the apparent modulus is the
  summed reaction of the loaded face over ``A delta / (N L_x)``;
* ``shear``: the pure-shear displacement ``u_x = gamma z / 2``, ``u_z = gamma x / 2`` and no
  rotation on every boundary node; the apparent ``G_zx = 2 W / (V gamma^2)`` from the
  strain energy at the end.

The load is ramped over a quarter of the run with mass-proportional damping
(``*CONTROL, DAMPING``) so the end state is static (dynamic relaxation).
"""

from __future__ import annotations

import csv
import subprocess
from pathlib import Path

import numpy as np

from ..cells.block import block_frame

__all__ = ["block_deck", "wheelsim_apparent_modulus"]


def _num(value):
    return repr(float(value))


def block_deck(lattice, n, material, mode, run_time, damping, strain=1e-4):
    """Deck text of the block test and the figures that turn its output into a modulus.

    Returns
    -------
    deck : str
    info : dict
        ``area`` (m^2), ``span`` (m), ``volume`` (m^3), ``strain`` (-), ``loaded`` (node
        labels of the loaded face, uniaxial).
    """
    nodes, ends, strut_of = block_frame(lattice, n)
    lo, hi = nodes.min(axis=0), nodes.max(axis=0)
    tol = 1e-9 * float(np.max(hi - lo))
    lines = ["** lunarwheel block of cells", "*NODE"]
    lines += [f"{i + 1}, {_num(x)}, {_num(y)}, {_num(z)}" for i, (x, y, z) in enumerate(nodes)]
    lines.append("*MATERIAL, NAME=STRUT, TYPE=ISOTROPIC")
    lines.append(f"{_num(material.E)}, {_num(material.nu)}, {_num(material.density)}")
    for k in range(lattice.n_struts):
        members = np.flatnonzero(strut_of == k)
        if not len(members):
            continue
        lines.append(f"*ELEMENT, TYPE=B31, ELSET=S{k}")
        lines += [f"{e + 1}, {ends[e, 0] + 1}, {ends[e, 1] + 1}" for e in members]
        t = float(lattice.t[k])
        if lattice.shape == "circle":
            lines.append(f"*BEAM SECTION, ELSET=S{k}, MATERIAL=STRUT, SECTION=CIRC, RADIUS={_num(t / 2)}")
        else:
            w = float(lattice.w[k]) if lattice.shape == "rectangle" else t
            lines.append(f"*BEAM SECTION, ELSET=S{k}, MATERIAL=STRUT, SECTION=RECT, WIDTH={_num(w)}, HEIGHT={_num(t)}")
    ramp = 0.25 * run_time

    def nset(name, labels):
        lines.append(f"*NSET, NSET={name}")
        lines.append(", ".join(str(int(v) + 1) for v in labels))

    info = {"span": float(hi[0] - lo[0]), "area": float((hi[1] - lo[1]) * (hi[2] - lo[2]))}
    info["volume"] = float(np.prod(hi - lo))
    info["strain"] = strain
    if mode == "uniaxial":
        left = np.flatnonzero(nodes[:, 0] <= lo[0] + tol)
        right = np.flatnonzero(nodes[:, 0] >= hi[0] - tol)
        a = left[np.argmin(np.sum((nodes[left] - lo) ** 2, axis=1))]
        b = left[np.argmax(nodes[left, 1] - nodes[left, 2])]
        nset("LEFT", left)
        nset("RIGHT", right)
        nset("PIN_A", [a])
        nset("PIN_B", [b])
        lines += [
            "*BOUNDARY, NSET=LEFT, DOFS=1",
            f"*BOUNDARY, NSET=RIGHT, DOFS=1, VALUE={_num(strain * info['span'])}, RAMP={_num(ramp)}",
            "*BOUNDARY, NSET=PIN_A, DOFS=23",
            "*BOUNDARY, NSET=PIN_B, DOFS=3",
        ]
        info["loaded"] = [int(v) + 1 for v in right]
    elif mode == "shear":
        on_face = np.flatnonzero(np.any((nodes <= lo + tol) | (nodes >= hi - tol), axis=1))
        for p in on_face:
            x = nodes[p] - lo
            nset(f"B{p + 1}", [p])
            lines += [
                f"*BOUNDARY, NSET=B{p + 1}, DOFS=1, VALUE={_num(0.5 * strain * x[2])}, RAMP={_num(ramp)}",
                f"*BOUNDARY, NSET=B{p + 1}, DOFS=3, VALUE={_num(0.5 * strain * x[0])}, RAMP={_num(ramp)}",
                f"*BOUNDARY, NSET=B{p + 1}, DOFS=2456",
            ]
    else:
        raise ValueError(f"block test: mode must be 'uniaxial' or 'shear', got {mode!r}")
    lines += [
        f"*CONTROL, SETTLE_TIME={_num(run_time)}, DRIVE_TIME=0.0, DAMPING={_num(damping)}",
        f"*OUTPUT, HISTORY_DT={_num(run_time / 20)}, NODES=YES",
    ]
    return "\n".join(lines) + "\n", info


def wheelsim_apparent_modulus(solver, folder, lattice, n, material, mode, run_time, damping):
    """Run the block test in ``folder``; the apparent modulus (Pa) and the run's steps."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    deck, info = block_deck(lattice, n, material, mode, run_time, damping)
    (folder / "deck.inp").write_text(deck)
    done = subprocess.run(
        [str(Path(solver).resolve()), "deck.inp", "-o", "."], cwd=folder, capture_output=True, text=True
    )
    if done.returncode != 0:
        raise RuntimeError(f"block test {lattice.name} n={n} {mode}: {done.stderr.strip()}")
    if mode == "uniaxial":
        rows = {int(r["label"]): float(r["rfx"]) for r in csv.DictReader(open(folder / "nodes.csv"))}
        force = sum(rows[k] for k in info["loaded"])
        return force / info["area"] / info["strain"]
    history = list(csv.DictReader(open(folder / "history.csv")))
    energy = float(history[-1]["internal_energy"])
    return 2.0 * energy / (info["volume"] * info["strain"] ** 2)
