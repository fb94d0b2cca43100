# mission_outcome: does the vehicle still reach its orbit, and does the FDI method matter for
# it when every method runs at the same false-alarm budget? Each run flies orbit_insertion
# (the upper stage in closed-loop guidance on the navigated state to a 200 x 200 km orbit)
# with its own Table 1 sensor errors, vehicle dispersions and, in 80 % of the runs, one fault
# on a random gyro or accelerometer during the upper-stage burn: a step, a ramp or a stuck
# output. Step and ramp sizes are drawn log-uniform from 0.3 to 30,000 times the layout's
# smallest detectable step (`rocketsim fdi design`: a step detected on one sample with
# probability 0.5 by a raw GLT at a per-sample pfa of 1e-6; a ramp reaches its size 100 s
# after its onset), so they span undetectable, detectable and mission-ending faults.
# Five configurations fly their own vehicle on the same draws (fly: each): the Kalman-
# compensated GLT with w_hat from least squares (the paper's FDI), from the onboard dynamics
# model and from the truth, the plain GLT, and no FDI. Before the runs, each configuration's
# thresholds are calibrated on 300 fault-free dispersed flights (seeds apart from the runs')
# to at most 1 % of fault-free missions with any alarm, so that the methods are compared at
# one false-alarm rate. A run succeeds when the guided stage's thrust ends with the true orbit
# within the mission tolerances of the target, the orbit plane included.
# The dispersions are fdi_rates' but for half its thrust dispersion: the first stage flies an
# open-loop programme, and a thrust 2 % off either way lofts or depresses its trajectory
# enough to exhaust the upper stage's margin (docs/verification/orbit_insertion.md).
name: mission_outcome
description: Orbit insertion success at one false-alarm budget (1 % of missions), faults across detectability; ls, model and truth compensation, raw GLT, no FDI
scenario: orbit_insertion
set: ["duration_s=400", "navigation.csv=false", "fdi.csv=false"]
runs: 1000
seed: 1
faults:
  probability: 0.8
  channels: [gyro, accel]
  sensors: [1, 6]
  types: [step, ramp, stuck]
  onset_s: [160, 340]
  size: {unit: min_step, distribution: log_uniform, range: [0.3, 30000], pfa: 1.0e-6, pd: 0.5,
         ramp_time_s: 100}
  size_bins_min_step: [0.3, 1, 3, 10, 30, 100, 300, 1000, 3000, 10000, 30000]
dispersions:   # 1-sigma, normal
  thrust_scale: 0.005   # a thrust-controlled liquid engine; see the comment above
  isp_scale: 0.003
  dry_mass_scale: 0.01
  cg_offset_m: [0.03, 0.005, 0.005]
  aero_axial_scale: 0.05
  aero_normal_scale: 0.05
  aero_moment_scale: 0.05
calibration:   # 1 % over two channels: 0.5 % each, which needs at least 199 flights
  runs: 300
  false_alarm_per_mission: 0.01
configurations:
  - {name: ls, decide: compensated, regressor: ls}
  - {name: raw, decide: raw}
  - {name: off, enabled: false}
  - {name: model, decide: compensated, regressor: model}
  - {name: truth, decide: compensated, regressor: truth}
fly: each
mission:       # |truth - target| at the end of the guided stage's thrust
  perigee_alt_km: 5
  apogee_alt_km: 5
  inclination_deg: 0.05
  # The angle between the achieved and the target plane: the inclination's tolerance again,
  # so that a plane turned about the position (at the orbit's northern-most point mostly a
  # RAAN error, barely an inclination one) is held to the same 0.05 deg (about 7 m/s of
  # out-of-plane velocity at 7.8 km/s); the plane angle is never below |inclination error|.
  plane_angle_deg: 0.05
