// The `aero` section: reference geometry, coefficient tables against Mach, angle and an
// optional third angle, damping.
#include "scenarios/aero_loader.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace rocketsim::scenarios {

using dynamics::AeroParams;
using dynamics::kDegToRad;
using dynamics::Vec3;

namespace {

// Breakpoints of one table axis (a key naming the angle in degrees).
struct Axis {
  std::string key;
  std::vector<double> values;  // SI (rad for angles)
};

std::string Per(const Axis& a) {
  return "one entry per " + a.key + " breakpoint (" + std::to_string(a.values.size()) + ")";
}

// A coefficient: a number (constant), a list with one value per Mach breakpoint, a list of
// rows (one per Mach breakpoint) of values per angle breakpoint, or a list (per Mach) of lists
// (per angle) of values per third-axis breakpoint. The nesting depth is that of the first
// entry; every other entry must follow it. 0 to 2 levels fill `t2`, 3 levels fill `t3`.
// Every number of a coefficient's table within +-100: the coefficients of a launch vehicle
// are of order 1 (a normal-force slope of 2 to 30 per radian, an axial force of 0.1 to 1.5),
// so 100 bounds any data book's while it catches a unit or sign slip (CD: -1000).
void CheckCoefficientValues(const input::Node& n) {
  if (n.IsScalar()) {
    const double v = n.AsNumber();
    if (std::abs(v) > 100.0) {
      char msg[96];
      std::snprintf(msg, sizeof msg,
                    "an aerodynamic coefficient must be within [-100, 100], found %g", v);
      n.Fail(msg);
    }
    return;
  }
  if (!n.IsSequence()) return;  // the table reader reports the shape
  for (std::size_t i = 0; i < n.size(); ++i) CheckCoefficientValues(n.Element(i));
}

void ReadCoefficient(const input::Node& parent, const std::string& key, const Axis& mach,
                     const Axis& angle, const Axis& third, std::optional<dynamics::Table2D>* t2,
                     std::optional<dynamics::Table3D>* t3) {
  const input::Node n = parent.Child(key);
  CheckCoefficientValues(n);
  if (n.IsScalar()) {
    const double v = n.AsNumber();
    t2->emplace(std::vector<double>{0.0}, std::vector<double>{0.0},
                Eigen::MatrixXd::Constant(1, 1, v), n.path());
    return;
  }
  const std::size_t nm = mach.values.size(), na = angle.values.size(), nt = third.values.size();
  if (!n.IsSequence() || n.size() != nm) {
    n.Fail("must be a number, or a list with " + Per(mach));
  }
  if (!n.Element(0).IsSequence()) {
    const std::vector<double> v = n.AsNumbers(nm);
    Eigen::MatrixXd z(static_cast<Eigen::Index>(nm), 1);
    for (std::size_t i = 0; i < v.size(); ++i) z(static_cast<Eigen::Index>(i), 0) = v[i];
    t2->emplace(mach.values, std::vector<double>{0.0}, z, n.path());
    return;
  }
  const input::Node first_row = n.Element(0);
  const bool three = first_row.size() > 0 && first_row.Element(0).IsSequence();
  if (!three) {
    Eigen::MatrixXd z(static_cast<Eigen::Index>(nm), static_cast<Eigen::Index>(na));
    for (std::size_t i = 0; i < nm; ++i) {
      const input::Node row = n.Element(i);
      if (!row.IsSequence() || row.size() != na) {
        row.Fail("each row must have one entry per angle breakpoint (" + std::to_string(na) + ")");
      }
      const std::vector<double> v = row.AsNumbers(na);
      for (std::size_t j = 0; j < v.size(); ++j) {
        z(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = v[j];
      }
    }
    t2->emplace(mach.values, angle.values, z, n.path());
    return;
  }
  std::vector<double> values;
  values.reserve(nm * na * nt);
  for (std::size_t i = 0; i < nm; ++i) {
    const input::Node row = n.Element(i);
    if (!row.IsSequence() || row.size() != na) {
      row.Fail("each row of a 3-level table must be a list with " + Per(angle));
    }
    for (std::size_t j = 0; j < na; ++j) {
      const input::Node cell = row.Element(j);
      if (!cell.IsSequence() || cell.size() != nt) {
        cell.Fail("each entry of a 3-level table must be a list with " + Per(third));
      }
      for (double v : cell.AsNumbers(nt)) values.push_back(v);
    }
  }
  t3->emplace(mach.values, angle.values, third.values, std::move(values), n.path());
}

// Angle breakpoints [deg], strictly increasing; {0} when absent.
Axis ReadAngleAxis(const input::Node& n, const std::string& key) {
  Axis a{key, {0.0}};
  if (n.Has(key)) {
    a.values = n.Numbers(key);
    for (double& x : a.values) x *= kDegToRad;
  }
  return a;
}

}  // namespace

AeroParams ReadAero(const input::Node& n) {
  AeroParams a;
  const std::string mode = n.Choice("angle_mode");
  const bool total = mode == "total";
  a.angle_mode = total ? AeroParams::AngleMode::Total : AeroParams::AngleMode::AlphaBeta;
  // Reference area and lengths of a launch vehicle: up to 1,000 m^2 (a 35 m diameter) and 1 km.
  a.reference_area_m2 = n.Number("reference_area_m2");
  a.reference_length_m = n.Number("reference_length_m");
  a.reference_span_m = n.NumberOr("reference_span_m", a.reference_length_m);
  a.reference_chord_m = n.NumberOr("reference_chord_m", a.reference_length_m);
  a.moment_reference_m = n.Vector3("moment_reference_m");
  Axis mach{"mach", {0.0}};
  if (n.Has("mach")) mach.values = n.Numbers("mach");  // Mach up to 50: beyond orbital speed in air
  const Axis angle = ReadAngleAxis(n, "angle_deg");
  // The third axis: sideslip (asin, so within +-90 deg) in alpha_beta mode, the aerodynamic
  // roll angle (atan2, +-180 deg) in total mode.
  const char* third_key = total ? "roll_angle_deg" : "beta_deg";
  const char* other_key = total ? "beta_deg" : "roll_angle_deg";
  if (n.Has(other_key)) {
    n.Child(other_key).Fail(std::string("must be absent with angle_mode ") + mode +
                            " (the third table axis is " + third_key + ")");
  }
  const Axis third = ReadAngleAxis(n, third_key);
  auto coef = [&](const char* key, std::optional<dynamics::Table2D>* t2,
                  std::optional<dynamics::Table3D>* t3) {
    if (n.Has(key)) ReadCoefficient(n, key, mach, angle, third, t2, t3);
  };
  AeroParams::Tables3D& t3 = a.tables_3d;
  coef("CA", &a.CA, &t3.CA);
  coef("CN", &a.CN, &t3.CN);
  coef("CY", &a.CY, &t3.CY);
  coef("Cl", &a.Cl, &t3.Cl);
  coef("Cm", &a.Cm, &t3.Cm);
  coef("Cn", &a.Cn, &t3.Cn);
  coef("CD", &a.CD, &t3.CD);
  coef("CL", &a.CL, &t3.CL);
  coef("CC", &a.CC, &t3.CC);
  if (total) {
    // These act out of the total-angle plane, which total mode does not have.
    const char* in_plane[][2] = {{"CY", "CN"}, {"Cn", "Cm"}, {"CC", "CL"}};
    for (const auto& k : in_plane) {
      if (n.Has(k[0])) {
        n.Child(k[0]).Fail(std::string("must be absent with angle_mode total (") + k[1] +
                           " acts in the total-angle plane)");
      }
    }
  }
  if (auto d = n.OptionalChild("damping")) {
    a.Clp = d->Number("Clp_per_rad");
    a.Cmq = d->Number("Cmq_per_rad");
    a.Cnr = d->Number("Cnr_per_rad");
    const std::string rates = d->Choice("rates");
    a.damping_rates =
        rates == "air" ? AeroParams::DampingRates::Air : AeroParams::DampingRates::Inertial;
    d->Finish();
  }
  n.Finish();
  return a;
}

}  // namespace rocketsim::scenarios
