$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  A lunarwheel campaign: the study (geometry, missions, scenarios, budgets), never threads,
  resources or output folders. Each stage owns the schema of its own section; every key has
  a default, so an empty section (or an absent one) is a valid campaign.
type: object
additionalProperties: false
properties:
  campaign:
    type: string
    pattern: "^[A-Za-z0-9][A-Za-z0-9_.-]*$"
    description: Name of the campaign; every output goes under results/<campaign>/.
    default: default
  system:
    description: System level (thesis chapter 4, Appendix A).
    $ref: "system.schema.yaml"
    default: {}
  component:
    description: Component level campaign (thesis section 6.1).
    $ref: "component.schema.yaml"
    default: {}
  cells:
    description: Cell optimisation (thesis section 6.2, Appendix B).
    $ref: "cells.schema.yaml"
    default: {}
  verification:
    description: Verification (thesis section 6.3) - lattice wheels modelled strut by strut.
    $ref: "verification.schema.yaml"
    default: {}
