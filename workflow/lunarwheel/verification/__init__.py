"""Verification (thesis section 6.3): lattice wheels modelled strut by strut, the component
errors e_k against the homogeneous trade-offs and the system-component coupling q_k."""
