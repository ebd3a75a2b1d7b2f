# The six-layer graded wheel of thesis section 6.1.3 (Figure 6.2): six radial material
# layers of equal thickness, 60 design variables, about 6000 evaluations (the thesis's
# estimate of what the problem needs; it was never finished there). Same code and rules
# as the homogeneous campaign: only the layers and the budget differ.
campaign: graded
component:
  evaluator: wheelsim
  geometry: {source: explicit, D_w: 0.61, b_w: 0.254, D_h: 0.3, ground_gap: 0.0005}
  mesh: {radial: 6, circumferential: 48, axial: 4}
  layers: 6
  material_axes: cylindrical
  tread_band: {enabled: true, thickness: 0.0005}
  # The steel band limits the stable step to about 1e-5 s; selective mass scaling to
  # 7e-5 s keeps the wheel's rigid-body inertia for a tenth of the steps. Measured on
  # thesis.yaml's wheel (MT design) against the run without mass scaling: obstacle max
  # torsion +1.3 %, RMS area -0.1 %, maneuver lateral deflection +0.6 %; at 1e-4 s the
  # torsion was 16-23 % high (the wheel rings after meeting the step).
  simulation: {dt: 7.0e-5}
  algorithm:
    population: 10
    evaluations: 6000
    seed: 1
