# Soft accelerometer fault during the yaw weave: accelerometer 1 drifts at 0.01 mg per
# second from 40 s (0.5 mg, ten times the 1-sigma bias, after 50 s).
base: analysis_base
name: analysis_accel_ramp
description: Accelerometer 1 ramp 0.01 mg/s from 40 s, dispersed truth
imu:
  faults:
    - {channel: accel, sensor: 1, type: ramp, onset_s: 40.0, rate_mg_per_s: 0.01}
