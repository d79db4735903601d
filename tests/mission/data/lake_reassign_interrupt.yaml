# Test scenario: lake_pullout with the reassignment strategy and interrupts (Table 5.4).
format: flotilla-scenario/1
include: lake_pullout.yaml
name: lake_reassign_interrupt
mission:
  plan: ../../../plans/clv_interrupts_reassign.yaml
  execution: interrupt_reassign
