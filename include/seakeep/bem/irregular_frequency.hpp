// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Removal of the interior (irregular-frequency) ring from a radiation impulse response.
///
/// A source formulation on the body alone has spurious solutions at the eigenfrequencies of the
/// interior sloshing problem (John 1950; rankine_system.hpp, LidOptions). In the time domain the
/// discretised interior mode is a pole of the memory recursion close to the unit circle: the
/// impulse excites it at t = 0 and it then rings for the whole record, without radiation damping
/// (measured on the hemisphere: ka ≈ 2.6, amplitude 0.035, 0.025, 0.017, 0.011 K33(0) on 144,
/// 256, 576, 1024 panels, slowly growing; tests/bem/test_irregular_frequency.cpp). Its transform
/// spoils A(ω), B(ω) in a band around the ring (B33 off by 16 % of its peak at ka 2.5 on 576
/// panels) while the rest of K(t) is the physical response.
///
/// The treatment here is a post-processing of K(t) with a measured error: the late part of the
/// record, where the physical response has decayed, is fitted by one exponentially modulated
/// sinusoid e^{γt}(c cos ωt + d sin ωt) (periodogram peak, then least squares in c, d with a
/// golden-section refinement of ω and γ); when that one mode explains most of the late record and
/// is (nearly) undamped — which the physical response, damped by radiation, never is — it is a free
/// mode of the discrete recursion, present with the same amplitude and phase since t = 0, and is
/// subtracted from the whole record. The physical tail of a damped response is left alone (for
/// the hemisphere in surge no mode passes the test). Measured effect: tests/bem/
/// test_irregular_frequency.cpp, tests/bem/test_hemisphere_range.cpp and docs/validation.md.
///
/// What it does not do: the spurious pole also contributes c/(iω − s) to the discrete transfer
/// function far from the ring, which a forced harmonic run of the same discrete system keeps
/// (measured on 64 panels at ka 0.8: forced B33 0.293, impulse response 0.293 as computed and 0.302
/// with the ring removed; A33 0.488, 0.474 and 0.490). That term is discretisation error of the
/// same order as the ring's amplitude and vanishes with it as the mesh is refined; removing it
/// changes the error off the ring by that much (tests/bem/test_hemisphere_range.cpp shows the whole
/// range within 3 % at 1024 panels).
#include <vector>

#include <seakeep/bem/radiation.hpp>

namespace seakeep::bem {

/// When a late-record oscillation counts as an interior ring.
struct RingRemovalOptions {
  /// The fit window is [window_start × T, T] of a record of length T (the physical response must
  /// have decayed there; the window must hold several ring periods).
  double window_start = 0.5;
  /// The share of the window's energy Σ K² that the fitted mode must explain (measured: 0.95–0.99
  /// for the hemisphere's heave ring, ≤ 0.56 for the physical tails of heave and surge).
  double min_explained = 0.8;
  /// The least growth γ L over the window's length L: rings are undamped or growing (measured
  /// +0.10 … +0.16), physical tails decay (≤ −0.3 in the hemisphere's surge).
  double min_growth = -0.25;
  /// Entries whose late window has an rms below this fraction of max |K_ij| are not examined.
  double min_window_rms = 1e-4;
};

/// What was found in one entry K_ij (i, j = 0..5) of an impulse response.
struct InteriorRing {
  int i = 0;                 ///< row of the entry: the force mode, 0..5
  int j = 0;                 ///< column of the entry: the forced (velocity) mode, 0..5
  double omega = 0.0;        ///< ring frequency [rad/s]
  double growth = 0.0;       ///< γ [1/s] (positive: growing)
  double amplitude = 0.0;    ///< √(c² + d²) at t = 0, relative to max_t |K_ij(t)|
  double explained = 0.0;    ///< share of the window's energy the mode explains
  bool removed = false;      ///< whether it passed the tests and was subtracted
};

/// Examines every forced entry K_ij of `irf` (but those below 1e-6 of max |K|, zero by symmetry up
/// to round-off) and subtracts the rings that pass the tests in
/// `options`; returns what was found in each examined entry (removed or not).
std::vector<InteriorRing> remove_interior_rings(RadiationIrf& irf, const RingRemovalOptions& options = {});

}  // namespace seakeep::bem
