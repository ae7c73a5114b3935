// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Post-processing of response time series: harmonic analysis of regular-wave runs after the
/// transient, statistics of irregular runs, relative motion and velocity at a hull point, and
/// slamming (Singh & Sen 2007 eq. (26); Ochi 1964).
#include <array>
#include <vector>

namespace seakeep::post {

/// One harmonic y_k(t) = amplitude · cos(k ω t + phase).
struct Harmonic {
  double amplitude = 0.0;  ///< amplitude (≥ 0), in the units of y
  double phase_deg = 0.0;  ///< phase in degrees, (−180, 180]
};

/// Least-squares fit y(t) ≈ mean + Σ_{k=1..3} A_k cos(k ω t + φ_k) over t ≥ t_start.
struct HarmonicFit {
  double mean = 0.0;                    ///< the constant term, in the units of y
  std::array<Harmonic, 3> harmonics{};  ///< (A_k, φ_k) for k = 1, 2, 3
  double residual_rms = 0.0;  ///< rms of what the fit leaves
  int samples = 0;            ///< samples fitted (t ≥ t_start)
};

/// Fits the mean and the first three harmonics of ω [rad/s] to the samples with t ≥ t_start.
/// Throws seakeep::ParameterError when fewer than one period or fewer than 8 samples remain.
HarmonicFit harmonic_fit(const std::vector<double>& t, const std::vector<double>& y, double omega, double t_start);

/// Mean, standard deviation, maximum and minimum over t ≥ t_start.
struct Statistics {
  double mean = 0.0;  ///< mean of y
  double std = 0.0;   ///< standard deviation of y about the mean (population form, divided by n)
  double max = 0.0;   ///< largest y
  double min = 0.0;   ///< smallest y
  int samples = 0;    ///< samples with t ≥ t_start
};
/// Statistics of y over the samples with t ≥ t_start; throws seakeep::ParameterError when t and
/// y differ in length or fewer than 2 samples remain.
Statistics statistics(const std::vector<double>& t, const std::vector<double>& y, double t_start);

/// Slam pressure p_s = ½ k_s ρ V_R² (Singh & Sen 2007 §2.6) while the point moves down relative to
/// the water surface (V_R < 0), zero otherwise.
double slam_pressure(double relative_velocity, double slam_coefficient, double rho);

/// Ochi's (1964) slam criterion: the point re-enters the water (relative displacement Z_R, point
/// above the surface when Z_R > 0, crossing to ≤ 0) with a downward relative velocity whose size
/// exceeds 0.093 √(g L). Returns the number of such events over t ≥ t_start.
int count_slams(const std::vector<double>& t, const std::vector<double>& relative_motion,
                const std::vector<double>& relative_velocity, double g, double length, double t_start);

}  // namespace seakeep::post
