$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Cell optimisation (thesis section 6.2, Appendix B): for each trade-off of the component
  campaign, the unit cell and base material whose effective orthotropic properties match it
  while no strut yields or buckles under the trade-off's strain histories.
type: object
additionalProperties: false
properties:
  targets:
    type: string
    enum: [campaign, thesis]
    description: >
      Source of the target materials (-): 'campaign' reads component/tradeoffs.parquet and its
      strain histories; 'thesis' uses thesis Table 6-4 with the representative strain envelope.
    default: campaign
  cell_types:
    type: array
    description: >
      Cell families fitted with every property (-). Closed forms of Appendix B: cubic, bcc, fcc,
      cuboctahedron, hexagonal, reentrant; frame homogenisation: ortho_cubic, ortho_bcc,
      ortho_bcc_pure, ortho_fcc, ortho_octet, ortho_cuboctahedron, ortho_diamond, hexagonal_frame.
    items:
      type: string
      enum: [cubic, bcc, fcc, cuboctahedron, hexagonal, reentrant, ortho_cubic, ortho_bcc,
             ortho_bcc_pure, ortho_fcc, ortho_octet, ortho_cuboctahedron, ortho_diamond,
             hexagonal_frame]
    minItems: 1
    uniqueItems: true
    default: [cubic, bcc, fcc, cuboctahedron, hexagonal, ortho_fcc, ortho_diamond, hexagonal_frame]
  materials:
    type: array
    description: Base materials of the struts (-), keys of lunarwheel.cells.materials.MATERIALS.
    items:
      type: string
      enum: [SS304, Al3003, Al5052, Ti6Al4V, PP]
    minItems: 1
    uniqueItems: true
    default: [SS304, Al3003, Al5052, Ti6Al4V, PP]
  single_property_fits:
    type: array
    description: >
      Single-property variants of eq 6.5 (-): thesis Table 6-7 fits the cubic cell to G_zx,
      Table 6-8 the cuboctahedron to E_zz.
    items:
      type: object
      additionalProperties: false
      required: [cell, property]
      properties:
        cell:
          type: string
          description: Cell family (-).
          enum: [cubic, bcc, fcc, cuboctahedron, hexagonal, reentrant, ortho_cubic, ortho_bcc,
                 ortho_bcc_pure, ortho_fcc, ortho_octet, ortho_cuboctahedron, ortho_diamond,
                 hexagonal_frame]
          default: cubic
        property:
          type: string
          description: Property fitted alone (Pa for moduli, - for Poisson's ratios).
          enum: [E_xx, E_yy, E_zz, G_xy, G_yz, G_zx, nu_xy, nu_yz, nu_zx]
          default: G_zx
    default:
      - {cell: cubic, property: G_zx}
      - {cell: cuboctahedron, property: E_zz}
  t_min:
    type: number
    description: Smallest strut thickness t_cell (m), eq 6.5; below t_max.
    exclusiveMinimum: 0
    maximum: 0.1
    default: 0.00035
  t_max:
    type: number
    description: Largest strut thickness t_cell (m), eq 6.5.
    exclusiveMinimum: 0
    maximum: 0.1
    default: 0.008
  cell_length_min:
    type: number
    description: >
      Smallest cell edge or wall length (m); below cell_length_max, or below
      (D_w - D_h) / 10 when that is null.
    exclusiveMinimum: 0
    maximum: 1
    default: 0.002
  cell_length_max:
    type: [number, "null"]
    description: >
      Largest cell edge or wall length (m); null takes (D_w - D_h) / 10 of eq 6.5 from the
      system targets (or D_w, D_h below).
    exclusiveMinimum: 0
    maximum: 1
    default: null
  D_w:
    type: number
    description: Wheel diameter (m) for the cell-size bound when no system targets exist.
    exclusiveMinimum: 0
    maximum: 10
    default: 0.61
  D_h:
    type: number
    description: Hub diameter (m) for the cell-size bound when no system targets exist; below D_w.
    exclusiveMinimum: 0
    maximum: 10
    default: 0.3
  slenderness_min:
    type: number
    description: Smallest strut length over thickness (-), the validity limit of the beam model.
    minimum: 1
    maximum: 1000
    default: 5
  yield_safety:
    type: number
    description: Safety factor on the strut von Mises stress against yield (-).
    minimum: 1
    maximum: 100
    default: 1.0
  buckling_safety:
    type: number
    description: Safety factor on the compressive strut force against the Euler load (-).
    minimum: 1
    maximum: 100
    default: 1.0
  buckling_length_factor:
    type: number
    description: Euler effective length factor K of the struts (-); 1 is pinned-pinned.
    minimum: 0.5
    maximum: 2
    default: 1.0
  timoshenko:
    type: boolean
    description: Shear-flexible (Timoshenko) struts in the frame homogenisation (-).
    default: true
  n_starts:
    type: integer
    description: Latin-hypercube starts of SLSQP per fit (-).
    minimum: 1
    maximum: 100
    default: 4
  maxiter:
    type: integer
    description: SLSQP iterations per start (-).
    minimum: 1
    maximum: 10000
    default: 150
  seed:
    type: integer
    description: Seed of the starts and of the envelope directions (-).
    minimum: 0
    maximum: 4294967295
    default: 0
  envelope_directions:
    type: integer
    description: Random strain-space directions used to pick the extreme states of a history (-).
    minimum: 0
    maximum: 100000
    default: 200
  representative:
    type: object
    description: >
      Representative strain envelope used without strain histories: the wheel load over the
      contact patch with Coulomb tractions, through the target's compliance.
    additionalProperties: false
    default: {}
    properties:
      wheel_load:
        type: number
        description: Wheel load W_w (N), thesis Table 6-1.
        exclusiveMinimum: 0
        maximum: 1.0e+6
        default: 490.5
      contact_area:
        type: number
        description: Contact patch area (m^2); 0.029 is the ML solution's patch (thesis 6.1.3).
        exclusiveMinimum: 0
        maximum: 10
        default: 0.029
      friction:
        type: number
        description: Wheel-ground friction coefficient (-), thesis Table 6-1.
        minimum: 0
        maximum: 2
        default: 0.3
