// SPDX-License-Identifier: Apache-2.0
#include <seakeep/waves/linear_field.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

#include "check.hpp"

#if defined(SEAKEEP_WAVES_MVEC)
#include <immintrin.h>
// glibc's vector math library (libmvec, x86_64 vector ABI, AVX2 variants): cos, sin and exp of four
// doubles, within 4 ulp (the glibc manual's bound for its vector functions).
extern "C" {
__attribute__((target("avx2"))) __m256d _ZGVdN4v_cos(__m256d);
__attribute__((target("avx2"))) __m256d _ZGVdN4v_sin(__m256d);
__attribute__((target("avx2"))) __m256d _ZGVdN4v_exp(__m256d);
}
#endif

namespace seakeep::waves::detail {

namespace {

#if defined(SEAKEEP_WAVES_MVEC)
bool cpu_has_avx2() noexcept {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") != 0;
}
const bool avx2 = cpu_has_avx2();

/// θ_i = k_i s − ω_i t + ε_i (the scalar expression, the same IEEE operations), then cos θ_i and,
/// with sin_out, sin θ_i, four at a time over n (a multiple of 4) padded components.
__attribute__((target("avx2"))) void phases_avx2(const double* k, const double* omega, const double* phase,
                                                 std::size_t n, double s, double t, double* cos_out,
                                                 double* sin_out) noexcept {
  const __m256d vs = _mm256_set1_pd(s), vt = _mm256_set1_pd(t);
  for (std::size_t i = 0; i < n; i += 4) {
    const __m256d theta = _mm256_add_pd(
        _mm256_sub_pd(_mm256_mul_pd(_mm256_loadu_pd(k + i), vs), _mm256_mul_pd(_mm256_loadu_pd(omega + i), vt)),
        _mm256_loadu_pd(phase + i));
    _mm256_storeu_pd(cos_out + i, _ZGVdN4v_cos(theta));
    if (sin_out != nullptr) _mm256_storeu_pd(sin_out + i, _ZGVdN4v_sin(theta));
  }
}

/// e^{f k_i z} for n (a multiple of 4) components.
__attribute__((target("avx2"))) void exponentials_avx2(const double* k, std::size_t n, double f, double* out) noexcept {
  const __m256d vf = _mm256_set1_pd(f);
  for (std::size_t i = 0; i < n; i += 4) _mm256_storeu_pd(out + i, _ZGVdN4v_exp(_mm256_mul_pd(_mm256_loadu_pd(k + i), vf)));
}
#endif

}  // namespace

void LinearField::phases(std::size_t first, std::size_t n, double s, double t, double* cos_out,
                         double* sin_out) const noexcept {
#if defined(SEAKEEP_WAVES_MVEC)
  if (vector_) {
    phases_avx2(k_.data() + first, omega_.data() + first, phase_.data() + first, (n + 3) / 4 * 4, s, t, cos_out,
                sin_out);
    return;
  }
#endif
  for (std::size_t i = 0; i < n; ++i) {
    const double theta = k_[first + i] * s - omega_[first + i] * t + phase_[first + i];
    cos_out[i] = std::cos(theta);
    if (sin_out != nullptr) sin_out[i] = std::sin(theta);
  }
}

void LinearField::exponentials(std::size_t first, std::size_t n, double f, double* out) const noexcept {
#if defined(SEAKEEP_WAVES_MVEC)
  if (vector_) {
    exponentials_avx2(k_.data() + first, (n + 3) / 4 * 4, f, out);
    return;
  }
#endif
  for (std::size_t i = 0; i < n; ++i) out[i] = std::exp(k_[first + i] * f);
}

LinearField::LinearField(std::vector<WaveComponent> components, const LinearWaveOptions& options)
    : components_(std::move(components)), options_(options) {
  constexpr std::string_view owner = "linear wave";
  require_finite(owner, "heading", options.heading, "rad");
  require_depth(owner, options.depth);
  require_positive(owner, "gravity", options.gravity, "m/s^2");
  require_positive(owner, "density", options.density, "kg/m^3");
  SEAKEEP_VERIFY(options.stretching == Stretching::wheeler ||
                     options.stretching == Stretching::linear_extrapolation ||
                     options.stretching == Stretching::none,
                 "{}: unknown stretching value {}; valid: wheeler, linear_extrapolation, none", owner,
                 static_cast<int>(options.stretching));
  deep_ = std::isinf(options.depth);
  cos_heading_ = std::cos(options.heading);
  sin_heading_ = std::sin(options.heading);
  const double g = options.gravity;
  terms_.reserve(components_.size());
  for (const WaveComponent& c : components_) {
    require_non_negative(owner, "component amplitude", c.amplitude, "m");
    require_positive(owner, "component angular frequency", c.angular_frequency, "rad/s");
    require_positive(owner, "component wavenumber", c.wavenumber, "rad/m");
    require_finite(owner, "component phase", c.phase, "rad");
    Term t;
    t.amplitude = c.amplitude;
    t.a_phi = c.amplitude * g / c.angular_frequency;
    t.a_u = c.amplitude * g * c.wavenumber / c.angular_frequency;
    t.a_acc = c.amplitude * g * c.wavenumber;
    t.a_g = c.amplitude * g;
    if (!deep_) {
      t.inv_norm = 1.0 / (1.0 + std::exp(-2.0 * c.wavenumber * options.depth));
    }
    terms_.push_back(t);
    k_.push_back(c.wavenumber);
    omega_.push_back(c.angular_frequency);
    phase_.push_back(c.phase);
  }
  // k, ω, ε padded to a multiple of four with k = ω = ε = 0 (their cosines and exponentials are
  // computed and never used).
  const std::size_t padded = (terms_.size() + 3) / 4 * 4;
  k_.resize(padded, 0.0);
  omega_.resize(padded, 0.0);
  phase_.resize(padded, 0.0);
#if defined(SEAKEEP_WAVES_MVEC)
  vector_ = avx2 && terms_.size() >= 4;
#endif
}

double LinearField::elevation_at(double s, double t, double* cos_buf, double* sin_buf) const noexcept {
  double eta = 0.0;
  for (std::size_t first = 0; first < terms_.size(); first += block) {
    const std::size_t n = std::min(block, terms_.size() - first);
    phases(first, n, s, t, cos_buf, sin_buf);
    for (std::size_t i = 0; i < n; ++i) eta += terms_[first + i].amplitude * cos_buf[i];
  }
  return eta;
}

double LinearField::elevation(double x, double y, double t) const noexcept {
  double cos_buf[block];
  return elevation_at(x * cos_heading_ + y * sin_heading_, t, cos_buf, nullptr);
}

WaveState LinearField::evaluate(const Vec3& x, double t) const noexcept {
  WaveState out;
  const double s = x.x() * cos_heading_ + x.y() * sin_heading_;
  const double z = x.z();
  // The phases' cosines and sines are needed twice (η first, for the wet test and Wheeler's z');
  // up to `block` components they are kept on the stack, beyond it recomputed block by block.
  double cos_buf[block];
  double sin_buf[block];
  double e1_buf[block];
  double e2_buf[block];
  const bool one_block = terms_.size() <= block;
  const double eta = elevation_at(s, t, cos_buf, one_block ? sin_buf : nullptr);
  out.elevation = eta;
  const double rho = options_.density;
  const double g = options_.gravity;
  if (z > eta) {  // dry: p = 0, so p_d = ρ g z
    out.dynamic_pressure = rho * g * z;
    return out;
  }
  out.wet = true;
  // Evaluation height z' of the linear formulas.
  double ze = z;
  const bool extrapolate = options_.stretching == Stretching::linear_extrapolation && z > 0.0;
  if (options_.stretching == Stretching::wheeler) {
    ze = deep_ ? z - eta : (z - eta) * options_.depth / (options_.depth + eta);
  } else if (extrapolate) {
    ze = 0.0;
  }
  double u_h = 0.0, w = 0.0, du_h = 0.0, dw = 0.0, phi = 0.0, phi_t = 0.0;
  for (std::size_t first = 0; first < terms_.size(); first += block) {
    const std::size_t n = std::min(block, terms_.size() - first);
    if (!one_block) phases(first, n, s, t, cos_buf, sin_buf);
    // C = cosh k(z'+d)/cosh kd, S = sinh k(z'+d)/cosh kd, written with decaying exponentials only
    // so that large kd (and d = ∞) are exact: C = (e^{kz'} + e^{−k(z'+2d)})/(1 + e^{−2kd}).
    exponentials(first, n, ze, e1_buf);
    if (!deep_) exponentials(first, n, -(ze + 2.0 * options_.depth), e2_buf);
    for (std::size_t i = 0; i < n; ++i) {
      const Term& c = terms_[first + i];
      const double ct = cos_buf[i];
      const double st = sin_buf[i];
      double cz, sz;
      const double e1 = e1_buf[i];
      if (deep_) {
        cz = e1;
        sz = e1;
      } else {
        const double e2 = e2_buf[i];
        cz = (e1 + e2) * c.inv_norm;
        sz = (e1 - e2) * c.inv_norm;
      }
      if (extrapolate) {  // first-order Taylor continuation from z = 0: C' = k S, S' = k C
        const double kz = k_[first + i] * z;
        const double c0 = cz, s0 = sz;
        cz = c0 + kz * s0;
        sz = s0 + kz * c0;
      }
      u_h += c.a_u * cz * ct;
      w += c.a_u * sz * st;
      du_h += c.a_acc * cz * st;
      dw -= c.a_acc * sz * ct;
      phi += c.a_phi * cz * st;
      phi_t -= c.a_g * cz * ct;
    }
  }
  out.velocity = Vec3(u_h * cos_heading_, u_h * sin_heading_, w);
  out.acceleration = Vec3(du_h * cos_heading_, du_h * sin_heading_, dw);
  out.potential = phi;
  out.dphi_dt = phi_t;
  out.dynamic_pressure = -rho * phi_t;
  out.total_pressure = out.dynamic_pressure - rho * g * z;
  return out;
}

}  // namespace seakeep::waves::detail
