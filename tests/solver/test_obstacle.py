"""Contact with the rigid step obstacle (front face x = X0, top z = Z + HEIGHT).

1. Bar impact on the front face: an elastic bar of length L moving at v0 along +x hits a
   rigid wall end-on (no friction, no gravity). Exact (1D wave theory, nu = 0): the contact
   lasts 2 L / c, c = sqrt(E / rho), after which the bar leaves at -v0 (elastic rebound;
   the solver's normal contact damping is switched off, DAMPING_RATIO=0, for that).
2. Resting on the top face: a block placed on the top of the step carries its weight there:
   the total contact force equals m g within 0.5 %, and the block rests at z = Z + HEIGHT.
"""

import numpy as np
import pandas as pd
import pytest

from wsharness import box_mesh, isotropic

E, RHO = 1.0e6, 1000.0
G = 9.81


def test_bar_rebounds_from_front_face(case):
    length, side, n = 0.5, 0.02, 25
    c = np.sqrt(E / RHO)
    v0, gap = 0.01, 0.001
    arrival = gap / v0
    duration = arrival + 2 * length / c
    total = duration + 1.0 * length / c
    mesh = box_mesh(n=(n, 1, 1), size=(length, side, side), origin=(-length - gap, -side / 2, 0.01))
    body = "\n".join([
        isotropic("M", E, 0.0, RHO).strip(),
        "*SOLID SECTION, ELSET=SOLID, MATERIAL=M",
        "*GROUND, Z=0.0, MU=0.0, DAMPING_RATIO=0.0",
        "*OBSTACLE, X=0.0, HEIGHT=0.1",
        "*CONTACT, NSET=XMAX",
        f"*INITIAL VELOCITY, NSET=ALL, VX={v0:.17g}",
        f"*CONTROL, SETTLE_TIME=0.0, DRIVE_TIME={total:.17g}",
        f"*OUTPUT, HISTORY_DT={length / c / 200:.17g}, WATCH=ALL",
    ]) + "\n"
    run = case(mesh, body)
    history = run.history()
    touching = history.loc[history["contact_area"] > 0, "time"]
    assert len(touching) > 0, "the bar never touched the step"
    measured = touching.iloc[-1] - touching.iloc[0]
    assert measured == pytest.approx(2 * length / c, rel=0.03), (
        f"contact lasted {measured:.5f} s, 2 L / c = {2 * length / c:.5f} s"
    )
    assert touching.iloc[0] == pytest.approx(arrival, abs=2 * length / c / 50)
    watch = pd.read_csv(run.outdir / "watch.csv")
    after = watch[watch["time"] > duration + 0.3 * length / c]
    v_after = np.polyfit(after["time"], after["ux"], 1)[0]
    assert v_after == pytest.approx(-v0, rel=0.02), f"rebound velocity {v_after:.5f} m/s, expected {-v0}"


def test_block_rests_on_step_top(case):
    height = 0.05
    size = (0.1, 0.1, 0.05)
    mesh = box_mesh(n=(2, 2, 1), size=size, origin=(0.05, 0.0, height))
    weight = RHO * np.prod(size) * G
    body = "\n".join([
        isotropic("M", E, 0.3, RHO).strip(),
        "*SOLID SECTION, ELSET=SOLID, MATERIAL=M",
        "*GROUND, Z=0.0, MU=0.3",
        f"*OBSTACLE, X=0.0, HEIGHT={height:.17g}",
        "*CONTACT, NSET=ZMIN",
        f"*CONTROL, SETTLE_TIME=0.3, DRIVE_TIME=0.0, DAMPING=1500.0, GRAVITY={G:.17g}",
        "*OUTPUT, HISTORY_DT=0.003, WATCH=ZMIN",
    ]) + "\n"
    run = case(mesh, body)
    extra = pd.read_csv(run.outdir / "history_extra.csv")
    assert extra["contact_fz"].iloc[-1] == pytest.approx(weight, rel=0.005)
    history = run.history()
    assert history["contact_area"].iloc[-1] == pytest.approx(0.01, rel=1e-6)
    watch = pd.read_csv(run.outdir / "watch.csv")
    sink = -watch["uz"].iloc[-1]
    assert 0 < sink < 1e-3 * size[2], f"block sank {sink:.3e} m into the step top"
