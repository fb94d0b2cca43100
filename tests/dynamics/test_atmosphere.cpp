// US Standard Atmosphere 1976 against the published tables and the NESC reference simulations.
//
// Published values: U.S. Standard Atmosphere, 1976 (NOAA-S/T 76-1562, NASA-TM-X-74335), the
// layer-base values of its Table 4 / Table I (pressure to 7 significant figures at the layer
// bases, otherwise 5; temperature to 3 decimals; density to 5 significant figures, 4 at 86 km).
// Tolerance = half a unit of the last printed digit: the table was computed from the same defining
// constants, so a correct implementation rounds to the printed value.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "dynamics/atmosphere.h"
#include "nesc_csv.h"

namespace rocketsim::dynamics {
namespace {

constexpr double kR0 = 6356766.0;  // US-1976 radius for geopotential height, m

double GeopotentialToGeometric(double h) { return kR0 * h / (kR0 - h); }

// Half a unit in the last place of `printed_sig_digits` significant figures of `value`.
double HalfUlpOfPrinted(double value, int printed_sig_digits) {
  const double e = std::floor(std::log10(std::fabs(value)));
  return 0.5 * std::pow(10.0, e - (printed_sig_digits - 1));
}

struct Published {
  double h_geopotential_m;
  double t_K;   // 3 decimals
  double p_Pa;  // 7 significant figures
  double rho;   // kg/m^3, 5 significant figures (4 at 84.852 km)
  int rho_digits;
};

// Layer bases (geopotential), U.S. Standard Atmosphere 1976: T_b and P_b from Table 4 and the
// text (P_b to 7 figures), rho from Table I at the same heights.
const Published kLayerBases[] = {
    {0.0, 288.150, 101325.0, 1.2250, 5},        {11000.0, 216.650, 22632.06, 0.36392, 5},
    {20000.0, 216.650, 5474.889, 0.088035, 5},  {32000.0, 228.650, 868.0187, 0.013225, 5},
    {47000.0, 270.650, 110.9063, 0.0014275, 5}, {51000.0, 270.650, 66.93887, 0.00086160, 5},
    {71000.0, 214.650, 3.956420, 6.4211e-5, 5}, {84852.0, 186.946, 0.3733836, 6.958e-6, 4},
};

TEST(EnvironmentAtmosphere, LayerBasesMatchPublished1976Table) {
  for (const Published& b : kLayerBases) {
    const double z = GeopotentialToGeometric(b.h_geopotential_m);
    const AtmosphereState s = UsStandardAtmosphere1976(z);
    SCOPED_TRACE("H = " + std::to_string(b.h_geopotential_m) + " m'");
    EXPECT_NEAR(s.temperature_K, b.t_K, 5e-4);
    EXPECT_NEAR(s.pressure_Pa, b.p_Pa, HalfUlpOfPrinted(b.p_Pa, 7));
    EXPECT_NEAR(s.density_kg_m3, b.rho, HalfUlpOfPrinted(b.rho, b.rho_digits));
  }
}

TEST(EnvironmentAtmosphere, SpeedOfSoundMatchesPublished) {
  // Table I: a = 340.294 m/s at sea level, 295.070 m/s from 11 to 20 km', 274.10 m/s at 86 km.
  EXPECT_NEAR(UsStandardAtmosphere1976(0.0).speed_of_sound_m_s, 340.294, 5e-4);
  EXPECT_NEAR(UsStandardAtmosphere1976(GeopotentialToGeometric(11000.0)).speed_of_sound_m_s,
              295.070, 5e-4);
  EXPECT_NEAR(UsStandardAtmosphere1976(GeopotentialToGeometric(20000.0)).speed_of_sound_m_s,
              295.070, 5e-4);
  EXPECT_NEAR(UsStandardAtmosphere1976(86000.0).speed_of_sound_m_s, 274.10, 5e-3);
}

TEST(EnvironmentAtmosphere, InteriorPointsMatchPublishedTableI) {
  // Table I at geometric altitude: T (3 decimals), P and rho (5 significant figures).
  struct Row {
    double z_m, t_K, p_Pa, rho;
  };
  const Row rows[] = {
      {-5000.0, 320.676, 1.7776e5, 1.9311},
      {5000.0, 255.676, 5.4048e4, 7.3643e-1},
      {25000.0, 221.552, 2.5492e3, 4.0084e-2},
      // P at 60 and 80 km not checked here (the printed figures were not available to us for
      // verification); rho and T pin those rows (and rho = P M0 / (R* T)).
      {60000.0, 247.021, 0.0, 3.0968e-4},
      {80000.0, 198.639, 0.0, 1.8458e-5},
  };
  for (const Row& r : rows) {
    SCOPED_TRACE("Z = " + std::to_string(r.z_m) + " m");
    const AtmosphereState s = UsStandardAtmosphere1976(r.z_m);
    EXPECT_NEAR(s.temperature_K, r.t_K, 5e-4);
    if (r.p_Pa > 0) {
      EXPECT_NEAR(s.pressure_Pa, r.p_Pa, HalfUlpOfPrinted(r.p_Pa, 5));
    }
    EXPECT_NEAR(s.density_kg_m3, r.rho, HalfUlpOfPrinted(r.rho, 5));
  }
}

TEST(EnvironmentAtmosphere, At86kmPressureDensityExactTemperatureIsMolecularScale) {
  // Table I at Z = 86 km: T = 186.87 K (kinetic), P = 3.7338e-1 Pa, rho = 6.958e-6 kg/m^3.
  const AtmosphereState s = UsStandardAtmosphere1976(86000.0);
  EXPECT_NEAR(s.pressure_Pa, 0.37338, HalfUlpOfPrinted(0.37338, 5));
  EXPECT_NEAR(s.density_kg_m3, 6.958e-6, HalfUlpOfPrinted(6.958e-6, 4));
  // Documented simplification: T_M = 186.946 K is reported, the kinetic T = T_M M/M0 with
  // M/M0 = 0.999579 (standard, Table 8) is 186.87 K.
  EXPECT_NEAR(s.temperature_K, 186.946, 5e-4);
  EXPECT_NEAR(s.temperature_K * 0.999579, 186.87, 5e-3);
}

TEST(EnvironmentAtmosphere, HydrostaticEquilibriumHolds) {
  // dP/dZ = -rho g(Z), g(Z) = g0 (r0 / (r0 + Z))^2: the defining equation of the standard, checked
  // by central differences (step 1 m; truncation ~ (dZ/H)^2 ~ 1e-8 relative).
  for (double z : {100.0, 5000.0, 15000.0, 25000.0, 40000.0, 49000.0, 60000.0, 78000.0, 85000.0,
                   95000.0, 150000.0}) {
    const double dz = 1.0;
    const double dpdz = (UsStandardAtmosphere1976(z + dz).pressure_Pa -
                         UsStandardAtmosphere1976(z - dz).pressure_Pa) /
                        (2.0 * dz);
    const AtmosphereState s = UsStandardAtmosphere1976(z);
    const double g = 9.80665 * std::pow(kR0 / (kR0 + z), 2);
    EXPECT_NEAR(dpdz / (-s.density_kg_m3 * g), 1.0, 1e-6) << "Z = " << z;
  }
}

TEST(EnvironmentAtmosphere, ContinuousAcrossLayerBoundaries) {
  for (const Published& b : kLayerBases) {
    const double z = GeopotentialToGeometric(b.h_geopotential_m);
    const AtmosphereState lo = UsStandardAtmosphere1976(z - 1e-6);
    const AtmosphereState hi = UsStandardAtmosphere1976(z + 1e-6);
    EXPECT_NEAR(hi.pressure_Pa / lo.pressure_Pa, 1.0, 1e-9) << "Z = " << z;
    EXPECT_NEAR(hi.temperature_K / lo.temperature_K, 1.0, 1e-9) << "Z = " << z;
  }
}

TEST(EnvironmentAtmosphere, Above86kmIsothermalThenVacuum) {
  const AtmosphereState s86 = UsStandardAtmosphere1976(86000.0);
  const AtmosphereState s120 = UsStandardAtmosphere1976(120000.0);
  const AtmosphereState s500 = UsStandardAtmosphere1976(500000.0);
  EXPECT_NEAR(s120.temperature_K, 186.946, 5e-4);
  EXPECT_NEAR(s500.temperature_K, 186.946, 5e-4);
  // Isothermal: P2/P1 = exp(-g0 M0 (H2 - H1) / (R* T)).
  const double h86 = GeometricToGeopotential1976(86000.0);
  const double h120 = GeometricToGeopotential1976(120000.0);
  const double expected = std::exp(-9.80665 * 28.9644e-3 * (h120 - h86) / (8.31432 * 186.946));
  EXPECT_NEAR(s120.pressure_Pa / s86.pressure_Pa / expected, 1.0, 1e-5);
  EXPECT_LT(s500.density_kg_m3, 1e-30);
  EXPECT_GT(s500.density_kg_m3, 0.0);
  for (double z : {1.0e6, 2.0e6, std::numeric_limits<double>::infinity()}) {
    const AtmosphereState v = UsStandardAtmosphere1976(z);
    EXPECT_EQ(v.pressure_Pa, 0.0);
    EXPECT_EQ(v.density_kg_m3, 0.0);
    EXPECT_NEAR(v.temperature_K, 186.946, 5e-4);
    EXPECT_TRUE(std::isfinite(v.speed_of_sound_m_s));
  }
}

TEST(EnvironmentAtmosphere, BelowMinus5kmClampedAndNanPropagates) {
  const AtmosphereState m5 = UsStandardAtmosphere1976(-5000.0);
  const AtmosphereState m9 = UsStandardAtmosphere1976(-9000.0);
  EXPECT_EQ(m9.pressure_Pa, m5.pressure_Pa);
  EXPECT_EQ(m9.temperature_K, m5.temperature_K);
  EXPECT_EQ(UsStandardAtmosphere1976(-std::numeric_limits<double>::infinity()).density_kg_m3,
            m5.density_kg_m3);
  // Between -5 km and 0 the first layer continues: warmer and denser than sea level.
  EXPECT_GT(UsStandardAtmosphere1976(-1000.0).temperature_K, 288.15);
  const AtmosphereState n = UsStandardAtmosphere1976(std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(std::isnan(n.temperature_K) && std::isnan(n.pressure_Pa) &&
              std::isnan(n.density_kg_m3) && std::isnan(n.speed_of_sound_m_s));
}

// --- NESC check cases 01 and 06: every reference sim reports US-1976 air data along its own
// trajectory (altitudeMsl = geodetic height, used as the geometric altitude). We evaluate our
// model at each row's altitude and compare. Conversion factors: tests/data/nesc/README.md.
constexpr double kM_per_ft = 0.3048;
constexpr double kKgM3_per_SlugFt3 = 515.3788183931961;
constexpr double kPa_per_PsF = 47.88025898033584;
constexpr double kK_per_R = 5.0 / 9.0;

struct RelErr {
  double t = 0, p = 0, rho = 0, a = 0;                     // max |ref / ours - 1|
  double p_min = std::numeric_limits<double>::infinity();  // min signed (ref / ours - 1) of P
};

// Compares rows [0, rows - skip_last) of one reference sim with our model.
RelErr CompareWithNescSim(const test::CsvColumns& csv, std::size_t skip_last = 0) {
  const auto& alt = csv.Col("altitudeMsl_ft");
  const auto& rho = csv.Col("airDensity_slug_ft3");
  const auto& a = csv.Col("speedOfSound_ft_s");
  const auto& p = csv.Col("ambientPressure_lbf_ft2");
  const auto& t = csv.Col("ambientTemperature_dgR");
  RelErr e;
  for (std::size_t i = 0; i + skip_last < csv.rows; ++i) {
    const AtmosphereState s = UsStandardAtmosphere1976(alt[i] * kM_per_ft);
    const double ep = p[i] * kPa_per_PsF / s.pressure_Pa - 1.0;
    e.t = std::max(e.t, std::fabs(t[i] * kK_per_R / s.temperature_K - 1.0));
    e.p = std::max(e.p, std::fabs(ep));
    e.p_min = std::min(e.p_min, ep);
    e.rho = std::max(e.rho, std::fabs(rho[i] * kKgM3_per_SlugFt3 / s.density_kg_m3 - 1.0));
    e.a = std::max(e.a, std::fabs(a[i] * kM_per_ft / s.speed_of_sound_m_s - 1.0));
  }
  std::printf("  %s: max rel err T %.2e  P %.2e (min signed %+.2e)  rho %.2e  a %.2e\n",
              csv.path.substr(csv.path.rfind('/') + 1).c_str(), e.t, e.p, e.p_min, e.rho, e.a);
  return e;
}

test::CsvColumns ReadSim(const std::string& case_dir, int sim) {
  char file[32];
  std::snprintf(file, sizeof file, "Atmos_%s_sim_%02d.csv", case_dir.c_str(), sim);
  return test::ReadCsv(test::NescPath(case_dir, file));  // throws (test fails) if missing
}

// Cases 01 and 06 (9144 m down to ~4750 m, troposphere). What the data show, and the bounds used:
// - sims 03, 04, 05, 06 evaluate the standard analytically. They agree with us and with each
//   other to <= 2.1e-5 in P and rho (the largest, sim_06, has the signature of the modern
//   R* = 8.314462: its P error grows with altitude as 5.256 ln(T/T0) dR/R), <= 1.6e-6 in T and
//   <= 1e-6 in a. Bound: 2.5e-5 (P, rho), 2e-6 (T, a), i.e. the spread between the references.
// - sims 01 and 02 interpolate linearly in a table: their P error is one-signed (linear
//   interpolation overestimates the convex P(h)) and oscillates between table nodes, up to 2.2e-3
//   (01) and 3.5e-4 (02). Bound: -5e-5 (node rounding) <= error <= 2.5e-3 / 4e-4.
// - sim_03 is the known outlier "density 0.3 % low": only its last row (t = 30 s) is off, and that
//   row holds the air data of the altitude one output step earlier (t = 29.9 s) - checked below.
TEST(EnvironmentAtmosphere, MatchesAnalyticNescReferenceSims) {
  for (const std::string case_dir : {"01", "06"}) {
    for (int sim : {3, 4, 5, 6}) {
      SCOPED_TRACE("case " + case_dir + " sim " + std::to_string(sim));
      const RelErr e = CompareWithNescSim(ReadSim(case_dir, sim), sim == 3 ? 1 : 0);
      EXPECT_LT(e.t, 2e-6);
      EXPECT_LT(e.p, 2.5e-5);
      EXPECT_LT(e.rho, 2.5e-5);
      EXPECT_LT(e.a, 2e-6);
    }
  }
}

TEST(EnvironmentAtmosphere, MatchesTabulatedNescReferenceSimsWithinInterpolationError) {
  for (const std::string case_dir : {"01", "06"}) {
    for (int sim : {1, 2}) {
      SCOPED_TRACE("case " + case_dir + " sim " + std::to_string(sim));
      const RelErr e = CompareWithNescSim(ReadSim(case_dir, sim));
      const double bound = sim == 1 ? 2.5e-3 : 4e-4;
      EXPECT_LT(e.p, bound);
      EXPECT_LT(e.rho, bound);
      // Linear interpolation of the convex P(h) overestimates; the small negative excursions
      // (observed >= -1.5e-5) are the rounding of the table nodes (5 figures: <= 5e-5).
      EXPECT_GT(e.p_min, -5e-5);
      EXPECT_LT(e.t, 5e-6);
      EXPECT_LT(e.a, 5e-5);
    }
  }
}

TEST(EnvironmentAtmosphere, NescSim03LastRowIsOneStepLate) {
  for (const std::string case_dir : {"01", "06"}) {
    const test::CsvColumns csv = ReadSim(case_dir, 3);
    const std::size_t last = csv.rows - 1;
    const double rho_last = csv.Col("airDensity_slug_ft3")[last] * kKgM3_per_SlugFt3;
    const auto& alt = csv.Col("altitudeMsl_ft");
    const double at_own = UsStandardAtmosphere1976(alt[last] * kM_per_ft).density_kg_m3;
    const double at_prev = UsStandardAtmosphere1976(alt[last - 1] * kM_per_ft).density_kg_m3;
    EXPECT_LT(rho_last / at_own - 1.0, -2e-3) << "case " << case_dir;  // the "0.3 % low"
    EXPECT_NEAR(rho_last / at_prev, 1.0, 1e-6) << "case " << case_dir;
  }
}

}  // namespace
}  // namespace rocketsim::dynamics
