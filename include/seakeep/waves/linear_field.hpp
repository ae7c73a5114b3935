// SPDX-License-Identifier: Apache-2.0
#pragma once
/// A sum of long-crested linear wave components sharing heading, depth and stretching: the engine
/// behind AiryWave (one component) and IrregularSea (many). Formulas in airy.hpp.
#include <cstddef>
#include <vector>

#include <seakeep/core/constants.hpp>
#include <seakeep/waves/dispersion.hpp>
#include <seakeep/waves/incident_wave.hpp>

namespace seakeep::waves {

/// Settings shared by linear wave fields (regular Airy waves and irregular seas).
struct LinearWaveOptions {
  double heading = 0.0;       ///< β [rad], direction of propagation from +x towards +y (π: head seas)
  double depth = deep_water;  ///< d [m]; +∞ (deep_water) by default
  double gravity = default_gravity;            ///< g [m/s²]
  double density = default_sea_water_density;  ///< ρ [kg/m³]
  Stretching stretching = Stretching::wheeler;  ///< continuation above z = 0
};

/// One linear component: η_i = a cos(k (x cos β + y sin β) − ω t + ε).
struct WaveComponent {
  double amplitude = 0.0;          ///< a [m]
  double angular_frequency = 0.0;  ///< ω [rad/s]
  double wavenumber = 0.0;         ///< k [rad/m], from the dispersion relation
  double phase = 0.0;              ///< ε [rad]
};

namespace detail {

/// Precomputed coefficients of a set of linear components; evaluation allocates nothing. Where
/// glibc's vector math library is available (x86_64 with AVX2, checked at run time), a field of four
/// or more components (an irregular sea) takes its components' cosines, sines and exponentials four
/// at a time from it (within 4 ulp of the scalar ones); the sums over the components are the same,
/// in the same order. Fields of fewer components (a regular wave) use the scalar functions.
class LinearField {
 public:
  LinearField() = default;
  /// Validates the options (ParameterError naming the bad value) and precomputes per component.
  LinearField(std::vector<WaveComponent> components, const LinearWaveOptions& options);

  /// η at (x, y, t).
  [[nodiscard]] double elevation(double x, double y, double t) const noexcept;
  /// Everything at (x, t); see incident_wave.hpp.
  [[nodiscard]] WaveState evaluate(const Vec3& x, double t) const noexcept;

  [[nodiscard]] const LinearWaveOptions& options() const noexcept { return options_; }
  [[nodiscard]] const std::vector<WaveComponent>& components() const noexcept { return components_; }

 private:
  struct Term {  // per component, beside its k, ω, ε in k_, omega_, phase_
    double amplitude = 0.0;
    double a_phi = 0.0;   // a g / ω
    double a_u = 0.0;     // a g k / ω
    double a_acc = 0.0;   // a g k
    double a_g = 0.0;     // a g
    double inv_norm = 1.0;  // 1 / (1 + e^{−2kd}), 1 in deep water
  };
  /// Components per block of the evaluation's stack buffers.
  static constexpr std::size_t block = 256;
  /// cos θ_i (and sin θ_i where sin_out is given) for components first … first + n − 1 at (s, t);
  /// the buffers hold n rounded up to a multiple of four.
  void phases(std::size_t first, std::size_t n, double s, double t, double* cos_out, double* sin_out) const noexcept;
  /// η at (s, t) (s = x cos β + y sin β), block by block through phases(); the buffers hold one
  /// block, and after a single-block field its cosines (and sines where sin_buf is given).
  double elevation_at(double s, double t, double* cos_buf, double* sin_buf) const noexcept;
  /// e^{k_i f} for components first … first + n − 1 (buffer as for phases).
  void exponentials(std::size_t first, std::size_t n, double f, double* out) const noexcept;

  std::vector<WaveComponent> components_;
  std::vector<Term> terms_;
  std::vector<double> k_, omega_, phase_;  // k, ω, ε of the terms, padded to a multiple of four
  LinearWaveOptions options_;
  double cos_heading_ = 1.0;
  double sin_heading_ = 0.0;
  bool deep_ = true;
  bool vector_ = false;  // the libmvec path (see the class comment)
};

}  // namespace detail
}  // namespace seakeep::waves
