$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Verification (thesis section 6.3): each trade-off's best feasible cells tessellated into a
  lattice wheel, simulated strut by strut in both drive scenarios, and compared with the
  homogeneous trade-off (Table 6-10) and the system targets (Table 6-11).
type: object
additionalProperties: false
properties:
  per_tradeoff:
    type: integer
    minimum: 1
    maximum: 50
    description: >
      Feasible full fits verified per trade-off, smallest e_s first (-). Each costs two
      wheelsim runs of the lattice wheel.
    default: 1
  cell_types:
    type: [array, "null"]
    description: >
      Only these cell families are verified (-); null takes any feasible cell.
    items:
      type: string
      enum: [cubic, bcc, fcc, cuboctahedron, hexagonal, reentrant, ortho_cubic, ortho_bcc,
             ortho_bcc_pure, ortho_fcc, ortho_octet, ortho_cuboctahedron, ortho_diamond,
             hexagonal_frame]
    minItems: 1
    uniqueItems: true
    default: null
  arrangement:
    type: [string, "null"]
    enum: [cylindrical, cartesian, null]
    description: >
      How cells fill the annulus (-): cylindrical (cell z radial, x circumferential, y axial)
      or cartesian (cells along x, y, z, clipped at hub and tread); null follows
      component.material_axes, the axes the homogeneous wheel and the cell fit assumed.
    default: null
  band:
    type: object
    additionalProperties: false
    description: Divisions of the tread shells the strut ends are tied to.
    default: {}
    properties:
      circumferential:
        type: integer
        minimum: 8
        maximum: 2000
        description: Shells around the tread (-).
        default: 64
      axial:
        type: integer
        minimum: 1
        maximum: 200
        description: Shells across the tread (-).
        default: 8
  skin:
    type: object
    additionalProperties: false
    description: >
      Tread skin used when the component campaign models no tread band: beams have no
      contact area, so the contact needs a surface. Polypropylene, 1 mm: its membrane
      stiffness E t (1.5 MN/m) is small against the lattice's.
    default: {}
    properties:
      thickness:
        type: number
        exclusiveMinimum: 0
        maximum: 0.05
        description: Skin thickness (m).
        default: 0.001
      E:
        type: number
        exclusiveMinimum: 0
        description: Skin Young's modulus (Pa).
        default: 1.5e+9
      nu:
        type: number
        minimum: -0.99
        maximum: 0.49
        description: Skin Poisson's ratio (-).
        default: 0.42
      density:
        type: number
        exclusiveMinimum: 0
        description: Skin density (kg/m^3).
        default: 905.0
  strut_elements:
    type: integer
    minimum: 1
    maximum: 16
    description: >
      Beam elements per strut (-). One element cannot buckle (its bending is linear and its
      axial force never turns it sideways); four, with the initial bow below, carry a
      pin-ended strut's Euler load within a few per cent, so the direct model buckles.
      Each costs one more node per strut and a shorter stable step.
    default: 4
  imperfection:
    type: number
    minimum: 0
    maximum: 0.05
    description: >
      Initial bow of every strut (-): its inner nodes lie off the chord on a half sine of
      this amplitude over the strut length (1e-3: 0.03 mm on a 3 cm strut, within the
      straightness of a drawn wire), so a compressed strut starts to bend.
    default: 0.001
  dt:
    type: number
    minimum: 0
    description: >
      Target time step of the lattice runs (s), reached by selective mass scaling (the
      rigid-body motion keeps its inertia); 0 = the stable step, about 3e-6 s for 0.35 mm
      steel struts of 3 cm.
    default: 5.0e-5
  frames:
    type: integer
    minimum: 0
    maximum: 1000
    description: >
      ParaView frames per run (-); the peak strut utilisations are read from them, so 0
      leaves those columns empty.
    default: 20
  timeout:
    type: number
    exclusiveMinimum: 0
    description: Wall-clock limit of one lattice run (s).
    default: 7200.0
