# Soft gyro fault during the yaw weave: gyro 1 drifts at 0.02 deg/h per second from 40 s
# (0.5 deg/h, ten times the 1-sigma bias, after 25 s; 1.2 deg/h at 100 s).
base: analysis_base
name: analysis_gyro_ramp
description: Gyro 1 ramp 0.02 deg/h/s from 40 s, dispersed truth
imu:
  faults:
    - {channel: gyro, sensor: 1, type: ramp, onset_s: 40.0, rate_deg_h_per_s: 0.02}
