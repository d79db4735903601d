# A plan of generic tokens only (test data for tests/verify/pnml_export_test.cc): it fits a P/T net
# and exports to PNML. A job counter: `idle` starts two jobs, each job finishes on its own event.
flotilla_plan: 1
name: generic_counter
description: two jobs counted with generic tokens

places:
  - name: idle
    start: true
  - name: running
  - name: finished
  - name: end
    end: true
transitions:
  - name: start_jobs
    inputs: [SignalLow]
    from: {idle: ">= 1 G"}
    to: {running: add 2 G, idle: consume 1 G}
  - name: finish_job
    inputs: [ProxyEnteredArea]
    from: {running: ">= 1 G"}
    to: {finished: take 1 G}
  - name: all_done
    from: {finished: ">= 2 G"}
    to: {end: [take 2 G]}
