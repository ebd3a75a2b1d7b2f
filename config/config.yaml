# The embedded default campaign: the thesis problem on a coarse mesh with a small budget, so
# that `make run` finishes in minutes on a 2-core machine. Every key left out takes the
# schema's default (the thesis value); see workflow/schemas/*.schema.yaml.
campaign: default

component:
  evaluator: wheelsim
  # 96 elements around: the contact area counts tread nodes, so the patch must span several
  # of them for the designs' areas to differ by more than one node's share (on 3 x 32 x 3
  # every design had 0.0299-0.0304 m^2 and the trade-offs were picked on that noise).
  mesh: {radial: 2, circumferential: 96, axial: 4}
  tread_band: {enabled: false}   # the steel band costs ~4x per run; thesis.yaml has it
  # The schema's quasi-static policy without mass scaling (without the band the stable step
  # is 6e-5 to 3e-4 s, so a dt would only add steps) and with 0.2 s of settling: the policy's
  # 0.05 s suits the thesis wheel's MT design, but the softest, heaviest designs of the
  # design space still bounce then (the manoeuvre's measured force balance 0.85-0.89 on 4 of
  # 6 random designs, which the solver rightly records as untrusted).
  quasi_static:
    maneuver: {dt: 0.0, settle_time: 0.2}
    obstacle: {dt: 0.0, settle_time: 0.2}
  algorithm: {population: 10, evaluations: 40, seed: 1}

cells:
  cell_types: [cubic, cuboctahedron, hexagonal, ortho_diamond]
  materials: [SS304, PP]
  n_starts: 2
