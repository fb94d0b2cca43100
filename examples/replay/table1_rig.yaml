# An FDI replay configuration for the reference paper's IMU: six gyros and six
# accelerometers on the dodecahedron axes, case aligned with the body, sampled at 100 Hz,
# with the paper's Table 1 error sigmas (the compensation filter's prior) and noise, and
# both FDI channels as the shipped paper scenarios fly them. The imu and fdi sections take
# the keys of a scenario's (docs/scenario_reference.md), without position_m and csv.
#
#   rocketsim fdi replay DATA.csv --config examples/replay/table1_rig.yaml [--set fdi.accel.pfa=1e-4]
name: table1_rig
samples: rate              # rate: gyro_<i>_rad_s, accel_<i>_m_s2; increment: gyro_<i>_rad, accel_<i>_m_s
imu:
  rate_hz: 100             # the data's sample rate: t_s must step by 1 / rate_hz
  gyro_axes: dodecahedron
  accel_axes: dodecahedron
  gyro: {model: table1}
  accel: {model: table1}
  # Faults known to be in the data (optional): summary.json scores their detection and
  # isolation, and fdi_<channel>.csv's fault_active marks them when the data has no
  # <channel>_<i>_fault columns. This one is the paper's 0.5 mg step (paper_accel_step).
  faults:
    - {channel: accel, sensor: 1, type: step, onset_s: 30.0, bias_mg: 0.5}
fdi:
  gyro: {pfa: 1.0e-6, decide: compensated, regressor: ls, settle_s: 5}
  accel: {pfa: 1.0e-6, decide: compensated, regressor: ls, settle_s: 5}
