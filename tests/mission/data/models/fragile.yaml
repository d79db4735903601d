# The default air-boat (every key left out) with a hull that is holed by any shore it meets
# faster than 0.5 m/s (tests/mission/boat_lost_test.cc).
format_version: 1
hull:
  aground_speed_mps: 0.5
