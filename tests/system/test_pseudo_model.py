"""Pseudo-model eqs 4.1-4.7 and the contact-area coupling model eq 6.8."""

import numpy as np
import pytest

from lunarwheel.system import pseudo_model as pm


def test_contact_length_is_the_chord_of_the_flattened_circle():
    """A plane at depth delta cuts a circle of radius r in a chord 2 sqrt(r^2 - (r-delta)^2)."""
    D, delta = 0.61, 0.04
    r = D / 2
    assert pm.contact_length(D, delta) == pytest.approx(2 * np.sqrt(r**2 - (r - delta) ** 2), rel=1e-14)
    assert pm.contact_length(D, D / 2) == pytest.approx(D)  # through the centre: a diameter
    assert pm.contact_length(D, 0.0) == 0.0


def test_contact_length_rejects_impossible_deflection():
    with pytest.raises(ValueError, match="contact_length"):
        pm.contact_length(0.5, 0.6)


def test_areas_and_hooke_laws():
    assert pm.contact_area_rectangle(0.2, 0.25) == pytest.approx(0.05)
    assert pm.contact_area_ellipse(0.2, 0.25) == pytest.approx(np.pi / 4 * 0.05)
    assert pm.vertical_deflection(81.5, 4930.0) == pytest.approx(0.016531, rel=1e-4)
    assert pm.lateral_deflection(490.5, 1e5) == pytest.approx(4.905e-3)
    assert pm.torsional_deflection(10.0, 1e5) == pytest.approx(1e-4)


def test_contact_patch_reproduces_the_thesis_hand_off_area():
    """Eq 6.8 with delta = W_w/K_V at the thesis's hand-off wheel gives its 0.151 m^2 target."""
    area = pm.contact_patch_area(0.61, 0.254, 490.5, 2090.0)
    assert area == pytest.approx(0.151, rel=2e-3)
