"""Energy balance through an elastic impact.

An elastic block thrown at the rigid ground (no damping, no gravity) bounces off. With no
dissipation but friction, the balance KE + IE + CE + D_friction + D_damping = W_ext holds at
every instant (W_ext = 0 here: no loads, no supports), i.e. the total stays at the initial
kinetic energy. Required within 1 % of it over the whole history, with and without friction
(oblique impact: friction work is then counted as dissipated energy, and must be > 0).
"""

import numpy as np
import pytest

from wsharness import box_mesh, isotropic


# Penalty None: the solver's defaults (penalty and normal contact damping, whose dissipation
# must then be in damping_energy); otherwise the setting DECK.md recommends for impacts
# (p = 0.1 E_c / L_c; here E_c = 1 MPa, L_c = 0.0367 m mean edge) without contact damping,
# i.e. a truly elastic impact.
# The default penalty (10 E_c/L_c, set for the wheel's line contact) leaks about 4 % of the
# energy at contact onset; a strict xfail keeps that documented limitation checked: the day
# the balance holds, the test reports it (tests/solver/KNOWN_FAILURES.md has the numbers).
DEFAULT_PENALTY_LEAK = pytest.mark.xfail(
    strict=True, reason="default penalty: ~4 % energy error at impact onset (KNOWN_FAILURES.md)")


@pytest.mark.parametrize("penalty", [
    pytest.param(None, id="default-penalty", marks=DEFAULT_PENALTY_LEAK),
    pytest.param(0.1 * 1.0e6 / ((0.1 / 3 + 0.1 / 3 + 0.05 / 2) / 3), id="impact-penalty"),
])
@pytest.mark.parametrize("mu, vx", [(0.0, 0.0), (0.3, 0.5)], ids=["normal", "oblique-friction"])
def test_impact_conserves_energy(case, mu, vx, penalty):
    e, nu, rho = 1.0e6, 0.3, 500.0
    vz = -1.0
    gap = 0.002
    mesh = box_mesh(n=(3, 3, 2), size=(0.1, 0.1, 0.05), origin=(0.0, 0.0, gap))
    c = np.sqrt(e / rho)
    # Contact lasts a few wave transits of the 0.05 m height; run until well after rebound.
    duration = gap / abs(vz) + 20 * 0.05 / c
    body = (
        isotropic("M", e, nu, rho)
        + "*SOLID SECTION, ELSET=SOLID, MATERIAL=M\n"
        + f"*GROUND, Z=0.0, MU={mu:.17g}" + (f", PENALTY={penalty:.17g}, DAMPING_RATIO=0.0" if penalty else "")
        + "\n*CONTACT, NSET=ZMIN\n"
        + f"*INITIAL VELOCITY, NSET=ALL, VX={vx:.17g}, VZ={vz:.17g}\n"
        + f"*CONTROL, SETTLE_TIME=0.0, DRIVE_TIME={duration:.17g}\n"
        + f"*OUTPUT, HISTORY_DT={duration / 500:.17g}\n"
    )
    run = case(mesh, body)
    h = run.history()
    ke0 = 0.5 * rho * 0.1 * 0.1 * 0.05 * (vx**2 + vz**2)
    assert h["kinetic_energy"].iloc[0] == pytest.approx(ke0, rel=1e-9)
    total = h["kinetic_energy"] + h["internal_energy"] + h["contact_energy"] + h["friction_energy"] + run.damping_energy(h) - h["external_work"]
    error = np.abs(total - ke0).max() / ke0
    assert error < 0.01, f"energy balance off by {error:.3%} of the initial kinetic energy"
    assert run.summary()["energy_error"] < 0.01
    # The block did hit the ground and bounce: contact happened and it moves up at the end.
    assert h["contact_area"].max() > 0
    assert h["contact_area"].iloc[-1] == 0
    assert h["contact_energy"].max() > 0.1 * ke0 or h["internal_energy"].max() > 0.1 * ke0
    if mu > 0:
        assert h["friction_energy"].iloc[-1] > 0
