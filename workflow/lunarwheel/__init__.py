"""lunarwheel: multi-objective design of compliant (non-pneumatic) lunar rover wheels.

Stages (thesis chapter 3): the system level (closed-form models, chapter 4), the component
level (explicit FE campaign with the ``wheelsim`` solver, section 6.1), cell optimisation
(section 6.2) and verification (section 6.3). Every stage is callable without Snakemake.
"""

__version__ = "0.1.0"
