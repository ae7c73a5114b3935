// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Fast tabulated transient kernel: an explicit object holding piecewise 2-D Chebyshev patches of
/// H, F, F_R, F_Z (definitions in transient.hpp), built once from the accurate evaluator.
///
/// Method (chosen by measurement, benchmarks/README.md):
/// - β < small_beta_max ("near" table): H, F/β, F_R/(sβ), F_Z/β — entire functions of μ and of
///   λ = β²/4 (the power series of transient.hpp) — in tensor Chebyshev patches of degree
///   (near_deg_mu, near_deg_lambda) over (μ, λ); λ-strips of uniform width (in λ the waterline phase
///   λs advances at a constant rate), μ split dyadically per strip until the patch meets the build
///   tolerance.
/// - β ≥ small_beta_max ("far" table), in w = 4/β² ∈ (0, 4/small_beta_max²]: the large-β expansion
///   X = X_alg + e^{−λμ} λ^{p_X} [c_X cos(λs) + d_X sin(λs)], λ = β²/4, s = √(1−μ²), p = 0, ½, 3/2, 3/2
///   for H, F, F_R, F_Z (transient.hpp, item 3). The smooth, non-oscillating factors — the algebraic
///   tails scaled by powers of β and the Watson amplitudes c_X, d_X — are tabulated in (μ, w); the
///   decay e^{−λμ} and the phase λs are evaluated analytically (fast_exp, fast_sincos below), so the
///   table stays valid for every β ≥ small_beta_max, β → ∞ included (w → 0).
/// Build: every patch is fitted at its Chebyshev nodes from the accurate evaluator (the long-double
/// power series for β < 9.25, the large-β expansion beyond) and accepted only if, on a check grid
/// of Chebyshev–Lobatto points (patch edges and corners included), the reconstructed H, F, F_R, F_Z
/// differ from the accurate values by ≤ tolerance·max(1, |value|) (default 3e-7; the accurate path's
/// own error is ≤ 1.4e-7 there); otherwise it is split in μ.
/// Defaults (measured, benchmarks/README.md): 831 near + 98 far patches, 1.2 MB, ≈ 0.5 s to build.
/// Measured error (tests/green/test_transient_table.cpp), worst over H, F, F_R, F_Z of
/// |err|/max(1,|value|) on μ ∈ [0,1], β ∈ [0,60]: 3.2e-7 against the 3285-point multiprecision table
/// (at μ = 1e-3, β = 7.55), 2.6e-7 at random points against the live multiprecision series, 4.6e-7
/// against the accurate evaluator on a dense grid with every patch edge (μ = 0, β = 8.34, where that
/// evaluator itself is off by up to 1.8e-7). Beyond β = 60 the tested bound is 1e-6·(β/60)³ (F_R, F_Z
/// grow like λ^{3/2} at μ = 0, so amplitude errors are magnified), checked to β = 300. Cost ≈ 80–95 ns per evaluation (not the 40 ns target;
/// why in benchmarks/README.md); through evaluate_memory_batch, 39 ns per evaluation with the sums
/// of the level-3 memory loop (AVX2; benchmarks/bem/bench_level3_kernel).
///
/// No static state: each TransientKernelTable owns its data; it is immutable after construction, so
/// one table may be shared by threads, and two simulations never share one by accident.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include <seakeep/core/constants.hpp>
#include <seakeep/green/transient.hpp>

namespace seakeep::green {

namespace detail {

/// e^x for −708 ≤ x ≤ 0 (relative error ≲ 1e-14): Cody–Waite reduction by ln 2 and a degree-11
/// Taylor polynomial on |r| ≤ ln2/2; the libm call costs ~3× more in this use.
inline double fast_exp(double x) noexcept {
  constexpr double log2e = 1.4426950408889634074;
  constexpr double ln2_hi = 6.93147180369123816490e-01;  // fdlibm's split of ln 2
  constexpr double ln2_lo = 1.90821492927058770002e-10;
  constexpr double round_magic = 6755399441055744.0;      // 1.5·2^52: adds then subtracts to round
  if (x < -708.0) return 0.0;
  const double n = (x * log2e + round_magic) - round_magic;
  const double r = (x - n * ln2_hi) - n * ln2_lo;
  double p = 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  const std::int64_t bits = (static_cast<std::int64_t>(n) + 1023) << 52;
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return p * scale;
}

/// sin x and cos x for 0 ≤ x (absolute error ≲ 1e-15 + 1e-16·x for x < 1.6e6, libm beyond):
/// two-constant Cody–Waite reduction by π/2 (fdlibm's pio2_1, pio2_1t; q·pio2_1 is exact for
/// q < 2^20) and Taylor polynomials of degree 15/16 on |r| ≤ π/4.
inline void fast_sincos(double x, double& sin_x, double& cos_x) noexcept {
  if (!(x < 1.6e6)) {
    sin_x = std::sin(x);
    cos_x = std::cos(x);
    return;
  }
  constexpr double two_over_pi = 6.36619772367581382433e-01;
  constexpr double pio2_1 = 1.57079632673412561417e+00;
  constexpr double pio2_1t = 6.07710050650619224932e-11;
  constexpr double round_magic = 6755399441055744.0;
  const double q = (x * two_over_pi + round_magic) - round_magic;
  const double r = (x - q * pio2_1) - q * pio2_1t;
  const double r2 = r * r;
  double ps = -1.0 / 1307674368000.0;
  ps = ps * r2 + 1.0 / 6227020800.0;
  ps = ps * r2 - 1.0 / 39916800.0;
  ps = ps * r2 + 1.0 / 362880.0;
  ps = ps * r2 - 1.0 / 5040.0;
  ps = ps * r2 + 1.0 / 120.0;
  ps = ps * r2 - 1.0 / 6.0;
  const double sr = r + r * r2 * ps;
  double pc = 1.0 / 20922789888000.0;
  pc = pc * r2 - 1.0 / 87178291200.0;
  pc = pc * r2 + 1.0 / 479001600.0;
  pc = pc * r2 - 1.0 / 3628800.0;
  pc = pc * r2 + 1.0 / 40320.0;
  pc = pc * r2 - 1.0 / 720.0;
  pc = pc * r2 + 1.0 / 24.0;
  pc = pc * r2 - 0.5;
  const double cr = 1.0 + r2 * pc;
  const unsigned quadrant = static_cast<unsigned>(static_cast<std::int64_t>(q)) & 3u;
  const double a = (quadrant & 1u) ? cr : sr;  // sin for quadrants 0, 2; cos for 1, 3
  const double b = (quadrant & 1u) ? sr : cr;
  sin_x = (quadrant & 2u) ? -a : a;
  cos_x = ((quadrant + 1u) & 2u) ? -b : b;
}

#if defined(__GNUC__)
/// Two doubles as one GCC/Clang vector (an SSE2 register on x86-64); only used inside inline
/// functions, never passed across an ABI boundary.
typedef double packed2 __attribute__((vector_size(16)));
#endif

/// T_0(x) … T_N(x) by the three-term recurrence T_{i} = 2x T_{i−1} − T_{i−2} (N ≥ 1), shared by the
/// patch sums below (so their lanes see the same T values, bit for bit).
template <int N>
inline void chebyshev_values(double x, double* t) noexcept {
  t[0] = 1.0;
  t[1] = x;
  const double x2 = 2.0 * x;
  for (int i = 2; i <= N; ++i) t[i] = x2 * t[i - 1] - t[i - 2];
}

/// Σ_i Σ_j c[i][j][l] T_i(x) T_j(y) for l < L, L a multiple of 2 (Chebyshev tensor patch, lanes
/// innermost). The products T_i T_j are formed first and the lanes summed as packed vectors into
/// two interleaved accumulators, so the multiply–adds are independent and vectorised (a scalar or
/// row-by-row Horner form measured 2–4× slower).
/// `stride` is the number of lanes stored per coefficient (≥ L): the first L of them are summed,
/// so a caller may skip trailing lanes; each lane's sum is the same sequence of operations whatever
/// L and stride are (bit-identical values).
template <int NX, int NY, int L, int stride = L>
inline void chebyshev_patch(const double* c, double x, double y, double* out) noexcept {
  static_assert(L % 2 == 0 && stride >= L && NX >= 1 && NY >= 1, "lanes come in pairs");
  double tx[NX + 1], ty[NY + 1];
  chebyshev_values<NX>(x, tx);
  chebyshev_values<NY>(y, ty);
#if defined(__GNUC__)
  constexpr int V = L / 2;
  packed2 acc0[V], acc1[V];
  for (int v = 0; v < V; ++v) acc0[v] = acc1[v] = packed2{0.0, 0.0};
#pragma GCC unroll 16
  for (int i = 0; i <= NX; ++i) {
#pragma GCC unroll 16
    for (int j = 0; j <= NY; ++j) {
      const int k = i * (NY + 1) + j;
      const double t = tx[i] * ty[j];
      for (int v = 0; v < V; ++v) {
        packed2 cv;
        std::memcpy(&cv, c + k * stride + 2 * v, sizeof cv);
        if (k & 1)
          acc1[v] += cv * t;
        else
          acc0[v] += cv * t;
      }
    }
  }
  for (int v = 0; v < V; ++v) {
    const packed2 sum = acc0[v] + acc1[v];
    std::memcpy(out + 2 * v, &sum, sizeof sum);
  }
#else
  double acc[L] = {};
  for (int i = 0; i <= NX; ++i)
    for (int j = 0; j <= NY; ++j) {
      const double t = tx[i] * ty[j];
      for (int l = 0; l < L; ++l) acc[l] += c[(i * (NY + 1) + j) * stride + l] * t;
    }
  for (int l = 0; l < L; ++l) out[l] = acc[l];
#endif
}

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define SEAKEEP_TABLE_AVX2 1
typedef double packed4 __attribute__((vector_size(32)));
/// chebyshev_patch<NX, NY, 4> with the four lanes in one AVX register (the CPU must have AVX2:
/// TransientKernelTable checks it at run time). Each lane is the same sequence of IEEE multiplies
/// and adds as in the two-register form (target avx2 does not enable FMA contraction), so the
/// values are bit-identical; it takes half the instructions (measured 2.0× on the patch alone).
/// (Built with -mfma or -march=native, the compiler may contract either form into FMAs differently:
/// then the two agree to rounding only, and tests/bem/test_memory_length.cpp's bitwise check says so.)
template <int NX, int NY>
__attribute__((target("avx2"))) inline void chebyshev_patch4_avx2(const double* c, double x, double y,
                                                                 double* out) noexcept {
  double tx[NX + 1], ty[NY + 1];
  chebyshev_values<NX>(x, tx);
  chebyshev_values<NY>(y, ty);
  packed4 acc0 = {0.0, 0.0, 0.0, 0.0}, acc1 = {0.0, 0.0, 0.0, 0.0};
#pragma GCC unroll 16
  for (int i = 0; i <= NX; ++i) {
#pragma GCC unroll 16
    for (int j = 0; j <= NY; ++j) {
      const int k = i * (NY + 1) + j;
      const double t = tx[i] * ty[j];
      packed4 cv;
      std::memcpy(&cv, c + k * 4, sizeof cv);
      if (k & 1)
        acc1 += cv * t;
      else
        acc0 += cv * t;
    }
  }
  const packed4 sum = acc0 + acc1;
  std::memcpy(out, &sum, sizeof sum);
}
#endif

}  // namespace detail

/// Tabulated H, F, F_R, F_Z for μ ∈ [0, 1], β ≥ 0 (see the file comment). Construction takes
/// ≈ 0.5 s (Release) and builds everything; evaluation is inline, noexcept and allocation-free.
/// Usage: `const TransientKernelTable table;  auto v = transient_green(table, R, Z, t, g);`
class TransientKernelTable {
 public:
  /// Degrees of the near (β < small_beta_max) patches in μ and λ = β²/4.
  static constexpr int near_deg_mu = 5;
  static constexpr int near_deg_lambda = 5;  ///< Chebyshev degree in λ = β²/4 of the near patches
  /// Degrees of the far patches in μ and w = 4/β².
  static constexpr int far_deg_mu = 4;
  static constexpr int far_deg_w = 3;  ///< Chebyshev degree in w = 4/β² of the far patches
  /// The switch between the near and far tables.
  static constexpr double small_beta_max = 10.0;
  /// Finest dyadic μ split (2^max_mu_depth cells per strip).
  static constexpr int max_mu_depth = 8;

  /// Builds the table; tolerance is the acceptance bound on |err|/max(1,|value|) per patch against
  /// the accurate evaluator (transient_kernel). near_strip_width is the λ-width of the near strips,
  /// far_strips the number of strips in w.
  explicit TransientKernelTable(double tolerance = 3e-7, double near_strip_width = 0.5, int far_strips = 16);

  /// H, F, F_R, F_Z at μ ∈ [0, 1] (clamped), β ≥ 0.
  TransientKernel kernel(double mu, double beta) const noexcept {
    mu = mu > 0.0 ? (mu < 1.0 ? mu : 1.0) : 0.0;  // NaN → 0 (never an out-of-range index)
    const double s = std::sqrt((1.0 - mu) * (1.0 + mu));
    return kernel_impl(mu, s, beta);
  }

  /// Gf, Gf_t, ∂Gf_t/∂R, ∂Gf_t/∂Z at (R, Z, t) like transient_green(R, Z, t, g), from the table.
  TransientGreen evaluate(double R, double Z, double t, double g = seakeep::default_gravity) const noexcept {
    return evaluate_impl<true, false>(R, Z, t, g);
  }

  /// Gf_t, ∂Gf_t/∂R, ∂Gf_t/∂Z as evaluate() gives them, bit for bit, without Gf (left 0): what the
  /// memory sums need. Skips H's oscillatory lanes in the far patches (6 of 8 lanes summed).
  /// Where the CPU has AVX2 the near patches are summed in one 4-wide register (same values).
  TransientGreen evaluate_memory(double R, double Z, double t, double g = seakeep::default_gravity) const noexcept {
#if defined(SEAKEEP_TABLE_AVX2)
    if (avx2_) return evaluate_memory_avx2(R, Z, t, g);
#endif
    return evaluate_impl<false, false>(R, Z, t, g);
  }

  /// evaluate_memory at count points (R[k], Z[k]) and one time t, bit for bit as evaluate_memory
  /// gives each point, into Gf_t[k], dGft_dR[k], dGft_dZ[k] (arrays of count doubles; the outputs
  /// must not alias the inputs). For the memory sums, whose inner loop is one current point against
  /// the past points at one lag: the near-patch points' square roots, division and clamps are taken
  /// four at a time (AVX2 where the CPU has it), their patch lookups in a pass of their own, so the
  /// chains of dependent operations of neighbouring points overlap; points outside the near table
  /// (β ≥ small_beta_max, β = 0, t ≤ 0, R = Z = 0, non-finite) take evaluate_memory itself.
  void evaluate_memory_batch(const double* R, const double* Z, std::size_t count, double t, double g, double* Gf_t,
                             double* dGft_dR, double* dGft_dZ) const noexcept;

  /// Whether evaluate_memory uses the AVX2 form of the near patches on this CPU.
  bool uses_avx2() const noexcept { return avx2_; }

  /// Number of patches (near, far) and bytes of coefficient data and index.
  std::size_t near_patches() const noexcept { return near_patches_; }
  /// Number of far (β ≥ small_beta_max) patches.
  std::size_t far_patches() const noexcept { return far_patches_; }
  /// Bytes held by the coefficient data and the patch index.
  std::size_t memory_bytes() const noexcept {
    return data_.size() * sizeof(double) + index_.size() * sizeof(std::uint32_t);
  }
  /// Largest check-grid error of any accepted patch (≤ tolerance unless max_mu_depth was reached).
  double build_error() const noexcept { return build_error_; }

 private:
  static constexpr int mu_cells = 1 << max_mu_depth;
  static constexpr int near_coefs = (near_deg_mu + 1) * (near_deg_lambda + 1) * 4;
  static constexpr int far_alg_coefs = (far_deg_mu + 1) * (far_deg_w + 1) * 4;
  static constexpr int far_osc_coefs = (far_deg_mu + 1) * (far_deg_w + 1) * 8;
  /// Patch header: μ centre, 2/μ-width, oscillatory flag (far only), padding.
  static constexpr int header = 4;

  /// evaluate() (with_H) and evaluate_memory() (without Gf; wide: the AVX2 near patch).
  template <bool with_H, bool wide>
  TransientGreen evaluate_impl(double R, double Z, double t, double g) const noexcept {
    // √(R²+Z²) rather than std::hypot (no overflow below 1e150 m; hypot costs ~5 ns here).
    const double r0 = std::sqrt(R * R + Z * Z);
    TransientGreen out;
    if (!(t > 0.0)) return out;
    const double inv_r0 = 1.0 / r0;
    const double mu = r0 > 0.0 ? std::fmin(1.0, std::fmax(0.0, -Z * inv_r0)) : 0.0;
    const double s = r0 > 0.0 ? std::fmin(1.0, std::fabs(R) * inv_r0) : 1.0;
    const double sg = std::sqrt(g * inv_r0);
    const TransientKernel k = kernel_impl<with_H, wide>(mu, s, t * sg);
    const double scale_t = 2.0 * sg * inv_r0;
    if constexpr (with_H) out.Gf = 2.0 * inv_r0 * k.H;
    out.Gf_t = scale_t * k.F;
    out.dGft_dR = scale_t * inv_r0 * k.F_R;
    out.dGft_dZ = scale_t * inv_r0 * k.F_Z;
    return out;
  }

#if defined(SEAKEEP_TABLE_AVX2)
  __attribute__((target("avx2"), noinline)) TransientGreen evaluate_memory_avx2(double R, double Z, double t,
                                                                              double g) const noexcept {
    return evaluate_impl<false, true>(R, Z, t, g);
  }
#endif

  /// evaluate_memory_batch (wide: the AVX2 form; defined in transient_table.cpp).
  template <bool wide>
  void batch_impl(const double* R, const double* Z, std::size_t count, double t, double g, double* Gf_t,
                  double* dGft_dR, double* dGft_dZ) const noexcept;
#if defined(SEAKEEP_TABLE_AVX2)
  __attribute__((target("avx2"))) void batch_avx2(const double* R, const double* Z, std::size_t count, double t,
                                                  double g, double* Gf_t, double* dGft_dR,
                                                  double* dGft_dZ) const noexcept;
#endif

  /// with_H false: H is not formed where that saves work (the far patches' oscillatory lanes,
  /// stored last for that reason: c_F, c_R, c_Z, d_F, d_R, d_Z, c_H, d_H); out.H is then unset.
  /// wide: the near patch through detail::chebyshev_patch4_avx2 (only from evaluate_memory_avx2).
  template <bool with_H = true, bool wide = false>
  TransientKernel kernel_impl(double mu, double s, double beta) const noexcept {
    TransientKernel out;
    if (!(beta > 0.0)) return out;
    const int cell = mu >= 1.0 ? mu_cells - 1 : static_cast<int>(mu * mu_cells);
    const double lambda = 0.25 * beta * beta;
    if (beta < small_beta_max) {
      const int strip = static_cast<int>(lambda * near_inv_width_);
      const double* p = data_.data() + index_[static_cast<std::size_t>(strip * mu_cells + cell)];
      const double x = (mu - p[0]) * p[1];
      const double y = (lambda - near_width_ * (strip + 0.5)) * (2.0 * near_inv_width_);
      double v[4];
#if defined(SEAKEEP_TABLE_AVX2)
      if constexpr (wide) {
        detail::chebyshev_patch4_avx2<near_deg_mu, near_deg_lambda>(p + header, x, y, v);
      } else {
        detail::chebyshev_patch<near_deg_mu, near_deg_lambda, 4>(p + header, x, y, v);
      }
#else
      detail::chebyshev_patch<near_deg_mu, near_deg_lambda, 4>(p + header, x, y, v);
#endif
      out.H = v[0];
      out.F = beta * v[1];
      out.F_R = (s * beta) * v[2];
      out.F_Z = beta * v[3];
      return out;
    }
    const double ib = 1.0 / beta;
    const double ib2 = ib * ib;
    const double w = 4.0 * ib2;
    int strip = static_cast<int>(w * far_inv_width_);
    strip = strip >= far_strips_ ? far_strips_ - 1 : strip;
    const double* p = data_.data() + index_[far_index_offset_ + static_cast<std::size_t>(strip * mu_cells + cell)];
    const double x = (mu - p[0]) * p[1];
    const double y = (w - far_width_ * (strip + 0.5)) * (2.0 * far_inv_width_);
    double a[4];
    detail::chebyshev_patch<far_deg_mu, far_deg_w, 4>(p + header, x, y, a);
    const double ib3 = ib2 * ib;
    const double ib5 = ib3 * ib2;
    out.H = 1.0 + a[0] * ib2;
    out.F = a[1] * ib3;
    out.F_R = s * a[2] * ib5 * ib2;
    out.F_Z = a[3] * ib5;
    if (p[2] != 0.0 && lambda * mu < osc_cutoff) {
      double o[8];
      if constexpr (with_H) {
        detail::chebyshev_patch<far_deg_mu, far_deg_w, 8>(p + header + far_alg_coefs, x, y, o);
      } else {
        detail::chebyshev_patch<far_deg_mu, far_deg_w, 6, 8>(p + header + far_alg_coefs, x, y, o);
      }
      double sn, cs;
      detail::fast_sincos(lambda * s, sn, cs);
      const double e = detail::fast_exp(-lambda * mu);
      const double e1 = e * 0.5 * beta;     // e λ^{1/2}
      const double e3 = e1 * lambda;        // e λ^{3/2}
      if constexpr (with_H) out.H += e * (o[6] * cs + o[7] * sn);
      out.F += e1 * (o[0] * cs + o[3] * sn);
      out.F_R += e3 * (o[1] * cs + o[4] * sn);
      out.F_Z += e3 * (o[2] * cs + o[5] * sn);
    }
    return out;
  }

 public:
  /// λμ beyond which the oscillatory part is dropped (e^{−λμ} λ^{3/2} < 1e-12 for λ ≥ 25).
  static constexpr double osc_cutoff = 40.0;

 private:
  std::vector<double> data_;
  std::vector<std::uint32_t> index_;
  std::size_t far_index_offset_ = 0;
  double near_width_ = 0.5, near_inv_width_ = 2.0;  // λ-width of the near strips
  double far_width_ = 0.0, far_inv_width_ = 0.0;
  int far_strips_ = 0;
  std::size_t near_patches_ = 0, far_patches_ = 0;
  double build_error_ = 0.0;
  bool avx2_ = false;  ///< set at construction from the CPU (__builtin_cpu_supports)
};

/// The table path of transient_green(R, Z, t, g): table.evaluate(R, Z, t, g).
inline TransientGreen transient_green(const TransientKernelTable& table, double R, double Z, double t,
                                      double g = seakeep::default_gravity) noexcept {
  return table.evaluate(R, Z, t, g);
}

}  // namespace seakeep::green
