# Base of the regressor-analysis scenarios: the paper_no_fault flight, with the
# truth dispersed from the nominal vehicle that the onboard model believes in, so that the
# `model` regressor is not the truth. Fly each analysis scenario three times, with
#   --set fdi.gyro.regressor=ls|model|truth   (gyro faults)
#   --set fdi.accel.regressor=ls|model|truth  (accelerometer faults)
# and overlay the runs with `rocketsim compare` (docs/verification/closed_loop.md).
# Dispersions: about one sigma of a typical launcher budget (thrust 1.5 %, Isp 0.5 %, dry
# mass 2 %, CG 5 cm axial and 1 cm lateral, aerodynamic coefficients 5 to 10 %); the truth
# also flies the ascent_nominal wind table, which the onboard model does not know.
base: paper_no_fault
name: analysis_base
description: paper_no_fault with truth dispersions (no fault)
dispersions:
  thrust_scale: 0.015
  isp_scale: -0.005
  dry_mass_scale: 0.02
  cg_offset_m: [0.05, 0.01, -0.01]
  aero_axial_scale: 0.05
  aero_normal_scale: -0.08
  aero_moment_scale: 0.10
onboard_model:
  time_constant_s: 2.0
