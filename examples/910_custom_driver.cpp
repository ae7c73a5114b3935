// SPDX-License-Identifier: Apache-2.0
// 910 — a custom driver that owns its time loop.
//
// Shows: using seakeep::forces directly, without seakeep::motion: build a force model, keep the
// state yourself, solve (M + A∞) a = F for the free degrees of freedom (the impulsive added mass on
// the left, METHOD.md §5), and follow the model's protocol — accept(t_M) once per step, any number
// of evaluate() at times in [t_M, t_M + Δt] for your integrator's stages. Here the integrator is
// Heun's (explicit trapezoidal, second order) on heave and pitch; the same case through
// motion::simulate (RK4) is the check.
// Run:    build/release/examples/example_910_custom_driver [--smoke]
// Prints: heave and pitch amplitudes over the last wave period from the custom loop and from
//         motion::simulate, and the largest difference in heave and pitch between the two runs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include <Eigen/Dense>

#include <seakeep/core/constants.hpp>
#include <seakeep/forces/potential_force_model.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/hydrostatics.hpp>
#include <seakeep/geometry/panelise.hpp>
#include <seakeep/motion/simulation.hpp>
#include <seakeep/waves/airy.hpp>
#include <seakeep/waves/ramped_wave.hpp>

using namespace seakeep;

int main(int argc, char** argv) {
  const bool smoke = argc > 1 && std::strcmp(argv[1], "--smoke") == 0;
  const double rho = default_sea_water_density;
  auto hull = std::make_shared<geometry::WigleyHull>();
  const double length = hull->particulars().length;
  waves::LinearWaveOptions head;
  head.heading = pi;
  const double lambda = 1.2 * length;
  const auto airy = std::make_shared<waves::AiryWave>(waves::AiryWave::from_length(0.08 * lambda / (2 * pi), lambda, 0.0, head));
  const auto wave = std::make_shared<waves::RampedWave>(airy, 10.0);
  const double dt = 0.15;
  const int steps = smoke ? 120 : 400;
  const int free[2] = {2, 4};  // heave, pitch

  // The force model, as motion::simulate would build it (the same defaults for mass and inertia).
  forces::PotentialModelOptions o;
  o.level = forces::Level::linear;
  o.hull = hull;
  o.wetted_mesh = {smoke ? 12 : 24, smoke ? 4 : 6};
  o.fk_mesh = {o.wetted_mesh.panels_length, 2 * o.wetted_mesh.panels_girth};
  o.mass = forces::default_mass_properties(hull->particulars(),
                                           geometry::compute_hydrostatics(geometry::panelise_wetted(*hull, o.wetted_mesh)), rho);
  o.wave = wave;
  o.dt = dt;
  o.steps = steps + 1;
  std::unique_ptr<forces::ForceModel> model = forces::make_force_model(o);

  // (M + A∞) on the free block, factorised once.
  const Mat6 m_total = o.mass.matrix() + model->impulsive_added_mass();
  Eigen::Matrix2d m_free;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) m_free(i, j) = m_total(free[i], free[j]);
  }
  const Eigen::PartialPivLU<Eigen::Matrix2d> lu(m_free);
  auto acceleration = [&](const forces::BodyState& s) {
    const Vec6 f = model->evaluate(s).total();
    const Eigen::Vector2d a = lu.solve(Eigen::Vector2d(f[free[0]], f[free[1]]));
    Vec6 out = Vec6::Zero();
    out[free[0]] = a[0];
    out[free[1]] = a[1];
    return out;
  };

  // The loop: Heun's method. At level 1 the velocity (v_G, Ω) is dξ/dt (small motions).
  forces::BodyState state;
  model->accept(state);
  std::vector<Vec6> custom{state.displacement};
  for (int n = 0; n < steps; ++n) {
    const Vec6 a0 = acceleration(state);
    forces::BodyState predicted = state;
    predicted.t = (n + 1) * dt;
    predicted.displacement += dt * state.velocity;
    predicted.velocity += dt * a0;
    const Vec6 a1 = acceleration(predicted);  // a stage at t_M + Δt: still inside [t_M, t_M + Δt]
    state.displacement += 0.5 * dt * (state.velocity + predicted.velocity);
    state.velocity += 0.5 * dt * (a0 + a1);
    state.t = predicted.t;
    model->accept(state);  // commits t_{M+1}: the hydrodynamic history advances one step
    custom.push_back(state.displacement);
  }

  // The same through motion::simulate.
  motion::SimulationSetup setup;
  setup.hull = hull;
  setup.wave = wave;
  setup.wetted_mesh = o.wetted_mesh;
  setup.fk_mesh = o.fk_mesh;
  setup.dt = dt;
  setup.duration = steps * dt;
  const motion::SimulationResult reference = motion::simulate(setup);

  const double period = 2 * pi / airy->angular_frequency();
  const auto last = static_cast<std::size_t>(std::lround(period / dt));
  auto amplitude = [&](auto get) {
    double lo = 1e300, hi = -1e300;
    for (std::size_t k = custom.size() - last; k < custom.size(); ++k) {
      lo = std::min(lo, get(k));
      hi = std::max(hi, get(k));
    }
    return 0.5 * (hi - lo);
  };
  std::printf("Wigley hull, head wave lambda/L 1.2, kA 0.08, level 1, dt %.2f s, %d steps, %ld panels\n", dt, steps,
              static_cast<long>(reference.info.wetted_panels));
  std::printf("amplitudes over the last wave period (T = %.2f s):\n", period);
  std::printf("  custom Heun loop:        heave %.4f m, pitch %.5f rad\n",
              amplitude([&](std::size_t k) { return custom[k][2]; }), amplitude([&](std::size_t k) { return custom[k][4]; }));
  std::printf("  motion::simulate (RK4):  heave %.4f m, pitch %.5f rad\n",
              amplitude([&](std::size_t k) { return reference.samples[k].displacement[2]; }),
              amplitude([&](std::size_t k) { return reference.samples[k].displacement[4]; }));
  double d_heave = 0.0, d_pitch = 0.0;
  for (std::size_t k = 0; k < custom.size(); ++k) {
    d_heave = std::max(d_heave, std::abs(custom[k][2] - reference.samples[k].displacement[2]));
    d_pitch = std::max(d_pitch, std::abs(custom[k][4] - reference.samples[k].displacement[4]));
  }
  std::printf("largest difference over the run: heave %.2e m, pitch %.2e rad\n", d_heave, d_pitch);
  return 0;
}
