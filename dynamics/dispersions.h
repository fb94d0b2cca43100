// Truth dispersions: how the real vehicle differs from the nominal one that the flight
// computer's onboard model (gnc/onboard_model.h) believes in. The scenario's vehicle section
// is the nominal vehicle; the truth flies ApplyDispersions(nominal, d). Every value is a
// fixed, relative or absolute deviation (Monte Carlo campaigns draw them per run).
// Wind is dispersed separately: the truth flies the scenario's wind, the onboard model
// assumes still air.
#pragma once

#include "dynamics/vehicle.h"

namespace rocketsim::dynamics {

struct Dispersions {
  double thrust_scale = 0.0;        // relative: vacuum thrust (constant or table) x (1 + value)
  double isp_scale = 0.0;           // relative: Isp x (1 + value); a given mass flow follows
                                    // thrust / Isp: x (1 + thrust_scale) / (1 + isp_scale)
  double dry_mass_scale = 0.0;      // relative: every stage's dry mass and dry inertia (a mass
                                    // table: its empty row, added to every row; see .cpp)
  Vec3 cg_offset_m = Vec3::Zero();  // every stage's dry and propellant CG (table rows) moved
                                    // by this (booster groups: along the axis only)
  double aero_axial_scale = 0.0;    // relative: CA and CD tables (2-D or 3-D alike)
  double aero_normal_scale = 0.0;   // relative: CN, CY, CL and CC tables
  double aero_moment_scale = 0.0;   // relative: Cm, Cn (and Cl) tables

  bool any() const;
};

// The dispersed vehicle. Relative values must be > -1 (checked: std::invalid_argument).
VehicleParams ApplyDispersions(const VehicleParams& nominal, const Dispersions& d);

}  // namespace rocketsim::dynamics
