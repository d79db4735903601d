# Test scenario: lake_incidents with the standard execution model (clv_standard, no interrupts).
format: flotilla-scenario/1
include: lake_incidents.yaml
name: lake_incidents_standard
mission:
  plan: ../../../plans/clv_standard.yaml
  execution: standard
