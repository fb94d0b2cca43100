# The small campaign with its thresholds calibrated to a false-alarm budget on 40 fault-free
# flights: the calibration flights are spread over the ranks like the runs.
name: small_calibrated
scenario: paper_no_fault
set: ["duration_s=40", "navigation.csv=false", "fdi.csv=false", "fdi.gyro.settle_s=2", "fdi.accel.settle_s=2"]
runs: 8
seed: 3
faults:
  probability: 0.75
  channels: [gyro, accel]
  sensors: [1, 6]
  types: [step, ramp]
  onset_s: [8, 30]
  step: {gyro_deg_h: [0.05, 0.5], accel_mg: [0.05, 0.5]}
  ramp: {gyro_deg_h_per_s: [0.005, 0.05], accel_mg_per_s: [0.005, 0.05]}
dispersions: {thrust_scale: 0.01, cg_offset_m: [0.02, 0.005, 0.005]}
calibration:
  runs: 40
  false_alarm_per_mission: 0.1
configurations:
  - {name: raw, decide: raw}
  - {name: ls, regressor: ls, false_alarm_per_sample: 0.001}
  - {name: truth, regressor: truth, calibrate: false}
fly: ls
