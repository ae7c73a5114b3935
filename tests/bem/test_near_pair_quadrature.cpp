// SPDX-License-Identifier: Apache-2.0
// The S175 zero-speed instability (docs/validation.md, "The S175 at zero speed"): with one centroid
// point per source panel the memory coefficient of a wide, shallow, flared waterline panel at the
// first lag is overestimated ~16×, and the step matrix −Δt A⁻¹ C¹ of the memory recursion
// A σ^M = −Σ_L Δt C^L σ^{M−L} gets an eigenvalue −10.7 (growth ×10.7 per step, the divergence seen in
// seakeep run). The adaptive near-pair rule (HistoryOptions::near_adaptive, off by default)
// integrates the source panel; these tests pin the cause and the converged coefficients.
#include <catch2/catch.hpp>

#include <cmath>

#include <Eigen/Eigenvalues>

#include <seakeep/bem/convolution_history.hpp>
#include <seakeep/bem/rankine_system.hpp>
#include <seakeep/geometry/offsets_hull.hpp>
#include <seakeep/geometry/panelise.hpp>

using namespace seakeep;

namespace {

struct S175Panels {
  bem::BemPanels panels;
  bem::RankineSystem rankine;
};

const S175Panels& s175_160() {
  static const S175Panels p = [] {
    S175Panels s;
    const geometry::HullPtr hull = geometry::make_s175_hull(SEAKEEP_DATA_DIR);
    s.panels = bem::prepare_panels(geometry::panelise_wetted(*hull, {16, 5}));
    s.rankine = bem::assemble_rankine(s.panels);
    return s;
  }();
  return p;
}

/// Largest |eigenvalue| of −Δt A⁻¹ C¹ (the lag-1 step matrix of the memory recursion).
double lag1_radius(const S175Panels& s, bem::HistoryOptions o) {
  bem::ConvolutionHistory h(s.panels, o);
  const Eigen::MatrixXd b = -o.dt * s.rankine.lu.solve(h.normal(1));
  return b.eigenvalues().cwiseAbs().maxCoeff();
}

/// The stern-counter panel: of the panels aft of x = −80 m whose centroid lies less than 1 m deep, the
/// one facing down the most (160 panels: n_z −0.730 since the waterline-row re-panelisation of
/// 2026-12-14, −0.83 before it; without the x bound the most downward-facing shallow panel is now one
/// at x = −73 m, n_z −0.770).
Index stern_counter_panel(const bem::BemPanels& p) {
  Index best = -1;
  for (Index i = 0; i < p.size(); ++i) {
    if (p.collocation(i, 2) > -1.0 && p.collocation(i, 0) < -80.0 && (best < 0 || p.normals(i, 2) < p.normals(best, 2))) best = i;
  }
  return best;
}

}  // namespace

TEST_CASE("Near pairs: the S175's lag-1 memory step matrix is a contraction with the adaptive rule",
          "[bem][history][stability]") {
  const S175Panels& s = s175_160();
  REQUIRE(s.panels.size() == 160);
  bem::HistoryOptions o;
  o.dt = 0.3;
  o.steps = 1;
  const double centroid = lag1_radius(s, o);  // the default: the centroid rule
  o.near_adaptive = true;
  const double adaptive = lag1_radius(s, o);
  INFO("spectral radius of -dt A^-1 C^1: centroid " << centroid << ", adaptive " << adaptive);
  CHECK(centroid > 5.0);   // measured 10.75 on the older zip, 6.68 since 2026-12-14: the divergence
  CHECK(adaptive < 0.8);   // measured 0.636, 0.410 since 2026-12-14
}

TEST_CASE("Near pairs: the adaptive rule converges for the stern-counter self pair", "[bem][history]") {
  const S175Panels& s = s175_160();
  const Index i = stern_counter_panel(s.panels);
  REQUIRE(s.panels.normals(i, 2) < -0.7);  // the flared panel facing down (−0.730; −0.83 on the older zip)
  REQUIRE(s.panels.collocation(i, 0) < -80.0);
  const auto coefficients = [&](bool adaptive, double resolution) {
    bem::HistoryOptions o;
    o.dt = 0.3;
    o.steps = 5;
    o.near_adaptive = adaptive;
    o.near_resolution = resolution;
    bem::ConvolutionHistory h(s.panels, o);
    Eigen::MatrixXd c(2, 5);
    for (int lag = 1; lag <= 5; ++lag) {
      c(0, lag - 1) = h.normal(lag)(i, i);
      c(1, lag - 1) = h.potential(lag)(i, i);
    }
    return c;
  };
  const Eigen::MatrixXd reference = coefficients(true, 0.1);
  const Eigen::MatrixXd fine = coefficients(true, 0.5);
  const Eigen::MatrixXd centroid = coefficients(false, 0.5);
  for (int k = 0; k < 2; ++k) {
    const double scale = reference.row(k).cwiseAbs().maxCoeff();
    INFO("row " << k << " reference " << reference.row(k) << ", default " << fine.row(k) << ", centroid "
                << centroid.row(k));
    // Measured: within 1e-3 of the row's largest value at lags 1–5 (resolution 0.5 against 0.1).
    CHECK((fine.row(k) - reference.row(k)).cwiseAbs().maxCoeff() < 1e-2 * scale);
    // The centroid point is off by more than the coefficient itself (C_n at lag 1: 11.0 against 0.67 on
    // the older zip, 7.71 against 0.466 since 2026-12-14).
    CHECK((centroid.row(k) - reference.row(k)).cwiseAbs().maxCoeff() > 0.5 * scale);
  }
}
