// SPDX-License-Identifier: Apache-2.0
// The convective term of eq. (20) (Singh & Sen 2007; METHOD.md §5): at a panel moving with the hull
// at V in the ship frame, ∂φ/∂t = Dφ/Dt − U ∂φ/∂x − V·∇φ. Galilean invariance tests it: a hull
// towed at U in calm water, and the same hull described in a ship frame that advances at U − δ
// while the hull surges forward in it at δ, are one and the same flow (the same earth-frame
// positions at every time, the same body condition U n_x), so every hydrodynamic force must agree.
// The difference between the two descriptions is carried by −U ∂φ/∂x (frame speed) against −V·∇φ
// (the surge): without the convective term the second description loses δ/U of the speed term.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include <seakeep/forces/body_nonlinear_force_model.hpp>

#include "../wigley_head_wave.hpp"
#include "wigley_head_sea.hpp"

using namespace seakeep;

namespace {

/// The hydrodynamic part of the level-3 force: everything but Froude–Krylov and hydrostatics.
Vec6 hydrodynamic(const forces::ForceBreakdown& f) {
  return f.memory + f.forward_speed + f.convective + f.diffraction_impulsive;
}

struct Towed {
  double max_difference = 0.0;  ///< the largest |F_A − F_B| over the run's stages [N, N m]
  double scale = 0.0;           ///< the largest |F_A| after the impulsive start (steps ≥ 2) [N, N m]
  double convective = 0.0;      ///< the largest |convective| (impulsive part) of the surging description [N, N m]
};

/// Both descriptions over `steps` steps of `dt`, level 3 (level 4 with `body_exact`, calm water),
/// with or without the convective term; `quadratic`: with the quadratic pressure of eq. (15).
Towed towed(bool convective_term, bool body_exact, bool quadratic = false) {
  const double froude = 0.2;
  const double speed = froude * std::sqrt(default_gravity * 100.0);  // Wigley L = 100 m
  const double surge = 0.5;                                           // δ [m/s]
  const int steps = 8;
  const double dt = 0.5;
  forces::PotentialModelOptions a = forces_test::wigley_head_sea(speed, steps, dt);
  a.wave = nullptr;  // calm water: the steady disturbance of the towed hull alone
  // The waterline integral's weight U² (Neumann–Kelvin, the frame's stream only) is not Galilean
  // invariant (its U is the frame's, not the hull's speed through the water): left out of both.
  a.waterline_integral = false;
  forces::PotentialModelOptions b = a;
  b.speed = speed - surge;
  forces::BodyNonlinearModelOptions oa;
  oa.common = a;
  oa.kernel = forces::KernelChoice::exact;
  oa.convective_term = convective_term;
  oa.body_exact = body_exact;
  oa.quadratic_pressure = quadratic;
  forces::BodyNonlinearModelOptions ob = oa;
  ob.common = b;
  forces::BodyNonlinearForceModel model_a(oa);
  forces::BodyNonlinearForceModel model_b(ob);
  Towed out;
  for (int m = 0; m <= steps; ++m) {
    forces::BodyState sa, sb;
    sa.t = sb.t = m * dt;
    sb.displacement[0] = surge * sb.t;  // the hull surges at δ in the slower frame
    sb.velocity[0] = surge;
    model_a.accept(sa);
    model_b.accept(sb);
    for (double frac : {0.0, 0.5, 1.0}) {
      forces::BodyState ta = sa, tb = sb;
      ta.t = tb.t = (m + frac) * dt;
      tb.displacement[0] = surge * tb.t;
      const forces::ForceBreakdown fa = model_a.evaluate(ta);
      const forces::ForceBreakdown fb = model_b.evaluate(tb);
      if (m >= 2) out.scale = std::max(out.scale, hydrodynamic(fa).cwiseAbs().maxCoeff());
      out.max_difference = std::max(out.max_difference, (hydrodynamic(fa) - hydrodynamic(fb)).cwiseAbs().maxCoeff());
      out.convective = std::max(out.convective, fb.convective.cwiseAbs().maxCoeff());
      CHECK(fa.convective.cwiseAbs().maxCoeff() == 0.0);  // the towed hull does not move in its frame
    }
  }
  return out;
}

}  // namespace

TEST_CASE("Level 3: the convective term makes a surging description of a towed hull the towed one (Galilean invariance)",
          "[forces][level3]") {
  const Towed with = towed(true, false);
  const Towed without = towed(false, false);
  INFO("largest hydrodynamic force " << with.scale << " N; difference with the term " << with.max_difference
                                     << " N, without " << without.max_difference << " N; convective term up to "
                                     << with.convective << " N");
  REQUIRE(with.scale > 0.0);
  // The same earth-frame geometry to rounding of the 0.5 m/s · t offsets: the exact kernel's
  // series and the Rankine integrals agree to ~1e-12 of the force.
  CHECK(with.max_difference <= 1e-8 * with.scale);
  // Without it the surging description misses −ρ δ ∬ ∂φ/∂x n dS, of order δ/U = 8 % of the speed terms.
  CHECK(without.max_difference >= 1e-2 * without.scale);
  CHECK(with.convective > 0.0);  // its impulsive part (the memory part is in the memory force)
}

TEST_CASE("Level 4 in calm water: the same Galilean invariance with the convective term", "[forces][level4]") {
  const Towed with = towed(true, true);
  INFO("largest hydrodynamic force " << with.scale << " N; difference " << with.max_difference << " N");
  REQUIRE(with.scale > 0.0);
  CHECK(with.max_difference <= 1e-8 * with.scale);
}

TEST_CASE("Level 3: the quadratic pressure of eq. (15) is Galilean invariant too, and adds the steady flow's suction",
          "[forces][level3]") {
  // ½|∇φ|² of the disturbance is the same in any frame: with it both descriptions still agree. In
  // calm water it is the steady flow's ½|∇φ_s|², whose force the linear pressure lacks.
  const Towed linear = towed(true, false, false);
  const Towed quadratic = towed(true, false, true);
  INFO("largest hydrodynamic force " << quadratic.scale << " N (linear pressure " << linear.scale
                                     << " N); difference between the descriptions " << quadratic.max_difference << " N");
  CHECK(quadratic.max_difference <= 1e-8 * quadratic.scale);
  CHECK(std::abs(quadratic.scale - linear.scale) >= 1e-4 * linear.scale);
}

namespace {

/// The level-4 gradient at the original panels against the panel φ itself: over pairs of nearest
/// neighbours i, j on one side of the hull, the rms of (φ_j − φ_i) − ½(∇φ_i + ∇φ_j)·(x_j − x_i) over
/// the rms of φ_j − φ_i, after `steps` steps with the hull held in the kA 0.16 wave at Fn 0.2.
double tangential_mismatch(bool chain_rule) {
  const int steps = 6;
  forces::PotentialModelOptions o = forces_test::wigley_head_sea(0.2 * std::sqrt(default_gravity * 100.0), steps, 0.5);
  o.wave = test::wigley_head_wave(0.16);  // steep, so that η_x ∂φ/∂z is well above the panels' error
  o.wetted_mesh = {16, 4};
  forces::BodyNonlinearModelOptions o4;
  o4.common = o;
  o4.body_exact = true;
  o4.mapped_gradient_correction = chain_rule;
  forces::BodyNonlinearForceModel model(o4);
  for (int m = 0; m <= steps; ++m) {
    forces::BodyState s;
    s.t = m * 0.5;
    model.accept(s);
  }
  const forces::PanelPotential& pp = *model.panel_potential();
  const Points& x = *pp.collocation;
  const Points& n = *pp.normals;
  double miss = 0.0, size = 0.0;
  for (Index i = 0; i < x.rows(); ++i) {
    Index best = -1;
    double d_best = std::numeric_limits<double>::infinity();
    for (Index j = 0; j < x.rows(); ++j) {
      const double d = (x.row(j) - x.row(i)).norm();
      if (j != i && n.row(i).dot(n.row(j)) > 0.8 && d < d_best) {
        d_best = d;
        best = j;
      }
    }
    if (best < 0) continue;
    const double dphi = pp.potential[best] - pp.potential[i];
    const double predicted = 0.5 * (pp.gradient.row(i) + pp.gradient.row(best)).dot(x.row(best) - x.row(i));
    miss += (dphi - predicted) * (dphi - predicted);
    size += dphi * dphi;
  }
  return std::sqrt(miss / size);
}

}  // namespace

TEST_CASE("Level 4: the mapped solution's gradient carried to the original panels by the map's chain rule", "[forces][level4]") {
  // φ on an original panel is the mapped solution φ'(x, y, z − η_I) there, so its gradient is
  // (∂φ'/∂x − η_x ∂φ'/∂z, ∂φ'/∂y − η_y ∂φ'/∂z, ∂φ'/∂z): with it the neighbours' differences of φ
  // follow the gradient better than with the mapped gradient taken as it is.
  const double with = tangential_mismatch(true);
  const double without = tangential_mismatch(false);
  INFO("rms mismatch of neighbour differences: with the chain rule " << with << ", without " << without);
  CHECK(with < 0.9 * without);
}

TEST_CASE("Levels 3-4 with the convective term off: no convective force, at zero speed and at speed", "[forces][level4]") {
  for (double speed : {0.0, 6.264}) {
    for (bool exact : {false, true}) {
      forces::BodyNonlinearModelOptions o;
      o.common = forces_test::wigley_head_sea(speed, 2, 0.5);
      o.body_exact = exact;
      o.convective_term = false;
      forces::BodyNonlinearForceModel model(o);
      forces::BodyState s;
      s.velocity[2] = 0.3;  // a heave velocity, which the term would see
      model.accept(s);
      s.t = 0.25;
      const forces::ForceBreakdown f = model.evaluate(s);
      CHECK(f.convective == Vec6::Zero());
      CHECK(f.total().allFinite());
    }
  }
}
