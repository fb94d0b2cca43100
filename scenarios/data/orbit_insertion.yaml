# orbit_insertion: ascent_nominal's launcher carrying a 400 kg payload (its upper stage's dry
# mass 5.1 t instead of 6.2 t; with 1.5 t the upper stage lacks about 6 s of burn for a
# 200 km orbit) from the same site and azimuth to a 200 x 200 km orbit. The first stage flies
# ascent_nominal's attitude programme (roll programme, kick, gravity turn; no weaves) with a
# 2 deg kick instead of 1.5: less lofted, so that the open-loop first stage leaves the upper
# stage a propellant margin on either side of analysis_base's thrust dispersion
# (docs/verification/orbit_insertion.md). The upper stage steers in closed loop on the
# navigated state (guidance.orbit: linear-sine powered explicit guidance, docs/guidance.md)
# and its engine is cut off by the guidance when the target orbit's energy is reached (0.5 s
# thrust tail-off). The inclination is the one the launch site and azimuth give: the plane
# the vehicle flies in when the closed loop starts. The reference paper's FDI configuration
# (paper_no_fault) protects the navigation.
# `--set navigation.feedback=truth` flies the same guidance on the true state.
base: paper_no_fault
name: orbit_insertion
description: 200 x 200 km insertion, upper stage in closed-loop guidance on navigation, paper FDI
duration_s: 700
output:
  orbit_elements_after: "ignition:stage2"
vehicle:
  name: generic_2stage_400kg
  tvc:
    max_gimbal_deg: 5
    max_gimbal_rate_deg_s: 20
    time_constant_s: 0.05
    max_roll_torque_Nm: 60000
  stages:
    - name: stage1
      dry:
        mass_kg: 14000
        cg_m: [10.0, 0, 0]
        inertia_kg_m2: {xx: 31500, yy: 745000, zz: 745000}
      propellant:
        mass_kg: 110000
        cg_full_m: [11.0, 0, 0]
        cg_empty_m: [3.0, 0, 0]
        inertia_full_kg_m2: {xx: 123750, yy: 3730000, zz: 3730000}
      engine:
        thrust_vac_N: 2200000
        isp_vac_s: 300
        nozzle_exit_area_m2: 1.5
        gimbal_point_m: [0.5, 0, 0]
        ignition: {time_s: 0}
      separation: {after_burnout_s: 1.0}
      aero:
        angle_mode: total
        reference_area_m2: 7.0686
        reference_length_m: 3.0
        moment_reference_m: [22.0, 0, 0]     # centre of pressure: CN acts here, Cm = 0
        mach:      [0.0, 0.6, 0.9, 1.1, 1.3, 2.0, 3.0, 5.0, 10.0]
        angle_deg: [0, 4, 10, 20]
        CA: [[0.30, 0.30, 0.31, 0.34], [0.28, 0.28, 0.29, 0.32], [0.36, 0.36, 0.37, 0.40],
             [0.52, 0.52, 0.53, 0.56], [0.50, 0.50, 0.51, 0.54], [0.40, 0.40, 0.41, 0.44],
             [0.32, 0.32, 0.33, 0.36], [0.25, 0.25, 0.26, 0.29], [0.20, 0.20, 0.21, 0.24]]
        CN: [[0, 0.21, 0.55, 1.40], [0, 0.21, 0.55, 1.40], [0, 0.22, 0.58, 1.45],
             [0, 0.25, 0.65, 1.60], [0, 0.25, 0.65, 1.60], [0, 0.24, 0.62, 1.55],
             [0, 0.23, 0.60, 1.50], [0, 0.22, 0.58, 1.45], [0, 0.22, 0.58, 1.45]]
        damping: {Clp_per_rad: -0.5, Cmq_per_rad: -60, Cnr_per_rad: -60}
    - name: stage2
      dry:
        mass_kg: 5100                        # 400 kg of payload (ascent_nominal: 1.5 t)
        cg_m: [30.8, 0, 0]
        inertia_kg_m2: {xx: 8100, yy: 70900, zz: 70900}
      propellant:
        mass_kg: 19800
        cg_full_m: [29.0, 0, 0]
        cg_empty_m: [27.0, 0, 0]
        inertia_full_kg_m2: {xx: 22275, yy: 70500, zz: 70500}
      engine:
        thrust_vac_N: 306000
        isp_vac_s: 340
        nozzle_exit_area_m2: 0.8
        gimbal_point_m: [25.5, 0, 0]
        ignition: {after_separation_s: 1.0}
        tail_off_s: 0.5                      # thrust decays linearly to 0 after a cut-off
      aero:
        angle_mode: total
        reference_area_m2: 7.0686
        reference_length_m: 3.0
        moment_reference_m: [31.0, 0, 0]
        mach: [0.0, 1.0, 3.0, 10.0]
        CA: [0.25, 0.45, 0.30, 0.20]
        damping: {Clp_per_rad: -0.3, Cmq_per_rad: -20, Cnr_per_rad: -20}
guidance:
  phases:
    - {type: vertical, end_s: 8}
    - {type: kick, end_s: 14, angle_deg: 2.0}
    - {type: gravity_turn, end_s: 150, blend_time_constant_s: 4}
    - {type: pitch_rate, end_s: 400, pitch_rate_deg_s: -0.10}
  weaves: []
  orbit:
    stage: stage2
    perigee_alt_km: 200
    apogee_alt_km: 200
