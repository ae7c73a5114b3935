// SPDX-License-Identifier: Apache-2.0
// 400 — heave and pitch free decay of the Wigley hull at zero speed.
//
// Shows: seakeep::motion::simulate in calm water (no wave) from an initial displacement, and how to
// read a natural period and a logarithmic decrement off the response; the radiation memory is the
// only damping, so the decay measures the hull's wave damping near its natural frequency.
// Run:    build/release/examples/example_400_free_decay [--smoke]
// Prints: for a heave release (0.2 m) and a pitch release (0.01 rad): the period of the decay (mean
//         spacing of up-crossings), the mean logarithmic decrement of successive peaks and the
//         damping ratio it gives, beside the undamped period 2π √((M + A∞)/C) (A∞ standing in for the
//         added mass at the natural frequency: the gap between the two periods measures how far
//         A(ω_n) is from A∞).
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include <seakeep/core/constants.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/motion/simulation.hpp>

using namespace seakeep;

namespace {

struct Decay {
  double period = 0.0;     ///< mean spacing of up-crossings of zero [s]
  double decrement = 0.0;  ///< mean ln(x_k / x_{k+1}) of successive maxima
  int peaks = 0;
};

Decay analyse(const std::vector<double>& t, const std::vector<double>& x) {
  std::vector<double> crossings;
  std::vector<double> maxima;
  for (std::size_t i = 1; i + 1 < x.size(); ++i) {
    if (x[i] < 0.0 && x[i + 1] >= 0.0) crossings.push_back(t[i] + (t[i + 1] - t[i]) * (-x[i]) / (x[i + 1] - x[i]));
    if (x[i] > x[i - 1] && x[i] >= x[i + 1] && x[i] > 0.0) maxima.push_back(x[i]);
  }
  Decay d;
  if (crossings.size() >= 2) d.period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  // The release point is the first maximum (t = 0 is a maximum of a released displacement).
  maxima.insert(maxima.begin(), x.front());
  d.peaks = static_cast<int>(maxima.size());
  if (maxima.size() >= 2) d.decrement = std::log(maxima.front() / maxima.back()) / static_cast<double>(maxima.size() - 1);
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  const bool smoke = argc > 1 && std::strcmp(argv[1], "--smoke") == 0;
  motion::SimulationSetup setup;
  setup.hull = std::make_shared<geometry::WigleyHull>();
  setup.wetted_mesh = {smoke ? 12 : 24, smoke ? 4 : 6};
  setup.fk_mesh = {setup.wetted_mesh.panels_length, 2 * setup.wetted_mesh.panels_girth};
  setup.dt = 0.1;
  setup.duration = smoke ? 25.0 : 60.0;
  setup.free_dofs = {false, false, true, false, true, false};  // heave and pitch
  setup.level = forces::Level::linear;

  std::printf("Wigley hull (L 100 m), zero speed, calm water, level 1, RK4, dt %.2f s, %.0f s\n", setup.dt, setup.duration);
  const struct {
    const char* name;
    int dof;
    double release;
    const char* unit;
  } cases[] = {{"heave", 2, 0.2, "m"}, {"pitch", 4, 0.01, "rad"}};
  for (const auto& c : cases) {
    setup.initial_displacement = Vec6::Zero();
    setup.initial_displacement[c.dof] = c.release;
    const motion::SimulationResult r = motion::simulate(setup);
    std::vector<double> t, x;
    for (const auto& s : r.samples) {
      t.push_back(s.t);
      x.push_back(s.displacement[c.dof]);
    }
    const Decay d = analyse(t, x);
    const double m = r.info.mass_properties.matrix()(c.dof, c.dof) + r.info.added_mass_infinite(c.dof, c.dof);
    const double undamped = 2.0 * pi * std::sqrt(m / r.info.restoring(c.dof, c.dof));
    const double zeta = d.decrement / std::sqrt(4.0 * pi * pi + d.decrement * d.decrement);
    std::printf("%-6s release %.3g %s, %ld panels: period %.3f s (2 pi sqrt((M+A_inf)/C) = %.3f s), "
                "log decrement %.3f over %d peaks, damping ratio %.3f\n",
                c.name, c.release, c.unit, static_cast<long>(r.info.wetted_panels), d.period, undamped, d.decrement,
                d.peaks, zeta);
  }
  return 0;
}
