"""The wheel core's static stiffness and the hexahedron's finite-strain law against CalculiX.

The campaign's structured core (MT design of thesis Table 6-4, cylindrical material axes),
hub nodes clamped, tread nodes moved rigidly (``solver/bench/static_stiffness.py``):

- torsion: the plane field of the orthotropic annulus is exact (the free side faces carry
  no stress), K_T = 4 pi b G_rt / (r_i^-2 - r_o^-2); wheelsim within 1.5 % of it and of
  CalculiX's C3D8I on the same mesh (measured on this test's 2 x 48 x 4 mesh: -0.24 % and
  -0.79 %; thesis-size 2 x 86 x 10: -0.07 % and -1.09 %);
- lateral: wheelsim within 1 % of CalculiX (measured +0.33 %; thesis-size +0.42 %) and below
  the antiplane field's upper bound K_L = 2 pi b G_ry / ln(r_o / r_i) (36 % below it here);
- one cube compressed uniaxially by 5 %: wheelsim's nominal stress is E (lambda - 1) (a
  corotational law linear in the stretch) to 1e-4, CalculiX NLGEOM's E lambda (lambda^2 - 1) / 2
  (St Venant-Kirchhoff) to 1e-4, so wheelsim is 8.0 % stiffer there.

CalculiX (Debian ``calculix-ccx``, installed by ``.ci/run``) is needed for its parts; they
skip, saying so, where ``ccx`` is absent.
"""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "solver" / "bench"))

import static_stiffness as st  # noqa: E402

MESH = (2, 48, 4)
needs_ccx = pytest.mark.skipif(
    not st.ccx_available(), reason="CalculiX ccx not installed (apt-get install calculix-ccx)"
)


@pytest.fixture(scope="module")
def constants():
    return st.mt_constants("MT")


@needs_ccx
def test_torsion_matches_calculix_and_closed_form(wheelsim, tmp_path, constants):
    ws = st.wheelsim_stiffness("torsion", MESH, constants, tmp_path / "ws", solver=wheelsim)
    cx = st.calculix_stiffness("torsion", MESH, constants, tmp_path / "ccx")
    exact = st.hand_stiffness(constants)["K_T"]
    assert ws == pytest.approx(cx, rel=0.015), f"wheelsim {ws:.5g}, CalculiX {cx:.5g} N m/rad ({ws / cx - 1:+.2%})"
    assert ws == pytest.approx(exact, rel=0.015), f"wheelsim {ws:.5g}, closed form {exact:.5g} ({ws / exact - 1:+.2%})"


@needs_ccx
def test_lateral_matches_calculix_below_the_bound(wheelsim, tmp_path, constants):
    ws = st.wheelsim_stiffness("lateral", MESH, constants, tmp_path / "ws", solver=wheelsim)
    cx = st.calculix_stiffness("lateral", MESH, constants, tmp_path / "ccx")
    bound = st.hand_stiffness(constants)["K_L"]
    assert ws == pytest.approx(cx, rel=0.01), f"wheelsim {ws:.5g}, CalculiX {cx:.5g} N/m ({ws / cx - 1:+.2%})"
    assert ws < bound, f"wheelsim {ws:.5g} N/m above the antiplane upper bound {bound:.5g}"


def test_block_compression_is_linear_in_the_stretch(wheelsim, tmp_path):
    block = st.block_compression(tmp_path, strain=0.05, solver=wheelsim)
    assert block["wheelsim"] == pytest.approx(block["corotational_closed_form"], rel=1e-4), block
    if "calculix_nlgeom" not in block:
        pytest.skip("CalculiX ccx not installed: St Venant-Kirchhoff side not checked")
    assert block["calculix_nlgeom"] == pytest.approx(block["st_venant_kirchhoff_closed_form"], rel=1e-4), block
    assert block["wheelsim"] / block["calculix_nlgeom"] - 1 == pytest.approx(0.0796, abs=0.001), block
