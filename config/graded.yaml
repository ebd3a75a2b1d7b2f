# The six-layer graded wheel of thesis section 6.1.3 (Figure 6.2): six radial material
# layers of equal thickness, 60 design variables, about 6000 evaluations (the thesis's
# estimate of what the problem needs; it was never finished there). Same code and rules
# as the homogeneous campaign: only the layers and the budget differ.
campaign: graded
component:
  evaluator: wheelsim
  geometry: {source: explicit, D_w: 0.61, b_w: 0.254, D_h: 0.3, ground_gap: 0.0005}
  mesh: {radial: 6, circumferential: 72, axial: 6}
  layers: 6
  material_axes: cylindrical
  tread_band: {enabled: true, thickness: 0.0005}
  algorithm:
    population: 10
    evaluations: 6000
    seed: 1
