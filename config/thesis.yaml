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
  # 7e-5 s keeps the wheel's rigid-body inertia for a tenth of the steps. Measured on
  # thesis.yaml's wheel (MT design) against the run without mass scaling: obstacle max
  # torsion +1.3 %, RMS area -0.1 %, maneuver lateral deflection +0.6 %; at 1e-4 s the
  # torsion was 16-23 % high (the wheel rings after meeting the step).
  simulation: {dt: 7.0e-5}
  algorithm:
    population: 10
    evaluations: 1000
    seed: 1
    crossover_eta: 20.0
    crossover_probability: 0.8
    mutation_eta: 20.0
    mutation_probability: 0.2
