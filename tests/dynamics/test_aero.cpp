// Aerodynamic forces and moments (dynamics/aero.h) against hand-computed values: wind-axis
// coefficients converted to body axes, total-angle and alpha-beta forms of an axisymmetric
// body, 3-D tables and their third argument, per-axis reference lengths, and which body rate
// the damping derivatives act on (down to a whole truth simulation on a rotating Earth).
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "dynamics/aero.h"
#include "dynamics/truth_simulation.h"
#include "dynamics/vehicle.h"

namespace rocketsim::dynamics {
namespace {

Table2D Const(double v) { return Table2D({0.0}, {0.0}, Eigen::MatrixXd::Constant(1, 1, v)); }

// A table of angle only (one Mach breakpoint), angles in degrees.
Table2D OfAngle(const std::vector<double>& deg, const std::vector<double>& c) {
  std::vector<double> rad;
  for (double d : deg) rad.push_back(d * kDegToRad);
  Eigen::MatrixXd z(1, static_cast<Eigen::Index>(c.size()));
  for (std::size_t j = 0; j < c.size(); ++j) z(0, static_cast<Eigen::Index>(j)) = c[j];
  return Table2D({0.0}, rad, z);
}

// Air at angle of attack alpha and sideslip beta [deg], V = 100 m/s, density 0.2 kg/m^3:
// q = 1000 Pa; with S = 2 m^2, qS = 2000 N.
AirData AirAt(double alpha_deg, double beta_deg) {
  const double a = alpha_deg * kDegToRad, b = beta_deg * kDegToRad;
  const Vec3 v = 100.0 * Vec3(std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b));
  return ComputeAirData(v, 0.2, 340.0);
}

AeroParams Base(AeroParams::AngleMode mode) {
  AeroParams p;
  p.angle_mode = mode;
  p.reference_area_m2 = 2.0;
  return p;
}

AeroOutput Aero(const AeroParams& p, const AirData& air, const Vec3& w = Vec3::Zero()) {
  return ComputeAero(p, air, w, w, Vec3::Zero());
}

constexpr auto kAB = AeroParams::AngleMode::AlphaBeta;
constexpr auto kTotal = AeroParams::AngleMode::Total;

// The body-axis model as it was before wind-axis, 3-D and per-axis-length inputs existed,
// kept verbatim as the reference that 2-D data must still reproduce bit for bit (inertial
// rates: the only damping there was).
AeroOutput ReferenceBodyAxisAero(const AeroParams& p, const AirData& air, const Vec3& omega_B_rad_s,
                                 const Vec3& cg_m) {
  auto Lookup = [](const std::optional<Table2D>& t, double mach, double angle) {
    return t ? (*t)(mach, angle) : 0.0;
  };
  AeroOutput out;
  const double V = air.airspeed_m_s;
  if (V < 1e-6 || air.qbar_Pa <= 0.0) return out;
  const double qS = air.qbar_Pa * p.reference_area_m2;
  const double qSl = qS * p.reference_length_m;
  const double M = air.mach;
  const double at = air.alpha_total_rad;
  Vec3 F = Vec3::Zero();
  Vec3 Mom = Vec3::Zero();
  F.x() = -qS * Lookup(p.CA, M, at);
  Mom.x() = qSl * Lookup(p.Cl, M, at);
  if (p.angle_mode == AeroParams::AngleMode::AlphaBeta) {
    F.z() = -qS * Lookup(p.CN, M, air.alpha_rad);
    F.y() = qS * Lookup(p.CY, M, air.beta_rad);
    Mom.y() = qSl * Lookup(p.Cm, M, air.alpha_rad);
    Mom.z() = qSl * Lookup(p.Cn, M, air.beta_rad);
  } else {
    const double v = air.v_air_B_m_s.y(), w = air.v_air_B_m_s.z();
    const double cross = std::hypot(v, w);
    const double s = cross > 0.0 ? v / cross : 0.0;
    const double c = cross > 0.0 ? w / cross : 1.0;
    const double CN = Lookup(p.CN, M, at);
    const double Cm = Lookup(p.Cm, M, at);
    F.y() = -qS * CN * s;
    F.z() = -qS * CN * c;
    Mom.y() = qSl * Cm * c;
    Mom.z() = -qSl * Cm * s;
  }
  if (p.CD) F += -qS * (*p.CD)(M, at) * air.v_air_B_m_s / V;
  const double k = p.reference_length_m / (2.0 * V);
  Mom.x() += qSl * p.Clp * omega_B_rad_s.x() * k;
  Mom.y() += qSl * p.Cmq * omega_B_rad_s.y() * k;
  Mom.z() += qSl * p.Cnr * omega_B_rad_s.z() * k;
  out.force_B_N = F;
  out.moment_cg_B_Nm = Mom + (p.moment_reference_m - cg_m).cross(F);
  return out;
}

// A Mach x angle table with irregular values.
Table2D Irregular(const std::vector<double>& angle_deg, double scale) {
  const std::vector<double> mach{0.0, 0.8, 1.2, 3.0};
  std::vector<double> rad;
  for (double d : angle_deg) rad.push_back(d * kDegToRad);
  Eigen::MatrixXd z(4, static_cast<Eigen::Index>(rad.size()));
  for (Eigen::Index i = 0; i < z.rows(); ++i)
    for (Eigen::Index j = 0; j < z.cols(); ++j) z(i, j) = scale * std::sin(0.7 * i + 1.3 * j + 0.1);
  return Table2D(mach, rad, z);
}

TEST(AeroBodyAxes, TwoDimensionalDataGiveTheFormerNumbersBitForBit) {
  for (auto mode : {kAB, kTotal}) {
    AeroParams p = Base(mode);
    p.reference_area_m2 = 7.0686;
    p.reference_length_m = 3.0;
    p.moment_reference_m = Vec3(22.0, 0.1, -0.05);
    p.CA = Irregular({0, 4, 10, 20}, 0.4);
    p.CN = Irregular({-20, -4, 0, 4, 20}, 1.5);
    p.Cl = Irregular({0, 10}, 0.01);
    p.Cm = Irregular({-20, 0, 20}, 0.3);
    p.CD = Irregular({0, 20}, 0.05);
    if (mode == kAB) {
      p.CY = Irregular({-10, 0, 10}, 0.8);
      p.Cn = Irregular({-10, 10}, 0.2);
    }
    p.Clp = -0.5;
    p.Cmq = -60.0;
    p.Cnr = -45.0;
    p.damping_rates = AeroParams::DampingRates::Inertial;
    const Vec3 w_IB(0.05, -0.2, 0.13), w_EB(0.0501, -0.2003, 0.1302), cg(20.0, 0.0, 0.02);
    int n = 0;
    for (double speed : {30.0, 250.0, 900.0})
      for (double vy : {-40.0, 0.0, 7.0})
        for (double vz : {-60.0, 0.0, 3.0, 90.0}) {
          const AirData air = ComputeAirData(Vec3(speed, vy, vz), 0.4, 320.0);
          const AeroOutput now = ComputeAero(p, air, w_IB, w_EB, cg);
          const AeroOutput ref = ReferenceBodyAxisAero(p, air, w_IB, cg);
          for (int i = 0; i < 3; ++i) {
            EXPECT_EQ(now.force_B_N[i], ref.force_B_N[i]) << n << " " << i;
            EXPECT_EQ(now.moment_cg_B_Nm[i], ref.moment_cg_B_Nm[i]) << n << " " << i;
          }
          ++n;
        }
  }
}

TEST(AeroWindAxes, LiftAndDragAtAlpha10DegByHand) {
  const AirData air = AirAt(10.0, 0.0);
  ASSERT_NEAR(air.qbar_Pa, 1000.0, 1e-9);
  AeroParams p = Base(kAB);
  p.CD = Const(0.1);
  p.CL = Const(0.5);
  // F_x = qS (-CD cos a + CL sin a) = 2000 (-0.098481 + 0.086824); F_z = qS (-CD sin a -
  // CL cos a) = 2000 (-0.017365 - 0.492404).
  const Vec3 F = Aero(p, air).force_B_N;
  EXPECT_NEAR(F.x(), -23.31337293551128, 1e-9);
  EXPECT_NEAR(F.y(), 0.0, 1e-12);
  EXPECT_NEAR(F.z(), -1019.537388545594, 1e-9);
  // Sign: positive alpha and positive CL lift toward -z_B (nose-up plane), normal to the
  // velocity, tilted forward by alpha.
  p.CD.reset();
  const Vec3 L = Aero(p, air).force_B_N;
  EXPECT_LT(L.z(), 0.0);
  EXPECT_GT(L.x(), 0.0);
  EXPECT_NEAR(L.dot(air.v_air_B_m_s), 0.0, 1e-9);
  EXPECT_NEAR(L.norm(), 1000.0, 1e-9);
  EXPECT_NEAR(std::atan2(L.x(), -L.z()), 10.0 * kDegToRad, 1e-12);
}

TEST(AeroWindAxes, DragLiftAndSideForceAtAlpha10Beta5DegByHand) {
  const AirData air = AirAt(10.0, 5.0);
  AeroParams p = Base(kAB);
  p.CD = Const(0.1);
  p.CL = Const(0.5);
  p.CC = Const(0.2);
  // x_w = (ca cb, sb, sa cb), y_w = (-ca sb, cb, -sa sb), z_w = (-sa, 0, ca);
  // F = qS (-CD x_w + CC y_w - CL z_w), evaluated by hand.
  const Vec3 F = Aero(p, air).force_B_N;
  EXPECT_NEAR(F.x(), -56.89653524212357, 1e-9);
  EXPECT_NEAR(F.y(), 381.0467306871666, 1e-9);
  EXPECT_NEAR(F.z(), -1025.4590061577612, 1e-9);
  // The side force alone: magnitude qS CC, normal to the velocity and to the lift direction,
  // toward +y_B for positive CC.
  AeroParams c = Base(kAB);
  c.CC = Const(0.2);
  const Vec3 C = Aero(c, air).force_B_N;
  EXPECT_NEAR(C.norm(), 400.0, 1e-9);
  EXPECT_NEAR(C.dot(air.v_air_B_m_s), 0.0, 1e-9);
  EXPECT_NEAR(C.dot(Vec3(-std::sin(10 * kDegToRad), 0.0, std::cos(10 * kDegToRad))), 0.0, 1e-9);
  EXPECT_GT(C.y(), 0.0);
}

TEST(AeroWindAxes, BodyAndWindAxisCoefficientsAdd) {
  const AirData air = AirAt(8.0, 3.0);
  AeroParams body = Base(kAB);
  body.CA = Const(0.3);
  body.CN = Const(0.8);
  AeroParams wind = Base(kAB);
  wind.CL = Const(0.4);
  wind.CD = Const(0.05);
  AeroParams both = body;
  both.CL = wind.CL;
  both.CD = wind.CD;
  const Vec3 sum = Aero(body, air).force_B_N + Aero(wind, air).force_B_N;
  EXPECT_LT((Aero(both, air).force_B_N - sum).norm(), 1e-9);
  EXPECT_NEAR(Aero(body, air).force_B_N.x(), -600.0, 1e-9);  // -qS CA
}

// An axisymmetric body: alpha_beta tables odd (CN, Cm, CL) or even (CA, CD, Cl) in alpha,
// total-angle tables their alpha >= 0 half.
void AxisymmetricPair(AeroParams* ab, AeroParams* tot) {
  *ab = Base(kAB);
  *tot = Base(kTotal);
  const std::vector<double> full{-20, -10, 0, 10, 20}, half{0, 10, 20};
  ab->CN = OfAngle(full, {-1.3, -0.6, 0.0, 0.6, 1.3});
  tot->CN = OfAngle(half, {0.0, 0.6, 1.3});
  ab->Cm = OfAngle(full, {0.5, 0.2, 0.0, -0.2, -0.5});
  tot->Cm = OfAngle(half, {0.0, -0.2, -0.5});
  ab->CL = OfAngle(full, {-0.9, -0.45, 0.0, 0.45, 0.9});
  tot->CL = OfAngle(half, {0.0, 0.45, 0.9});
  ab->CA = tot->CA = OfAngle(half, {0.3, 0.33, 0.4});
  ab->CD = tot->CD = OfAngle(half, {0.02, 0.05, 0.1});
  ab->Cl = tot->Cl = OfAngle(half, {0.0, 0.01, 0.03});
  ab->moment_reference_m = tot->moment_reference_m = Vec3(2.0, 0.0, 0.0);
  ab->reference_length_m = tot->reference_length_m = 0.7;
  ab->Cmq = tot->Cmq = -30.0;
  ab->Clp = tot->Clp = -3.0;
}

TEST(AeroWindAxes, TotalModeEqualsAlphaBetaAtZeroSideslipForAxisymmetricBody) {
  AeroParams ab, tot;
  AxisymmetricPair(&ab, &tot);
  const Vec3 w(0.2, 0.1, 0.0), cg(3.0, 0.0, 0.0);
  for (double alpha : {-25.0, -7.0, -0.5, 0.0, 4.0, 15.0}) {
    const AirData air = AirAt(alpha, 0.0);
    const AeroOutput a = ComputeAero(ab, air, w, w, cg), t = ComputeAero(tot, air, w, w, cg);
    EXPECT_GT(a.force_B_N.norm(), 100.0);
    EXPECT_LT((a.force_B_N - t.force_B_N).norm(), 1e-12 * a.force_B_N.norm()) << alpha;
    EXPECT_LT((a.moment_cg_B_Nm - t.moment_cg_B_Nm).norm(), 1e-12 * a.moment_cg_B_Nm.norm())
        << alpha;
  }
}

TEST(AeroWindAxes, TotalModeLiftLiesInTheTotalAnglePlane) {
  AeroParams p = Base(kTotal);
  p.CL = Const(0.5);
  const AirData air = AirAt(12.0, 9.0);  // cross-flow with v > 0 and w > 0
  const Vec3 F = Aero(p, air).force_B_N;
  const Vec3 n = Vec3(0.0, air.v_air_B_m_s.y(), air.v_air_B_m_s.z()).normalized();
  EXPECT_NEAR(F.norm(), 1000.0, 1e-9);
  EXPECT_NEAR(F.dot(air.v_air_B_m_s), 0.0, 1e-9);
  EXPECT_NEAR(F.dot(Vec3::UnitX().cross(n)), 0.0, 1e-9);  // no component out of the plane
  EXPECT_LT(F.dot(n), 0.0);                               // against the cross-flow
}

// A 3-D coefficient on one Mach breakpoint: c(angle3, third) = c0 + c1 angle3 + c2 third +
// c3 angle3 third is bilinear, so the table reproduces it exactly.
Table3D Bilinear3D(const std::vector<double>& a_rad, const std::vector<double>& t_rad, double c0,
                   double c1, double c2, double c3) {
  std::vector<double> v;
  for (double a : a_rad)
    for (double t : t_rad) v.push_back(c0 + c1 * a + c2 * t + c3 * a * t);
  return Table3D({0.0}, a_rad, t_rad, v);
}

TEST(AeroTables3D, AlphaBetaThirdArgumentIsBetaSecondIsAlpha) {
  const double d = kDegToRad;
  AeroParams p = Base(kAB);
  p.tables_3d.CY = Bilinear3D({-20 * d, 20 * d}, {-10 * d, 10 * d}, 0.0, 0.0, -2.0, -3.0);
  p.tables_3d.CN = Bilinear3D({-20 * d, 20 * d}, {-10 * d, 10 * d}, 0.0, 4.0, 0.0, 1.5);
  p.tables_3d.CA = Bilinear3D({-20 * d, 20 * d}, {-10 * d, 10 * d}, 0.3, 0.1, 0.0, 0.0);
  const AirData air = AirAt(8.0, 4.0);
  const double a = air.alpha_rad, b = air.beta_rad;
  ASSERT_NEAR(a, 8.0 * d, 1e-12);
  ASSERT_NEAR(b, 4.0 * d, 1e-12);
  const Vec3 F = Aero(p, air).force_B_N;
  EXPECT_NEAR(F.y(), 2000.0 * (-2.0 * b - 3.0 * a * b), 1e-9);
  EXPECT_NEAR(F.z(), -2000.0 * (4.0 * a + 1.5 * a * b), 1e-9);
  // CA's 3-D form takes alpha (not alpha_t, which differs at beta != 0).
  EXPECT_NEAR(F.x(), -2000.0 * (0.3 + 0.1 * a), 1e-9);
  EXPECT_GT(std::fabs(air.alpha_total_rad - a), 1e-3);
}

TEST(AeroTables3D, TotalThirdArgumentIsAerodynamicRollAngle) {
  const double d = kDegToRad;
  AeroParams p = Base(kTotal);
  // CN(at, phi_a): 0.5 at phi_a = 0 (cross-flow along +z), 0.8 at 45 deg (between the fins).
  p.tables_3d.CN = Table3D({0.0}, {0.0}, {0.0, 45 * d}, {0.5, 0.8});
  // Cross-flow along +z: phi_a = 0.
  const AirData a0 = AirAt(10.0, 0.0);
  EXPECT_NEAR(Aero(p, a0).force_B_N.z(), -1000.0, 1e-9);
  // v = w: phi_a = 45 deg; the force opposes the cross-flow with magnitude qS 0.8.
  const Vec3 v = Vec3(100.0, 10.0, 10.0);
  const AirData a45 = ComputeAirData(v, 0.2, 340.0);
  const Vec3 F = Aero(p, a45).force_B_N;
  const double qS = a45.qbar_Pa * 2.0;
  EXPECT_NEAR(F.y(), -qS * 0.8 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(F.z(), -qS * 0.8 / std::sqrt(2.0), 1e-9);
  // Cross-flow along -y: phi_a = -90 deg, clamped to the 0 deg value.
  const AirData am90 = ComputeAirData(Vec3(100.0, -10.0, 0.0), 0.2, 340.0);
  EXPECT_NEAR(Aero(p, am90).force_B_N.y(), am90.qbar_Pa * 2.0 * 0.5, 1e-9);
}

TEST(AeroReferenceLengths, SpanScalesRollAndYawOnlyChordScalesPitchOnly) {
  AeroParams p = Base(kAB);
  p.reference_length_m = 1.0;
  p.Cl = Const(0.01);
  p.Cm = Const(-0.2);
  p.Cn = Const(0.05);
  p.Clp = -0.4;
  p.Cmq = -20.0;
  p.Cnr = -15.0;
  const AirData air = AirAt(5.0, 2.0);  // V = 100 m/s, qS = 2000 N
  const Vec3 w(0.3, 0.2, -0.1);
  // M_x = qS b (Cl + Clp p b / (2 V)), M_y = qS c (Cm + Cmq q c / (2 V)),
  // M_z = qS b (Cn + Cnr r b / (2 V)); no force, so no transfer to the CG.
  auto expected = [&](double b, double c) {
    return Vec3(2000.0 * b * (0.01 - 0.4 * 0.3 * b / 200.0),
                2000.0 * c * (-0.2 - 20.0 * 0.2 * c / 200.0),
                2000.0 * b * (0.05 - 15.0 * -0.1 * b / 200.0));
  };
  const Vec3 m1 = Aero(p, air, w).moment_cg_B_Nm;
  EXPECT_LT((m1 - expected(1.0, 1.0)).norm(), 1e-9);
  AeroParams span = p;
  span.reference_span_m = 3.0;
  const Vec3 ms = Aero(span, air, w).moment_cg_B_Nm;
  EXPECT_LT((ms - expected(3.0, 1.0)).norm(), 1e-9);
  EXPECT_EQ(ms.y(), m1.y());
  AeroParams chord = p;
  chord.reference_chord_m = 0.5;
  const Vec3 mc = Aero(chord, air, w).moment_cg_B_Nm;
  EXPECT_LT((mc - expected(1.0, 0.5)).norm(), 1e-9);
  EXPECT_EQ(mc.x(), m1.x());
  EXPECT_EQ(mc.z(), m1.z());
  // Unset span and chord mean reference_length_m.
  AeroParams l2 = p;
  l2.reference_length_m = 2.0;
  EXPECT_LT((Aero(l2, air, w).moment_cg_B_Nm - expected(2.0, 2.0)).norm(), 1e-9);
}

TEST(AeroDamping, ActsOnTheRateRelativeToTheEarthOrOnTheInertialRate) {
  AeroParams p = Base(kAB);
  p.Clp = -1.0;
  p.Cmq = -2.0;
  p.Cnr = -3.0;
  const AirData air = AirAt(0.0, 0.0);  // qS l / (2 V) with l = 1: 2000 / 200 = 10 N m s
  const Vec3 w_IB(0.1, 0.2, 0.3), w_EB(0.01, -0.02, 0.04);
  const Vec3 air_m = ComputeAero(p, air, w_IB, w_EB, Vec3::Zero()).moment_cg_B_Nm;
  EXPECT_LT((air_m - 10.0 * Vec3(-0.01, 0.04, -0.12)).norm(), 1e-12);
  p.damping_rates = AeroParams::DampingRates::Inertial;
  const Vec3 in_m = ComputeAero(p, air, w_IB, w_EB, Vec3::Zero()).moment_cg_B_Nm;
  EXPECT_LT((in_m - 10.0 * Vec3(-0.1, -0.4, -0.9)).norm(), 1e-12);
}

// A sphere-inertia body at rest relative to the rotating Earth (at 30 deg latitude, so the
// Earth rate has body x and z components) in a steady 30 m/s wind, with only damping
// derivatives: no force, and no moment except through the rate the damping acts on. Relative
// to the air it does not rotate, so with rates "air" it keeps turning with the Earth; with
// "inertial" the damping brakes the Earth rate itself: J dw/dt = -(q S l^2 |C| / (2 V)) w.
TruthParams EarthRateCase(AeroParams::DampingRates rates) {
  TruthParams p;
  p.environment.gravity.model = GravityParams::Model::None;  // stays near the start altitude
  p.environment.wind.mode = WindParams::Mode::Constant;
  p.environment.wind.constant_ned_m_s = Vec3(30.0, 0.0, 0.0);
  p.initial.lat_rad = 30.0 * kDegToRad;
  p.initial.alt_m = 1000.0;
  p.initial.rates_relative_to_earth = true;  // omega_EB = 0
  StageParams s;
  s.name = "body";
  s.dry.mass_kg = 100.0;
  s.dry.inertia_kg_m2 = 10.0 * Mat3::Identity();
  AeroParams& a = s.aero.emplace();
  a.angle_mode = kAB;
  a.reference_area_m2 = 1.0;
  a.reference_length_m = 1.0;
  a.Clp = a.Cmq = a.Cnr = -1.0;
  a.damping_rates = rates;
  p.vehicle.stages = {s};
  p.integration.rel_tol = 1e-10;
  p.integration.abs_tol_rate_rad_s = 1e-16;
  return p;
}

TEST(AeroDamping, BodyAtRestOnRotatingEarthKeepsTheEarthRateOnlyWithAirRates) {
  const double wE = EarthParams{}.rotation_rate_rad_s;
  for (auto rates : {AeroParams::DampingRates::Air, AeroParams::DampingRates::Inertial}) {
    const bool air = rates == AeroParams::DampingRates::Air;
    TruthSimulation sim(EarthRateCase(rates));
    ModelOutputs o;
    sim.Outputs(&o);
    ASSERT_NEAR(o.air.airspeed_m_s, 30.0, 1e-6);
    ASSERT_NEAR(o.omega_IB_B.norm(), wE, 1e-15);
    // At the start: the damping moment is zero on the air-relative rate, and
    // -q S l^2 C / (2 V) omega_IB on the inertial one (J = 10 kg m^2).
    const double k = o.air.qbar_Pa * 1.0 * 1.0 * 1.0 / (2.0 * o.air.airspeed_m_s);  // ~8 N m s
    ASSERT_GT(k, 4.0);
    const Vec3 want = air ? Vec3::Zero() : Vec3(-k * o.omega_IB_B / 10.0);
    EXPECT_LT((o.omega_dot_B - want).norm(), 1e-6 * wE * k / 10.0) << (air ? "air" : "inertial");
    std::vector<SimEvent> events;
    sim.Advance(10.0, Command{}, &events);
    sim.Outputs(&o);
    EXPECT_TRUE(events.empty());
    // The Earth rate in body axes, R_IB^T omega_IE_I, from the attitude flown.
    const Vec3 earth_B = o.q_IB.conjugate() * Vec3(0.0, 0.0, wE);
    if (air) {
      // Turning with the Earth: the relative rate stays zero (integrator noise only).
      EXPECT_LT((o.omega_IB_B - earth_B).norm(), 1e-9 * wE);
    } else {
      // Time constant J / k ~ 1.2 s: after 10 s the inertial rate is ~3e-4 of the Earth rate.
      EXPECT_LT(o.omega_IB_B.norm(), 0.01 * wE);
      EXPECT_GT((o.omega_IB_B - earth_B).norm(), 0.99 * wE);
    }
  }
}

}  // namespace
}  // namespace rocketsim::dynamics
