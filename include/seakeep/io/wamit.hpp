// SPDX-License-Identifier: Apache-2.0
#pragma once
/// WAMIT numeric output files .1 (added mass and damping) and .3 (excitation), so that tools that
/// read WAMIT's numeric files — OpenFAST HydroDyn (PotMod = 1, PotFile = PREFIX; it also wants
/// PREFIX.hst, not written here), BEMRosetta — read seakeep results. (WEC-Sim's BEMIO readWAMIT
/// parses WAMIT's formatted .out file instead, which is not written.) Sources: the WAMIT User
/// Manual v7.4, ch. 3 (outputs Re((U + iV) e^{iωt}) = W cos(ωt + δ), phases relative to the
/// incident elevation Re(A e^{iωt}) at X = Y = 0, nondimensional in ρ, g, A, ω and ULEN), and
/// the columns and scaling as the readers in OpenFAST HydroDyn (modules/hydrodyn/src/WAMIT.f90)
/// and BEMRosetta (wamit.cpp) take them:
///
///   .1   PER  I  J  Ā_ij  B̄_ij        Ā = A/(ρ L^k),  B̄ = B/(ρ L^k ω)
///   .3   PER  BETA  I  Mod(X̄)  Pha(X̄)  Re(X̄)  Im(X̄)   X̄ = X/(ρ g A L^m)
///
/// k = 3 for i, j ≤ 3, 4 for one translation and one rotation, 5 for i, j ≥ 4; m = 2 for forces,
/// 3 for moments; L = ULEN (1 m unless stated); PER = 2π/ω [s]; BETA the heading [deg]; Pha in
/// degrees. In .1, PER = −1 marks the zero-frequency limit and PER = 0 the infinite-frequency limit,
/// both with Ā only (HydroDyn needs both rows). Phases follow WAMIT's convention
/// Re(X e^{iωt}), relative to the incident crest at the origin (as seakeep's, bem/excitation.hpp).
/// Frequencies are written in the order given, the modes 1..6, headings in the order given; the
/// .3 frequencies must match those of the .1 file for HydroDyn (write both from the same list).
#include <array>
#include <complex>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <seakeep/core/constants.hpp>
#include <seakeep/core/types.hpp>

namespace seakeep::io {

/// Constants of the nondimensionalisation.
struct WamitScales {
  double rho = default_sea_water_density;  ///< [kg/m³]
  double g = default_gravity;              ///< [m/s²]
  double length = 1.0;                     ///< ULEN [m]
};

/// Radiation coefficients for the .1 file (SI, moments about the body's reference point).
struct WamitRadiation {
  std::vector<double> omega;       ///< [rad/s], positive
  std::vector<Mat6> added_mass;    ///< A(ω) [kg, kg m, kg m²]
  std::vector<Mat6> damping;       ///< B(ω) [kg/s, ...]
  std::optional<Mat6> added_mass_zero;      ///< A(0), written with PER = −1
  std::optional<Mat6> added_mass_infinite;  ///< A∞, written with PER = 0
};

/// Six complex force and moment amplitudes, surge … yaw (in WamitExcitation per unit wave
/// amplitude: [N/m, N·m/m]).
using Force6c = Eigen::Matrix<std::complex<double>, 6, 1>;

/// Excitation per unit wave amplitude for the .3 file: force[h][f] at heading h and frequency f.
struct WamitExcitation {
  std::vector<double> omega;        ///< [rad/s], positive
  std::vector<double> heading_deg;  ///< BETA [deg]
  std::vector<std::vector<Force6c>> force;  ///< [N/m, N m/m]
  std::array<bool, 6> modes{true, true, true, true, true, true};  ///< rows to write
};

/// The exponent k of ρ L^k for A_ij (1-based modes i, j).
int wamit_radiation_exponent(int i, int j);

/// Writes the .1 file to `out` (the A(0) and A∞ rows first when given, then each frequency, all 36
/// I, J pairs); ParameterError for a non-positive frequency or scale, or mismatched sizes.
void write_wamit_1(std::ostream& out, const WamitRadiation& data, const WamitScales& scales = {});
/// Writes the .3 file to `out` (per frequency, per heading, the selected modes); ParameterError for
/// a non-positive frequency or scale, a non-finite heading, or mismatched sizes.
void write_wamit_3(std::ostream& out, const WamitExcitation& data, const WamitScales& scales = {});
/// Write to a file; seakeep::InputError naming the file when it cannot be written.
void write_wamit_1(const std::string& path, const WamitRadiation& data, const WamitScales& scales = {});
/// Write to a file; seakeep::InputError naming the file when it cannot be written.
void write_wamit_3(const std::string& path, const WamitExcitation& data, const WamitScales& scales = {});

}  // namespace seakeep::io
