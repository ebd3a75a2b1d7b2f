$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  System level (thesis chapter 4, Appendix A): closed-form wheel, soil, rover and mission
  models, the 14 single-objective problems (eqs 4.58, 4.67), NSGA-II fronts and the
  Appendix A sweeps. Defaults are the thesis's Tables 4-4, 4-5, 4-6, A-3, A-4 and bounds.
type: object
additionalProperties: false
properties:
  reading:
    type: string
    enum: [printed, reconstructed]
    description: Reading of chapter 4 whose optimum is handed to the component level (-).
    default: reconstructed
  readings_reported:
    type: array
    items: {type: string, enum: [printed, reconstructed]}
    minItems: 1
    uniqueItems: true
    description: Readings solved and reported against Tables 4-7 and 4-8 (-).
    default: [printed, reconstructed]
  environment:
    type: object
    additionalProperties: false
    description: Lunar soil and gravity, Table 4-5 (c_env).
    default: {}
    properties:
      gravity: {type: number, exclusiveMinimum: 0, maximum: 30, description: "Gravity g (m/s^2).", default: 1.63}
      cohesion: {type: number, minimum: 0, maximum: 1.0e+6, description: "Soil cohesion C (Pa).", default: 170.0}
      friction_angle_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90, description: "Soil internal friction angle phi (deg).", default: 37.0}
      sinkage_exponent: {type: number, exclusiveMinimum: 0, maximum: 3, description: "Bekker sinkage exponent n (-).", default: 1.0}
      N_c: {type: number, minimum: 0, maximum: 100, description: "Cohesive bearing factor N_c for the bulldozing modulus K_c (-).", default: 1.5}
      N_gamma: {type: number, minimum: 0, maximum: 1000, description: "Frictional bearing factor N_gamma for K_gamma, eq 4.14 (-).", default: 25.0}
      density: {type: number, exclusiveMinimum: 0, maximum: 5000, description: "Soil specific mass gamma (kg/m^3).", default: 1680.0}
      k_c: {type: number, minimum: 0, maximum: 1.0e+8, description: "Bekker cohesive modulus k_c (Pa/m^(n-1)).", default: 1400.0}
      k_phi: {type: number, exclusiveMinimum: 0, maximum: 1.0e+10, description: "Bekker frictional modulus k_phi (Pa/m^n).", default: 820000.0}
      shear_modulus_k:
        type: number
        exclusiveMinimum: 0
        maximum: 1.0
        description: >
          Shear deformation modulus k of eq 4.9 (m); not in Table 4-5. 0.02 m makes the
          reconstructed 20-degree limit bind at K_V = 4.95 kN/m (thesis 4.93).
        default: 0.02
  rover:
    type: object
    additionalProperties: false
    description: Rover, Table 4-6 (c_rover), plus the slip and lateral friction of Table A-3.
    default: {}
    properties:
      mass: {type: number, exclusiveMinimum: 0, maximum: 1.0e+5, description: "Rover mass m_rover without payload (kg).", default: 200.0}
      wheelbase: {type: number, exclusiveMinimum: 0, maximum: 100, description: "Longitudinal wheel spacing L_rover (m).", default: 2.0}
      track: {type: number, exclusiveMinimum: 0, maximum: 100, description: "Lateral wheel spacing B_rover (m).", default: 1.0}
      speed: {type: number, exclusiveMinimum: 0, maximum: 20, description: "Operating speed v (m/s).", default: 0.6}
      excavation_speed: {type: number, exclusiveMinimum: 0, maximum: 20, description: "Excavation speed v_ex (m/s).", default: 0.1}
      wheels: {type: integer, minimum: 1, maximum: 32, description: "Number of wheels N (-).", default: 4}
      slip: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "Wheel slip s (-), Tables A-1 and A-3.", default: 0.2}
      lateral_friction: {type: number, minimum: 0, maximum: 3, description: "Coefficient of lateral resistance mu_s (-), Table A-3.", default: 0.55}
      yaw_rate:
        type: number
        exclusiveMinimum: 0
        maximum: 10
        description: >
          Skid-steer yaw rate Omega_st of eq 4.44 (rad/s); not given by the thesis, default
          identified from Table 4-7 (f_1: P_turn = 8.0 W).
        default: 0.0339
  tool:
    type: object
    additionalProperties: false
    description: Excavation scoop and soil-tool properties, Table 4-6.
    default: {}
    properties:
      width: {type: number, exclusiveMinimum: 0, maximum: 20, description: "Scoop width b_T (m).", default: 1.5}
      depth: {type: number, exclusiveMinimum: 0, maximum: 2, description: "Digging depth d_T (m).", default: 0.08}
      adhesion: {type: number, minimum: 0, maximum: 1.0e+6, description: "Soil-tool adhesion C_a (Pa).", default: 1930.0}
      surcharge: {type: number, minimum: 0, maximum: 1.0e+5, description: "Surcharge q (kg/m^2).", default: 1.0}
      rake_angle_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90, description: "Rake angle beta (deg).", default: 45.0}
      friction_angle_deg: {type: number, minimum: 0, exclusiveMaximum: 90, description: "Soil-tool friction angle delta (deg).", default: 10.0}
      failure_angle_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90, description: "Shear plane failure angle rho (deg).", default: 30.0}
  prospecting:
    type: object
    additionalProperties: false
    description: Prospecting mission, Table 4-4.
    default: {}
    properties:
      distance: {type: number, exclusiveMinimum: 0, maximum: 1.0e+7, description: "Total traverse L_total (m).", default: 5000.0}
      level_fraction: {type: number, minimum: 0, maximum: 1, description: "Share of the traverse on level ground (-).", default: 0.54}
      turn_fraction: {type: number, minimum: 0, maximum: 1, description: "Share of the traverse turning (-).", default: 0.15}
      slopes_deg:
        type: array
        items: {type: number, minimum: 0, exclusiveMaximum: 90}
        minItems: 1
        description: Slope angles of the climbing segments (deg).
        default: [5.0, 10.0, 15.0, 20.0]
      slope_fractions:
        type: array
        items: {type: number, minimum: 0, maximum: 1}
        minItems: 1
        description: Share of the traverse on each slope (-), same order and length as slopes_deg; with level_fraction and turn_fraction they sum to 1.
        default: [0.15, 0.10, 0.05, 0.01]
      climb_slope_deg: {type: number, minimum: 0, exclusiveMaximum: 90, description: "Steepest slope to climb, printed climb limit (deg).", default: 20.0}
      thrust_coefficient_min: {type: number, minimum: 0, maximum: 2, description: "Tractive effort H/W_w required at the slip s, Table A-1 (-).", default: 0.53}
  berm:
    type: object
    additionalProperties: false
    description: Berm building mission, Table 4-4.
    default: {}
    properties:
      height: {type: number, exclusiveMinimum: 0, maximum: 100, description: "Berm height (m).", default: 2.6}
      radius: {type: number, exclusiveMinimum: 0, maximum: 1.0e+4, description: "Berm radius (m).", default: 25.0}
      arc_deg: {type: number, exclusiveMinimum: 0, maximum: 360, description: "Berm arc (deg).", default: 180.0}
      side_slope_deg:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 90
        description: >
          Side slope of the berm's triangular cross-section (deg); not given in the thesis.
          45 deg makes the 2.6 m berm on the 25 m half circle 892 t, the mass with which
          Table 4-8 and Appendix A.1.2's distances and days are reproduced.
        default: 45.0
      haul_distance: {type: number, exclusiveMinimum: 0, maximum: 1.0e+5, description: "Driving per trip besides the excavation run (m): each way (printed reading) or in all, 25 m each way (reconstructed reading).", default: 50.0}
      turn_fraction: {type: number, minimum: 0, maximum: 1, description: "Share of the haul distance turning (-).", default: 0.10}
  bounds:
    type: object
    additionalProperties: false
    description: Design bounds of eqs 4.58 and 4.67 (g_2, g_3), SI units; each lower <= upper, the smallest hub below the largest wheel.
    default: {}
    properties:
      D_w: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 10}, minItems: 2, maxItems: 2, description: "Wheel diameter bounds (m).", default: [0.25, 0.6096]}
      b_w: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 10}, minItems: 2, maxItems: 2, description: "Wheel width bounds (m).", default: [0.1, 0.254]}
      D_h: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 10}, minItems: 2, maxItems: 2, description: "Hub diameter bounds (m); equal bounds fix it (thesis 0.3 m).", default: [0.3, 0.3]}
      K_V: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9}, minItems: 2, maxItems: 2, description: "Vertical stiffness bounds (N/m).", default: [1000.0, 250000.0]}
      K_T: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9}, minItems: 2, maxItems: 2, description: "Torsional stiffness bounds (N m/rad).", default: [500.0, 100000.0]}
      K_L: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9}, minItems: 2, maxItems: 2, description: "Lateral stiffness bounds (N/m).", default: [500.0, 100000.0]}
  ride:
    type: object
    additionalProperties: false
    description: Quarter-car dynamic terrainability, Table A-4; each triple has min < max and the nominal inside.
    default: {}
    properties:
      quarter_mass: {type: number, exclusiveMinimum: 0, maximum: 1.0e+4, description: "Quarter vehicle mass m_w (kg).", default: 50.0}
      speed: {type: number, exclusiveMinimum: 0, maximum: 50, description: "Speed v (m/s), 5 km/h.", default: 1.3888889}
      roughness: {type: number, exclusiveMinimum: 0, maximum: 1, description: "Road roughness constant G_0 (m^2/(cycle/m)).", default: 7.0e-5}
      K_D: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9}, minItems: 3, maxItems: 3, description: "Dynamic stiffness nominal, min, max (N/m).", default: [5000.0, 1000.0, 20000.0]}
      C_D: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9}, minItems: 3, maxItems: 3, description: "Dynamic damping nominal, min, max (N s/m).", default: [1000.0, 500.0, 2000.0]}
  sweeps:
    type: object
    additionalProperties: false
    description: Appendix A sweeps; nominal, min, max of Table A-3 (SI units), min < max and the nominal inside.
    default: {}
    properties:
      points: {type: integer, minimum: 3, maximum: 2001, description: "Samples per swept parameter (-).", default: 41}
      speed: {type: number, exclusiveMinimum: 0, maximum: 50, description: "Forward speed v (m/s), 5 km/h.", default: 1.3888889}
      D_h: {type: number, exclusiveMinimum: 0, maximum: 10, description: "Hub diameter (m).", default: 0.3}
      D_w: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 10}, minItems: 3, maxItems: 3, description: "Wheel diameter nominal, min, max (m).", default: [0.7, 0.05, 1.2]}
      b_w: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 10}, minItems: 3, maxItems: 3, description: "Wheel width nominal, min, max (m).", default: [0.4, 0.01, 1.0]}
      K_V: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9}, minItems: 3, maxItems: 3, description: "Vertical stiffness nominal, min, max (N/m).", default: [5000.0, 1000.0, 10000.0]}
      K_L:
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9}
        minItems: 3
        maxItems: 3
        description: >
          Lateral stiffness nominal, min, max (N/m); Table A-3 prints a nominal of 15 kN/m
          outside its own 0.5-5 kN/m range, read as 1.5 kN/m.
        default: [1500.0, 500.0, 5000.0]
      K_T: {type: array, items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9}, minItems: 3, maxItems: 3, description: "Torsional stiffness nominal, min, max (N m/rad).", default: [5000.0, 500.0, 5000.0]}
      C_r: {type: array, items: {type: number, minimum: 0, maximum: 3}, minItems: 3, maxItems: 3, description: "Rolling resistance coefficient nominal, min, max (-), Tables A-1, A-2.", default: [0.01, 0.01, 0.1]}
      C_st: {type: array, items: {type: number, minimum: 0, maximum: 3}, minItems: 3, maxItems: 3, description: "Steering resistance coefficient nominal, min, max (-).", default: [0.15, 0.15, 0.35]}
      C_t: {type: array, items: {type: number, minimum: 0, maximum: 2}, minItems: 3, maxItems: 3, description: "Tractive effort coefficient at 20 % slip nominal, min, max (-), Table A-2.", default: [0.55, 0.25, 0.95]}
  handoff:
    type: object
    additionalProperties: false
    description: What targets.json hands to the component level (coupling models eqs 6.6-6.8).
    default: {}
    properties:
      objective:
        type: string
        enum: [f1, f2, f3, f4, f5, f6, f7, f8, f9, f10, f11, f12, f13, f14]
        description: >
          Optimum that defines the hand-off (-); f7 (minimum berm-building distance), which
          the thesis calls the best trade-off and whose wheel (0.61 m, 0.254 m, 2.09 kN/m)
          gives its 0.151 m^2 contact-area target.
        default: f7
      wheel_load: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6, description: "Wheel load W_w of the FE drive scenarios, Table 6-1 (N).", default: 490.5}
      lateral_resistance_coefficient:
        type: number
        minimum: 0
        maximum: 3
        description: >
          R_L/W_w in q_1 = R_L/K_L (-); 1.0 reproduces the thesis's 5 mm target
          (490.5 N / 100 kN/m = 4.9 mm).
        default: 1.0
  budget:
    type: object
    additionalProperties: false
    description: Optimiser and sampling budgets (keep small for CI).
    default: {}
    properties:
      slsqp_starts: {type: integer, minimum: 1, maximum: 1000, description: "SLSQP starting points per problem (-).", default: 6}
      ga_population: {type: integer, minimum: 4, maximum: 10000, description: "Genetic algorithm population (-).", default: 30}
      ga_generations: {type: integer, minimum: 1, maximum: 10000, description: "Genetic algorithm generations (-).", default: 30}
      nsga_population: {type: integer, minimum: 4, maximum: 10000, description: "NSGA-II population (-).", default: 40}
      nsga_generations: {type: integer, minimum: 1, maximum: 10000, description: "NSGA-II generations (-).", default: 40}
      seed: {type: integer, minimum: 0, maximum: 4294967295, description: "Random seed of starts, GA and NSGA-II (-).", default: 1}
