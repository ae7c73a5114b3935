// SPDX-License-Identifier: Apache-2.0
#include <seakeep/geometry/hulls.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <vector>

#include <seakeep/core/constants.hpp>
#include <seakeep/core/error.hpp>

namespace seakeep::geometry {

namespace {
void verify_particulars(const HullParticulars& p, const char* hull) {
  SEAKEEP_VERIFY(p.length > 0 && p.beam > 0 && p.draft > 0 && p.depth >= p.draft,
                 "{}: need length > 0, beam > 0, draft > 0 and depth >= draft; got L={} B={} T={} D={}",
                 hull, p.length, p.beam, p.draft, p.depth);
}
}  // namespace

namespace {
std::atomic<std::uint64_t> next_girth_cache_key{1};

/// One thread's girth measure of the last station sampled: the hull's key, its sampling, u, and
/// the measure at the samples (empty: a section of no length).
struct GirthCache {
  std::uint64_t key = 0;
  int samples = 0;
  double weight = 0.0;
  double u = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> measure;
};
}  // namespace

SectionHull::SectionHull() noexcept : girth_cache_key_(next_girth_cache_key.fetch_add(1)) {}

Vec3 SectionHull::point(double u, double v) const {
  u = std::clamp(u, 0.0, 1.0);
  v = std::clamp(v, 0.0, 1.0);
  if (v == 0.0 || v == 1.0) return section_point(u, v);
  // v is the fraction of a girth measure m = ℓ/G + λ K/K_G, with ℓ the arc length, G the girth,
  // K = ∫ κ^(1/3) ds (κ the section's curvature) and K_G its total: the κ^(1/3) density
  // equidistributes the chord (area) error of the polygon inscribed in a curve, the length term
  // keeps flat parts resolved. Uniform v then puts more nodes round the bilge. The measure depends
  // on u alone: kept per thread for the last station (the mesher asks for many v at one u).
  const int n = girth_samples;
  thread_local GirthCache cache;
  if (cache.key != girth_cache_key_ || cache.samples != n || cache.weight != turning_weight || !(cache.u == u)) {
    cache.measure = girth_measure(u);
    cache.key = girth_cache_key_;
    cache.samples = n;
    cache.weight = turning_weight;
    cache.u = u;
  }
  const std::vector<double>& measure = cache.measure;
  if (measure.empty()) return section_point(u, v);
  const double target = v * measure.back();
  const auto it = std::lower_bound(measure.begin(), measure.end(), target);
  const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - measure.begin()));
  const double m0 = measure[i - 1];
  const double m1 = measure[i];
  const double frac = m1 > m0 ? (target - m0) / (m1 - m0) : 0.0;
  const double s = (static_cast<double>(i) - 1.0 + frac) / n;
  return section_point(u, s);
}

std::vector<double> SectionHull::girth_measure(double u) const {
  const int n = girth_samples;
  std::vector<Vec3> p(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) p[static_cast<std::size_t>(i)] = section_point(u, static_cast<double>(i) / n);
  std::vector<double> chord(p.size(), 0.0);
  for (std::size_t i = 1; i < p.size(); ++i) chord[i] = (p[i] - p[i - 1]).norm();
  std::vector<double> length(p.size(), 0.0);
  std::vector<double> bending(p.size(), 0.0);
  for (std::size_t i = 1; i < p.size(); ++i) {
    length[i] = length[i - 1] + chord[i];
    // Curvature at the chord's middle from the turning angles at its two ends.
    double kappa = 0.0;
    int count = 0;
    for (std::size_t j : {i - 1, i}) {
      if (j == 0 || j + 1 >= p.size()) continue;
      const Vec3 a = p[j] - p[j - 1];
      const Vec3 b = p[j + 1] - p[j];
      const double c = a.norm() * b.norm();
      if (c <= 0.0) continue;
      const double angle = std::acos(std::clamp(a.dot(b) / c, -1.0, 1.0));
      kappa += angle / (0.5 * (a.norm() + b.norm()));
      ++count;
    }
    if (count > 0) kappa /= count;
    bending[i] = bending[i - 1] + std::cbrt(kappa) * chord[i];
  }
  const double girth = length.back();
  if (!(girth > 0.0)) return {};
  std::vector<double> measure(p.size());
  const double total_bending = bending.back();
  for (std::size_t i = 0; i < p.size(); ++i) {
    measure[i] = length[i] / girth + (total_bending > 0.0 ? turning_weight * bending[i] / total_bending : 0.0);
  }
  return measure;
}

WigleyHull::WigleyHull(HullParticulars p) : p_(p) { verify_particulars(p_, "wigley"); }

double WigleyHull::half_breadth(double x, double z) const {
  const double xi = 2.0 * x / p_.length;
  const double X = xi * xi;
  if (X >= 1.0) return 0.0;
  const double zeta = std::min(z, 0.0) / p_.draft;
  const double Z = std::min(zeta * zeta, 1.0);
  const double Z4 = Z * Z * Z * Z;
  const double one_x = 1.0 - X;
  return 0.5 * p_.beam *
         (one_x * (1.0 - Z) * (1.0 + 0.2 * X) + Z * (1.0 - Z4) * one_x * one_x * one_x * one_x);
}

Vec3 WigleyHull::section_point(double u, double s) const {
  const double x = p_.length * (u - 0.5);
  const double z = -p_.draft + s * p_.depth;
  return {x, half_breadth(x, z), z};
}

ParabolicWigleyHull::ParabolicWigleyHull(HullParticulars p) : p_(p) {
  verify_particulars(p_, "wigley-parabolic");
}

double ParabolicWigleyHull::half_breadth(double x, double z) const {
  const double xi = 2.0 * x / p_.length;
  const double zeta = std::min(z, 0.0) / p_.draft;
  return 0.5 * p_.beam * std::max(0.0, 1.0 - xi * xi) * std::max(0.0, 1.0 - zeta * zeta);
}

Vec3 ParabolicWigleyHull::section_point(double u, double s) const {
  const double x = p_.length * (u - 0.5);
  const double z = -p_.draft + s * p_.depth;
  return {x, half_breadth(x, z), z};
}

Hemisphere::Hemisphere(double radius, double freeboard, Parametrisation parametrisation)
    : a_(radius), freeboard_(freeboard < 0.0 ? radius : freeboard), parametrisation_(parametrisation) {
  SEAKEEP_VERIFY(std::isfinite(radius) && radius > 0.0,
                 "hemisphere: radius must be a positive length in metres, got {}", radius);
  SEAKEEP_VERIFY(std::isfinite(freeboard_), "hemisphere: freeboard must be finite, got {}", freeboard);
}

Vec3 Hemisphere::point(double u, double v) const {
  if (parametrisation_ == Parametrisation::sections) {
    // Section at x = −a cos(πu): a half circle of radius ρ = √(a² − x²) below z = 0, then the
    // vertical wall; v is the fraction of that section's girth (ρπ/2 + freeboard).
    const double angle = pi * std::clamp(u, 0.0, 1.0);
    const double x = -a_ * std::cos(angle);
    const double rho = a_ * std::sin(angle);
    const double arc = 0.5 * pi * rho;
    const double s = std::clamp(v, 0.0, 1.0) * (arc + freeboard_);
    if (s < arc && rho > 0.0) {
      const double phi = s / rho;  // from the keel
      return {x, rho * std::sin(phi), -rho * std::cos(phi)};
    }
    return {x, rho, std::max(0.0, s - arc)};
  }
  const double azimuth = pi * std::clamp(u, 0.0, 1.0);
  const double arc = 0.5 * pi * a_;
  const double s = std::clamp(v, 0.0, 1.0) * (arc + freeboard_);
  double rho = a_;
  double z = 0.0;
  if (s < arc) {
    const double polar = s / a_;  // angle from the bottom pole
    rho = a_ * std::sin(polar);
    z = -a_ * std::cos(polar);
  } else {
    z = s - arc;
  }
  return {-rho * std::cos(azimuth), rho * std::sin(azimuth), z};
}

HullParticulars Hemisphere::particulars() const { return {2.0 * a_, 2.0 * a_, a_, a_ + freeboard_}; }

std::string Hemisphere::name() const { return fmt::format("hemisphere:radius={}", a_); }

TruncatedCylinder::TruncatedCylinder(double radius, double draft, double freeboard)
    : r_(radius), t_(draft), freeboard_(freeboard < 0.0 ? draft : freeboard) {
  SEAKEEP_VERIFY(std::isfinite(radius) && radius > 0.0,
                 "cylinder: radius must be a positive length in metres, got {}", radius);
  SEAKEEP_VERIFY(std::isfinite(draft) && draft > 0.0,
                 "cylinder: draft must be a positive length in metres, got {}", draft);
}

Vec3 TruncatedCylinder::point(double u, double v) const {
  const double azimuth = pi * std::clamp(u, 0.0, 1.0);
  const double s = std::clamp(v, 0.0, 1.0) * (r_ + t_ + freeboard_);
  const double rho = std::min(s, r_);
  const double z = s <= r_ ? -t_ : -t_ + (s - r_);
  return {-rho * std::cos(azimuth), rho * std::sin(azimuth), z};
}

std::vector<double> TruncatedCylinder::knuckles(double /*u*/) const {
  return {r_ / (r_ + t_ + freeboard_)};  // the bottom edge
}

HullParticulars TruncatedCylinder::particulars() const {
  return {2.0 * r_, 2.0 * r_, t_, t_ + freeboard_};
}

std::string TruncatedCylinder::name() const {
  return fmt::format("cylinder:radius={},draft={}", r_, t_);
}

}  // namespace seakeep::geometry
