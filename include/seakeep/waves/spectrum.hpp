// SPDX-License-Identifier: Apache-2.0
#pragma once
/// One-sided wave spectra S(ω) [m² s/rad] in angular frequency, with m_n = ∫0^∞ ωⁿ S(ω) dω and
/// H_s = 4 √m0.
#include <memory>
#include <string>
#include <string_view>

namespace seakeep::waves {

/// A one-sided wave elevation spectrum S(ω).
class WaveSpectrum {
 public:
  virtual ~WaveSpectrum() = default;
  /// S(ω) [m² s/rad]; 0 for ω ≤ 0.
  [[nodiscard]] virtual double density(double omega) const noexcept = 0;
  /// Spectral moment m_n = ∫0^∞ ωⁿ S(ω) dω (adaptive Gauss–Kronrod unless a closed form is known).
  /// Throws ParameterError where the moment diverges.
  [[nodiscard]] virtual double moment(int n) const;
  /// Significant wave height H_s [m] the spectrum was built with (= 4 √m0).
  [[nodiscard]] virtual double significant_height() const noexcept = 0;
  /// Peak (modal) frequency ω_p [rad/s].
  [[nodiscard]] virtual double peak_frequency() const noexcept = 0;
  /// Short name: "ittc" or "jonswap".
  [[nodiscard]] virtual std::string_view name() const noexcept = 0;

 protected:
  WaveSpectrum() = default;
  /// Copyable by derived spectra only (protected: no slicing through the interface).
  WaveSpectrum(const WaveSpectrum&) = default;
  /// Copy-assignable by derived spectra only (protected: no slicing through the interface).
  WaveSpectrum& operator=(const WaveSpectrum&) = default;
};

/// The ITTC two-parameter spectrum (ITTC 1978, 15th ITTC Seakeeping Committee; Singh & Sen 2007,
/// METHOD.md §7): S(ω) = 173 H_s² T1⁻⁴ ω⁻⁵ exp(−691 T1⁻⁴ ω⁻⁴), T1 the mean period 2π m0/m1.
/// Closed-form moments: with A = 173 H_s² T1⁻⁴, B = 691 T1⁻⁴, m_n = (A/4) B^{(n−4)/4} Γ(1 − n/4)
/// for n < 4 (m0 = A/(4B) = 0.06259 H_s² ≈ H_s²/16).
class IttcSpectrum final : public WaveSpectrum {
 public:
  /// H_s [m] > 0 and mean period T1 [s] > 0; ParameterError otherwise.
  IttcSpectrum(double significant_height, double mean_period);
  [[nodiscard]] double density(double omega) const noexcept override;
  [[nodiscard]] double moment(int n) const override;
  [[nodiscard]] double significant_height() const noexcept override { return hs_; }
  [[nodiscard]] double peak_frequency() const noexcept override;
  [[nodiscard]] std::string_view name() const noexcept override { return "ittc"; }
  /// Mean period T1 [s].
  [[nodiscard]] double mean_period() const noexcept { return t1_; }

 private:
  double hs_, t1_, a_, b_;
};

/// The JONSWAP spectrum (Hasselmann et al. 1973) in the H_s, T_p form of DNV-RP-C205 (2010) §3.5.5:
/// S(ω) = α (5/16) H_s² ω_p⁴ ω⁻⁵ exp(−(5/4)(ω/ω_p)⁻⁴) γ^{exp(−(ω−ω_p)²/(2σ²ω_p²))},
/// σ = σ_a (0.07) for ω ≤ ω_p and σ_b (0.09) above. The normalisation α is computed by quadrature
/// at construction so that 4 √m0 = H_s exactly; DNV's approximation A_γ = 1 − 0.287 ln γ is
/// available for comparison (goda_normalisation()).
class JonswapSpectrum final : public WaveSpectrum {
 public:
  /// H_s [m] > 0, T_p [s] > 0, 1 ≤ γ ≤ 10, σ_a, σ_b in (0, 1]; ParameterError otherwise.
  JonswapSpectrum(double significant_height, double peak_period, double gamma = 3.3,
                  double sigma_a = 0.07, double sigma_b = 0.09);
  [[nodiscard]] double density(double omega) const noexcept override;
  [[nodiscard]] double significant_height() const noexcept override { return hs_; }
  [[nodiscard]] double peak_frequency() const noexcept override { return wp_; }
  [[nodiscard]] std::string_view name() const noexcept override { return "jonswap"; }
  /// Peak period T_p [s].
  [[nodiscard]] double peak_period() const noexcept;
  /// Peak-enhancement factor γ.
  [[nodiscard]] double gamma() const noexcept { return gamma_; }
  /// The exact normalisation α (so that m0 = H_s²/16).
  [[nodiscard]] double normalisation() const noexcept { return alpha_; }
  /// DNV-RP-C205 (2010) §3.5.5 approximation A_γ = 1 − 0.287 ln γ.
  [[nodiscard]] double goda_normalisation() const noexcept;

 private:
  [[nodiscard]] double shape(double omega) const noexcept;  // S/α
  double hs_, wp_, gamma_, sigma_a_, sigma_b_, alpha_ = 1.0;
};

/// Parameters of make_spectrum: H_s [m], the period [s] (T1 for "ittc", T_p for "jonswap") and γ.
struct SpectrumParameters {
  double significant_height = 0.0;  ///< H_s [m]
  double period = 0.0;              ///< T1 (ittc) or T_p (jonswap) [s]
  double gamma = 3.3;               ///< JONSWAP peak enhancement (ignored by ittc)
};

/// Spectrum by name ("ittc" or "jonswap", case-sensitive); ParameterError naming an unknown kind.
[[nodiscard]] std::unique_ptr<WaveSpectrum> make_spectrum(std::string_view kind,
                                                          const SpectrumParameters& parameters);

}  // namespace seakeep::waves
