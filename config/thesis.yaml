# The thesis component campaign (section 6.1): the homogeneous orthotropic wheel, NSGA-II
# with population 10 and 1000 evaluations (Table 6-2), both drive scenarios of Table 6-1,
# the thin steel tread band on the outer surface. The system and cell stages take their
# schema defaults (the thesis values).
campaign: thesis
component:
  evaluator: wheelsim
  geometry: {source: explicit, D_w: 0.61, b_w: 0.254, D_h: 0.3, ground_gap: 0.0005}
  # The thesis wheel (section 6.1): 2 x 86 x 10 = 1,720 hexahedra and a band of 86 x 18 =
  # 1,548 shells on nodes of its own, tied to the core (the thesis bound its shell band to
  # the solid by a contact interface). The solver is verified and benchmarked on it
  # (solver/bench/bench_wheel.py, tests/solver/test_quasi_static.py run these decks).
  mesh: {radial: 2, circumferential: 86, axial: 10}
  layers: 1
  material_axes: cylindrical
  # 1 mm of 304 stainless steel (Table 6-5); the thesis gives no thickness.
  tread_band: {enabled: true, tied_axial: 18, thickness: 0.001, E: 210.0e+9, nu: 0.33, density: 7804.0}
  # quasi_static: the schema's policy per scenario (selective mass scaling of the band to
  # 5.5e-5 s / 4e-5 s, the drive compressed 4 / 2 times, 0.05 s of settling; objectives from
  # 0.25 s of real drive on), which check 11 perturbs on this very wheel (README, "How far
  # the objectives depend on the numerical settings").
  algorithm:
    population: 10
    evaluations: 1000
    seed: 1
    crossover_eta: 20.0
    crossover_probability: 0.8
    mutation_eta: 20.0
    mutation_probability: 0.2
