"""wheelsim decks of a lattice wheel: the homogeneous evaluation's scenario, strut by strut.

The hub, ground, step, control and output cards are those of the component campaign's
deck (:mod:`lunarwheel.component.deck`: same load, drive, time compression, damping, mass
scaling and step), so a lattice wheel and its homogeneous trade-off differ only in what
fills the annulus. The struts are ``*BEAM SECTION`` beams of the cell's base material,
``RECT`` (square struts, honeycomb walls with their depth along the axle) or ``CIRC``; the
tread is the component's band when it models one, otherwise a thin skin (config
``verification.skin``) that only carries the contact: beams alone have no contact area.
The strut ends on the tread are tied to the band's shells (``*TIE``).
"""

from __future__ import annotations

from ..component.deck import drive_cards

__all__ = ["tread_shell", "lattice_deck_text"]


def _num(value) -> str:
    """Shortest text that reads back as the same float64."""
    return repr(float(value))


def tread_shell(component_settings, skin):
    """``thickness`` (m), ``E`` (Pa), ``nu``, ``density`` (kg/m^3) of the tread shells, and
    ``kind`` (``band`` or ``skin``)."""
    band = component_settings["tread_band"]
    if band["enabled"]:
        return {"kind": "band", **{k: band[k] for k in ("thickness", "E", "nu", "density")}}
    return {"kind": "skin", **{k: skin[k] for k in ("thickness", "E", "nu", "density")}}


def _section_line(elset, lattice, k):
    """``*BEAM SECTION`` of cell strut ``k``."""
    t = float(lattice.t[k])
    if lattice.shape == "circle":
        return f"*BEAM SECTION, ELSET={elset}, MATERIAL=STRUT, SECTION=CIRC, RADIUS={_num(t / 2.0)}"
    width = float(lattice.w[k]) if lattice.shape == "rectangle" else t
    # Width along the axle: the honeycomb walls are extruded along y (the default n1).
    return f"*BEAM SECTION, ELSET={elset}, MATERIAL=STRUT, SECTION=RECT, WIDTH={_num(width)}, HEIGHT={_num(t)}"


def lattice_deck_text(
    component_settings, scenario_name, wheel, cells, material, shell, mesh_include, mesh_sha256, frames=0
):
    """The deck of one lattice wheel in one scenario (solver/DECK.md syntax).

    Parameters
    ----------
    component_settings : dict
        Validated component settings (scenarios, simulation).
    scenario_name : str
        ``maneuver`` or ``obstacle``.
    wheel : LatticeWheel
        The mesh's description (element sets ``S<layer>_<k>``).
    cells : sequence of Lattice
        The cell of each layer.
    material : Material
        The struts' base material.
    shell : dict
        :func:`tread_shell`.
    mesh_include : str
        The mesh file relative to the deck.
    mesh_sha256 : str
        Quoted in a comment, so the deck's text covers the mesh.
    frames : int
        ParaView frames to write.
    """
    scenario = component_settings["scenarios"][scenario_name]
    simulation = component_settings["simulation"]
    geometry = {"D_w": wheel.geometry["D_w"], "ground_gap": wheel.geometry["ground_gap"]}
    lines = [
        f"** lunarwheel lattice wheel ({wheel.arrangement}), scenario {scenario_name}",
        f"** mesh sha256 {mesh_sha256}",
        f"*INCLUDE, INPUT={mesh_include}",
        "*MATERIAL, NAME=STRUT, TYPE=ISOTROPIC",
        f"{_num(material.E)}, {_num(material.nu)}, {_num(material.density)}",
    ]
    for elset in wheel.strut_names:
        layer, k = (int(v) for v in elset[1:].split("_"))
        lines.append(_section_line(elset, cells[layer - 1], k))
    lines += [
        "*MATERIAL, NAME=TREAD, TYPE=ISOTROPIC",
        f"{_num(shell['E'])}, {_num(shell['nu'])}, {_num(shell['density'])}",
        f"*SHELL SECTION, ELSET=BAND, MATERIAL=TREAD, THICKNESS={_num(shell['thickness'])}",
    ]
    if len(wheel.mesh.point_sets["STRUT_TREAD"]):
        lines.append("*TIE, NSET=STRUT_TREAD, ELSET=BAND")
    lines += drive_cards(scenario, simulation, geometry, frames=frames, soil=component_settings.get("soil"))
    return "\n".join(lines) + "\n"
