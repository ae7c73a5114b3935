// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Long-crested irregular seas: a sum of linear (Airy) components drawn from a wave spectrum, with
/// random phases from a stated seed, any heading, Wheeler stretching by the total elevation
/// (Wheeler 1970) or the other Stretching choices (formulas in airy.hpp, conventions in
/// incident_wave.hpp).
///
/// Frequency discretisation (FrequencyScheme), over [ω_min, ω_max] (by default the range that
/// leaves `energy_cut`/2 of m0 below and above it):
/// - equal_energy (default): N bins of equal energy ΔE = (F(ω_max) − F(ω_min))/N of the cumulative
///   F(ω) = ∫0^ω S; each component has a = √(2ΔE) and its frequency is drawn uniformly *in F*
///   inside its bin (ω_i = F⁻¹(F(ω_min) + (i + U_i) ΔE)). The discrete m0 equals the spectrum's m0 in
///   the range exactly; the frequencies have no common spacing, so the record does not repeat
///   (repeat_period() = +∞).
/// - random_offset: equal Δω bins, ω_i = ω_min + (i + U_i) Δω, a_i = √(2 ΔE_i) with ΔE_i = ∫ S over
///   the bin: no exact repeat either, but the record decorrelates from itself only gradually beyond
///   2π/Δω.
/// - uniform: bin midpoints, a_i = √(2 ΔE_i); the envelope repeats with period 2π/Δω
///   (repeat_period()), so records must be shorter than that.
/// In every scheme the discrete m0 = Σ a_i²/2 is the spectrum's m0 over [ω_min, ω_max].
/// Randomness: std::mt19937_64 seeded with `seed`; each draw is the generator's 53 high bits
/// scaled to [0, 1) (not std::uniform_real_distribution, whose output differs between standard
/// libraries), offset U_i then phase ε_i = 2π U for component i in order. The same seed and
/// options give a bit-identical sea on every platform.
#include <cstdint>
#include <vector>

#include <seakeep/waves/incident_wave.hpp>
#include <seakeep/waves/linear_field.hpp>
#include <seakeep/waves/spectrum.hpp>

namespace seakeep::waves {

/// How a spectrum is cut into components (see the file comment).
enum class FrequencyScheme { equal_energy, random_offset, uniform };

/// Options of IrregularSea.
struct IrregularSeaOptions {
  int components = 200;        ///< N, 1..100000
  FrequencyScheme scheme = FrequencyScheme::equal_energy;  ///< discretisation
  double omega_min = 0.0;      ///< lower frequency [rad/s]; 0 with omega_max 0: automatic
  double omega_max = 0.0;      ///< upper frequency [rad/s]; 0 with omega_min 0: automatic
  double energy_cut = 1e-3;    ///< fraction of m0 the automatic range leaves out (half each side)
  std::uint64_t seed = 1;      ///< seed of std::mt19937_64 for the phases (and offsets)
  LinearWaveOptions wave;      ///< heading, depth, g, ρ, stretching
};

/// A long-crested irregular sea.
class IrregularSea final : public IncidentWave {
 public:
  /// Components drawn from `spectrum`; ParameterError for bad options (named value, valid range).
  explicit IrregularSea(const WaveSpectrum& spectrum, const IrregularSeaOptions& options = {});
  /// A sea of given components (amplitude, ω, phase; each wavenumber is recomputed from the
  /// dispersion relation for the options' depth).
  IrregularSea(std::vector<WaveComponent> components, const LinearWaveOptions& options);

  [[nodiscard]] double elevation(double x, double y, double t) const noexcept override {
    return field_.elevation(x, y, t);
  }
  [[nodiscard]] WaveState evaluate(const Vec3& x, double t) const noexcept override {
    return field_.evaluate(x, t);
  }
  [[nodiscard]] double gravity() const noexcept override { return field_.options().gravity; }
  [[nodiscard]] double density() const noexcept override { return field_.options().density; }
  [[nodiscard]] double depth() const noexcept override { return field_.options().depth; }
  [[nodiscard]] double heading() const noexcept override { return field_.options().heading; }

  /// The components (ascending frequency for the spectrum constructor).
  [[nodiscard]] const std::vector<WaveComponent>& components() const noexcept {
    return field_.components();
  }
  /// Moment of the discrete components Σ ½ a_i² ω_iⁿ.
  [[nodiscard]] double discrete_moment(int n) const noexcept;
  /// Frequency range [rad/s] the components were drawn from.
  [[nodiscard]] double omega_min() const noexcept { return omega_min_; }
  /// Upper end ω_max of that range [rad/s].
  [[nodiscard]] double omega_max() const noexcept { return omega_max_; }
  /// Period after which the record repeats [s]: 2π/Δω for FrequencyScheme::uniform, +∞ otherwise.
  [[nodiscard]] double repeat_period() const noexcept { return repeat_period_; }

 private:
  detail::LinearField field_;
  double omega_min_ = 0.0, omega_max_ = 0.0;
  double repeat_period_;
};

}  // namespace seakeep::waves
