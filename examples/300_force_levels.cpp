// SPDX-License-Identifier: Apache-2.0
// 300 — one time step of each force level (Singh & Sen 2007 §2; docs/method.md).
//
// Shows: building the force model of each level through the one interface
// (forces::make_force_model, forces::ForceModel), the accept/evaluate protocol for one step from
// rest, and the generalised force split by physical origin. Levels 3 (body nonlinear) and 4 (body
// exact) re-mesh the hull at every accept (level 4 below the incident wave, mapped to z = 0).
// Run:    build/release/examples/example_300_force_levels [--smoke]
// Prints: per level, the panels, A33∞ and C33, then the heave force [kN] and pitch moment [kN m]
//         at t = Δt (after a 0.05 m heave step in a head wave λ/L 1.2, kA 0.08) by origin:
//         Froude–Krylov, hydrostatic, diffraction (impulsive), memory, total; an error message
//         instead where a level cannot be built.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include <seakeep/core/constants.hpp>
#include <seakeep/core/error.hpp>
#include <seakeep/forces/potential_force_model.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/hydrostatics.hpp>
#include <seakeep/geometry/panelise.hpp>
#include <seakeep/waves/airy.hpp>

using namespace seakeep;

int main(int argc, char** argv) {
  const bool smoke = argc > 1 && std::strcmp(argv[1], "--smoke") == 0;
  const double rho = default_sea_water_density;
  const double g = default_gravity;
  auto hull = std::make_shared<geometry::WigleyHull>();
  const double length = hull->particulars().length;

  forces::PotentialModelOptions o;
  o.hull = hull;
  o.wetted_mesh = {smoke ? 12 : 24, smoke ? 4 : 6};
  o.fk_mesh = {o.wetted_mesh.panels_length, 2 * o.wetted_mesh.panels_girth};  // to the deck (level 2)
  o.fk_subdivision = 4;
  o.mass = forces::default_mass_properties(hull->particulars(),
                                           geometry::compute_hydrostatics(geometry::panelise_wetted(*hull, o.wetted_mesh)), rho);
  waves::LinearWaveOptions head;
  head.heading = pi;  // waves travel towards −x: head seas
  const double lambda = 1.2 * length;
  o.wave = std::make_shared<waves::AiryWave>(waves::AiryWave::from_length(0.08 * lambda / (2.0 * pi), lambda, 0.0, head));
  o.dt = 0.15;
  o.steps = 3;  // the history the model allocates: t = 0, Δt, 2Δt
  o.g = g;
  o.rho = rho;

  std::printf("Wigley hull, %s; head wave lambda/L 1.2, kA 0.08; dt %.2f s\n", smoke ? "smoke mesh" : "24 x 6 panels per side",
              o.dt);
  for (int level = 1; level <= 4; ++level) {
    o.level = static_cast<forces::Level>(level);
    std::printf("\nlevel %d (%s)\n", level, std::string(forces::to_string(o.level)).c_str());
    try {
      const auto start = std::chrono::steady_clock::now();
      std::unique_ptr<forces::ForceModel> model = forces::make_force_model(o);
      const double built = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      // The protocol: accept the state at t = 0, then evaluate in [0, Δt], accept t = Δt, ...
      forces::BodyState rest;
      model->accept(rest);
      forces::BodyState moved;
      moved.t = o.dt;
      moved.displacement[2] = 0.05;  // heave 5 cm up
      moved.velocity[2] = 0.05 / o.dt;
      model->accept(moved);
      const forces::ForceBreakdown f = model->evaluate(moved);
      std::printf("  model built in %.2f s; A33(inf) = %.4g t, C33 = %.4g kN/m\n", built,
                  model->impulsive_added_mass()(2, 2) / 1e3, model->restoring()(2, 2) / 1e3);
      std::printf("  %-24s %14s %16s\n", "at t = dt", "heave F3 [kN]", "pitch F5 [kN m]");
      const struct {
        const char* name;
        Vec6 value;
      } parts[] = {{"Froude-Krylov", f.froude_krylov},
                   {"hydrostatic", f.hydrostatic},
                   {"diffraction (impulsive)", f.diffraction_impulsive},
                   {"memory", f.memory},
                   {"total", f.total()}};
      for (const auto& part : parts) {
        std::printf("  %-24s %14.2f %16.1f\n", part.name, part.value[2] / 1e3, part.value[4] / 1e3);
      }
    } catch (const Error& e) {
      std::printf("  not available: %s\n", e.what());
    }
  }
  return 0;
}
