# The reference paper's 0.5 mg accelerometer step, put at the booster separation of
# ascent_boosters (89.26 s): the specific force drops by about a third within one tick and
# its direction shifts, the moment when the compensation filter's misalignment and scale-
# factor states are least able to tell a sensor bias from the manoeuvre.
base: ascent_boosters
name: boosters_accel_step
description: 0.5 mg step on accelerometer 1 at booster separation (89.26 s), paper FDI
imu:
  faults:
    - {channel: accel, sensor: 1, type: step, onset_s: 89.26, bias_mg: 0.5}
