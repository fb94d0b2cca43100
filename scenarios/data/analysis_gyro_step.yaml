# Hard gyro fault during the yaw weave: a 0.5 deg/h step on gyro 1 at 40 s.
base: analysis_base
name: analysis_gyro_step
description: Gyro 1 step 0.5 deg/h at 40 s, dispersed truth
imu:
  faults:
    - {channel: gyro, sensor: 1, type: step, onset_s: 40.0, bias_deg_h: 0.5}
