// SPDX-License-Identifier: Apache-2.0
// Investigation of the Δt stability of the level-1 Wigley run (hidden: [.investigate]).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <seakeep/bem/radiation.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>
#include <seakeep/motion/simulation.hpp>

#include "../wigley_head_wave.hpp"

using namespace seakeep;

namespace {

motion::SimulationSetup wigley_setup(double ka, double divisions, double periods, int nx = 16, int nz = 4) {
  const auto hull = std::make_shared<geometry::WigleyHull>();
  const double length = 1.2 * 100.0;
  const double k = 2.0 * pi / length;
  motion::SimulationSetup s;
  s.hull = hull;
  if (ka > 0.0) s.wave = test::wigley_head_wave(ka);
  const double period = 2.0 * pi / std::sqrt(default_gravity * k);
  s.wetted_mesh = {nx, nz};
  s.dt = period / divisions;
  s.duration = periods * period;
  return s;
}

}  // namespace

TEST_CASE("Investigate: Wigley level 1 kA 0.001 against Δt", "[.investigate]") {
  for (double div : {16.0, 20.0, 24.0, 28.0, 32.0}) {
    for (double ka : {0.001, 0.0}) {
      auto s = wigley_setup(ka, div, 6.0);
      if (ka == 0.0) s.initial_displacement[2] = 0.01;
      try {
        const auto info = motion::check_setup(s);
        const auto r = motion::simulate(s);
        const std::size_t per = r.samples.size() / 6;
        std::printf("T/%g dt %.4f kA %g omega_max %.3f wDt %.3f:", div, s.dt, ka, info.omega_max, info.omega_max * s.dt);
        for (int p = 0; p < 6; ++p) {
          double mx = 0.0;
          for (std::size_t i = p * per; i < (p + 1) * per; ++i) mx = std::max(mx, std::abs(r.samples[i].displacement[2]));
          std::printf(" %.3g", mx);
        }
        std::printf("\n");
      } catch (const std::exception& e) {
        std::printf("T/%g kA %g: %s\n", div, ka, e.what());
      }
    }
  }
}

TEST_CASE("Investigate: radiation IRF of the Wigley mesh against Δt", "[.investigate]") {
  const auto hull = std::make_shared<geometry::WigleyHull>();
  const auto mesh = geometry::panelise_wetted(*hull, {16, 4});
  for (double dt : {0.2, 0.274, 0.3, 0.365, 0.45}) {
    bem::RadiationOptions ro;
    ro.dt = dt;
    ro.duration = 40.0;
    ro.modes = {false, false, true, false, false, false};
    const auto irf = bem::radiation_irf(mesh, ro);
    std::printf("dt %.3f A33inf %.4g K33:", dt, irf.added_mass_infinite(2, 2));
    for (std::size_t i = 0; i < irf.kernel.size(); i += irf.kernel.size() / 12) std::printf(" %.3g", irf.kernel[i](2, 2));
    std::printf(" last %.3g\n", irf.kernel.back()(2, 2));
  }
}

#include <seakeep/forces/potential_force_model.hpp>
#include <seakeep/motion/rigid_body.hpp>

namespace {

/// The level-1 Wigley run with the model built here, so that its options can be varied; returns
/// the largest |heave| of each wave period.
std::vector<double> direct_run(double divisions, double ka, int order, motion::IntegratorKind kind, int periods,
                               int nx = 16, int nz = 4) {
  const auto s = wigley_setup(ka, divisions, periods, nx, nz);
  const auto info = motion::check_setup(s);
  forces::PotentialModelOptions o;
  o.level = forces::Level::linear;
  o.hull = s.hull;
  o.mass = info.mass_properties;
  o.wave = s.wave;
  o.dt = s.dt;
  o.steps = info.steps + 1;
  o.wetted_mesh = s.wetted_mesh;
  o.memory_extrapolation = order;
  forces::PotentialForceModel model(o);
  motion::RigidBodySystem system(model, info.mass_properties, s.free_dofs, true);
  auto integrator = motion::make_integrator(kind);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(12);
  if (ka == 0.0) y[2] = 0.01;
  system.accept(0.0, y);
  const int per = info.steps / periods;
  std::vector<double> out(static_cast<std::size_t>(periods), 0.0);
  for (int n = 0; n < info.steps; ++n) {
    integrator->step(system, n * s.dt, s.dt, y);
    system.accept((n + 1) * s.dt, y);
    auto& slot = out[static_cast<std::size_t>(std::min(n / per, periods - 1))];
    slot = std::max(slot, std::abs(y[2]));
    if (!y.allFinite() || std::abs(y[2]) > 1e6) break;
  }
  return out;
}

}  // namespace

TEST_CASE("Investigate: memory extrapolation order against Δt", "[.investigate]") {
  for (double div : {12.0, 16.0, 20.0, 24.0, 28.0, 32.0}) {
    for (int order : {2, 1, 0}) {
      const auto r = direct_run(div, 0.001, order, motion::IntegratorKind::rk4, 6);
      std::printf("T/%g order %d:", div, order);
      for (double v : r) std::printf(" %.3g", v);
      std::printf("\n");
      std::fflush(stdout);
    }
  }
}

TEST_CASE("Investigate: finer meshes at T/24", "[.investigate]") {
  for (auto mesh : {std::pair<int, int>{24, 6}, std::pair<int, int>{32, 8}}) {
    for (double div : {24.0, 32.0}) {
      for (int order : {2, 1}) {
        const auto r = direct_run(div, 0.001, order, motion::IntegratorKind::rk4, 3, mesh.first, mesh.second);
        std::printf("mesh %dx%d T/%g order %d:", mesh.first, mesh.second, div, order);
        for (double v : r) std::printf(" %.3g", v);
        std::printf("\n");
        std::fflush(stdout);
      }
    }
  }
}

TEST_CASE("Wigley level 1, kA 0.001, RK4 at Δt = T/24 stays bounded (the reported divergence)", "[motion][stability]") {
  // Measured (HEAD bem, 16×4 panels): the largest |heave| per wave period at T/24 is 0.0106, 0.00884,
  // 0.00859 m over three periods (T/32: 0.0107, 0.00937, 0.00867), and stable from T/12 to T/32 on
  // 16×4, 24×6 and 32×8 panels; a diverging run grows period on period.
  const auto r = direct_run(24.0, 0.001, 2, motion::IntegratorKind::rk4, 3);
  INFO("largest |heave| per period: " << r[0] << ", " << r[1] << ", " << r[2] << " m");
  REQUIRE(std::isfinite(r[2]));
  CHECK(r[2] <= 1.02 * r[1]);
  CHECK(r[2] < 0.0095);  // the linear response, ≈ 0.44 of the wave amplitude 0.0191 m
}
