"""Trade-off re-runs write ParaView frames that meshio reads back, on the real solver.

A coarse wheel (no band) is settled briefly and driven a few millimetres sideways; the deck
asks for 3 frames. Checked: the series file lists 3 frames, each VTU has the mesh's nodes,
and the last frame's node positions show the wheel pressed into the ground (its lowest node
at or below the reference gap, no node far below ground).
"""

import subprocess
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import meshio
import numpy as np

from lunarwheel.component.deck import deck_text
from lunarwheel.component.design_space import to_physical
from lunarwheel.component.mesh import write_wheel_mesh
from lunarwheel.component.settings import component_settings

ROOT = Path(__file__).resolve().parents[2]
SOLVER = ROOT / "solver" / "build" / "wheelsim"


def test_frames_are_written_and_readable(tmp_path):
    subprocess.run(["make", "-s", "-C", str(ROOT / "solver")], check=True)
    settings = component_settings(
        {
            "mesh": {"radial": 2, "circumferential": 24, "axial": 2},
            "tread_band": {"enabled": False},
            # 1 cm of drive at the real rates after 0.05 s of settling
            "quasi_static": {
                "maneuver": {
                    "dt": 0.0,
                    "compression": 1.0,
                    "settle_time": 0.05,
                    "ramp": 0.2 * 0.01 / 0.3,
                    "startup": 0.0,
                    "drive_damping": 75.0,
                    "drive_time": 0.01 / 0.3,
                }
            },
            "scenarios": {
                "maneuver": {"load": 490.5, "omega": 0.29, "vx": 0.0, "vy": 0.3, "mu": 0.3, "obstacle_height": 0.0}
            },
        }
    )
    info = write_wheel_mesh(settings, tmp_path / "mesh.inp", tmp_path / "mesh.json")
    physical = to_physical(np.full(10, 0.5), settings["design_space"], 1)
    run_dir = tmp_path / "run"
    run_dir.mkdir()
    # The brief settling and 1 cm drive leave the wheel far from equilibrium, which the solver
    # would report as an untrusted run (exit 3): this test is about the frames, so it asks the
    # solver to report the equilibrium figures without judging them.
    deck = deck_text(settings, physical, "maneuver", "../mesh.inp", info, frames=3)
    (run_dir / "deck.inp").write_text(deck.replace("*CONTROL, ", "*CONTROL, EQUILIBRIUM_CHECK=NO, ", 1))
    done = subprocess.run([str(SOLVER), "deck.inp"], cwd=run_dir, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    series = ElementTree.parse(run_dir / "frames.pvd").getroot()
    files = [entry.get("file") for entry in series.iter("DataSet")]
    assert len(files) == 3
    mesh = meshio.read(tmp_path / "mesh.inp", file_format="abaqus")
    last = meshio.read(run_dir / files[-1])
    assert last.points.shape == mesh.points.shape
    gap = info["geometry"]["ground_gap"]
    assert mesh.points[:, 2].min() >= gap - 1e-12
    lowest = last.points[:, 2].min()
    assert lowest <= gap  # settled onto the ground under the load
    assert lowest > -0.005  # penalty contact: penetration stays small
