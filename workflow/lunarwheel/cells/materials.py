"""Base materials of the cell struts.

Values are room-temperature, isotropic, linear-elastic data. Sources:

* ``SS304``: thesis Table 6-5 (density 7804 kg/m^3, E 210 GPa, nu 0.33, yield 860 MPa; the
  yield stress is that of cold-worked 304, annealed sheet yields near 215 MPa).
* ``Al3003``: aluminium 3003-H14, ASM Handbook vol. 2 / MatWeb "Aluminum 3003-H14":
  E 68.9 GPa, nu 0.33, yield 145 MPa, density 2730 kg/m^3.
* ``Al5052``: aluminium 5052-H32, ASM Handbook vol. 2 / MatWeb "Aluminum 5052-H32":
  E 70.3 GPa, nu 0.33, yield 193 MPa, density 2680 kg/m^3.
* ``Ti6Al4V``: Ti-6Al-4V grade 5 annealed, ASM Aerospace Specification Metals data sheet:
  E 113.8 GPa, nu 0.342, yield 880 MPa, density 4430 kg/m^3.
* ``PP``: polypropylene homopolymer, typical of MatWeb's "Overview of materials for
  Polypropylene, Molded": E 1.5 GPa, nu 0.42, yield 32 MPa, density 905 kg/m^3 (the thesis's
  Cell-3 prototype material; its non-linearity is outside this linear model, section 5.3.2).
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Material", "MATERIALS", "get_material"]


@dataclass(frozen=True)
class Material:
    """An isotropic base material.

    Attributes
    ----------
    name : str
        Key in :data:`MATERIALS`.
    E : float
        Young's modulus (Pa).
    nu : float
        Poisson's ratio (-).
    sigma_y : float
        Yield stress (Pa).
    density : float
        Density (kg/m^3).
    """

    name: str
    E: float
    nu: float
    sigma_y: float
    density: float

    @property
    def G(self):
        """Shear modulus ``E / (2 (1 + nu))`` (Pa)."""
        return self.E / (2.0 * (1.0 + self.nu))


MATERIALS = {
    m.name: m
    for m in (
        Material("SS304", 210e9, 0.33, 860e6, 7804.0),
        Material("Al3003", 68.9e9, 0.33, 145e6, 2730.0),
        Material("Al5052", 70.3e9, 0.33, 193e6, 2680.0),
        Material("Ti6Al4V", 113.8e9, 0.342, 880e6, 4430.0),
        Material("PP", 1.5e9, 0.42, 32e6, 905.0),
    )
}


def get_material(name):
    """The base material called ``name``.

    Raises
    ------
    ValueError
        For an unknown name, listing the known ones.
    """
    try:
        return MATERIALS[name]
    except KeyError:
        raise ValueError(f"unknown base material {name!r}; known: {', '.join(MATERIALS)}") from None
