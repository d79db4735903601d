# clv_lake_help_queue with a learned balking policy: each boat decides on its own LocalState-OQ
# Q-table (<request type, tasks left, requests in the operator's system>, thesis 6.3) trained on the
# abstract team model, so one can check how a policy learned there transfers to the physics
# (docs/balking.md, "Help queue in missions"). The table was made with
#   flotilla learn balking --method oq --episodes 5000 --seeds 1 --seed 1 -o OUT
# (default settings: 5 boats, 30 tasks, lambda 0.25, mu 0.27, time_cost rewards) and copied from
# OUT/q_oq_seed0.json; boat i uses table i. The loader refuses a table of another method, schema
# or configuration.
format: flotilla-scenario/1
include: clv_lake.yaml
name: clv_lake_help_queue_learned
description: clv_lake with a help queue and a learned (LocalState-OQ) balking policy

mission:
  help_queue:
    discipline: fifo
    types:
      battery_recharge: {service: {distribution: exponential, rate_per_s: 0.1}}
      losing_connection: {service: {distribution: exponential, rate_per_s: 0.27}}
    policy: {q_table: {file: help_queue/q_oq_seed0.json, method: oq}}
