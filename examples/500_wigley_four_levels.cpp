// SPDX-License-Identifier: Apache-2.0
// 500 — the Wigley hull in head waves at the four force levels of Singh & Sen (2007) §2.
//
// Shows: one motion::SimulationSetup run at levels 1 (linear), 2 (Froude–Krylov and hydrostatics on
// the exact wetted hull), 3 (body nonlinear: φ on the hull re-panelised below z = 0 every step) and
// 4 (body exact: the hull meshed below the incident wave and mapped to z = 0), the first harmonic of
// heave and pitch read off the last encounter period, and the cost of each level. The case is the
// paper's Figs. 6–9 wave (λ/L 1.2, kA 0.08) at zero speed, on a coarse mesh; a level that stops (a
// seakeep::DivergenceError, e.g. level 4's mapping breaking down) prints the diagnosis.
// Run:    build/release/examples/example_500_wigley_four_levels [--smoke]
//         (--smoke: 8 x 3 panels per side, 2 encounter periods; default 16 x 4, 4 periods, T/32)
// Prints: per level, the heave amplitude [m] and pitch amplitude [deg] of the first harmonic, their
//         phases [deg] and ratios to level 1, and the wall time of the run [s].
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include <Eigen/Dense>

#include <seakeep/core/constants.hpp>
#include <seakeep/core/error.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/motion/simulation.hpp>
#include <seakeep/waves/airy.hpp>
#include <seakeep/waves/ramped_wave.hpp>

using namespace seakeep;

namespace {

/// Amplitude and phase of the first harmonic a cos(ω t + φ) of one DOF over t ≥ from (least squares
/// with a mean).
void first_harmonic(const motion::SimulationResult& r, int dof, double omega, double from, double* amplitude,
                    double* phase) {
  Eigen::MatrixXd a(static_cast<Index>(r.samples.size()), 3);
  Eigen::VectorXd y(a.rows());
  Index rows = 0;
  for (const auto& s : r.samples) {
    if (s.t < from - 1e-9) continue;
    a.row(rows) << 1.0, std::cos(omega * s.t), std::sin(omega * s.t);
    y[rows++] = s.displacement[dof];
  }
  const Eigen::Vector3d c = a.topRows(rows).colPivHouseholderQr().solve(y.head(rows));
  *amplitude = std::hypot(c[1], c[2]);
  *phase = std::atan2(-c[2], c[1]);
}

}  // namespace

int main(int argc, char** argv) {
  const bool smoke = argc > 1 && std::strcmp(argv[1], "--smoke") == 0;
  const auto hull = std::make_shared<geometry::WigleyHull>();
  const double ship_length = hull->particulars().length;
  const double length = 1.2 * ship_length;
  const double k = 2.0 * pi / length;
  const double omega = std::sqrt(default_gravity * k);  // zero speed: ω_e = ω
  const double period = 2.0 * pi / omega;
  waves::LinearWaveOptions head;
  head.heading = pi;
  const int periods = smoke ? 2 : 4;
  const int steps_per_period = smoke ? 16 : 32;
  auto airy = std::make_shared<waves::AiryWave>(waves::AiryWave::from_length(0.08 / k, length, 0.0, head));

  motion::SimulationSetup s;
  s.hull = hull;
  s.wave = std::make_shared<waves::RampedWave>(airy, period);  // one period of ramp from rest
  s.wetted_mesh = {smoke ? 8 : 16, smoke ? 3 : 4};
  s.fk_mesh = {s.wetted_mesh.panels_length, 2 * s.wetted_mesh.panels_girth};
  s.fk_subdivision = smoke ? 2 : 4;
  s.dt = period / steps_per_period;
  s.duration = periods * period;
  s.free_dofs = {false, false, true, false, true, false};

  std::printf("Wigley hull (eq. 22), head waves lambda/L 1.2, kA 0.08 (A = %.3f m), Fn 0; %d x %d panels per side, "
              "dt = T/%d, %d periods; first harmonic over the last period\n",
              0.08 / k, s.wetted_mesh.panels_length, s.wetted_mesh.panels_girth, steps_per_period, periods);
  std::printf("%-18s %10s %8s %8s %10s %8s %8s %8s\n", "level", "heave [m]", "phase", "/L1", "pitch [deg]", "phase",
              "/L1", "wall [s]");
  double heave1 = 0.0, pitch1 = 0.0;
  for (int level = 1; level <= 4; ++level) {
    s.level = static_cast<forces::Level>(level);
    const std::string name = std::to_string(level) + " " + std::string(forces::to_string(s.level));
    try {
      const auto start = std::chrono::steady_clock::now();
      const motion::SimulationResult r = motion::simulate(s);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      double heave = 0.0, heave_phase = 0.0, pitch = 0.0, pitch_phase = 0.0;
      const double from = (periods - 1) * period;
      first_harmonic(r, 2, omega, from, &heave, &heave_phase);
      first_harmonic(r, 4, omega, from, &pitch, &pitch_phase);
      if (level == 1) {
        heave1 = heave;
        pitch1 = pitch;
      }
      std::printf("%-18s %10.4f %8.1f %8.4f %10.4f %8.1f %8.4f %8.2f\n", name.c_str(), heave, heave_phase * 180.0 / pi,
                  heave / heave1, pitch * 180.0 / pi, pitch_phase * 180.0 / pi, pitch / pitch1, wall);
    } catch (const DivergenceError& e) {
      std::printf("%-18s stopped at t = %.3g s: %s\n", name.c_str(), e.time(), e.what());
    }
  }
  return 0;
}
