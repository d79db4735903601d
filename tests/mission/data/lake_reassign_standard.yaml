# Test scenario: lake_pullout with the reassignment strategy and no interrupts (Table 5.4).
format: flotilla-scenario/1
include: lake_pullout.yaml
name: lake_reassign_standard
mission:
  plan: ../../../plans/clv_standard.yaml
  execution: standard_reassign
