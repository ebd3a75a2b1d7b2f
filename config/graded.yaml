# The six-layer graded wheel of thesis section 6.1.3 (Figure 6.2): six radial material
# layers of equal thickness, 60 design variables, about 6000 evaluations (the thesis's
# estimate of what the problem needs; it was never finished there). Same code and rules
# as the homogeneous campaign: only the layers, the radial divisions and the budget differ.
campaign: graded
component:
  evaluator: wheelsim
  geometry: {source: explicit, D_w: 0.61, b_w: 0.254, D_h: 0.3, ground_gap: 0.0005}
  # The thesis wheel's 86 x 10 hexahedra around and across and its tied band of 86 x 18
  # shells (config/thesis.yaml); six elements through the radius instead of two, one per
  # material layer (the radial divisions must be a multiple of the layers).
  mesh: {radial: 6, circumferential: 86, axial: 10}
  layers: 6
  material_axes: cylindrical
  tread_band: {enabled: true, tied_axial: 18, thickness: 0.001, E: 210.0e+9, nu: 0.33, density: 7804.0}
  # quasi_static: the schema's policy, as config/thesis.yaml.
  algorithm:
    population: 10
    evaluations: 6000
    seed: 1
