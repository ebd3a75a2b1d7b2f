$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Component level campaign (thesis section 6.1): the homogeneous orthotropic wheel optimised
  by NSGA-II on two explicit FE drive scenarios (Table 6-1). The defaults are the thesis
  campaign (Table 6-2: population 10, 1000 evaluations) on a coarse mesh.
type: object
additionalProperties: false
properties:
  evaluator:
    type: string
    enum: [wheelsim, zdt1]
    description: >
      What scores a design: the explicit FE solver wheelsim on both scenarios (the real
      problem), or the analytic ZDT1 test problem through the same rules and files (to
      prove the orchestration against pymoo's in-process NSGA-II).
    default: wheelsim
  solver:
    type: string
    description: Path of the wheelsim executable, relative to the project root or absolute.
    default: solver/build/wheelsim
  evaluations_per_job:
    type: integer
    minimum: 1
    maximum: 100000
    description: >
      Evaluations (designs x scenarios, -) run by one evaluation job: consecutive ones of a
      generation, design by design (2 = one design's both scenarios with wheelsim). A job
      runs as many at once as it has threads (--cores locally, cpus_per_task on Slurm).
      It changes no result, only how many jobs, processes and Slurm jobs a generation
      costs: on config/config.yaml 20 instead of 1 cut the CPU time of the orchestration
      from 1.29 to 0.37 s per evaluation (README, "Speed").
    default: 20
  geometry:
    type: object
    additionalProperties: false
    description: Wheel geometry (m); from the system stage or explicit.
    default: {}
    properties:
      source:
        type: string
        enum: [explicit, system]
        description: >
          explicit = the values below; system = keys D_w, b_w, D_h of
          results/<campaign>/system/targets.json (m).
        default: explicit
      D_w:
        type: number
        exclusiveMinimum: 0
        maximum: 10
        description: Outer wheel diameter (m), thesis 0.61 m.
        default: 0.61
      b_w:
        type: number
        exclusiveMinimum: 0
        maximum: 5
        description: Wheel width along the axle (m), thesis 0.254 m.
        default: 0.254
      D_h:
        type: number
        exclusiveMinimum: 0
        maximum: 10
        description: Hub diameter (m), thesis 0.3 m; must be below D_w.
        default: 0.3
      ground_gap:
        type: number
        minimum: 0
        maximum: 0.01
        description: Initial gap between the lowest tread node and the ground z = 0 (m).
        default: 0.0005
  mesh:
    type: object
    additionalProperties: false
    description: Structured hexahedral mesh of the annulus (divisions, -).
    default: {}
    properties:
      radial:
        type: integer
        minimum: 1
        maximum: 64
        description: Element layers through the annulus thickness (-); a multiple of layers.
        default: 6
      circumferential:
        type: integer
        minimum: 8
        maximum: 1024
        description: Elements around the circumference (-).
        default: 48
      axial:
        type: integer
        minimum: 1
        maximum: 64
        description: Elements across the width (-).
        default: 4
  layers:
    type: integer
    enum: [1, 6]
    description: >
      Radial material layers (-): 1 = the homogeneous wheel (10 design variables), 6 = the
      graded wheel of thesis Figure 6.2 (60 design variables), equal radial thickness.
    default: 1
  material_axes:
    type: string
    enum: [cylindrical, cartesian]
    description: >
      Orientation of the design's x, y, z material axes in each element: cylindrical =
      the axes at the contact patch carried round the wheel (x circumferential, y axial,
      z radial); cartesian = the global x, y, z in the reference configuration.
    default: cylindrical
  base_density:
    type: number
    exclusiveMinimum: 0
    maximum: 30000
    description: >
      Density of the cell base material (kg/m^3); element density = rho_rel times it.
      Default 7804 kg/m^3, the steel of the cell stage (thesis Table 6-5).
    default: 7804.0
  design_space:
    type: object
    additionalProperties: false
    description: Bounds of the physical design variables (eq 6.1, lower bounds chosen).
    default: {}
    properties:
      rho_rel:
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 1}
        minItems: 2
        maxItems: 2
        description: Relative density bounds (-), eq 6.1 upper bound 0.91; lower below upper.
        default: [0.01, 0.91]
      modulus:
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+12}
        minItems: 2
        maxItems: 2
        description: Young's modulus bounds E_xx, E_yy, E_zz (Pa), eq 6.1 upper bound 1e+7 Pa; lower below upper.
        default: [1.0e+4, 1.0e+7]
      shear_modulus:
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+12}
        minItems: 2
        maxItems: 2
        description: Shear modulus bounds G_xy, G_yz, G_zx (Pa), eq 6.1 upper bound 1e+7 Pa; lower below upper.
        default: [1.0e+4, 1.0e+7]
      poisson:
        type: array
        items: {type: number, minimum: -1, maximum: 1}
        minItems: 2
        maxItems: 2
        description: Poisson's ratio bounds nu_xy, nu_yz, nu_zx (-), eq 6.1 [-0.5, 0.5]; lower below upper.
        default: [-0.5, 0.5]
  tread_band:
    type: object
    additionalProperties: false
    description: Thin steel band of shells on the outer surface (thesis section 6.1).
    default: {}
    properties:
      enabled:
        type: boolean
        description: Model the band (shell elements on the outer surface) (-).
        default: false
      thickness:
        type: number
        exclusiveMinimum: 0
        maximum: 0.05
        description: Band thickness (m).
        default: 0.0005
      E:
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e+13
        description: Band Young's modulus (Pa), steel.
        default: 2.0e+11
      nu:
        type: number
        minimum: -0.99
        maximum: 0.49
        description: Band Poisson's ratio (-).
        default: 0.3
      density:
        type: number
        exclusiveMinimum: 0
        maximum: 30000
        description: Band density (kg/m^3).
        default: 7850.0
  scenarios:
    type: object
    additionalProperties: false
    description: >
      The two drive scenarios of Table 6-1 (real, uncompressed values). A scenario given in
      part keeps the rest of its own default below (the obstacle its step, the manoeuvre its
      lateral speed); only keys neither gives take the generic defaults of $defs/scenario.
    default: {}
    properties:
      maneuver:
        type: object
        $ref: "#/$defs/scenario"
        description: Skid-steer manoeuvre; gives the maximum lateral deflection.
        default: {load: 490.5, omega: 0.29, vx: 0.0, vy: 0.3, mu: 0.3, obstacle_height: 0.0, drive_distance: 0.15}
      obstacle:
        type: object
        $ref: "#/$defs/scenario"
        description: Drive over a step; gives the RMS contact area and the maximum torsion.
        default: {load: 490.5, omega: 0.29, vx: 0.1, vy: 0.0, mu: 0.3, obstacle_height: 0.03, drive_distance: 0.2}
  soil:
    type: object
    additionalProperties: false
    description: >
      The terramechanics ground of the scenarios with ground terramechanics (solver/DECK.md,
      *SOIL). The Bekker, Janosi-Hanamoto and cohesion values are the system level's (Table
      4-5, system.environment): the workflow copies them here from the same config, so they
      are not given in this section; the defaults below are the system level's defaults,
      for the component stage run on its own.
    default: {}
    properties:
      cohesion: {type: number, minimum: 0, maximum: 1.0e+6, description: "Soil cohesion c (Pa), system.environment.cohesion.", default: 170.0}
      friction_angle_deg: {type: number, minimum: 0, exclusiveMaximum: 90, description: "Internal friction angle phi (deg), system.environment.friction_angle_deg.", default: 37.0}
      sinkage_exponent: {type: number, exclusiveMinimum: 0, maximum: 3, description: "Bekker sinkage exponent n (-), system.environment.sinkage_exponent.", default: 1.0}
      k_c: {type: number, minimum: 0, maximum: 1.0e+8, description: "Bekker cohesive modulus k_c (Pa/m^(n-1)), system.environment.k_c.", default: 1400.0}
      k_phi: {type: number, exclusiveMinimum: 0, maximum: 1.0e+10, description: "Bekker frictional modulus k_phi (Pa/m^n), system.environment.k_phi.", default: 820000.0}
      shear_modulus_k: {type: number, exclusiveMinimum: 0, maximum: 1.0, description: "Janosi-Hanamoto shear deformation modulus K (m), system.environment.shear_modulus_k.", default: 0.02}
      unload_modulus:
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e+12
        description: >
          Slope of the soil's elastic unloading and reloading below its plastic sinkage
          (Pa/m); not in Table 4-5. Wong's k_u = k_0 + A_u z_max for dry sands gives 1e7 to
          1e8 Pa/m at the thesis wheel's 2-3 cm of sinkage; 4e7 is about 50 times the virgin
          curve's slope k_c / b + k_phi.
        default: 4.0e+7
      bekker_length:
        type: number
        minimum: 0
        maximum: 100
        description: >
          The length b of Bekker's k_c / b (m); 0 takes the wheel width b_w (Bekker's plate
          width). The system level's eq 4.8 writes the contact length L_w instead; with
          Table 4-5's k_c (1400) against k_phi (820000) the two differ by under 1 % in
          k_c / b + k_phi.
        default: 0.0
  simulation:
    type: object
    additionalProperties: false
    description: Solver settings shared by every evaluation.
    default: {}
    properties:
      time_compression:
        type: number
        minimum: 1
        maximum: 1000
        description: >
          Factor (-) by which the drive velocities and spin rate are raised and the drive
          time shortened (same distance and slip): the drive is quasi-static, so this buys
          steps at the price of inertia effects.
        default: 1.0
      settle_time:
        type: number
        exclusiveMinimum: 0
        maximum: 100
        description: Settling phase, load ramped on with damping (s).
        default: 0.3
      settle_damping:
        type: number
        minimum: 0
        maximum: 1.0e+5
        description: Mass-proportional damping while settling (1/s).
        default: 60.0
      drive_damping:
        type: number
        minimum: 0
        maximum: 1.0e+5
        description: >
          Damping of the motion relative to the hub while driving (1/s): it calms the
          vibrations the start-up ramp leaves without dragging the rolling, sliding wheel.
          It resists deformation rates, so it adds to the force of a wheel denting on the
          step (solver/DECK.md, DRIVE_DAMPING). On config/thesis.yaml (MT design) half of
          75 1/s moves every objective by less than 1.5 %; with 300 1/s (and mass scaling to
          1e-4 s) the obstacle's maximum torsion was 16 % above the run without mass scaling.
        default: 75.0
      drive_ramp_fraction:
        type: number
        minimum: 0
        exclusiveMaximum: 1
        description: >
          Fraction of the drive time over which spin and velocity ramp up smoothly (-),
          below 1: the objectives are measured after the ramp.
        default: 0.2
      dt:
        type: number
        minimum: 0
        maximum: 1
        description: >
          Target time step for mass scaling (s); 0 = the stable step, no scaling. Refused at
          load when a scenario's run would need more than max_steps steps of it, or when even
          the most favourable design of the design space (softest, densest) would get more
          than the solver's MAX_ADDED_MASS (100 times the wheel's mass) added to the ring of
          elements on the hub (a lower bound, lunarwheel.config_relations).
        default: 0.0
      contact_factor:
        type: number
        minimum: 2
        maximum: 1000
        description: >
          Times each tread node's contact spring counts in the solver's stable step
          (CONTACT_FACTOR of *CONTROL, solver/DECK.md), doubled in the obstacle scenario,
          where a node can press on the ground and the step at once. The solver's own
          default, 24, resolves impacts; the rolling wheel touches slowly: on
          config/config.yaml 24 instead of 4 moves every objective by less than 0.4 % and
          takes 2.3 (manoeuvre) and 1.7 (obstacle) times the steps. No effect on runs with
          mass scaling (dt > 0), which count the springs 4 times (8 with the obstacle).
        default: 4.0
      gravity:
        type: number
        minimum: 0
        maximum: 30
        description: Gravity on the wheel's own mass (m/s^2), lunar 1.62 m/s^2.
        default: 1.62
      hub_mass:
        type: number
        minimum: 0
        maximum: 1.0e+4
        description: Mass of the rigid hub (kg).
        default: 5.0
      energy_tol:
        type: number
        exclusiveMinimum: 0
        maximum: 10
        description: Relative energy error at which a run is failed (-).
        default: 0.2
      max_steps:
        type: integer
        minimum: 1
        maximum: 2000000000
        description: Step limit of one run (-); a run needing more fails (the solver's MAX_STEPS range).
        default: 5000000
      history_points:
        type: integer
        minimum: 10
        maximum: 100000
        description: Rows of history.csv per run (-).
        default: 400
      timeout:
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e+7
        description: Wall-clock limit of one evaluation (s); beyond it the run is a timeout.
        default: 7200.0
  algorithm:
    type: object
    additionalProperties: false
    description: NSGA-II settings (Table 6-2).
    default: {}
    properties:
      population:
        type: integer
        minimum: 2
        maximum: 10000
        description: Population size (-), Table 6-2.
        default: 10
      evaluations:
        type: integer
        minimum: 1
        maximum: 10000000
        description: >
          Evaluation budget (-), Table 6-2 (rounded up to whole generations); at least one
          population.
        default: 1000
      seed:
        type: integer
        minimum: 0
        maximum: 4294967295
        description: Seed of the driver's random generator (-).
        default: 1
      crossover_eta:
        type: number
        exclusiveMinimum: 0
        maximum: 1000
        description: SBX distribution index (-), Table 6-2.
        default: 20.0
      crossover_probability:
        type: number
        minimum: 0
        maximum: 1
        description: SBX probability per mating (-), Table 6-2.
        default: 0.8
      mutation_eta:
        type: number
        exclusiveMinimum: 0
        maximum: 1000
        description: Polynomial mutation distribution index (-), Table 6-2.
        default: 20.0
      mutation_probability:
        type: number
        minimum: 0
        maximum: 1
        description: Polynomial mutation probability per variable (-), Table 6-2.
        default: 0.2
      tournament_size:
        type: integer
        enum: [2]
        description: Tournament size (-), Table 6-2 (binary tournament).
        default: 2
  hypervolume_reference:
    type: [array, "null"]
    items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+12}
    description: >
      Reference point of the progress hypervolume in objective units (m, 1/m^2, rad for
      wheelsim; - for zdt1), one value per objective of the evaluator; null = [0.2, 1000,
      0.2] (wheelsim) or [1.1, 1.1] (zdt1).
    default: null
  tradeoffs:
    type: object
    additionalProperties: false
    description: >
      Weights w1, w2, w3 (-) of eq 6.4 for TO-1..3 (Table 6-3), on the objectives
      max lateral deflection, 1/RMS contact area, max torsion, each divided by its largest
      value over the feasible evaluations. Each triple sums to 1.
    default: {}
    properties:
      TO-1:
        type: array
        $ref: "#/$defs/weights"
        description: Trade-off 1 weights (-), Table 6-3.
        default: [0.16666666666666666, 0.16666666666666666, 0.6666666666666666]
      TO-2:
        type: array
        $ref: "#/$defs/weights"
        description: Trade-off 2 weights (-), Table 6-3.
        default: [0.16666666666666666, 0.6666666666666666, 0.16666666666666666]
      TO-3:
        type: array
        $ref: "#/$defs/weights"
        description: Trade-off 3 weights (-), Table 6-3.
        default: [0.25, 0.5, 0.25]
      strain_interval:
        type: number
        exclusiveMinimum: 0
        maximum: 100
        description: Time between strain frames of the trade-off re-runs (s, compressed time).
        default: 0.005
      frames:
        type: integer
        minimum: 0
        maximum: 1000
        description: >
          ParaView frames (VTU files and a .pvd series) written by each trade-off re-run,
          equally spaced over the run (-); 0 writes none.
        default: 20
$defs:
  weights:
    type: array
    items: {type: number, minimum: 0, maximum: 1}
    minItems: 3
    maxItems: 3
  scenario:
    type: object
    additionalProperties: false
    properties:
      load:
        type: number
        minimum: 0
        maximum: 1.0e+6
        description: Vertical hub load W_w (N).
        default: 490.5
      omega:
        type: number
        minimum: -100
        maximum: 100
        description: Spin rate about +y (rad/s).
        default: 0.29
      vx:
        type: number
        minimum: -10
        maximum: 10
        description: Forward hub velocity (m/s); vx and vy not both 0.
        default: 0.0
      vy:
        type: number
        minimum: -10
        maximum: 10
        description: Lateral hub velocity (m/s).
        default: 0.0
      mu:
        type: number
        minimum: 0
        maximum: 2
        description: Coulomb friction coefficient with ground and step (-).
        default: 0.3
      obstacle_height:
        type: number
        minimum: 0
        maximum: 1
        description: Step height (m); 0 = no step; below the axle (D_w / 2).
        default: 0.0
      obstacle_clearance:
        type: number
        minimum: 0
        maximum: 1
        description: Gap between the tread and the step's front face at rest (m).
        default: 0.01
      obstacle_edge_radius:
        type: number
        minimum: 0
        maximum: 1
        description: >
          Radius of the step's rounded edge (m), at most obstacle_height. Keep it several
          contact penetrations (about 0.3 mm on the thesis wheel): at a sharp edge a tread
          node line hooks under the edge (solver/DECK.md, *OBSTACLE).
        default: 0.005
      drive_distance:
        type: number
        exclusiveMinimum: 0
        maximum: 100
        description: Distance the hub travels in the drive phase (m).
        default: 0.1
      ground:
        type: string
        enum: [rigid, terramechanics, continuum]
        description: >
          The ground under the wheel: rigid (the plane z = 0, penalty contact with Coulomb
          friction mu), terramechanics (wheelsim's *SOIL: a Bekker-Wong / Janosi-Hanamoto
          height field with the soil of component.soil, which is the system level's Table
          4-5 soil; mu then acts on the step only) or continuum (a Drucker-Prager regolith:
          not implemented yet, refused). The soil is far softer than the rigid plane: give
          simulation.settle_time long enough for the wheel to sink (on the default campaign's
          wheel and settle time the maneuver has sunk 11.6 mm when its drive starts and 28 mm
          at its end), or the measured drive includes the sinking.
        default: rigid
