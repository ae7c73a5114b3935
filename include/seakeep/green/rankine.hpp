// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Rankine influence of a flat, constant-strength source panel (triangle or quadrilateral):
///   potential  S(p)  = ∫_panel 1/|p − q| dS_q,
///   gradient   ∇_p S,
///   solid angle ψ(p) = ∫_panel ∂/∂n_q (1/|p − q|) dS_q = ∫ n·(p − q)/|p − q|³ dS_q
///   (the normal-derivative / double-layer influence; n·∇_p S = −ψ off the panel),
/// and the same for the image source in z = 0 (1/r' with q reflected to (qx, qy, −qz)).
///
/// Near field: the exact flat-panel formulas of Hess & Smith (1964) in Newman's (1986) form,
///   S = Σ_i d_i L_i − z ψ,  ∇S = −Σ_i L_i m_i − ψ n,
///   L_i = ln[(r_i + r_{i+1} + s_i)/(r_i + r_{i+1} − s_i)], m_i the outward in-plane normal of edge i,
///   d_i = (v_i − p)·m_i, s_i the edge length, r_i = |p − v_i|, z = (p − c)·n;
///   ψ by van Oosterom & Strackee (1983) on the triangles of a fan (atan2 form, exact to rounding).
/// Far field (|p − c| > far_field_ratio·D, D the largest centroid-to-corner distance): Radon's
/// 7-point degree-5 rule on each fan triangle, i.e. the multipole expansion about the centroid
/// exact through order 5, whose relative error ≤ (D/ρ)^6 ≈ 2e-11 at ρ = 60 D (tested ≤ 1e-10).
///
/// Corners are ordered counter-clockwise seen from the side n points to (n = normalised
/// (v2 − v0) × (v3 − v1) for a quad, (v1 − v0) × (v2 − v0) for a triangle); a slightly non-planar
/// quad is projected on its mean plane through the centroid. On the panel plane (|z| ≤ 1e-12 D),
/// ψ is returned as 0, the principal value; the one-sided limits from the side n points to / from
/// the other side are ψ = ±2π (`solid_angle_jump`) inside the panel, so ∇S·n → ∓2π there: this is
/// the self-influence jump term that the BEM adds for the side the fluid is on.
#include <cmath>

#include <seakeep/core/constants.hpp>
#include <seakeep/core/types.hpp>

namespace seakeep::green {

/// Influence of one panel at one field point (see file comment for definitions).
struct RankineInfluence {
  double potential = 0.0;          ///< ∫ 1/r dS [m]
  Vec3 gradient = Vec3::Zero();    ///< ∇_p ∫ 1/r dS [-]
  double solid_angle = 0.0;        ///< ∫ ∂(1/r)/∂n_q dS [sr], principal value on the panel
};

/// |jump| of the solid angle (and of ∇S·n) across the panel, inside it: 2π.
inline constexpr double solid_angle_jump = 2.0 * seakeep::pi;

/// Beyond this multiple of the panel radius D the 7-point-per-triangle far-field rule is used.
inline constexpr double far_field_ratio = 60.0;

namespace detail {

/// Panel plane data: centroid, unit normal, area, radius D, projected corners.
struct PanelFrame {
  Vec3 centroid;
  Vec3 normal;
  double area;
  double radius;
  Vec3 corner[4];
  int n;
};

inline PanelFrame panel_frame(const Vec3* corners, int n) noexcept {
  PanelFrame f;
  f.n = n;
  Vec3 cross = n == 4 ? Vec3((corners[2] - corners[0]).cross(corners[3] - corners[1]))
                      : Vec3((corners[1] - corners[0]).cross(corners[2] - corners[0]));
  const double cross_norm = cross.norm();
  f.normal = cross / cross_norm;
  f.area = 0.5 * cross_norm;  // exact for a planar quad and a triangle
  // Area centroid (fan of triangles from corner 0).
  Vec3 mean = Vec3::Zero();
  for (int i = 0; i < n; ++i) mean += corners[i];
  mean /= n;
  if (n == 3) {
    f.centroid = mean;
  } else {
    const double a1 = 0.5 * (corners[1] - corners[0]).cross(corners[2] - corners[0]).dot(f.normal);
    const double a2 = 0.5 * (corners[2] - corners[0]).cross(corners[3] - corners[0]).dot(f.normal);
    f.centroid = (a1 * (corners[0] + corners[1] + corners[2]) + a2 * (corners[0] + corners[2] + corners[3])) /
                 (3.0 * (a1 + a2));
  }
  // Project on the mean plane through the mean of the corners (a no-op for planar panels).
  double radius2 = 0.0;
  for (int i = 0; i < n; ++i) {
    f.corner[i] = corners[i] - (corners[i] - mean).dot(f.normal) * f.normal;
    radius2 = std::fmax(radius2, (f.corner[i] - f.centroid).squaredNorm());
  }
  f.centroid -= (f.centroid - mean).dot(f.normal) * f.normal;
  f.radius = std::sqrt(radius2);
  return f;
}

/// Solid angle of triangle (a, b, c) seen from the origin, van Oosterom & Strackee (1983), with the
/// sign of ψ = ∫ n·(p−q)/r³ dS for p at the origin (positive on the side the CCW normal points to).
inline double triangle_solid_angle(const Vec3& a, const Vec3& b, const Vec3& c) noexcept {
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double numerator = a.dot(b.cross(c));
  const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return -2.0 * std::atan2(numerator, denominator);
}

inline RankineInfluence panel_exact(const PanelFrame& f, const Vec3& p) noexcept {
  RankineInfluence out;
  const double z = (p - f.centroid).dot(f.normal);
  const bool on_plane = std::fabs(z) <= 1e-12 * f.radius;
  double psi = 0.0;
  Vec3 rel[4] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  double r[4] = {0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < f.n; ++i) {
    rel[i] = f.corner[i] - p;
    r[i] = rel[i].norm();
  }
  if (!on_plane) {
    psi = triangle_solid_angle(rel[0], rel[1], rel[2]);
    if (f.n == 4) psi += triangle_solid_angle(rel[0], rel[2], rel[3]);
  }
  double potential = 0.0;
  Vec3 grad = Vec3::Zero();
  for (int i = 0; i < f.n; ++i) {
    const int j = (i + 1) % f.n;
    const Vec3 edge = f.corner[j] - f.corner[i];
    const double s = edge.norm();
    if (s == 0.0) continue;  // degenerate (collapsed) edge
    const Vec3 m = edge.cross(f.normal) / s;  // outward in-plane normal for CCW corners
    const double d = rel[i].dot(m);
    const double sum_r = r[i] + r[j];
    const double gap = sum_r - s;  // > 0 unless p lies on the edge segment
    if (gap <= 0.0) continue;      // on the edge: d·L → 0; the gradient is log-singular there
    const double L = std::log1p(2.0 * s / gap);
    potential += d * L;
    grad -= L * m;
  }
  potential -= z * psi;
  grad -= psi * f.normal;
  out.potential = potential;
  out.gradient = grad;
  out.solid_angle = psi;
  return out;
}

/// Radon's degree-5 rule on a triangle: barycentric points and weights (sum of weights = 1).
inline RankineInfluence panel_far(const PanelFrame& f, const Vec3& p) noexcept {
  // a = (6 − √15)/21, b = (9 + 2√15)/21, c = (6 + √15)/21, d = (9 − 2√15)/21;
  // weights 9/40 (centroid), (155 − √15)/1200 (a-points), (155 + √15)/1200 (c-points).
  constexpr double a = 0.101286507323456338800987361915123;
  constexpr double b = 0.797426985353087322398025276169754;
  constexpr double c = 0.470142064105115089770441209513447;
  constexpr double d = 0.059715871789769820459117580973106;
  constexpr double w0 = 0.225;
  constexpr double wa = 0.125939180544827152595683945500181;
  constexpr double wc = 0.132394152788506180737649387833152;
  constexpr double bary[7][3] = {{1.0 / 3, 1.0 / 3, 1.0 / 3}, {a, a, b}, {a, b, a}, {b, a, a},
                                 {c, c, d}, {c, d, c}, {d, c, c}};
  constexpr double weight[7] = {w0, wa, wa, wa, wc, wc, wc};
  RankineInfluence out;
  const int triangles = f.n - 2;
  for (int t = 0; t < triangles; ++t) {
    const Vec3& v0 = f.corner[0];
    const Vec3& v1 = f.corner[t + 1];
    const Vec3& v2 = f.corner[t + 2];
    const double area = 0.5 * (v1 - v0).cross(v2 - v0).dot(f.normal);
    for (int q = 0; q < 7; ++q) {
      const Vec3 point = bary[q][0] * v0 + bary[q][1] * v1 + bary[q][2] * v2;
      const Vec3 diff = p - point;
      const double inv_r = 1.0 / diff.norm();
      const double w = area * weight[q];
      const double w_inv_r3 = w * inv_r * inv_r * inv_r;
      out.potential += w * inv_r;
      out.gradient -= w_inv_r3 * diff;
      out.solid_angle += w_inv_r3 * diff.dot(f.normal);
    }
  }
  return out;
}

inline RankineInfluence panel_influence(const PanelFrame& f, const Vec3& p) noexcept {
  if ((p - f.centroid).squaredNorm() > far_field_ratio * far_field_ratio * f.radius * f.radius) {
    return panel_far(f, p);
  }
  return panel_exact(f, p);
}

}  // namespace detail

/// One source panel with its plane data (centroid, normal, radius, projected corners) formed once:
/// for many field points against the same panel (the influence matrix's columns, the carried
/// Rankine potential), where forming them per pair cost as much as a far-field evaluation. Its
/// values are those of rankine_panel, rankine_panel_image and rankine_panel_self, bit for bit
/// (those are defined through it).
class RankinePanel {
 public:
  /// The panel with 3 or 4 corners (CCW about the normal; see the file comment).
  RankinePanel(const Vec3* corners, int n_corners) noexcept : frame_(detail::panel_frame(corners, n_corners)) {}
  /// Influence at p (see the file comment).
  RankineInfluence influence(const Vec3& p) const noexcept { return detail::panel_influence(frame_, p); }
  /// Influence at p of the image panel in z = 0 (source at q' = (qx, qy, −qz)): ∫ 1/|p − q'| dS_q,
  /// its gradient in p, and ∫ ∂/∂n_q (1/|p − q'|) dS_q (normal n of the original panel).
  RankineInfluence image_influence(const Vec3& p) const noexcept {
    RankineInfluence out = detail::panel_influence(frame_, Vec3(p.x(), p.y(), -p.z()));
    out.gradient.z() = -out.gradient.z();
    return out;
  }
  /// Self-influence at the panel's own centroid (see rankine_panel_self).
  RankineInfluence self_influence() const noexcept { return detail::panel_exact(frame_, frame_.centroid); }
  /// The area centroid (the collocation point of self_influence).
  const Vec3& centroid() const noexcept { return frame_.centroid; }

 private:
  detail::PanelFrame frame_;
};

/// Influence at p of the panel with the given 3 or 4 corners (CCW about the normal; see file comment).
inline RankineInfluence rankine_panel(const Vec3* corners, int n_corners, const Vec3& p) noexcept {
  return RankinePanel(corners, n_corners).influence(p);
}

/// Influence at p of the image panel in z = 0 (source at q' = (qx, qy, −qz)): ∫ 1/|p − q'| dS_q,
/// its gradient in p, and ∫ ∂/∂n_q (1/|p − q'|) dS_q (normal n of the original panel).
inline RankineInfluence rankine_panel_image(const Vec3* corners, int n_corners, const Vec3& p) noexcept {
  return RankinePanel(corners, n_corners).image_influence(p);
}

/// Self-influence at the panel's own centroid: the potential (finite), the principal-value
/// gradient (in-plane part; normal part 0) and ψ = 0; add ∓solid_angle_jump·n to the gradient
/// (±solid_angle_jump to ψ) for the limit from the side n points to (+) or the other side (−).
inline RankineInfluence rankine_panel_self(const Vec3* corners, int n_corners) noexcept {
  return RankinePanel(corners, n_corners).self_influence();
}

/// Area centroid of the panel (the collocation point rankine_panel_self uses).
inline Vec3 panel_centroid(const Vec3* corners, int n_corners) noexcept {
  return RankinePanel(corners, n_corners).centroid();
}

}  // namespace seakeep::green
