// NASA/TM-2015-218675 atmospheric check cases 01, 02 and 06: the whole truth simulation
// (scenario loader -> TruthSimulation -> ModelOutputs) against every reference simulation
// shipped in tests/data/nesc/{01,02,06}/ (see its README.md for the columns, the SI
// factors and the spread between the reference sims).
//
// We fly the shipped scenarios nesc_01, nesc_02 and nesc_06 with a zero Command in 0.01 s
// steps and compare at every reference time stamp (0.1 s grid; sim_05 every 0.01 s with
// single-precision stamps, matched by rounding to the 0.01 s grid - a float stamp is within
// 2e-6 s of its grid point, which at the largest rate here (feVelocity_Z' = 9.8 m/s^2, altitude'
// = 293 m/s) is below 6e-4 m, far below the altitude tolerance, and at 0.01 s grid).
//
// Tolerances (absolute, SI; CaseTolerances and kSimTol below). The rule: about 3x the max
// pairwise spread between the reference sims that agree with each other, with a floor set by
// what the references resolve (their printed digits) and by our integrator tolerance (the
// nesc scenarios use rel_tol 1e-12: our own trajectory error is < 1e-6 m and never the limit).
// A reference sim that deviates from that group gets its own bound (kSimTol: ~2-3x its
// deviation) instead of being skipped:
//   - case 02, sim_02 Euler angles: up to 3.7 deg from the rest (README), body rates agree;
//     sim_06 is the widest of the rest (0.01 deg, 5e-3 deg/s);
//   - case 06, sim_03 altitude (0.19 m from us and sims 04-06 at 30 s) and its down velocity;
//     its last air-data row is one output step late (compared one step earlier, see below);
//   - case 06, sims 01 and 02: they interpolate the atmosphere in a table (up to 0.22 % in
//     pressure and density, test_atmosphere.cpp), so their drag, altitude and air data differ;
//   - sims 01/02 |g| (rounded set-up constants), sim_06 true airspeed (its knot conversion).
// Each bound is far below the effect it checks (noted per line), so wrong physics fails.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "dynamics/truth_simulation.h"
#include "nesc_csv.h"
#include "scenarios/loader.h"

namespace rocketsim::dynamics {
namespace {

constexpr double kFt = 0.3048;                  // m per ft
constexpr double kSlugFt3 = 515.3788183931961;  // kg/m^3 per slug/ft^3
constexpr double kPsf = 47.88025898033584;      // Pa per lbf/ft^2
constexpr double kRankine = 5.0 / 9.0;          // K per degR
constexpr double kKnot = 1852.0 / 3600.0;       // m/s per nmi/h
constexpr double kDt = 0.01;                    // our output grid [s]
constexpr int kSteps = 3000;                    // 30 s

enum class Wrap { None, Deg180 };

struct Column {
  std::string ref;                                  // reference column name (English units)
  double factor;                                    // SI = English x factor
  std::function<double(const ModelOutputs&)> ours;  // our SI value
  Wrap wrap = Wrap::None;
};

Vec3 Deg(const Vec3& v) { return v * kRadToDeg; }

std::vector<Column> AllColumns() {
  std::vector<Column> c;
  auto add = [&c](std::string ref, double f, std::function<double(const ModelOutputs&)> g,
                  Wrap w = Wrap::None) {
    c.push_back({std::move(ref), f, std::move(g), w});
  };
  add("altitudeMsl_ft", kFt, [](const ModelOutputs& o) { return o.geodetic.alt_m; });
  add("latitude_deg", 1.0, [](const ModelOutputs& o) { return o.geodetic.lat_rad * kRadToDeg; });
  add(
      "longitude_deg", 1.0, [](const ModelOutputs& o) { return o.geodetic.lon_rad * kRadToDeg; },
      Wrap::Deg180);
  const char* xyz[3] = {"X", "Y", "Z"};
  for (int i = 0; i < 3; ++i) {
    add(std::string("feVelocity_ft_s_") + xyz[i], kFt,
        [i](const ModelOutputs& o) { return o.v_ned_m_s[i]; });
    add(std::string("gePosition_ft_") + xyz[i], kFt,
        [i](const ModelOutputs& o) { return o.p_IB_E[i]; });
    add(std::string("eiPosition_ft_") + xyz[i], kFt,
        [i](const ModelOutputs& o) { return o.p_IB_I[i]; });
    add(std::string("eiVelocity_ft_s_") + xyz[i], kFt,
        [i](const ModelOutputs& o) { return o.v_IB_I[i]; });
  }
  add("localGravity_ft_s2", kFt, [](const ModelOutputs& o) { return o.gravity_I.norm(); });
  add(
      "eulerAngle_deg_Yaw", 1.0, [](const ModelOutputs& o) { return o.euler.yaw_rad * kRadToDeg; },
      Wrap::Deg180);
  add("eulerAngle_deg_Pitch", 1.0,
      [](const ModelOutputs& o) { return o.euler.pitch_rad * kRadToDeg; });
  add(
      "eulerAngle_deg_Roll", 1.0,
      [](const ModelOutputs& o) { return o.euler.roll_rad * kRadToDeg; }, Wrap::Deg180);
  const char* pqr[3] = {"Roll", "Pitch", "Yaw"};
  for (int i = 0; i < 3; ++i) {
    add(std::string("bodyAngularRateWrtEi_deg_s_") + pqr[i], 1.0,
        [i](const ModelOutputs& o) { return Deg(o.omega_IB_B)[i]; });
  }
  return c;
}

// Air data, compared in case 06 only (cases 01/02 have no aerodynamics; their air
// data are checked against the atmosphere model in test_atmosphere.cpp).
std::vector<Column> AirDataColumns() {
  std::vector<Column> c;
  auto add = [&c](std::string ref, double f, std::function<double(const ModelOutputs&)> g) {
    c.push_back({std::move(ref), f, std::move(g), Wrap::None});
  };
  add("airDensity_slug_ft3", kSlugFt3,
      [](const ModelOutputs& o) { return o.atmosphere.density_kg_m3; });
  add("speedOfSound_ft_s", kFt,
      [](const ModelOutputs& o) { return o.atmosphere.speed_of_sound_m_s; });
  add("ambientPressure_lbf_ft2", kPsf,
      [](const ModelOutputs& o) { return o.atmosphere.pressure_Pa; });
  add("ambientTemperature_dgR", kRankine,
      [](const ModelOutputs& o) { return o.atmosphere.temperature_K; });
  add("mach", 1.0, [](const ModelOutputs& o) { return o.air.mach; });
  add("dynamicPressure_lbf_ft2", kPsf, [](const ModelOutputs& o) { return o.air.qbar_Pa; });
  add("trueAirspeed_nmi_h", kKnot, [](const ModelOutputs& o) { return o.air.airspeed_m_s; });
  return c;
}

// Flies the shipped scenario and returns the outputs at t = k * kDt, k = 0..kSteps.
std::vector<ModelOutputs> Fly(const std::string& scenario) {
  const flight::Scenario s = scenarios::LoadScenarioFile(scenario);
  TruthSimulation sim(s.truth);
  std::vector<ModelOutputs> out(kSteps + 1);
  std::vector<SimEvent> events;
  const Command zero{};
  sim.Outputs(&out[0]);
  for (int k = 1; k <= kSteps; ++k) {
    sim.Advance(k * kDt, zero, &events);
    EXPECT_FALSE(sim.terminated()) << scenario << " terminated at t = " << sim.t();
    sim.Outputs(&out[k]);
  }
  // Nothing happens in 30 s of free fall from 9144 m: no burnout, staging, impact, apogee.
  EXPECT_TRUE(events.empty()) << scenario << ": unexpected event " << events.front().type;
  return out;
}

struct MaxErr {
  double err = 0.0;  // max |ours - ref| in SI
  double t = 0.0;    // time of the max
  int n = 0;         // rows compared
};

// Max error of one column of one reference sim against our trajectory.
// With last_row_late, the last row is compared with our value one reference step (0.1 s) earlier.
MaxErr Compare(const test::CsvColumns& csv, const Column& col,
               const std::vector<ModelOutputs>& ours, bool last_row_late = false) {
  const auto& time = csv.Col("time");
  const auto& ref = csv.Col(col.ref);
  MaxErr m;
  for (std::size_t i = 0; i < csv.rows; ++i) {
    const long k = std::lround(time[i] / kDt);
    // Float stamps are within 2e-6 s of the grid; anything else is not a grid row.
    if (k < 0 || k > kSteps || std::fabs(time[i] - k * kDt) > 1e-5) {
      ADD_FAILURE() << csv.path << ": time " << time[i] << " is not on the 0.01 s grid";
      continue;
    }
    const long k_ours = (last_row_late && i + 1 == csv.rows) ? k - 10 : k;
    double e = col.ours(ours[static_cast<std::size_t>(k_ours)]) - ref[i] * col.factor;
    if (col.wrap == Wrap::Deg180) e = std::remainder(e, 360.0);
    if (!(std::fabs(e) <= m.err)) {  // also catches NaN
      m.err = std::isnan(e) ? INFINITY : std::fabs(e);
      m.t = time[i];
    }
    ++m.n;
  }
  return m;
}

// The reference sims of each case (README table): a missing file fails the test.
const std::map<std::string, std::vector<int>> kSims = {
    {"01", {1, 2, 3, 4, 5, 6}}, {"02", {1, 2, 4, 5, 6}}, {"06", {1, 2, 3, 4, 5, 6}}};

// Tolerances per case and reference column (SI value of the quantity). Spreads are quoted from
// tests/data/nesc/README.md and NN/sim_spread.csv, or (positions, inertial velocity,
// gravity, air data, which those tables omit) computed the same way from the CSVs; "w/o" = the
// spread without the most deviant sim.
using TolTable = std::map<std::string, double>;
TolTable CaseTolerances(const std::string& c) {
  // Cases 01 and 02 have the same translation; case 06 changes the rows noted below.
  TolTable t = {
      // Altitude: max pairwise spread 7.1e-4 m (sim_01 vs sim_05); bound 2e-3 m (~3x). Sims
      // 03-06 agree with us to 1e-6 m, our integrator error (rel_tol 1e-12) is below that.
      // A GM error of 1e-6 relative moves the 30 s altitude by 4 mm; dropping J2 by 6 m.
      {"altitudeMsl_ft", 2e-3},
      // Latitude: exactly 0 in every sim (equatorial drop); > 1e-9 deg (0.1 mm) is a bug.
      {"latitude_deg", 1e-9},
      // Longitude: spread 7.5e-8 deg (sim_02; 1e-8 w/o); bound 2e-7 deg (2 cm, ~3x). The
      // Coriolis drift it checks is 5.75e-5 deg (6.4 m).
      {"longitude_deg", 2e-7},
      // NED velocity: north 0 in all sims (spread 1.4e-13 m/s): 1e-9. East: spread 2.1e-4 m/s
      // (sim_02; 9e-8 w/o), bound 6e-4 (3x), the Coriolis east velocity is ~0.6 m/s. Down:
      // spread 4.5e-5 m/s (sim_01 vs sim_02), bound 1.5e-4 (3x) of 292.7 m/s.
      {"feVelocity_ft_s_X", 1e-9},
      {"feVelocity_ft_s_Y", 6e-4},
      {"feVelocity_ft_s_Z", 1.5e-4},
      // ECEF position (sims 01, 03, 05, 06): spread 4.6e-4 m in X (sim_01), 1.1e-3 m in Y
      // (sim_03 vs the rest); bound 3e-3 m (~3x the worst). Z is 0 (2.7e-13 m spread).
      {"gePosition_ft_X", 3e-3},
      {"gePosition_ft_Y", 3e-3},
      {"gePosition_ft_Z", 1e-6},
      // ECI position and velocity (sims 04-06 only): spread 1.6e-5 m and 3e-9 m/s, i.e. the
      // printed resolution (12 digits of 2.1e7 ft = 3e-5 m, of 1528 ft/s = 3e-9 m/s). Bounds
      // 1e-4 m and 1e-8 m/s (~3x); the Earth-rotation term of the ECI velocity (465.8 m/s)
      // and its change are many orders larger.
      {"eiPosition_ft_X", 1e-4},
      {"eiPosition_ft_Y", 1e-4},
      {"eiPosition_ft_Z", 1e-6},
      {"eiVelocity_ft_s_X", 1e-8},
      {"eiVelocity_ft_s_Y", 1e-8},
      {"eiVelocity_ft_s_Z", 1e-9},
      // |g|: sims 03-06 agree with us to 7e-11 m/s^2; bound 1e-7 (a GM error of 1e-8 relative).
      // sims 01 and 02 (2.9e-6 and 8.7e-6 off, the rounding of their set-up) have their own.
      {"localGravity_ft_s2", 1e-7},
      // Euler angles (sphere, not rotating inertially): spread 8.9e-8 deg (sim_02 roll); bound
      // 3e-7 deg (3x). The roll drift -omega_E t it checks is -0.1254 deg at 30 s.
      {"eulerAngle_deg_Yaw", 3e-7},
      {"eulerAngle_deg_Pitch", 3e-7},
      {"eulerAngle_deg_Roll", 3e-7},
      // Body rates: 0 in every sim (spread 9e-19 deg/s): 1e-9 deg/s.
      {"bodyAngularRateWrtEi_deg_s_Roll", 1e-9},
      {"bodyAngularRateWrtEi_deg_s_Pitch", 1e-9},
      {"bodyAngularRateWrtEi_deg_s_Yaw", 1e-9},
  };
  if (c == "02") {
    // Tumbling brick. Sims 01, 04 and 05 agree with each other to 8.4e-5 deg (Euler) and
    // 5e-5 deg/s (rates; sim_05 the widest), and 01/04 with us to 6e-9: bounds 3e-4 deg and
    // 1.5e-4 deg/s (~3x). sim_06 and sim_02 deviate more and have their own bounds (below).
    // A wrong gyroscopic term or inertia axis swings the 10-30 deg/s rates by tens of deg/s
    // within seconds; a 1e-4 relative inertia error drifts the Euler angles by ~0.01 deg.
    for (const char* a : {"eulerAngle_deg_Yaw", "eulerAngle_deg_Pitch", "eulerAngle_deg_Roll"}) {
      t[a] = 3e-4;
    }
    for (const char* a : {"bodyAngularRateWrtEi_deg_s_Roll", "bodyAngularRateWrtEi_deg_s_Pitch",
                          "bodyAngularRateWrtEi_deg_s_Yaw"}) {
      t[a] = 1.5e-4;
    }
  }
  if (c == "06") {
    // Drag with US-1976. Sims 04, 05, 06 evaluate the standard analytically as we do: they
    // agree with each other to 3.0e-3 m in altitude and 3.8e-4 m/s in down velocity, and with us
    // to 3.3e-3 m and 3.9e-4 m/s. Bounds 0.01 m and 1.2e-3 m/s (~3x). Drag moves the 30 s
    // altitude by 209 m and the down velocity by 29 m/s: a density or CD*S error of 1e-4
    // relative shows as ~0.02 m. Sims 01, 02 (tabulated atmosphere) and 03 have their own bounds.
    t["altitudeMsl_ft"] = 0.01;
    t["gePosition_ft_X"] = 0.01;
    t["eiPosition_ft_X"] = 0.01;
    t["feVelocity_ft_s_Z"] = 1.2e-3;
    t["eiVelocity_ft_s_X"] = 1.2e-3;
    // ECI Y velocity: spread 2.3e-8 m/s (sim_04 vs sim_06) -> 7e-8.
    t["eiVelocity_ft_s_Y"] = 7e-8;
    t["trueAirspeed_nmi_h"] = 1.2e-3;
    // |g| follows the altitude (d|g|/dh = 3.1e-6 1/s^2): 0.01 m -> 3e-8; bound 1e-7 kept.
    // Air data along the trajectory, sims 04-06 (analytic US-1976): observed <= 9.6e-6 kg/m^3
    // (sim_06: the modern R* = 8.314462, 1.3e-5 relative), 3.7e-4 m/s, 0.59 Pa, 2.1e-5 K,
    // 8e-7 Mach, 0.23 Pa qbar. Bounds ~3x: 3e-5 kg/m^3, 1e-3 m/s, 2 Pa (of 3e4-5.5e4),
    // 1e-4 K, 3e-6, 1 Pa (of 2.5e4). A wrong lapse rate, R*, M0 or layer base fails by >>.
    t["airDensity_slug_ft3"] = 3e-5;
    t["speedOfSound_ft_s"] = 1e-3;
    t["ambientPressure_lbf_ft2"] = 2.0;
    t["ambientTemperature_dgR"] = 1e-4;
    t["mach"] = 3e-6;
    t["dynamicPressure_lbf_ft2"] = 1.0;
  }
  return t;
}

// Reference sims that differ from the consistent group, each with its own bound: ~2-3x its
// observed deviation from the others (which is what the spread tables show), rounded up.
// Key: "case/sim/column".
const std::map<std::string, double> kSimTol = {
    // |g| of sims 01 and 02 (all cases): 2.9e-6 and 8.7e-6 m/s^2 from sims 03-06 (they print
    // 10-12 digits of ft/s^2 and round the set-up constants); still catch a missing J2 (1.4e-2).
    {"01/1/localGravity_ft_s2", 1e-5},
    {"01/2/localGravity_ft_s2", 3e-5},
    {"02/1/localGravity_ft_s2", 1e-5},
    {"02/2/localGravity_ft_s2", 3e-5},
    {"06/1/localGravity_ft_s2", 1e-5},
    {"06/2/localGravity_ft_s2", 3e-5},
    // Case 02, sim_02 Euler angles (README: the known outlier, up to 1.3 / 3.4 / 3.7 deg from
    // the rest while its body rates agree to 1.2e-3 deg/s - its attitude integration drifts).
    // Bound 5 deg: still catches a wrong Euler sequence or frame (tens of degrees).
    {"02/2/eulerAngle_deg_Yaw", 5.0},
    {"02/2/eulerAngle_deg_Pitch", 5.0},
    {"02/2/eulerAngle_deg_Roll", 5.0},
    {"02/2/bodyAngularRateWrtEi_deg_s_Roll", 3e-3},
    {"02/2/bodyAngularRateWrtEi_deg_s_Pitch", 4e-3},
    {"02/2/bodyAngularRateWrtEi_deg_s_Yaw", 1.5e-3},
    // Case 02, sim_06: the widest of the others (README "w/o sim_02" spread = sim_06 vs rest):
    // Euler 2.1e-3 / 5.0e-3 / 1.04e-2 deg, rates 3.0e-3 / 4.7e-3 / 1.2e-3 deg/s.
    {"02/6/eulerAngle_deg_Yaw", 6e-3},
    {"02/6/eulerAngle_deg_Pitch", 0.015},
    {"02/6/eulerAngle_deg_Roll", 0.03},
    {"02/6/bodyAngularRateWrtEi_deg_s_Roll", 9e-3},
    {"02/6/bodyAngularRateWrtEi_deg_s_Pitch", 0.015},
    {"02/6/bodyAngularRateWrtEi_deg_s_Yaw", 3.5e-3},
    // Case 06, sims 01 and 02 interpolate the atmosphere in a table (pressure and density up
    // to 2.2e-3 and 3.5e-4 relative high, test_atmosphere.cpp): more drag, so 0.085 m / 0.041 m
    // lower at 30 s and 0.013 / 0.005 m/s slower. Bounds ~3x.
    {"06/1/altitudeMsl_ft", 0.25},
    {"06/1/gePosition_ft_X", 0.25},
    {"06/1/feVelocity_ft_s_Z", 0.04},
    {"06/1/trueAirspeed_nmi_h", 0.04},
    {"06/2/altitudeMsl_ft", 0.12},
    {"06/2/feVelocity_ft_s_Z", 0.015},
    {"06/2/trueAirspeed_nmi_h", 0.015},
    // Their air data: observed 8.0e-4 kg/m^3, 8.4e-3 m/s, 93 Pa, 3.8e-4 K, 5.9e-5 Mach, 23 Pa
    // qbar (sim_01) and 2.0e-4, 6.7e-4, 15 Pa, 4.9e-4 K, 1.6e-5 (sim_02): their table
    // interpolation error (bounded at 2.5e-3 / 4e-4 relative in test_atmosphere.cpp).
    {"06/1/airDensity_slug_ft3", 2e-3},
    {"06/1/speedOfSound_ft_s", 0.025},
    {"06/1/ambientPressure_lbf_ft2", 150.0},
    {"06/1/ambientTemperature_dgR", 1.2e-3},
    {"06/1/mach", 1.8e-4},
    {"06/1/dynamicPressure_lbf_ft2", 65.0},
    {"06/2/airDensity_slug_ft3", 6e-4},
    {"06/2/speedOfSound_ft_s", 2e-3},
    {"06/2/ambientPressure_lbf_ft2", 45.0},
    {"06/2/ambientTemperature_dgR", 1.5e-3},
    {"06/2/mach", 5e-5},
    // Case 06, sim_03: the known altitude outlier (README: 0.27 m from sim_01; 0.19 m from us
    // and sims 04-06 at 30 s, growing smoothly) and its down velocity (0.030 m/s). Bounds ~3x.
    {"06/3/altitudeMsl_ft", 0.6},
    {"06/3/gePosition_ft_X", 0.6},
    {"06/3/feVelocity_ft_s_Z", 0.1},
    // Its air data are US-1976 at its own (0.19 m different) altitude, dT/dh = 6.5e-3 K/m: up
    // to 1.2e-3 K, 7.7e-4 m/s, 0.9 Pa, 1.5e-5 kg/m^3 from ours; its |g| likewise 5.8e-7.
    {"06/3/ambientTemperature_dgR", 4e-3},
    {"06/3/speedOfSound_ft_s", 3e-3},
    {"06/3/ambientPressure_lbf_ft2", 3.0},
    {"06/3/airDensity_slug_ft3", 5e-5},
    {"06/3/localGravity_ft_s2", 2e-6},
    // sim_06's true airspeed is 3.5e-3 m/s off every other sim in every case although its
    // velocity agrees to 4e-4 m/s (its knot conversion); bound 0.01 m/s.
    {"06/6/trueAirspeed_nmi_h", 0.01},
};

// sim_03's last row (t = 30 s) of air data holds the values of the row before (29.9 s; shown in
// test_atmosphere.cpp "NescSim03LastRowIsOneStepLate": its density there is 0.3 % low). We
// compare that row with our air data at 29.9 s, at the tolerance of the other rows, rather
// than skipping it or widening the bound to the 26 m of descent in one output step.
const std::set<std::string> kLastRowOneStepLate = {
    "06/3/airDensity_slug_ft3", "06/3/speedOfSound_ft_s", "06/3/ambientPressure_lbf_ft2",
    "06/3/ambientTemperature_dgR"};

void CheckCase(const std::string& c) {
  const std::vector<ModelOutputs> ours = Fly("nesc_" + c);
  std::vector<Column> cols = AllColumns();
  if (c == "06") {
    for (auto& a : AirDataColumns()) cols.push_back(a);
  }
  const TolTable tol = CaseTolerances(c);
  std::printf("NESC case %s: max |ours - reference| (SI), time of max, tolerance\n", c.c_str());
  for (int sim : kSims.at(c)) {
    char file[40];
    std::snprintf(file, sizeof file, "Atmos_%s_sim_%02d.csv", c.c_str(), sim);
    const std::string path = test::NescPath(c, file);
    test::CsvColumns csv;
    try {
      csv = test::ReadCsv(path);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "NESC reference data missing or unreadable: " << e.what();
      continue;
    }
    // Every sim has altitude and the NED velocity; 301 rows (0.1 s), sim_05 3001 (0.01 s).
    EXPECT_TRUE(csv.Has("altitudeMsl_ft") && csv.Has("feVelocity_ft_s_Z")) << path;
    EXPECT_EQ(csv.rows, sim == 5 ? 3001u : 301u) << path;
    int compared = 0;
    for (const Column& col : cols) {
      if (!csv.Has(col.ref)) continue;
      const std::string key = c + "/" + std::to_string(sim) + "/" + col.ref;
      const auto o = kSimTol.find(key);
      const auto g = tol.find(col.ref);
      ASSERT_TRUE(o != kSimTol.end() || g != tol.end()) << "no tolerance for " << key;
      const double bound = o != kSimTol.end() ? o->second : g->second;
      const bool late = kLastRowOneStepLate.count(key) != 0;
      const MaxErr m = Compare(csv, col, ours, late);
      std::printf("  %s sim_%02d %-34s %10.3e at %5.2f s  (tol %.1e)%s\n", c.c_str(), sim,
                  col.ref.c_str(), m.err, m.t, bound, o != kSimTol.end() ? " own" : "");
      EXPECT_LE(m.err, bound) << "case " << c << " sim_" << sim << " " << col.ref
                              << " (SI) max error at t = " << m.t << " s";
      ++compared;
    }
    EXPECT_GE(compared, 10) << path;
  }
}

TEST(DynamicsNesc, Case01DroppedSphereJ2RotatingEarth) { CheckCase("01"); }
TEST(DynamicsNesc, Case02TumblingBrick) { CheckCase("02"); }
TEST(DynamicsNesc, Case06SphereWithDragOverEllipsoid) { CheckCase("06"); }

}  // namespace
}  // namespace rocketsim::dynamics
