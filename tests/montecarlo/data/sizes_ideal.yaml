# Step faults sized in min_step on IDEAL sensors (white noise only, no Table 1 errors), raw
# GLT decisions at the yardstick's pfa, persistence 1 of 1 and no isolation, so that every
# sample after the onset is an independent detection trial of the full sensor set with the
# analytic probability of fdi/design (tests/montecarlo/test_campaign_sizes.cpp).
name: sizes_ideal
scenario: paper_no_fault
set: ["duration_s=10", "navigation.csv=false", "fdi.csv=false",
      "imu.gyro.model=ideal", "imu.gyro.noise_1sigma_deg_h=0.01",
      "imu.accel.model=ideal", "imu.accel.noise_1sigma_g=5e-6",
      "fdi.gyro.settle_s=2", "fdi.accel.settle_s=2"]
runs: 60
seed: 21
faults:
  probability: 1.0
  channels: [gyro, accel]
  sensors: [1, 6]
  types: [step]
  onset_s: [4, 7]
  size: {unit: min_step, distribution: log_uniform, range: [0.5, 2], pfa: 1.0e-6, pd: 0.5}
  size_bins_min_step: [0.5, 0.8, 1.25, 2]
configurations:
  - {name: raw, decide: raw, pfa: 1.0e-6, isolation: false}
fly: raw
per_sample_windows:
  - {name: after, from_onset_s: 0, to_onset_s: 2}
