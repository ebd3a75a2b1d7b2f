"""Closed-form unit-cell models of thesis Appendix B and Table 5-8, re-derived.

Square struts of side ``t`` throughout (``A = t^2``, ``I = t^4 / 12``): with that section
the thesis's single-property cubic fits (Table 6-7) reproduce ``G_zx`` exactly, so it is the
section behind Tables 6-6 to 6-8. Stiffness matrices are in Voigt order 11, 22, 33, 12, 23,
31 with engineering shears. Each model was checked against the periodic frame homogenisation
of :mod:`lunarwheel.cells.homogenise` (tests in ``tests/cells``).
"""
