# mission_outcome: does the vehicle still reach its orbit? Each run flies orbit_insertion
# (the upper stage in closed-loop guidance on the navigated state to a 200 x 200 km orbit)
# with its own Table 1 sensor errors, vehicle dispersions and, in 80 % of the runs, one fault
# on a random gyro or accelerometer during the upper-stage burn: a step, a ramp or a stuck
# output. Three configurations fly their own vehicle on the same draws (fly: each): the
# Kalman-compensated GLT with w_hat from least squares (the paper's FDI), the plain GLT, and
# no FDI at all; each one's isolations reconfigure its own navigation, which its guidance
# steers on. A run succeeds when the guided stage's thrust ends with the true orbit within
# the mission tolerances of the target.
# Fault sizes span harmless to mission-ending: steps to 100 deg/h and 10 mg, ramps reaching
# them within 100 s to 1000 s. The dispersions are fdi_rates' but for half its thrust
# dispersion: the first stage flies an open-loop programme, and a thrust 2 % off either way
# lofts or depresses its trajectory enough to exhaust the upper stage's margin
# (docs/verification/orbit_insertion.md); with 0.5 % (1 sigma) the fault-free runs measure
# what is left of that.
name: mission_outcome
description: Orbit insertion success with FDI (ls compensated), raw GLT and no FDI, faults in the upper-stage burn
scenario: orbit_insertion
set: ["duration_s=400", "navigation.csv=false", "fdi.csv=false"]
runs: 300
seed: 1
faults:
  probability: 0.8
  channels: [gyro, accel]
  sensors: [1, 6]
  types: [step, ramp, stuck]
  onset_s: [160, 340]
  step: {gyro_deg_h: [1, 100], accel_mg: [0.1, 10]}
  ramp: {gyro_deg_h_per_s: [0.01, 1], accel_mg_per_s: [0.001, 0.1]}
dispersions:   # 1-sigma, normal
  thrust_scale: 0.005   # a thrust-controlled liquid engine; see the comment above
  isp_scale: 0.003
  dry_mass_scale: 0.01
  cg_offset_m: [0.03, 0.005, 0.005]
  aero_axial_scale: 0.05
  aero_normal_scale: 0.05
  aero_moment_scale: 0.05
configurations:
  - {name: ls, decide: compensated, regressor: ls}
  - {name: raw, decide: raw}
  - {name: off, enabled: false}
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
