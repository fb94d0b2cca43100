#include "scenarios/mass_table_loader.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "dynamics/mass_properties.h"
#include "scenarios/schema.h"
#include "scenarios/vehicle_loader.h"

namespace rocketsim::scenarios {

using dynamics::Mat3;
using dynamics::Vec3;

namespace {

// A column of the table, as long as the breakpoints; absent optional columns are zeros.
std::vector<double> Column(const input::Node& t, const std::string& key, std::size_t n) {
  if (t.Declaration(key).presence != input::Presence::Required && !t.Has(key))
    return std::vector<double>(n, 0.0);
  std::vector<double> c = t.Numbers(key);
  if (c.size() != n) {
    t.Child(key).Fail("must have as many entries as breakpoints (" + std::to_string(n) +
                      "), found " + std::to_string(c.size()));
  }
  return c;
}

}  // namespace

dynamics::MassTable ReadMassTable(const input::Node& t, const dynamics::EngineParams* engine,
                                  double* propellant_mass_kg) {
  const std::string variable = t.Choice("variable");
  const bool fraction = variable == "propellant_fraction";
  const bool by_time = variable == "time_since_ignition_s";
  if (by_time && engine == nullptr)
    t.Child("variable").Fail("time_since_ignition_s needs an engine on this stage");
  const input::Node bp_node = t.Child("breakpoints");
  const std::vector<double> bp = t.Numbers(
      "breakpoints", fraction ? input::Range::Closed(0.0, 1.0) : input::Range::NonNegative());
  const std::size_t n = bp.size();
  if (fraction && (bp.front() != 0.0 || bp.back() != 1.0)) {
    bp_node.Fail("propellant fraction breakpoints must span [0, 1] (0 = empty, 1 = full), found [" +
                 input::FormatNumber(bp.front()) + ", " + input::FormatNumber(bp.back()) + "]");
  }
  if (!fraction && bp.front() != 0.0) {
    bp_node.Element(0).Fail("must start at 0 (the full stage at ignition), found " +
                            input::FormatNumber(bp.front()));
  }
  const std::vector<double> mass = Column(t, "mass_kg", n);
  const std::vector<double> cx = Column(t, "cg_x_m", n);
  const std::vector<double> cy = Column(t, "cg_y_m", n);
  const std::vector<double> cz = Column(t, "cg_z_m", n);
  const std::vector<double> ixx = Column(t, "Ixx_kg_m2", n);
  const std::vector<double> iyy = Column(t, "Iyy_kg_m2", n);
  const std::vector<double> izz = Column(t, "Izz_kg_m2", n);
  const std::vector<double> ixy = Column(t, "Ixy_kg_m2", n);
  const std::vector<double> ixz = Column(t, "Ixz_kg_m2", n);
  const std::vector<double> iyz = Column(t, "Iyz_kg_m2", n);
  const bool about_reference = t.Choice("inertia_about") == "reference";
  t.Finish();

  // Row order from full to empty (a fraction table runs from empty to full).
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = fraction ? n - 1 - k : k;
  const input::Node mass_node = t.Child("mass_kg");
  for (std::size_t k = 1; k < n; ++k) {
    if (mass[order[k]] > mass[order[k - 1]]) {
      mass_node.Element(order[k]).Fail(
          "mass must not increase as propellant is consumed: " +
          input::FormatNumber(mass[order[k]]) + " kg at breakpoint " +
          input::FormatNumber(bp[order[k]]) + " after " + input::FormatNumber(mass[order[k - 1]]) +
          " kg at breakpoint " + input::FormatNumber(bp[order[k - 1]]));
    }
  }
  const double drop = mass[order.front()] - mass[order.back()];
  if (!(drop > 0.0)) {
    mass_node.Fail(
        "the mass must fall from full to empty (the fall is the stage's propellant; a stage "
        "without propellant is described by dry)");
  }
  const double tol = kMassTableTolerance * drop;
  const std::string tol_text = " within 0.5 % of the mass drop";

  // Propellant consumed at each row (in file order).
  std::vector<double> used(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (fraction) used[i] = (1.0 - bp[i]) * drop;
    if (variable == "consumed_propellant_kg") used[i] = bp[i];
    if (by_time) used[i] = dynamics::PropellantUsed(*engine, bp[i]);
  }
  if (!fraction && std::fabs(used[n - 1] - drop) > tol) {
    const std::string what =
        by_time
            ? "the engine's nominal propellant use from 0 to " + input::FormatNumber(bp[n - 1]) +
                  " s (" + input::FormatNumber(used[n - 1]) + " kg)"
            : "the last breakpoint (" + input::FormatNumber(bp[n - 1]) + " kg)";
    bp_node.Element(n - 1).Fail(what + " must equal the table's mass drop from full to empty (" +
                                input::FormatNumber(drop) + " kg)" + tol_text);
  }
  // Only propellant leaves the stage: the mass column must fall by the propellant consumed.
  for (std::size_t i = 0; i < n; ++i) {
    const double fallen = mass[order.front()] - mass[i];
    if (std::fabs(fallen - used[i]) > tol) {
      mass_node.Element(i).Fail(
          "mass must fall by the propellant consumed: at breakpoint " + input::FormatNumber(bp[i]) +
          " " + input::FormatNumber(used[i]) + " kg are consumed but the mass has fallen by " +
          input::FormatNumber(fallen) + " kg (tolerance 0.5 % of the mass drop)");
    }
  }

  dynamics::MassTable table;
  const input::Node ixx_node = t.Child("Ixx_kg_m2");
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[k];
    // The end of the table is burnout exactly: consumed masses scaled by drop / (last one),
    // a change of at most the tolerance above.
    table.consumed_kg.push_back(k + 1 == n ? drop : used[i] * (drop / used[order.back()]));
    table.mass_kg.push_back(mass[i]);
    const Vec3 cg(cx[i], cy[i], cz[i]);
    table.cg_m.push_back(cg);
    Mat3 J;
    // Products of inertia in the positive-integral convention, as ReadInertia.
    J << ixx[i], -ixy[i], -ixz[i], -ixy[i], iyy[i], -iyz[i], -ixz[i], -iyz[i], izz[i];
    if (about_reference) J -= dynamics::ParallelAxis(mass[i], cg);
    const std::string problem = InertiaTensorProblem(J);
    if (!problem.empty()) {
      ixx_node.Element(i).Fail(
          "row " + std::to_string(i) + " (breakpoint " + input::FormatNumber(bp[i]) +
          "): " + problem +
          (about_reference ? " (about the CG, from the inertia about the reference point)" : ""));
    }
    table.inertia_cg_kg_m2.push_back(J);
  }
  *propellant_mass_kg = drop;
  return table;
}

}  // namespace rocketsim::scenarios
