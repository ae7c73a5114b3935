// SPDX-License-Identifier: Apache-2.0
// Heave and pitch of a level-1/3 run of the Wigley case of Singh & Sen (2007) Figs. 6-9 with a
// chosen memory length T_mem (bem::BodyNonlinearOptions::memory_length; issue 6, Cost), the same
// setup as `seakeep run examples/cases/fig06_wigley_fn020_wl12_ka008.toml` (Wigley eq. 22, L 100 m,
// head regular waves λ/L 1.2, ramp 12 s, heave and pitch free, default mass and gyradii, RK4),
// which sets T_mem and the far-history coarsening as nonlinear.* keys. Prints one line of key=value:
// the first-harmonic amplitudes of heave [m] and pitch [deg] at the encounter frequency over the
// second half of the record (the CLI's default analysis window), the wall time and the level-3
// profile. Usage:
//   level3_memory_length LEVEL PANELS_LENGTH PANELS_GIRTH DT DURATION STEEPNESS FROUDE [T_MEM_S [T_FAR_S STRIDE [T_REF_S]]]
// (T_MEM_S omitted or "inf": the whole history, the direct computation; T_FAR_S and STRIDE: the
// far-history coarsening, bem::BodyNonlinearOptions::far_history_lag and far_history_stride, "inf": off;
// T_REF_S: the far history on the mean wetted surface, bem::BodyNonlinearOptions::reference_lag, "inf": off).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <sys/resource.h>

#include <seakeep/core/constants.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/motion/simulation.hpp>
#include <seakeep/post/analysis.hpp>
#include <seakeep/waves/airy.hpp>
#include <seakeep/waves/ramped_wave.hpp>

using namespace seakeep;

int main(int argc, char** argv) {
  if (argc < 8) {
    std::fprintf(stderr, "usage: %s LEVEL PANELS_LENGTH PANELS_GIRTH DT DURATION STEEPNESS FROUDE [T_MEM_S [T_FAR_S STRIDE [T_REF_S]]]\n",
                 argv[0]);
    return 2;
  }
  const int level = std::atoi(argv[1]);
  const int nl = std::atoi(argv[2]), ng = std::atoi(argv[3]);
  const double dt = std::atof(argv[4]), duration = std::atof(argv[5]), steepness = std::atof(argv[6]);
  const double froude = std::atof(argv[7]);
  const double t_mem = argc > 8 && std::string(argv[8]) != "inf" ? std::atof(argv[8])
                                                                 : std::numeric_limits<double>::infinity();
  const double t_far = argc > 9 && std::string(argv[9]) != "inf" ? std::atof(argv[9])
                                                                 : std::numeric_limits<double>::infinity();
  const int stride = argc > 10 ? std::atoi(argv[10]) : 3;
  const double t_ref = argc > 11 && std::string(argv[11]) != "inf" ? std::atof(argv[11])
                                                                   : std::numeric_limits<double>::infinity();
  const double g = default_gravity;
  auto hull = std::make_shared<geometry::WigleyHull>();
  const double length = hull->particulars().length;
  motion::SimulationSetup setup;
  setup.hull = hull;
  setup.speed = froude * std::sqrt(g * length);
  const double lambda = 1.2 * length, k = 2.0 * pi / lambda, omega = std::sqrt(g * k);
  waves::LinearWaveOptions opt;
  opt.heading = pi;  // head seas, 180°
  auto airy = std::make_shared<waves::AiryWave>(waves::AiryWave::from_length(steepness / k, lambda, 0.0, opt));
  setup.wave = std::make_shared<waves::RampedWave>(airy, 12.0);
  setup.level = static_cast<forces::Level>(level);
  setup.dt = dt;
  setup.duration = duration;
  setup.wetted_mesh = {nl, ng};
  setup.fk_mesh = {nl, 2 * ng};
  setup.fk_subdivision = 4;
  setup.memory_length = t_mem;
  setup.far_history_lag = t_far;
  setup.far_history_stride = stride;
  setup.reference_lag = t_ref;
  const auto start = std::chrono::steady_clock::now();
  const motion::SimulationResult r = motion::simulate(setup);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<double> t, heave, pitch;
  for (const motion::TimeSample& s : r.samples) {
    t.push_back(s.t);
    heave.push_back(s.displacement[2]);
    pitch.push_back(s.displacement[4]);
  }
  const double encounter = omega + k * setup.speed;  // head seas: ω_e = ω + k U
  const post::HarmonicFit h = post::harmonic_fit(t, heave, encounter, 0.5 * duration);
  const post::HarmonicFit p = post::harmonic_fit(t, pitch, encounter, 0.5 * duration);
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const forces::BodyNonlinearProfile& pr = r.level3_profile;
  std::printf("level=%d panels=%lld steps=%d t_mem=%g t_far=%g stride=%d t_ref=%g wall_s=%.3f heave_a1=%.17g pitch_a1_deg=%.17g heave_ph=%.6g "
              "pitch_ph=%.6g peak_mib=%.1f meshing_s=%.3g coefficients_s=%.3g solve_s=%.3g carry_s=%.3g "
              "forces_s=%.3g kernel_evaluations=%zu\n",
              level, static_cast<long long>(r.info.wetted_panels), r.info.steps, t_mem, t_far, stride, t_ref, wall,
              h.harmonics[0].amplitude, p.harmonics[0].amplitude * 180.0 / pi, h.harmonics[0].phase_deg,
              p.harmonics[0].phase_deg, static_cast<double>(u.ru_maxrss) / 1024.0, pr.meshing, pr.coefficients,
              pr.solve, pr.carry, pr.forces, pr.kernel_evaluations);
  return 0;
}
