// SPDX-License-Identifier: Apache-2.0
// Heave and pitch RAOs of the Wigley hull (Singh & Sen 2007 eq. (22)) at Fn 0 in head seas, issue 5:
// level-1 time-domain runs in small regular waves (harmonic fit after the transient) against the
// RAOs of the coupled heave–pitch equations in the frequency domain,
//   ξ = [C − ω²(M + A(ω)) + iωB(ω)]⁻¹ X(ω),
// with A, B from the radiation impulse response (bem::radiation_irf, frequency_coefficients) and X
// from the time-domain diffraction run with a wave packet (bem::diffraction_run,
// excitation_from_diffraction), all on the same mean wetted mesh, Δt and reference point G, and
// the mass and restoring the simulation itself uses (SimulationInfo).
// Measured (128 panels, Δt 0.25 s; 24 s CPU for the three runs and both frequency-domain runs),
// time domain vs frequency domain, amplitude (phase):
//   λ/L 0.8: heave 0.0994 vs 0.0984 (+1.10 %, −0.50°), pitch 0.02786 vs 0.02759 rad/m (+0.97 %, −0.64°)
//   λ/L 1.2: heave 0.4339 vs 0.4323 (+0.35 %, −0.15°), pitch 0.03846 vs 0.03826 rad/m (+0.51 %, −0.16°)
//   λ/L 2.0: heave 0.7750 vs 0.7732 (+0.23 %, −0.04°), pitch 0.02981 vs 0.02982 rad/m (−0.04 %, +0.02°)
// The largest gap, at the shortest wave, is of the size of the Froude–Krylov quadrature difference
// (4 × 4 sub-panels in the simulation, one point per panel in bem::froude_krylov; kΔx = 0.49).
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <memory>
#include <vector>

#include <seakeep/bem/excitation.hpp>
#include <seakeep/bem/radiation.hpp>
#include <seakeep/core/constants.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>
#include <seakeep/motion/simulation.hpp>
#include <seakeep/post/analysis.hpp>
#include <seakeep/waves/airy.hpp>
#include <seakeep/waves/ramped_wave.hpp>

using namespace seakeep;
using cd = std::complex<double>;

TEST_CASE("Wigley Fn 0 head seas: level-1 time-domain heave and pitch RAOs within 3 % of the frequency-domain RAOs",
          "[validation][rao][wigley][heavy]") {
  const auto hull = std::make_shared<geometry::WigleyHull>();
  const double length = hull->particulars().length;
  const double g = default_gravity;
  const double amplitude = 0.05;  // m: kA ≤ 0.004, linear
  const double dt = 0.25;         // s: T/29 at λ/L = 0.8
  const std::vector<double> ratios{0.8, 1.2, 2.0};  // λ/L
  const geometry::PanelisationOptions mesh_options{16, 4};
  const geometry::PanelMesh mesh = geometry::panelise_wetted(*hull, mesh_options);

  motion::SimulationSetup s;
  s.hull = hull;
  s.wetted_mesh = mesh_options;
  s.fk_mesh = {16, 8};
  s.level = forces::Level::linear;
  s.dt = dt;
  s.free_dofs = {false, false, true, false, true, false};

  std::vector<double> omega;
  std::vector<cd> td_heave, td_pitch;
  motion::SimulationInfo info;
  for (double r : ratios) {
    const double k = 2.0 * pi / (r * length);
    const double w = std::sqrt(g * k);
    const double period = 2.0 * pi / w;
    waves::LinearWaveOptions wo;
    wo.heading = pi;  // head seas: waves travel to −x, the bow points to +x
    const auto airy = std::make_shared<waves::AiryWave>(amplitude, w, 0.0, wo);
    s.wave = std::make_shared<waves::RampedWave>(airy, 2.0 * period);
    s.duration = 12.0 * period;
    const auto run = motion::simulate(s);
    info = run.info;
    std::vector<double> t, heave, pitch;
    for (const auto& sample : run.samples) {
      t.push_back(sample.t);
      heave.push_back(sample.displacement[2]);
      pitch.push_back(sample.displacement[4]);
    }
    // The last five periods (seven after the ramp: the transient has decayed).
    const double t_start = s.duration - 5.0 * period;
    const auto fh = post::harmonic_fit(t, heave, w, t_start);
    const auto fp = post::harmonic_fit(t, pitch, w, t_start);
    omega.push_back(w);
    td_heave.push_back(std::polar(fh.harmonics[0].amplitude / amplitude, fh.harmonics[0].phase_deg * pi / 180.0));
    td_pitch.push_back(std::polar(fp.harmonics[0].amplitude / amplitude, fp.harmonics[0].phase_deg * pi / 180.0));
  }

  // Frequency domain on the same mesh, Δt and reference point.
  const Vec3 cog = info.mass_properties.cog;
  bem::RadiationOptions ro;
  ro.dt = dt;
  ro.duration = 100.0;
  ro.modes = {false, false, true, false, true, false};
  ro.reference = cog;
  const auto irf = bem::radiation_irf(mesh, ro);
  const auto fc = bem::frequency_coefficients(irf, omega);
  bem::DiffractionOptions dopt;
  dopt.dt = dt;
  dopt.heading_deg = 180.0;
  dopt.peak_frequency = 0.7;  // packet ≥ 40 % of its peak over 0.55–0.88 rad/s
  dopt.reference = cog;
  dopt.focus_time = bem::packet_focus_time(mesh, dopt.heading_deg, dopt.peak_frequency, g);
  dopt.duration = bem::packet_passage_end(dopt.focus_time, dopt.peak_frequency) + 40.0;
  const auto record = bem::diffraction_run(mesh, dopt);
  const auto x = bem::excitation_from_diffraction(record, omega);

  const int idx[2] = {2, 4};
  const Mat6 mass = info.mass_properties.matrix();
  for (std::size_t f = 0; f < omega.size(); ++f) {
    const double w = omega[f];
    Eigen::Matrix2cd z;
    Eigen::Vector2cd rhs;
    for (int i = 0; i < 2; ++i) {
      rhs(i) = x.total[f](idx[i]);
      for (int j = 0; j < 2; ++j) {
        const int a = idx[i], b = idx[j];
        z(i, j) = cd(info.restoring(a, b) - w * w * (mass(a, b) + fc.added_mass[f](a, b)), w * fc.damping[f](a, b));
      }
    }
    const Eigen::Vector2cd fd = z.partialPivLu().solve(rhs);
    const double eh = std::abs(td_heave[f]) / std::abs(fd(0)) - 1.0;
    const double ep = std::abs(td_pitch[f]) / std::abs(fd(1)) - 1.0;
    const double ph = std::arg(td_heave[f] / fd(0)) * 180.0 / pi;
    const double pp = std::arg(td_pitch[f] / fd(1)) * 180.0 / pi;
    INFO("λ/L " << ratios[f] << ", ω " << w << " rad/s: heave |ξ3|/A time domain " << std::abs(td_heave[f])
                << ", frequency domain " << std::abs(fd(0)) << " (" << 100.0 * eh << " %, phase " << ph
                << "°); pitch |ξ5|/A " << std::abs(td_pitch[f]) << " vs " << std::abs(fd(1)) << " rad/m (" << 100.0 * ep
                << " %, phase " << pp << "°)");
    // Amplitudes, and the complex RAOs (amplitude and phase together) against |ξ_FD|.
    CHECK(std::abs(eh) < 0.03);
    CHECK(std::abs(ep) < 0.03);
    CHECK(std::abs(td_heave[f] - fd(0)) < 0.03 * std::abs(fd(0)));
    CHECK(std::abs(td_pitch[f] - fd(1)) < 0.03 * std::abs(fd(1)));
    WARN("Wigley Fn 0 RAO λ/L " << ratios[f] << ": heave TD " << std::abs(td_heave[f]) << " FD " << std::abs(fd(0))
                                << " (" << 100.0 * eh << " %, " << ph << "°), pitch TD " << std::abs(td_pitch[f])
                                << " FD " << std::abs(fd(1)) << " rad/m (" << 100.0 * ep << " %, " << pp << "°)");
  }
}
