// The `aero` section: reference geometry, coefficient tables against Mach and angle, damping.
#include "scenarios/aero_loader.h"

#include <string>
#include <vector>

namespace rocketsim::scenarios {

using dynamics::kDegToRad;
using dynamics::Vec3;

namespace {

// A coefficient: a number (constant), a list with one value per Mach breakpoint, or a list of
// rows (one per Mach breakpoint) of values per angle breakpoint.
dynamics::Table2D ReadCoefficient(const Node& parent, const std::string& key,
                                  const std::vector<double>& mach,
                                  const std::vector<double>& angle_rad) {
  const Node n = parent.Child(key);
  if (n.IsScalar()) {
    const double v = n.AsNumber();
    return dynamics::Table2D({0.0}, {0.0}, Eigen::MatrixXd::Constant(1, 1, v), n.path());
  }
  if (!n.IsSequence() || n.size() != mach.size()) {
    n.Fail("must be a number, or a list with one entry per mach breakpoint (" +
           std::to_string(mach.size()) + ")");
  }
  const bool rows = n.Element(0).IsSequence();
  if (!rows) {
    const std::vector<double> v = n.AsNumbers(mach.size());
    Eigen::MatrixXd z(static_cast<Eigen::Index>(mach.size()), 1);
    for (std::size_t i = 0; i < v.size(); ++i) z(static_cast<Eigen::Index>(i), 0) = v[i];
    return dynamics::Table2D(mach, {0.0}, z, n.path());
  }
  Eigen::MatrixXd z(static_cast<Eigen::Index>(mach.size()),
                    static_cast<Eigen::Index>(angle_rad.size()));
  for (std::size_t i = 0; i < mach.size(); ++i) {
    const Node row = n.Element(i);
    if (!row.IsSequence() || row.size() != angle_rad.size()) {
      row.Fail("each row must have one entry per angle breakpoint (" +
               std::to_string(angle_rad.size()) + ")");
    }
    const std::vector<double> v = row.AsNumbers(angle_rad.size());
    for (std::size_t j = 0; j < v.size(); ++j) {
      z(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = v[j];
    }
  }
  return dynamics::Table2D(mach, angle_rad, z, n.path());
}

}  // namespace

dynamics::AeroParams ReadAero(const Node& n) {
  dynamics::AeroParams a;
  const std::string mode = n.ChoiceOr("angle_mode", "total", {"total", "alpha_beta"});
  a.angle_mode = mode == "total" ? dynamics::AeroParams::AngleMode::Total
                                 : dynamics::AeroParams::AngleMode::AlphaBeta;
  a.reference_area_m2 = n.Number("reference_area_m2", Range::Positive());
  a.reference_length_m = n.NumberOr("reference_length_m", 1.0, Range::Positive());
  a.moment_reference_m = n.Vector3Or("moment_reference_m", Vec3::Zero());
  std::vector<double> mach{0.0}, angle{0.0};
  if (n.Has("mach")) mach = n.Numbers("mach", 1, true, Range::NonNegative());
  if (n.Has("angle_deg")) {
    angle = n.Numbers("angle_deg", 1, true, Range::Closed(-180.0, 180.0));
    for (double& x : angle) x *= kDegToRad;
  }
  auto coef = [&](const char* key, std::optional<dynamics::Table2D>* out) {
    if (n.Has(key)) out->emplace(ReadCoefficient(n, key, mach, angle));
  };
  coef("CA", &a.CA);
  coef("CN", &a.CN);
  coef("CY", &a.CY);
  coef("Cl", &a.Cl);
  coef("Cm", &a.Cm);
  coef("Cn", &a.Cn);
  coef("CD", &a.CD);
  if (a.angle_mode == dynamics::AeroParams::AngleMode::Total) {
    if (n.Has("CY")) n.Child("CY").Fail("must be absent with angle_mode total (CN acts in the total-angle plane)");
    if (n.Has("Cn")) n.Child("Cn").Fail("must be absent with angle_mode total (Cm acts in the total-angle plane)");
  }
  if (auto d = n.OptionalChild("damping")) {
    a.Clp = d->NumberOr("Clp_per_rad", 0.0);
    a.Cmq = d->NumberOr("Cmq_per_rad", 0.0);
    a.Cnr = d->NumberOr("Cnr_per_rad", 0.0);
    d->Finish();
  }
  n.Finish();
  return a;
}


}  // namespace rocketsim::scenarios
