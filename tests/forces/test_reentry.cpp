// SPDX-License-Identifier: Apache-2.0
// Level 3 at the bow's re-entry (docs/validation.md, "The Wigley at λ/L 1.2 ... at level 4"): a
// Wigley hull (8 × 3 panels per side) at Fn 0.2 in head waves (λ/L 1.2, kA 0.08) is held at rest
// for two wave periods (so that the memory part of φ is built up at the waterline), then heaved and
// pitched (2 m, 6°, in phase, bow up first) so that the forefoot leaves the water and re-enters.
// The panels whose body-fixed centroid was dry at one of the two earlier steps enter the
// second-order backward difference of ∂φ/∂t (METHOD.md §5) with the earlier φ taken as 0 there
// (forces::DryPointRule::zero, the paper's rule and the default) or continued there
// (DryPointRule::continued). Asserted for both: re-entry happens, and the re-entering panels'
// ∂φ/∂t stays of the size of the panels wet throughout (median ratio to its four nearest wet
// neighbours' largest ≤ 2, largest ≤ 2 × the largest over the panels wet throughout).
// Not a test that tells the two rules apart: on this coarse mesh both meet the bounds (measured
// in docs/validation.md); a spike of the 1/Δt kind at the re-entering panels would fail it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <seakeep/forces/body_nonlinear_force_model.hpp>
#include <seakeep/forces/potential_force_model.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/hydrostatics.hpp>

#include "../wigley_head_wave.hpp"

using namespace seakeep;

namespace {

/// The prescribed motion: at rest until `hold`, then q(t) = q0 sin ω (t − hold), q0 heave +2 m,
/// pitch −6° (bow up: the forefoot rises 2 + 50 sin 6° = 7.2 m against the 6.25 m draft, so it is
/// out of the water for ω(t − hold) in about 1.0 … 2.1 rad), with its velocity and acceleration.
/// ω = 0.717 rad/s, the frequency of the λ = 120 m wave at zero speed (deep water, ω² = g k).
struct Motion {
  double omega = 0.717;  // [rad/s]
  Vec6 q0 = (Vec6() << 0.0, 0.0, 2.0, 0.0, -6.0 * pi / 180.0, 0.0).finished();
  double hold = 17.5;
  [[nodiscard]] Vec6 q(double t) const { return t < hold ? Vec6::Zero() : Vec6(q0 * std::sin(omega * (t - hold))); }
  [[nodiscard]] Vec6 v(double t) const { return t < hold ? Vec6::Zero() : Vec6(q0 * (omega * std::cos(omega * (t - hold)))); }
  [[nodiscard]] Vec6 a(double t) const { return t < hold ? Vec6::Zero() : Vec6(q0 * (-omega * omega * std::sin(omega * (t - hold)))); }
};

struct ReentryResult {
  int reentering = 0;          ///< (panel, step) pairs whose centroid was dry at an earlier step
  double reentering_max = 0.0;  ///< largest |∂φ/∂t| over them [m²/s²]
  double wet_max = 0.0;         ///< largest |∂φ/∂t| over the panels wet at both earlier steps
  int dry_carried = 0;          ///< the model's own count
  std::vector<double> ratios;   ///< |∂φ/∂t| of each re-entering panel over its 4 wet neighbours' largest, sorted
  double ratio_median = 0.0;
};

/// Runs the prescribed motion at Δt and returns the largest |∂φ/∂t| on re-entering and on
/// always-wet panels over the steps from the third on (where the backward difference has two
/// earlier steps).
ReentryResult run(forces::DryPointRule rule, double dt, double speed) {
  const Motion motion;
  // To ω(t − hold) = 3.5 rad: past the re-entry of the bow (≈ 2.1 rad); the bow goes down by at most
  // 0.35 × 7.2 m after it, far from the deck (5.94 m above the waterline).
  const int steps = static_cast<int>(std::lround((motion.hold + 3.5 / motion.omega) / dt));
  const auto hull = std::make_shared<geometry::WigleyHull>();
  forces::BodyNonlinearModelOptions o;
  o.common.hull = hull;
  o.common.wetted_mesh = {8, 3};
  o.common.fk_mesh = {12, 6};
  o.common.fk_subdivision = 2;
  o.common.dt = dt;
  o.common.steps = steps;
  o.common.speed = speed;
  const auto h = geometry::compute_hydrostatics(geometry::panelise_wetted(*hull, {8, 3}));
  o.common.mass = forces::default_mass_properties(hull->particulars(), h, o.common.rho);
  o.dry_points = rule;
  o.common.wave = test::wigley_head_wave(0.08);  // λ/L 1.2, kA 0.08 (the fig06 case of Singh & Sen 2007)
  forces::BodyNonlinearForceModel model(o);
  const Vec3 cog = o.common.mass.cog;
  ReentryResult r;
  std::vector<Pose> poses;
  for (int m = 0; m <= steps; ++m) {
    forces::BodyState s;
    s.t = m * dt;
    s.displacement = motion.q(s.t);
    s.velocity = motion.v(s.t);  // only heave and pitch: Ω = θ' e_y exactly
    model.accept(s);
    model.set_accepted_acceleration(motion.a(s.t));  // the whole ∂φ/∂t, −A∞ a part included
    const Pose now = Pose::from_displacements(s.displacement, cog);
    poses.push_back(now);
    if (m < 2) continue;
    const forces::PanelPotential* pp = model.panel_potential();
    const Points& x = *pp->collocation;
    std::vector<char> dry(static_cast<std::size_t>(x.rows()), 0);
    for (Index i = 0; i < x.rows(); ++i) {
      const Vec3 body = now.rotation.transpose() * (x.row(i).transpose() - now.translation);
      for (int back = 1; back <= 2; ++back) dry[i] = dry[i] || poses[m - back].apply(body).z() > 0.0;
    }
    for (Index i = 0; i < x.rows(); ++i) {
      const double rate = std::abs(pp->dphi_dt[i]);
      if (!dry[i]) {
        r.wet_max = std::max(r.wet_max, rate);
        continue;
      }
      ++r.reentering;
      r.reentering_max = std::max(r.reentering_max, rate);
      // Its neighbours: the four nearest panels of this mesh wet at both earlier steps.
      std::vector<std::pair<double, Index>> near;
      for (Index j = 0; j < x.rows(); ++j)
        if (!dry[j]) near.emplace_back((x.row(j) - x.row(i)).squaredNorm(), j);
      std::sort(near.begin(), near.end());
      double nb = 0.0;
      for (std::size_t k = 0; k < std::min<std::size_t>(4, near.size()); ++k)
        nb = std::max(nb, std::abs(pp->dphi_dt[near[k].second]));
      const double ratio = rate / nb;
      r.ratios.push_back(ratio);
    }
  }
  std::sort(r.ratios.begin(), r.ratios.end());
  if (!r.ratios.empty()) r.ratio_median = r.ratios[r.ratios.size() / 2];
  r.dry_carried = model.profile().dry_carried;
  return r;
}

}  // namespace

TEST_CASE("Level 3: dphi/dt on panels re-entering the water stays of the size of the panels wet throughout",
          "[forces][level3][reentry][heavy]") {
  const double dt = 0.4;                                // T/22 of the 8.77 s wave
  const double U = 0.2 * std::sqrt(default_gravity * 100.0);  // Fn 0.2, L = 100 m
  const ReentryResult c = run(forces::DryPointRule::continued, dt, U);
  const ReentryResult z = run(forces::DryPointRule::zero, dt, U);
  for (const ReentryResult* r : {&c, &z}) {
    INFO((r == &c ? "continued" : "zero") << ": re-entering (panel, step) pairs " << r->reentering << " (model count "
                                          << r->dry_carried << "); largest |dphi/dt| re-entering " << r->reentering_max
                                          << ", wet throughout " << r->wet_max << " m^2/s^2; median ratio to the neighbours "
                                          << r->ratio_median);
    CHECK(r->reentering > 10);
    CHECK(r->dry_carried > 10);
    CHECK(r->wet_max > 0.0);
    CHECK(r->ratio_median <= 2.0);
    CHECK(r->reentering_max <= 2.0 * r->wet_max);
  }
  // The rule changes only the re-entering panels: the same motion with the paper's rule meets the
  // same mesh (the same count of dry points).
  CHECK(z.dry_carried == c.dry_carried);
}
