# mission_noise_ratio: does the reference paper's "about 5x" rule (compensation stops paying
# once the gyro noise is about five times the dynamic error term) predict where the
# compensated GLT stops mattering for the mission? mission_outcome's flight, dispersions,
# false-alarm budget and mission tolerances, with gyro faults only (steps and ramps, sizes
# log-uniform from 0.3 to 30,000 times the Table 1 layout's smallest detectable step) and the
# gyros' white noise swept as multiples of Table 1 (0.01 deg/h per sample): at 1x the noise
# is 0.12-0.18 of the dynamic error term (docs/verification/paper_reproduction.md), at 10x
# about 1.5, at 100x about 15, past the rule's 5. The sizes' yardstick is the Table 1 noise
# at every sweep value, so each value sees the same physical faults. Run i flies value
# i mod 3; the thresholds are calibrated per configuration and sweep value (199 flights
# each, the fewest a 1 % budget over two channels allows).
name: mission_noise_ratio
description: Orbit insertion with gyro faults at one false-alarm budget as the gyro noise is swept from 1x to 100x Table 1
scenario: orbit_insertion
set: ["duration_s=400", "navigation.csv=false", "fdi.csv=false"]
runs: 600
seed: 2
sweep:
  name: gyro_noise_x_table1
  keys: [imu.gyro.noise_1sigma_deg_h]
  base: [0.01]
  values: [1, 10, 100]
faults:
  probability: 0.8
  channels: [gyro]
  sensors: [1, 6]
  types: [step, ramp]
  onset_s: [160, 340]
  size: {unit: min_step, distribution: log_uniform, range: [0.3, 30000], pfa: 1.0e-6, pd: 0.5,
         ramp_time_s: 100}
  size_bins_min_step: [0.3, 1, 3, 10, 30, 100, 300, 1000, 3000, 10000, 30000]
dispersions:   # mission_outcome's
  thrust_scale: 0.005
  isp_scale: 0.003
  dry_mass_scale: 0.01
  cg_offset_m: [0.03, 0.005, 0.005]
  aero_axial_scale: 0.05
  aero_normal_scale: 0.05
  aero_moment_scale: 0.05
calibration:
  runs: 597
  false_alarm_per_mission: 0.01
configurations:
  - {name: ls, decide: compensated, regressor: ls}
  - {name: raw, decide: raw}
  - {name: off, enabled: false}
fly: each
mission:
  perigee_alt_km: 5
  apogee_alt_km: 5
  inclination_deg: 0.05
  plane_angle_deg: 0.05
