# ascent_boosters: ascent_nominal's launcher with two solid strap-on boosters: a three-body
# vehicle of about 186 t at lift-off. The core and the upper stage are ascent_nominal's
# stages; the boosters burn in parallel with the core from lift-off and are dropped 1 s
# after their burnout (about 88 s), so the flight has a second, off-axis staging event in
# the middle of the atmospheric ascent. It flies ascent_nominal's manoeuvres (roll
# programme, kick, gravity turn, yaw and pitch weaves) with the reference paper's FDI
# configuration (paper_no_fault: raw and compensated GLT on both sensor types).
# Boosters (round values of the small-solid class, not any particular motor): 3 t case,
# 15 t of propellant, 450 kN vacuum thrust at Isp 270 s (170 kg/s, 88.3 s), 1.2 m diameter,
# 14 m long, on the core's +y and -y sides 2.1 m from its axis, nozzles fixed and canted
# 3 deg toward the axis. Lift-off thrust-to-weight about 1.6.
# Body axes: x from the core's nozzle exit plane toward the nose; positions in metres.
base: paper_no_fault
name: ascent_boosters
description: Core, two strap-on solid boosters and an upper stage, ascent_nominal's manoeuvres, paper FDI
vehicle:
  name: generic_2stage_2boosters
  stages:
    - name: boosters
      boosters: {roll_positions_deg: [0, 180], cant_deg: 3}
      dry:                                   # one booster (the +y one), thin-shell case
        mass_kg: 3000
        cg_m: [7.0, 2.1, 0]
        inertia_kg_m2: {xx: 1080, yy: 49500, zz: 49500}
      propellant:                            # cast grain: its CG barely moves as it burns
        mass_kg: 15000
        cg_full_m: [6.5, 2.1, 0]
        cg_empty_m: [6.8, 2.1, 0]
        inertia_full_kg_m2: {xx: 2700, yy: 246000, zz: 246000}
      engine:
        thrust_vac_N: 450000
        isp_vac_s: 270
        nozzle_exit_area_m2: 0.35
        gimbal_point_m: [0.3, 2.1, 0]
        ignition: {time_s: 0}
      separation: {after_burnout_s: 1.0}
      aero_increment:                        # the two boosters' drag and normal force, on the
        angle_mode: total                    # core's reference area, acting near x = 9 m
        reference_area_m2: 7.0686
        reference_length_m: 3.0
        moment_reference_m: [9.0, 0, 0]
        mach:      [0.0, 0.9, 1.1, 2.0, 5.0]
        angle_deg: [0, 10, 20]
        CA: [[0.10, 0.11, 0.12], [0.12, 0.13, 0.14], [0.20, 0.21, 0.22], [0.14, 0.15, 0.16],
             [0.08, 0.09, 0.10]]
        CN: [[0, 0.15, 0.40], [0, 0.16, 0.42], [0, 0.18, 0.46], [0, 0.17, 0.44], [0, 0.16, 0.42]]
    - name: core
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
        moment_reference_m: [22.0, 0, 0]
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
        mass_kg: 6200
        cg_m: [31.0, 0, 0]
        inertia_kg_m2: {xx: 9300, yy: 81400, zz: 81400}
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
      aero:
        angle_mode: total
        reference_area_m2: 7.0686
        reference_length_m: 3.0
        moment_reference_m: [31.0, 0, 0]
        mach: [0.0, 1.0, 3.0, 10.0]
        CA: [0.25, 0.45, 0.30, 0.20]
        damping: {Clp_per_rad: -0.3, Cmq_per_rad: -20, Cnr_per_rad: -20}
