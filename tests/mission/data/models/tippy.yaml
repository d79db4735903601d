# The default air-boat (every key left out) with a hull that capsizes at a small tilt: it stays
# upright at rest but not under way (tests/mission/boat_lost_test.cc).
format_version: 1
hull:
  capsize_angle_deg: 2.0
