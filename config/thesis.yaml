# The thesis component campaign (section 6.1): the homogeneous orthotropic wheel, NSGA-II
# with population 10 and 1000 evaluations (Table 6-2), both drive scenarios of Table 6-1,
# the thin steel tread band on the outer surface. The system and cell stages take their
# schema defaults (the thesis values).
campaign: thesis
component:
  evaluator: wheelsim
  geometry: {source: explicit, D_w: 0.61, b_w: 0.254, D_h: 0.3, ground_gap: 0.0005}
  mesh: {radial: 4, circumferential: 48, axial: 4}
  layers: 1
  material_axes: cylindrical
  tread_band: {enabled: true, thickness: 0.0005}
  # The steel band limits the stable step to about 1e-5 s; selective mass scaling to
  # 1e-4 s keeps the wheel's rigid-body inertia and changes the objectives by about 1 %
  # (measured on the coarse mesh) for a tenth of the steps.
  simulation: {dt: 1.0e-4}
  algorithm:
    population: 10
    evaluations: 1000
    seed: 1
    crossover_eta: 20.0
    crossover_probability: 0.8
    mutation_eta: 20.0
    mutation_probability: 0.2
