# fdi_rates: FDI statistics over random faults. Each run flies paper_no_fault for
# 300 s with its own Table 1 sensor errors (drawn from the run's seed), its own vehicle
# dispersions and, in 70 % of the runs, one fault: a step or a ramp on a random gyro or
# accelerometer at a random time after the filters have settled. Four FDI configurations
# watch the same sensor stream of each flight (paired comparison): the raw GLT, and the
# Kalman-compensated GLT with w_hat from least squares (the paper), from the onboard model,
# and from the truth (oracle). The ls configuration flies the vehicle (its isolations
# reconfigure the navigation).
# Fault sizes span undetectable to obvious: steps up to ten times the 1-sigma biases
# (0.5 deg/h, 0.5 mg), ramps reaching them within 25 s to 500 s.
name: fdi_rates
description: Raw GLT vs compensated GLT (ls, model, truth regressors) over random faults
scenario: paper_no_fault
set: ["duration_s=300", "navigation.csv=false", "fdi.csv=false"]
runs: 1000
seed: 1
faults:
  probability: 0.7
  channels: [gyro, accel]
  sensors: [1, 6]
  types: [step, ramp]
  onset_s: [20, 250]
  step: {gyro_deg_h: [0.01, 0.5], accel_mg: [0.01, 0.5]}
  ramp: {gyro_deg_h_per_s: [0.001, 0.02], accel_mg_per_s: [0.001, 0.02]}
dispersions:   # 1-sigma, normal
  thrust_scale: 0.01
  isp_scale: 0.003
  dry_mass_scale: 0.01
  cg_offset_m: [0.03, 0.005, 0.005]
  aero_axial_scale: 0.05
  aero_normal_scale: 0.05
  aero_moment_scale: 0.05
configurations:
  - {name: raw, decide: raw}
  - {name: ls, decide: compensated, regressor: ls}
  - {name: model, decide: compensated, regressor: model}
  - {name: truth, decide: compensated, regressor: truth}
fly: ls
# Per-sample rates with no persistence (to compare with the chi-square false-alarm and
# detection probabilities per sample) in windows placed on each run's onset: the 10 s
# before it, its first 2 s and the 8 s after those (docs/montecarlo.md).
per_sample_windows:
  - {name: before_onset, from_onset_s: -10, to_onset_s: 0}
  - {name: first_2s, from_onset_s: 0, to_onset_s: 2}
  - {name: from_2s_to_10s, from_onset_s: 2, to_onset_s: 10}
