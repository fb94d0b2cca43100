# NASA/TM-2015-218675 atmospheric check case 06: Dropped sphere with constant CD over the rotating ellipsoidal Earth.
# Set up from tests/data/nesc/06/case.yaml (SI values converted there with exact
# factors); the reference trajectories are compared in tests/dynamics/test_nesc.cpp.
name: nesc_06
description: NESC atmospheric check case 06, Dropped sphere with constant CD over the rotating ellipsoidal Earth
duration_s: 30
tick_rate_hz: 100
output: {trajectory_rate_hz: 10, kml: false}
environment:
  earth: {shape: wgs84, rotating: true, rotation_rate_rad_s: 7.292115e-5}
  gravity: {model: j2, gm_m3_s2: 3.986004418e14, j2: 1.08262982e-3, reference_radius_m: 6378137.0}
  atmosphere: us1976
  wind: {mode: none}
integrator:
  method: adams
  rel_tol: 1.0e-12
  abs_tol_position_m: 1.0e-8
  abs_tol_velocity_m_s: 1.0e-10
  abs_tol_rate_rad_s: 1.0e-13
  abs_tol_attitude: 1.0e-13
initial:
  lat_deg: 0.0
  lon_deg: 0.0
  alt_m: 9144.0                               # 30000 ft
  velocity_ned_m_s: [0, 0, 0]
  euler_deg: {yaw: 0, pitch: 0, roll: 0}

vehicle:
  name: sphere
  stages:
    - name: sphere
      dry:
        mass_kg: 14.593902937206364          # 1 slug
        cg_m: [0, 0, 0]
        inertia_kg_m2: {xx: 4.880944613993042, yy: 4.880944613993042, zz: 4.880944613993042}
      aero:
        reference_area_m2: 0.018241465452480003  # 0.1963495 ft^2 (6 in diameter)
        CD: 0.1                                  # along the air-relative velocity
