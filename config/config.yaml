# The embedded default campaign: the thesis problem on a coarse mesh with a small budget, so
# that `make run` finishes in minutes on a 2-core machine. Every key left out takes the
# schema's default (the thesis value); see workflow/schemas/*.schema.yaml.
campaign: default

component:
  evaluator: wheelsim
  mesh: {radial: 3, circumferential: 32, axial: 3}
  tread_band: {enabled: false}   # the steel band costs ~4x per run; thesis.yaml has it
  algorithm: {population: 10, evaluations: 40, seed: 1}

cells:
  cell_types: [cubic, cuboctahedron, hexagonal, ortho_diamond]
  materials: [SS304, PP]
  n_starts: 2
