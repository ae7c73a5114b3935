// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Analytic hull surfaces: the Wigley hulls and the validation bodies.
#include <cstdint>
#include <vector>

#include <seakeep/geometry/hull_surface.hpp>

namespace seakeep::geometry {

/// A hull described section by section: subclasses give a point of the section at station u for a
/// raw parameter s ∈ [0,1] (keel → deck edge); this class maps v to a girth measure (arc length
/// plus a share `turning_weight` for the turning of the section, sampled with `girth_samples`
/// chords) so that uniform v gives even panels with more of them round the bilge.
/// point() keeps, per thread, the girth measure of the last station it sampled (the same values:
/// it depends on u alone), so section_point must be a pure function of (u, s) for the object's life.
class SectionHull : public HullSurface {
 public:
  [[nodiscard]] Vec3 point(double u, double v) const final;
  /// Point of the section at station u and raw section parameter s.
  [[nodiscard]] virtual Vec3 section_point(double u, double s) const = 0;

 protected:
  /// Gives the hull its own key in point()'s per-thread cache (copies share it: the same sections).
  SectionHull() noexcept;
  /// The girth measure m at the girth_samples + 1 samples of the section at u (empty: no length).
  [[nodiscard]] std::vector<double> girth_measure(double u) const;

  /// Number of chords over s ∈ [0, 1] that sample the girth measure at each point() call.
  int girth_samples = 96;
  /// Weight λ of the curvature term in the girth measure m = ℓ/G + λ K/K_G (ℓ arc length, G girth,
  /// K = ∫ κ^(1/3) ds, K_G its total); 0: v proportional to arc length.
  double turning_weight = 2.0;

 private:
  std::uint64_t girth_cache_key_;  ///< never reused: a hull made at a freed one's address misses the cache
};

/// The Wigley hull of Singh & Sen (2007) eq. (22) (METHOD.md §9):
/// y/(B/2) = (1−X)(1−Z)(1+0.2X) + Z(1−Z⁴)(1−X)⁴, X = (2x/L)², Z = (z/T)², for −T ≤ z ≤ 0,
/// wall-sided above z = 0 (the waterline offsets) up to the deck at z = D − T.
/// Defaults L 100 m, B 10 m, T 6.25 m, D 12.194 m (the paper's Table 1).
class WigleyHull final : public SectionHull {
 public:
  /// The hull of particulars `p`; ParameterError unless L, B, T > 0 and D ≥ T.
  explicit WigleyHull(HullParticulars p = {100.0, 10.0, 6.25, 12.194});
  /// Half-breadth at (x, z) [m], eq. (22) below z = 0, the waterline value above.
  [[nodiscard]] double half_breadth(double x, double z) const;
  [[nodiscard]] Vec3 section_point(double u, double s) const override;
  [[nodiscard]] HullParticulars particulars() const override { return p_; }
  [[nodiscard]] std::string name() const override { return "wigley (Singh & Sen 2007, eq. 22)"; }

 private:
  HullParticulars p_;
};

/// The classic parabolic Wigley hull y = (B/2)(1 − ξ²)(1 − ζ²), ξ = 2x/L, ζ = z/T (Wigley 1926;
/// the ITTC Wigley model), wall-sided above z = 0 up to the deck at z = D − T.
class ParabolicWigleyHull final : public SectionHull {
 public:
  /// The hull of particulars `p` (default as WigleyHull); ParameterError unless L, B, T > 0 and D ≥ T.
  explicit ParabolicWigleyHull(HullParticulars p = {100.0, 10.0, 6.25, 12.194});
  /// Half-breadth at (x, z) [m], hull frame: (B/2)(1 − ξ²)(1 − ζ²) below z = 0, the waterline value
  /// above, 0 beyond |x| = L/2.
  [[nodiscard]] double half_breadth(double x, double z) const;
  [[nodiscard]] Vec3 section_point(double u, double s) const override;
  [[nodiscard]] HullParticulars particulars() const override { return p_; }
  [[nodiscard]] std::string name() const override { return "wigley-parabolic (y = B/2 (1-xi^2)(1-zeta^2))"; }

 private:
  HullParticulars p_;
};

/// A floating hemisphere of radius a with its centre on z = 0, continued above z = 0 as a vertical
/// cylinder of the same radius up to z = freeboard (so that it can heave and be cut by waves).
/// u is the azimuth around the y ≥ 0 half from the −x meridian to the +x meridian; v is meridian
/// arc length from the bottom pole.
class Hemisphere final : public HullSurface {
 public:
  /// How (u, v) cover the surface.
  enum class Parametrisation {
    meridians,  ///< u: azimuth, v: meridian arc from the bottom pole (pole triangles at the keel)
    sections,   ///< u: x with cosine spacing, v: girth of the circular section (poles at the ends)
  };
  explicit Hemisphere(double radius, double freeboard = -1.0,
                      Parametrisation parametrisation = Parametrisation::meridians);  ///< freeboard < 0: = radius
  [[nodiscard]] Vec3 point(double u, double v) const override;
  [[nodiscard]] HullParticulars particulars() const override;
  [[nodiscard]] std::string name() const override;
  /// Radius a [m].
  [[nodiscard]] double radius() const { return a_; }

 private:
  double a_;
  double freeboard_;
  Parametrisation parametrisation_;
};

/// A truncated vertical circular cylinder of radius R and draft T with a flat bottom, up to
/// z = freeboard; v is meridian arc length from the bottom centre.
class TruncatedCylinder final : public HullSurface {
 public:
  TruncatedCylinder(double radius, double draft, double freeboard = -1.0);  ///< < 0: = draft
  [[nodiscard]] Vec3 point(double u, double v) const override;
  [[nodiscard]] std::vector<double> knuckles(double u) const override;
  [[nodiscard]] HullParticulars particulars() const override;
  [[nodiscard]] std::string name() const override;

 private:
  double r_;
  double t_;
  double freeboard_;
};

}  // namespace seakeep::geometry
