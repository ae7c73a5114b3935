// SPDX-License-Identifier: Apache-2.0
// 600 — an irregular head sea and slam statistics at the bow, at zero speed.
//
// Shows: an ITTC two-parameter sea (seakeep::waves::IttcSpectrum, IrregularSea: random phases from a
// stated seed, so the run repeats exactly), a ramped start, the simulation loop with a callback
// that computes the relative motion and velocity at a hull point as the run goes, and the
// statistics of seakeep::post: mean/std/extremes and Ochi's slam count beside Ochi's expected number.
// Run:    build/release/examples/example_600_irregular_slamming [--smoke]
// Prints: the sea (H_s, T1, components, H_s of the discrete components), the statistics of heave,
//         pitch, incident elevation and relative motion at the forward perpendicular over the second
//         half of the run, and at two probes (FP keel, FP 2 m below the waterline) the counted slams
//         and Ochi's expected number N P(emergence and V_R > 0.093 √(gL)).
// The relative motion here is rigid-body minus incident elevation (rw1 − rw3 of eq. (26)); the
// disturbance term rw2 is left out for brevity (`seakeep run` includes it).
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include <seakeep/core/constants.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/motion/simulation.hpp>
#include <seakeep/post/analysis.hpp>
#include <seakeep/waves/irregular_sea.hpp>
#include <seakeep/waves/ramped_wave.hpp>
#include <seakeep/waves/spectrum.hpp>

using namespace seakeep;

int main(int argc, char** argv) {
  const bool smoke = argc > 1 && std::strcmp(argv[1], "--smoke") == 0;
  const double g = default_gravity;
  auto hull = std::make_shared<geometry::WigleyHull>();
  const geometry::HullParticulars p = hull->particulars();

  const double hs = 4.0, t1 = 8.0;
  const waves::IttcSpectrum spectrum(hs, t1);
  waves::IrregularSeaOptions sea_options;
  sea_options.components = smoke ? 40 : 200;
  sea_options.seed = 2007;
  sea_options.wave.heading = pi;  // head seas
  auto sea = std::make_shared<waves::IrregularSea>(spectrum, sea_options);
  std::printf("ITTC sea H_s %.1f m, T1 %.1f s, %d components (discrete H_s %.3f m), seed %llu, head seas\n", hs, t1,
              sea_options.components, 4.0 * std::sqrt(sea->discrete_moment(0)),
              static_cast<unsigned long long>(sea_options.seed));

  motion::SimulationSetup setup;
  setup.hull = hull;
  setup.wave = std::make_shared<waves::RampedWave>(sea, 10.0);
  setup.wetted_mesh = {smoke ? 12 : 24, smoke ? 4 : 6};
  setup.fk_mesh = {setup.wetted_mesh.panels_length, 2 * setup.wetted_mesh.panels_girth};
  setup.dt = 0.15;
  setup.duration = smoke ? 40.0 : 600.0;
  setup.level = forces::Level::linear;
  setup.cog = Vec3::Zero();  // G amidships on the waterline (the default for this fore-aft symmetric hull)

  // Probes at the forward perpendicular: the keel and 2 m below the waterline.
  const double x_probe = 0.5 * p.length;
  const double probe_z[2] = {-p.draft, -2.0};
  std::vector<double> t, heave, pitch, eta, rel, vel;
  const double cog_x = setup.cog->x();
  const double h = 1e-4;
  auto on_sample = [&](const motion::TimeSample& s) {
    // Small motions: z_P = ξ3 − (x_P − x_G) ξ5 (pitch positive bow down).
    const double arm = x_probe - cog_x;
    const double rw1 = s.displacement[2] - arm * s.displacement[4];
    const double rvel1 = s.velocity[2] - arm * s.velocity[4];
    const double rw3 = setup.wave->elevation(x_probe, 0.0, s.t);
    const double rvel3 = (setup.wave->elevation(x_probe, 0.0, s.t + h) - setup.wave->elevation(x_probe, 0.0, s.t - h)) / (2 * h);
    t.push_back(s.t);
    heave.push_back(s.displacement[2]);
    pitch.push_back(s.displacement[4]);
    eta.push_back(rw3);
    rel.push_back(rw1 - rw3);
    vel.push_back(rvel1 - rvel3);
  };
  const motion::SimulationResult r = motion::simulate(setup, on_sample);
  const double t_start = 0.5 * setup.duration;

  std::printf("level 1, %ld panels, dt %.2f s, %.0f s; statistics over t >= %.0f s:\n", static_cast<long>(r.info.wetted_panels),
              setup.dt, setup.duration, t_start);
  std::printf("  %-30s %9s %9s %9s %9s\n", "", "mean", "std", "max", "min");
  const struct {
    const char* name;
    const std::vector<double>* y;
  } series[] = {{"heave [m]", &heave}, {"pitch [rad]", &pitch}, {"incident elevation at FP [m]", &eta},
                {"relative motion at FP [m]", &rel}, {"relative velocity at FP [m/s]", &vel}};
  for (const auto& s : series) {
    const post::Statistics st = post::statistics(t, *s.y, t_start);
    std::printf("  %-30s %9.4f %9.4f %9.4f %9.4f\n", s.name, st.mean, st.std, st.max, st.min);
  }

  // Ochi (1964): a slam is a re-entry of the probe with |V_R| above 0.093 √(gL). For a Gaussian
  // narrow-band response the probability per cycle is exp(−d²/(2σ_r²) − v²/(2σ_v²)), d the probe's
  // depth; the number of cycles is the analysed time over the mean up-crossing period 2π σ_r/σ_v.
  const post::Statistics sr = post::statistics(t, rel, t_start);
  const post::Statistics sv = post::statistics(t, vel, t_start);
  const double threshold = 0.093 * std::sqrt(g * p.length);
  const double cycles = (setup.duration - t_start) / (2.0 * pi * sr.std / sv.std);
  std::printf("Ochi's threshold velocity 0.093 sqrt(gL) = %.2f m/s; %.1f response cycles analysed\n", threshold, cycles);
  for (double z : probe_z) {
    std::vector<double> height(rel.size());
    for (std::size_t i = 0; i < rel.size(); ++i) height[i] = z + rel[i];  // probe above the water when > 0
    const int slams = post::count_slams(t, height, vel, g, p.length, t_start);
    const double expected =
        cycles * std::exp(-z * z / (2.0 * sr.std * sr.std) - threshold * threshold / (2.0 * sv.std * sv.std));
    std::printf("  probe at FP, z = %5.2f m: %d slams counted, %.3g expected (Ochi)\n", z, slams, expected);
  }
  return 0;
}
