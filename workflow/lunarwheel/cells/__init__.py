"""Cell optimisation (thesis section 6.2, Appendix B): unit-cell models, numerical
homogenisation of beam lattices, base materials, strut feasibility and the fit of eq 6.5."""
