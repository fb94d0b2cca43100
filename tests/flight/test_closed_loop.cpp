// The closed loop, stepped directly (no I/O): strapdown navigation against the
// truth, its error growth against the INS error equations driven by the drawn sensor
// errors, flight on estimates, FDI on and off under a large fault, and the onboard model's
// predictions against the truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dynamics/gravity.h"
#include "flight/closed_loop.h"
#include "scenarios/loader.h"

namespace {

using rocketsim::dynamics::kDegToRad;
using rocketsim::dynamics::kRadToDeg;
using rocketsim::flight::ClosedLoop;
using rocketsim::flight::NavError;
using rocketsim::flight::Scenario;
using rocketsim::scenarios::LoadScenarioFile;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct MaxErrors {
  double pos_m = 0, vel_m_s = 0, att_rad = 0;
  void Track(const NavError& e) {
    pos_m = std::max(pos_m, e.position_ned_m.norm());
    vel_m_s = std::max(vel_m_s, e.velocity_ned_m_s.norm());
    att_rad = std::max(att_rad, e.attitude_rad.norm());
  }
};

void Fly(ClosedLoop* loop) {
  std::vector<rocketsim::dynamics::SimEvent> events;
  while (!loop->finished()) {
    loop->Step(&events);
    events.clear();
  }
}

// Ideal sensors (Z = H w exactly): the navigation error is the strapdown algorithm's own
// (coning/sculling truncation at 100 Hz, the one-tick-lagged angular acceleration in the
// lever-arm removal, trapezoidal gravity) and stays within centimetres over the 300 s
// powered ascent. Bounds 0.5 m, 1 cm/s, 2e-6 rad (measured: 3.6 cm, 5.2 mm/s, 6e-11 rad;
// the velocity error is mostly the half-tick lag of the angular acceleration in the
// lever-arm removal, with the IMU 18 m ahead of the CG).
TEST(ClosedLoopNavigation, FollowsTruthWithIdealSensors) {
  const Scenario s = LoadScenarioFile(
      "ascent_nominal", {"duration_s=300", "imu.gyro.model=ideal", "imu.accel.model=ideal"});
  ClosedLoop loop(s);
  ASSERT_NE(loop.navigator(), nullptr);
  MaxErrors m;
  std::vector<rocketsim::dynamics::SimEvent> events;
  while (!loop.finished()) {
    loop.Step(&events);
    m.Track(loop.nav_error());
  }
  std::printf("  ideal sensors, 300 s: max |dp| %.3e m, |dv| %.3e m/s, attitude %.3e rad\n",
              m.pos_m, m.vel_m_s, m.att_rad);
  EXPECT_LT(m.pos_m, 0.5);
  EXPECT_LT(m.vel_m_s, 1e-2);
  EXPECT_LT(m.att_rad, 2e-6);
  EXPECT_EQ(loop.model_substitution_ticks(), 0);
}

// Table 1 errors (scale factor, misalignment, bias, drawn from the seed), noise off: the
// navigation error must follow the linearised INS error equations driven by the drawn
// errors, integrated here independently along the true trajectory:
//   dphi_I' = R_IB dw_B,   dv_I' = R_IB df_B + dphi_I x (R_IB f_B) + (g(p + dp) - g(p)),
//   dp_I' = dv_I,   with dw_B = P e_gyro, df_B = P e_accel, P = (H^T H)^-1 H^T and
//   e = H_e x + (1 + sf) b the sensors' error on the true interval average x.
// Agreement to 3 % of the error (plus the ideal-sensor floor) at 100, 200 and 300 s.
TEST(ClosedLoopNavigation, DriftFollowsTheDrawnSensorErrors) {
  const Scenario s = LoadScenarioFile("ascent_nominal",
                                      {"duration_s=300", "imu.gyro.noise_1sigma_deg_h=0",
                                       "imu.accel.noise_1sigma_g=0", "navigation.feedback=truth"});
  ClosedLoop loop(s);
  const auto* imu = loop.imu();
  ASSERT_NE(imu, nullptr);
  using rocketsim::sensors::SensorKind;
  auto P = [&](SensorKind k) {
    const auto H = imu->axes_body(k);
    return Eigen::Matrix<double, 3, Eigen::Dynamic>((H.transpose() * H).inverse() * H.transpose());
  };
  const auto Pg = P(SensorKind::Gyro), Pa = P(SensorKind::Accel);
  const auto Eg = imu->error_matrix_body(SensorKind::Gyro),
             Ea = imu->error_matrix_body(SensorKind::Accel);
  const auto& drawn_g = imu->errors(SensorKind::Gyro);
  const auto& drawn_a = imu->errors(SensorKind::Accel);
  const Eigen::VectorXd bg =
      (1.0 + drawn_g.scale_factor.array()).matrix().cwiseProduct(drawn_g.bias);
  const Eigen::VectorXd ba =
      (1.0 + drawn_a.scale_factor.array()).matrix().cwiseProduct(drawn_a.bias);
  const rocketsim::dynamics::Gravity gravity(s.truth.environment.gravity);
  const auto& earth = loop.truth().model().earth();
  auto g_I = [&](const Vec3& p_I, double t) {
    const Mat3 R_IE = earth.R_IE(t);
    return Vec3(R_IE * gravity.GravitationEcef(R_IE.transpose() * p_I));
  };
  const double dt = 1.0 / s.tick_rate_hz;
  Vec3 dphi = Vec3::Zero(), dv = Vec3::Zero(), dp = Vec3::Zero();
  std::vector<rocketsim::dynamics::SimEvent> events;
  int checks = 0;
  while (!loop.finished()) {
    const Mat3 R0 = loop.outputs().q_IB.toRotationMatrix();
    const Vec3 p0 = loop.outputs().p_IB_I;
    const double t0 = loop.outputs().t_s;
    loop.Step(&events);
    events.clear();
    if (!loop.has_sample()) continue;
    const Mat3 R1 = loop.outputs().q_IB.toRotationMatrix();
    const Vec3 w = loop.w_avg(), f = loop.f_avg();
    const Vec3 dw_B = Pg * (Eg * w + bg), df_B = Pa * (Ea * f + ba);
    // Trapezoid in time; R at the interval's ends.
    const Vec3 dphi0 = dphi;
    dphi += 0.5 * dt * (R0 + R1) * dw_B;
    const Vec3 fI0 = R0 * f, fI1 = R1 * f;
    const Vec3 dv0 = dv;
    dv += 0.5 * dt *
          ((R0 * df_B + dphi0.cross(fI0) + g_I(p0 + dp, t0) - g_I(p0, t0)) +
           (R1 * df_B + dphi.cross(fI1)));
    dp += 0.5 * dt * (dv0 + dv);
    const long k = loop.tick();
    if (k % 10000 == 0) {
      const NavError e = loop.nav_error();
      // Predicted errors in the navigation error's axes (NED at the true position; body).
      const auto& o = loop.outputs();
      const Mat3 R_NI =
          rocketsim::dynamics::Earth::R_EN(o.geodetic.lat_rad, o.geodetic.lon_rad).transpose() *
          earth.R_IE(o.t_s).transpose();
      const Vec3 p_pred = R_NI * dp, v_pred = R_NI * dv;
      const Vec3 a_pred = R1.transpose() * dphi;
      std::printf(
          "  t %5.0f s: |dp| nav %.4e pred %.4e m, |dv| nav %.4e pred %.4e m/s, att nav %.4e pred "
          "%.4e rad\n",
          o.t_s, e.position_ned_m.norm(), p_pred.norm(), e.velocity_ned_m_s.norm(), v_pred.norm(),
          e.attitude_rad.norm(), a_pred.norm());
      EXPECT_LT((e.position_ned_m - p_pred).norm(), 0.03 * p_pred.norm() + 0.5);
      EXPECT_LT((e.velocity_ned_m_s - v_pred).norm(), 0.03 * v_pred.norm() + 5e-3);
      EXPECT_LT((e.attitude_rad - a_pred).norm(), 0.03 * a_pred.norm() + 2e-6);
      ++checks;
    }
  }
  EXPECT_EQ(checks, 3);
}

struct EndState {
  double alt_m, speed_m_s, gamma_deg;
};
EndState End(const ClosedLoop& loop) {
  const auto& o = loop.outputs();
  const double v = o.v_ned_m_s.norm();
  return {o.geodetic.alt_m, v, std::asin(-o.v_ned_m_s.z() / v) * kRadToDeg};
}

// Flight on its own estimates with ideal sensors and no dispersions reaches the end state
// of the flight on truth (the attitude programme's "target") within 1 km of altitude,
// 3 m/s of speed and 0.05 deg of flight-path angle after 380 s (measured: 421 m, 1.1 m/s,
// 0.022 deg). Why not closer: the gravity turn steers along the navigated velocity and
// amplifies early direction errors enormously; a 5 mm/s initial east velocity error alone
// moves the end altitude by 950 m (measured with navigation.alignment), and the ideal-
// sensor navigation error reaches 5 mm/s.
TEST(ClosedLoopFlight, OnEstimatesReachesTheTruthFedEndState) {
  const std::vector<std::string> ideal = {"imu.gyro.model=ideal", "imu.accel.model=ideal"};
  std::vector<std::string> truth_fed = ideal;
  truth_fed.push_back("navigation.feedback=truth");
  const Scenario s_nav = LoadScenarioFile("ascent_nominal", ideal);
  const Scenario s_truth = LoadScenarioFile("ascent_nominal", truth_fed);
  ASSERT_EQ(s_nav.feedback, Scenario::Feedback::Navigation);
  ClosedLoop nav(s_nav), truth(s_truth);
  Fly(&nav);
  Fly(&truth);
  const EndState a = End(nav), b = End(truth);
  std::printf(
      "  on navigation: alt %.1f m, speed %.3f m/s, gamma %.5f deg; on truth: %.1f, %.3f, %.5f\n",
      a.alt_m, a.speed_m_s, a.gamma_deg, b.alt_m, b.speed_m_s, b.gamma_deg);
  EXPECT_NEAR(a.alt_m, b.alt_m, 1000.0);
  EXPECT_NEAR(a.speed_m_s, b.speed_m_s, 3.0);
  EXPECT_NEAR(a.gamma_deg, b.gamma_deg, 0.05);
}

// A large fault (gyro 2 stuck at zero... here a 2 deg/s step, beyond any error budget) at
// 20 s. FDI off: navigation integrates its share of the fault, the autopilot steers the
// vehicle off course (end altitude off by kilometres, attitude error of degrees). FDI on:
// the fault is isolated on its first tick and the end state stays within the bounds of
// the fault-free flight on the same sensors (100 m, 1 m/s, 0.05 deg).
TEST(ClosedLoopFlight, LargeGyroFaultCorruptsTheFlightOnlyWithoutFdi) {
  const std::string fault =
      "imu.faults=[{channel: gyro, sensor: 2, type: step, onset_s: 20, bias_deg_s: 2}]";
  const Scenario nominal = LoadScenarioFile("paper_no_fault");
  const Scenario fdi_on = LoadScenarioFile("paper_no_fault", {fault});
  const Scenario fdi_off = LoadScenarioFile("paper_no_fault", {fault, "fdi.enabled=false"});
  ClosedLoop a(nominal), b(fdi_on), c(fdi_off);
  Fly(&a);
  Fly(&b);
  Fly(&c);
  const EndState ea = End(a), eb = End(b), ec = End(c);
  const double att_b = b.nav_error().attitude_rad.norm() * kRadToDeg;
  const double att_c = c.nav_error().attitude_rad.norm() * kRadToDeg;
  std::printf(
      "  fault-free: alt %.0f m v %.1f m/s; FDI on: %.0f m %.1f m/s (att err %.4f deg); "
      "FDI off: %.0f m %.1f m/s (att err %.2f deg)\n",
      ea.alt_m, ea.speed_m_s, eb.alt_m, eb.speed_m_s, att_b, ec.alt_m, ec.speed_m_s, att_c);
  EXPECT_NEAR(eb.alt_m, ea.alt_m, 100.0);
  EXPECT_NEAR(eb.speed_m_s, ea.speed_m_s, 1.0);
  EXPECT_NEAR(eb.gamma_deg, ea.gamma_deg, 0.05);
  EXPECT_LT(att_b, 0.05);
  EXPECT_GT(std::abs(ec.alt_m - ea.alt_m), 2000.0);
  EXPECT_GT(att_c, 5.0);
  ASSERT_NE(b.fdi_gyro(), nullptr);
  EXPECT_EQ(c.fdi_gyro(), nullptr);
  EXPECT_FALSE((b.fdi_gyro()->channel().trusted_mask() >> 1) & 1u);  // gyro 2 excluded
}

// The onboard model against the truth, per tick (interval averages), outside the ticks
// in the 5 s after a staging event (burnout, separation and ignition change the vehicle
// inside a tick, which the model learns only at the next one, and its anchors restart).
struct ModelErrors {
  double w_max = 0, f_max = 0, w_rms = 0, f_rms = 0, t_w_max = 0, t_f_max = 0;
  long n = 0;
};
ModelErrors ModelVsTruth(const Scenario& s) {
  ClosedLoop loop(s);
  ModelErrors m;
  std::vector<rocketsim::dynamics::SimEvent> events;
  double last_event_s = -1e9;
  while (!loop.finished()) {
    loop.Step(&events);
    for (const auto& e : events) {
      if (e.type == "burnout" || e.type == "separation" || e.type == "ignition")
        last_event_s = e.t_s;
    }
    events.clear();
    const double t = loop.outputs().t_s;
    if (!loop.has_sample() || t < 1.0 || t - last_event_s < 5.0) continue;
    const double ew = (loop.w_model() - loop.w_avg()).norm();
    const double ef = (loop.f_model() - loop.f_avg()).norm();
    if (ew > m.w_max) m.t_w_max = t;
    if (ef > m.f_max) m.t_f_max = t;
    m.w_max = std::max(m.w_max, ew);
    m.f_max = std::max(m.f_max, ef);
    m.w_rms += ew * ew;
    m.f_rms += ef * ef;
    ++m.n;
  }
  m.w_rms = std::sqrt(m.w_rms / m.n);
  m.f_rms = std::sqrt(m.f_rms / m.n);
  return m;
}

// No dispersions, still air: the model is the truth's own equations on the navigated state,
// so its error is navigation error and the one-step Heun prediction: bounds 1e-4 rad/s
// and 5e-3 m/s^2 (0.5 mg). Measured: 4.5e-5 rad/s, and 2.3e-3 m/s^2 just before the
// first-stage burnout, where the specific force grows fastest.
TEST(OnboardModel, MatchesTruthWithoutDispersions) {
  const Scenario s =
      LoadScenarioFile("paper_no_fault", {"environment.wind.north_m_s=[0, 0, 0, 0, 0, 0]",
                                          "environment.wind.east_m_s=[0, 0, 0, 0, 0, 0]"});
  ASSERT_FALSE(s.dispersions.any());
  const ModelErrors m = ModelVsTruth(s);
  std::printf(
      "  no dispersions: |w_model - w| max %.3e (t %.2f s) rms %.3e rad/s; |f_model - f| max %.3e "
      "(t %.2f s) rms %.3e m/s^2\n",
      m.w_max, m.t_w_max, m.w_rms, m.f_max, m.t_f_max, m.f_rms);
  EXPECT_LT(m.w_max, 1e-4);
  EXPECT_LT(m.f_max, 5e-3);
}

// With analysis_base's dispersions (thrust, Isp, dry mass, CG, aerodynamics, and the wind
// the model does not know), the anchored model stays inside the bound documented in
// docs/verification/closed_loop.md: 0.02 rad/s (about 1 deg/s) and 0.3 m/s^2 at any tick outside
// staging transients, 5e-3 rad/s and 0.1 m/s^2 rms (measured: 1.0e-2 and 0.21 max, 2.3e-3
// and 0.06 rms).
TEST(OnboardModel, DispersedTruthStaysInsideTheDocumentedBound) {
  const Scenario s = LoadScenarioFile("analysis_base");
  ASSERT_TRUE(s.dispersions.any());
  const ModelErrors m = ModelVsTruth(s);
  std::printf(
      "  dispersed: |w_model - w| max %.3e (t %.2f s) rms %.3e rad/s; |f_model - f| max %.3e (t "
      "%.2f s) rms %.3e m/s^2\n",
      m.w_max, m.t_w_max, m.w_rms, m.f_max, m.t_f_max, m.f_rms);
  EXPECT_LT(m.w_max, 0.02);
  EXPECT_LT(m.f_max, 0.3);
  EXPECT_LT(m.w_rms, 5e-3);
  EXPECT_LT(m.f_rms, 0.1);
}

}  // namespace

namespace {

// The regressor comparison (ls / model / truth) on the soft (ramp) faults of the analysis scenarios
// (dispersed truth, Table 1 errors, seed 1), FDI in the loop with isolation. Measured and
// checked here (docs/verification/closed_loop.md discusses them):
//  - ls and the truth oracle detect on the same tick: the least-squares regressor's error
//    is at the sensor-noise level, so there is nothing for the oracle to gain;
//  - accelerometer ramp (0.01 mg/s from 40 s): model detects 0.74 s LATER than ls (3.08 s
//    against 2.34 s after onset): the dispersed truth leaves the model's specific force
//    0.06 m/s^2 rms off, which the compensation turns into residual that is not fault;
//  - gyro ramp (0.02 deg/h/s): model detects 0.08 s earlier (2.87 s against 2.95 s).
//  In every case the first isolation is the faulty sensor 1.
struct Detection {
  double delay_s = -1;
  int isolated = 0;
};
Detection FlyRamp(const std::string& scenario, const std::string& channel,
                  const std::string& regressor) {
  const Scenario s = LoadScenarioFile(scenario, {"fdi." + channel + ".regressor=" + regressor});
  ClosedLoop loop(s);
  Fly(&loop);
  const auto* m = channel == "gyro" ? loop.fdi_gyro() : loop.fdi_accel();
  const nlohmann::json r = m->scorer().FaultResults();
  Detection d;
  if (r.size() != 1 || r[0]["compensated"]["delay_s"].is_null()) return d;
  d.delay_s = r[0]["compensated"]["delay_s"].get<double>();
  d.isolated = r[0]["isolation"].is_null() ? 0 : r[0]["isolation"]["sensor"].get<int>();
  return d;
}

TEST(RegressorComparison, LsModelTruthOnRampFaults) {
  struct Case {
    std::string scenario, channel;
    double model_minus_ls_s;
  };
  for (const Case& c :
       {Case{"analysis_accel_ramp", "accel", 0.74}, Case{"analysis_gyro_ramp", "gyro", -0.08}}) {
    SCOPED_TRACE(c.scenario);
    const Detection ls = FlyRamp(c.scenario, c.channel, "ls");
    const Detection model = FlyRamp(c.scenario, c.channel, "model");
    const Detection truth = FlyRamp(c.scenario, c.channel, "truth");
    std::printf("  %s: delay ls %.2f s, model %.2f s, truth %.2f s\n", c.scenario.c_str(),
                ls.delay_s, model.delay_s, truth.delay_s);
    ASSERT_GE(ls.delay_s, 0.0);
    ASSERT_GE(model.delay_s, 0.0);
    EXPECT_NEAR(ls.delay_s, truth.delay_s, 0.011);
    EXPECT_NEAR(model.delay_s - ls.delay_s, c.model_minus_ls_s, 0.05);
    EXPECT_EQ(ls.isolated, 1);
    EXPECT_EQ(model.isolated, 1);
    EXPECT_EQ(truth.isolated, 1);
  }
}

}  // namespace
