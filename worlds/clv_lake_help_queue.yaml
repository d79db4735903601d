# clv_lake with the operator as the single server of thesis chapter 6 (docs/balking.md, "Help
# queue in missions"): bravo's and charlie's battery requests (their critical level) and every
# boat's losing-connection request (leaving the base station's 250 m radio range) queue for the
# one operator, who serves them shortest-job-first with exponential service times (the thesis'
# mu = 0.27 /s for a permission, slower for a recharge); each boat joins or balks by eq. 6.1
# (alpha 10, beta 3) from the requests in the operator's system and the locations left on its
# path. A waiting boat holds station; a balked battery request runs on (and may run flat).
format: flotilla-scenario/1
include: clv_lake.yaml
name: clv_lake_help_queue
description: clv_lake with a help queue (SJF, eq. 6.1 balking)

mission:
  help_queue:
    discipline: sjf
    types:
      battery_recharge: {service: {distribution: exponential, rate_per_s: 0.1}}
      losing_connection: {service: {distribution: exponential, rate_per_s: 0.27}}
    policy: {dynamic_threshold: {alpha: 10, beta: 3}}
