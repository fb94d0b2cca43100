# Hard accelerometer fault during the yaw weave: a 0.5 mg step on accelerometer 1 at 40 s.
base: analysis_base
name: analysis_accel_step
description: Accelerometer 1 step 0.5 mg at 40 s, dispersed truth
imu:
  faults:
    - {channel: accel, sensor: 1, type: step, onset_s: 40.0, bias_mg: 0.5}
