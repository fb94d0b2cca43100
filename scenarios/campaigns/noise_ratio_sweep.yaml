# noise_ratio_sweep: where does the Kalman parity compensation stop helping? (the
# reference paper's "about 5x" conclusion). Both sensor types' white noise is swept
# together as multiples of Table 1 (0.01 deg/h and 5e-6 g per sample), from a tenth to 100
# times, so the ratio r = noise / motion-dependent parity error runs from well below to well
# above 1. docs/verification/paper_reproduction.md section 3 measures that ratio on this flight: at Table 1
# noise r is 0.12-0.18 for the gyros (the error term is 4-8x larger than the noise), and the
# accelerometers' motion term is 5-7 sigma rms per parity component. Run i flies value
# i mod 7; the runs are fault-free.
# Compared: raw GLT against compensated GLT (ls regressor) at the same per-sample pfa. The
# raw statistic carries the motion-dependent error it does not remove, which shows as
# excess false alarms; compensation helps while those exist and stops helping once the raw
# false-alarm rate has fallen to the compensated one (docs/verification/montecarlo.md reads the result).
name: noise_ratio_sweep
description: Raw vs compensated GLT as the sensor noise is swept from 0.1x to 100x Table 1
scenario: paper_no_fault
set: ["duration_s=200", "navigation.csv=false", "fdi.csv=false"]
runs: 140
seed: 7
sweep:
  name: noise_x_table1
  keys: [imu.gyro.noise_1sigma_deg_h, imu.accel.noise_1sigma_g]
  base: [0.01, 5.0e-6]
  values: [0.1, 0.3, 1, 3, 10, 30, 100]
faults:
  probability: 0.0
  channels: [gyro, accel]
  sensors: [1, 6]
  types: [step]
  onset_s: [30, 150]
  step: {gyro_deg_h: [0.1, 0.1], accel_mg: [0.05, 0.05]}
configurations:
  - {name: raw, decide: raw}
  - {name: ls, decide: compensated, regressor: ls}
fly: ls
