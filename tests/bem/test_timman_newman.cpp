// SPDX-License-Identifier: Apache-2.0
// The Timman–Newman relation at forward speed, T_35(ω, U) = T_53(ω, −U) for the complete
// heave–pitch coefficients of a port–starboard symmetric hull (Timman & Newman 1962), and why the
// paper's direct (Bernoulli) form of the −U ∂φ/∂x pressure does not satisfy it on a 3-D hull.
//
// At infinite frequency (the Rankine potentials ψ_k, ψ = 0 on z = 0, ∂ψ_k/∂n = n_k) the complete
// coefficient of the pitch velocity in heave is B∞35 + U A∞33 (the m-term U θ n_z acts as a heave
// velocity U θ, bem::add_m_terms), and the relation B∞35(U) = B∞53(−U) = −B∞53(U) becomes, with the
// direct form B∞jk = ρ U ∬ ∂ψ_k/∂x n_j dS,
//   ∬ (∂ψ5/∂x n3 + ∂ψ3/∂x n5) dS = ∬ ψ3 n3 dS.
// For harmonic ψ decaying at infinity and vanishing on z = 0 the momentum-flux tensor
// T_xj = ∂xψa ∂jψb + ∂jψa ∂xψb − δ_xj ∇ψa·∇ψb is divergence-free and T_xz = 0 on z = 0, so the
// left side equals ∬ n_x ∇ψ3·∇ψ5 dS exactly; and ∬ n5 ∂xψ3 = ∬ n3 ψ3 + ∬ n_x (r × ∇ψ3)_y (surface
// Stokes, ψ = 0 on the waterline). Tuck's theorem drops the last term, exactly so only for a steady
// flow tangent to the hull, not for the uniform stream; the lever x in (r × ∇ψ)_y keeps it O(1)
// even for slender hulls (measured below: ∬ n_x ∇ψ3·∇ψ5 ≈ 0.37 ∬ ψ3 n3 for Wigley hulls of
// B/L 0.1 to 0.01). So the direct form violates the relation by construction; Tuck's form
// (bem::SpeedPressure::tuck, the strip-theory form) satisfies it at infinite frequency exactly, and
// the memory part then tests the reciprocity of the forward-speed transient Green function.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include <seakeep/bem/radiation.hpp>
#include <seakeep/bem/rankine_system.hpp>
#include <seakeep/core/constants.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/panelise.hpp>
#include <seakeep/green/rankine.hpp>

using namespace seakeep;

namespace {

constexpr double g = 9.81;

struct InfiniteFrequency {
  double d35 = 0.0;       ///< ∬ ∂ψ5/∂x n3 dS (the solver's gradient_x)
  double d53 = 0.0;       ///< ∬ ∂ψ3/∂x n5 dS
  double flux = 0.0;      ///< ∬ n_x ∇ψ3·∇ψ5 dS (full gradients from the panel integrals)
  double psi3_n3 = 0.0;   ///< ∬ ψ3 n3 dS (= −A∞33/ρ)
};

InfiniteFrequency rankine_heave_pitch(int n) {
  const geometry::WigleyHull hull;
  const auto mesh = geometry::panelise_wetted(hull, {n, n / 4});
  const bem::BemPanels panels = bem::prepare_panels(mesh);
  const bem::RankineSystem sys = bem::assemble_rankine(panels);
  const Index count = panels.size();
  const Eigen::MatrixXd modes = bem::mode_normals(panels, Vec3::Zero());
  Eigen::MatrixXd normal_velocity(count, 2);
  normal_velocity.col(0) = modes.col(2);
  normal_velocity.col(1) = modes.col(4);
  const Eigen::MatrixXd sigma = sys.solve(normal_velocity, Eigen::MatrixXd());
  const Eigen::MatrixXd psi = sys.potential * sigma;
  const Eigen::MatrixXd psi_x = sys.gradient_x * sigma;
  // Full exterior gradients at the collocation points, as assemble_rankine forms gradient_x:
  // −(1/4π) ∇(∫1/r − ∫1/r') plus the jump ½ σ n of the panel's own source.
  std::vector<Eigen::Matrix<double, 3, 2>> grad(static_cast<std::size_t>(count), Eigen::Matrix<double, 3, 2>::Zero());
  for (Index j = 0; j < count; ++j) {
    Vec3 corners[4];
    const int k = mesh.corner_count(j);
    for (int c = 0; c < k; ++c) corners[c] = mesh.corner(j, c);
    for (Index i = 0; i < count; ++i) {
      const Vec3 p = panels.collocation.row(i).transpose();
      const auto direct = i == j ? green::rankine_panel_self(corners, k) : green::rankine_panel(corners, k, p);
      const auto image = green::rankine_panel_image(corners, k, p);
      Vec3 influence = -(direct.gradient - image.gradient) / (4.0 * pi);
      if (i == j) influence += 0.5 * Vec3(panels.normals.row(i).transpose());
      grad[static_cast<std::size_t>(i)] += influence * sigma.row(j);
    }
  }
  InfiniteFrequency out;
  for (Index i = 0; i < count; ++i) {
    const double a = panels.areas[i];
    const auto& gi = grad[static_cast<std::size_t>(i)];
    out.d35 += psi_x(i, 1) * modes(i, 2) * a;
    out.d53 += psi_x(i, 0) * modes(i, 4) * a;
    out.flux += panels.normals(i, 0) * gi.col(0).dot(gi.col(1)) * a;
    out.psi3_n3 += psi(i, 0) * modes(i, 2) * a;
  }
  return out;
}

/// max over ω of |T35(ω, U) − T53(ω, −U)| / √(|T33| |T55|), T = B + iωA with the m-terms, Fn 0.2.
double timman_newman_defect(int n, bem::SpeedPressure form) {
  const geometry::WigleyHull hull;
  const auto mesh = geometry::panelise_wetted(hull, {n, n / 4});
  const double speed = 0.2 * std::sqrt(g * 100.0);
  const std::vector<double> omega = {0.5, 0.75, 1.0, 1.25, 1.5, 2.0};
  bem::FrequencyCoefficients f[2];
  for (int s = 0; s < 2; ++s) {
    bem::RadiationOptions opt;
    opt.dt = 0.25;
    opt.duration = 60.0;
    opt.modes = {false, false, true, false, true, false};
    opt.speed = s == 0 ? speed : -speed;
    opt.speed_pressure = form;
    f[s] = bem::add_m_terms(bem::frequency_coefficients(bem::radiation_irf(mesh, opt), omega), opt.speed);
  }
  double worst = 0.0;
  for (std::size_t i = 0; i < omega.size(); ++i) {
    const auto t = [&](int s, int a, int b) {
      return std::complex<double>(f[s].damping[i](a, b), omega[i] * f[s].added_mass[i](a, b));
    };
    const double scale = std::sqrt(std::abs(t(0, 2, 2)) * std::abs(t(0, 4, 4)));
    worst = std::max(worst, std::abs(t(0, 2, 4) - t(1, 4, 2)) / scale);
  }
  return worst;
}

}  // namespace

TEST_CASE("Timman-Newman at infinite frequency: the momentum-flux identity holds, so the direct form misses the relation",
          "[bem][speed]") {
  // Measured (Wigley eq. 22, 72 / 288 / 648 panels): ∬(∂ψ5/∂x n3 + ∂ψ3/∂x n5) = −826.5 / −892.7 /
  // −908.3 m³, ∬ n_x ∇ψ3·∇ψ5 = −831.4 / −887.1 / −900.6 (identity within 0.9 %), ∬ ψ3 n3 = −2514 /
  // −2470 / −2441: the direct form's relation defect (sum − ∬ψ3n3)/∬ψ3n3 = −0.67 / −0.64 / −0.63, not
  // discretisation error. (The same ratio, −0.56 … −0.64, for Wigley hulls scaled to B/L 0.05, 0.025,
  // 0.01 at fixed B/T: slenderness does not remove it.)
  const InfiniteFrequency r = rankine_heave_pitch(24);
  const double sum = r.d35 + r.d53;
  INFO("d35 " << r.d35 << ", d53 " << r.d53 << ", sum " << sum << "; flux " << r.flux << "; psi3 n3 " << r.psi3_n3);
  CHECK(sum == Approx(r.flux).epsilon(0.02));
  const double defect = (sum - r.psi3_n3) / r.psi3_n3;
  CHECK(defect < -0.5);
}

TEST_CASE("Timman-Newman for the complete heave-pitch coefficients: Tuck's form satisfies it to the discretisation error, the direct form does not",
          "[bem][speed][validation][heavy]") {
  // Wigley hull, Fn 0.2, Δt 0.25 s, record 60 s, ω 0.5 … 2 rad/s; defect relative to √(|T33||T55|),
  // against which |T35| itself is 0.14 … 0.61. Measured: Tuck's form 0.144 (72 panels), 0.111 (288);
  // the direct form 0.611 (72). The Tuck-form residual is not the time step (0.151 at Δt 0.125),
  // not the record (0.145 at 120 s), not the waterline integral (0.140 without it); it shrinks
  // slowly with the panels: left open (docs/validation.md).
  const double tuck = timman_newman_defect(12, bem::SpeedPressure::tuck);
  const double direct = timman_newman_defect(12, bem::SpeedPressure::bernoulli);
  WARN("Timman-Newman defect, 72 panels: Tuck's form " << tuck << ", direct form " << direct);
  CHECK(tuck < 0.16);
  CHECK(direct > 3.0 * tuck);
}
