# engine/fields: current and wind fields evaluated from the world spec. Shared by physics and the
# renderer (which must not link Bullet), so they live apart from engine/physics.
flotilla_library(fields
  SOURCES current_field.cc wind_field.cc)
