#include "dynamics/dispersions.h"

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dynamics/mass_properties.h"

namespace rocketsim::dynamics {

namespace {

void Scale(std::optional<Table2D>* t, double factor) {
  if (!*t) return;
  **t = Table2D((*t)->x(), (*t)->y(), (*t)->z() * factor);
}

void Scale(std::optional<Table3D>* t, double factor) {
  if (!*t) return;
  std::vector<double> v = (*t)->values();
  for (double& c : v) c *= factor;
  **t = Table3D((*t)->x(), (*t)->y(), (*t)->z(), std::move(v));
}

// Axial (drag-like), normal (lift-like) and moment coefficients of one configuration, in
// either table form.
template <typename Tables>
void ScaleCoefficients(Tables* a, double axial, double normal, double moment) {
  Scale(&a->CA, axial);
  Scale(&a->CD, axial);
  Scale(&a->CN, normal);
  Scale(&a->CY, normal);
  Scale(&a->CL, normal);
  Scale(&a->CC, normal);
  Scale(&a->Cm, moment);
  Scale(&a->Cn, moment);
  Scale(&a->Cl, moment);
}

double Factor(double relative, const char* name) {
  if (!(relative > -1.0)) {
    throw std::invalid_argument(std::string("dispersions.") + name + ": must be > -1 (got " +
                                std::to_string(relative) + ")");
  }
  return 1.0 + relative;
}

// A mass table has no separate dry element: its empty (last) row is the stage's dry mass.
// dry_mass_scale adds (km - 1) times that row, at its CG and with its inertia, to every row,
// so that the propellant (the mass drop, which the engine must burn) is unchanged and a table
// built from a dry + propellant stage disperses row by row exactly as that stage does.
// cg_offset_m moves every row's CG (the inertia about the CG is unchanged).
void DisperseTable(MassTable* t, double km, const Vec3& cg_offset_m) {
  MassElement extra;
  extra.mass_kg = (km - 1.0) * t->mass_kg.back();
  extra.cg_m = t->cg_m.back();
  extra.inertia_kg_m2 = (km - 1.0) * t->inertia_cg_kg_m2.back();
  for (std::size_t i = 0; i < t->mass_kg.size(); ++i) {
    if (extra.mass_kg != 0.0) {
      MassElement parts[2];
      parts[0].mass_kg = t->mass_kg[i];
      parts[0].cg_m = t->cg_m[i];
      parts[0].inertia_kg_m2 = t->inertia_cg_kg_m2[i];
      parts[1] = extra;
      const MassProperties row = CombineMassElements(parts, 2);
      t->mass_kg[i] = row.mass_kg;
      t->cg_m[i] = row.cg_m;
      t->inertia_cg_kg_m2[i] = row.inertia_kg_m2;
    }
    t->cg_m[i] += cg_offset_m;
  }
}

}  // namespace

bool Dispersions::any() const {
  return thrust_scale != 0.0 || isp_scale != 0.0 || dry_mass_scale != 0.0 ||
         cg_offset_m != Vec3::Zero() || aero_axial_scale != 0.0 || aero_normal_scale != 0.0 ||
         aero_moment_scale != 0.0;
}

VehicleParams ApplyDispersions(const VehicleParams& nominal, const Dispersions& d) {
  const double kf = Factor(d.thrust_scale, "thrust_scale");
  const double ki = Factor(d.isp_scale, "isp_scale");
  const double km = Factor(d.dry_mass_scale, "dry_mass_scale");
  const double ka = Factor(d.aero_axial_scale, "aero_axial_scale");
  const double kn = Factor(d.aero_normal_scale, "aero_normal_scale");
  const double kc = Factor(d.aero_moment_scale, "aero_moment_scale");
  VehicleParams v = nominal;
  for (StageParams& s : v.stages) {
    // A booster group's data describe one booster, which is turned to each booster's place:
    // a lateral offset would turn with it, so a group moves along the axis only.
    const Vec3 offset = s.boosters ? Vec3(d.cg_offset_m.x(), 0.0, 0.0) : d.cg_offset_m;
    if (s.mass_table) {
      DisperseTable(&*s.mass_table, km, offset);
    } else {
      s.dry.mass_kg *= km;
      s.dry.inertia_kg_m2 *= km;
      s.dry.cg_m += offset;
      s.propellant_cg_full_m += offset;
      s.propellant_cg_empty_m += offset;
    }
    if (s.engine) {
      EngineParams& e = *s.engine;
      e.thrust_vac_N *= kf;
      if (e.thrust_vac_table) {
        std::vector<double> y = e.thrust_vac_table->y();
        for (double& f : y) f *= kf;
        e.thrust_vac_table = Table1D(e.thrust_vac_table->x(), std::move(y), "thrust table");
      }
      e.isp_vac_s *= ki;
      e.mass_flow_kg_s *= kf / ki;
    }
    for (std::optional<AeroParams>* aero : {&s.aero, &s.aero_increment}) {
      if (!*aero) continue;
      AeroParams& a = **aero;
      ScaleCoefficients(&a, ka, kn, kc);
      ScaleCoefficients(&a.tables_3d, ka, kn, kc);
    }
  }
  return v;
}

}  // namespace rocketsim::dynamics
