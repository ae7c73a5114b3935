// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Case files: a TOML description of one simulation (hull, loading, speed, wave, level, time
/// stepping, outputs), read with every key checked, so that a typo or a wrong type is an error that
/// names the file, the line and the key, and says what is valid.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <seakeep/core/types.hpp>

namespace seakeep::io {

/// The wave of a case.
struct WaveSpec {
  std::string type = "regular";  ///< "regular", "fenton", "ittc", "jonswap", or "none" (calm water)
  // regular
  std::optional<double> length_ratio;  ///< λ/L
  std::optional<double> length;        ///< λ [m]
  std::optional<double> period;        ///< T [s]
  std::optional<double> steepness;     ///< kA
  std::optional<double> amplitude;     ///< A [m]
  // irregular
  double significant_height = 0.0;     ///< H_s [m]
  double mean_period = 0.0;            ///< T1 [s] (ITTC)
  double peak_period = 0.0;            ///< T_p [s] (JONSWAP)
  double gamma = 3.3;                  ///< JONSWAP peak enhancement
  int components = 200;                ///< irregular: number of components (equal-energy bins; 1 to 100000, checked by the sea)
  unsigned long long seed = 1;         ///< irregular: seed of the random phases (same seed, same sea)
  double heading_deg = 180.0;          ///< direction of travel from +x; 180 = head seas
};

/// One simulation case, as read (units SI unless the key says otherwise).
struct Case {
  std::string source;  ///< file name
  std::string title;   ///< free text echoed in the log and in summary.json
  /// Force level of Singh & Sen (2007) §2: 1 linear, 2 Froude–Krylov and hydrostatics on the exact
  /// wetted hull, 3 body nonlinear, 4 body exact.
  int level = 1;
  // [hull]
  /// [hull] name: the hull surface, named as the HULL argument of the other commands (e.g. "wigley",
  /// "s175", "hemisphere:radius=R"); resolved by the run, which refuses a mesh file.
  std::string hull = "wigley";
  int panels_length = 40;  ///< panels along the length of the mean wetted hull, per side (≥ 2)
  /// Panels along the girth of the mean wetted hull, per side (≥ 1); the level-2 to-deck mesh uses
  /// twice this.
  int panels_girth = 10;
  int fk_subdivision = 4;  ///< each panel split n × n for the Froude–Krylov and hydrostatic quadrature (1 to 16)
  /// Quadrature of the memory coefficients of near panel pairs at every level: "centroid" (one point,
  /// the default) or "adaptive" (motion::SimulationSetup::near_adaptive).
  std::string near_pairs = "centroid";
  // [loading] (optional: defaults per hull)
  std::optional<double> mass;           ///< body mass [kg]; absent: ρ∇ of the mean wetted mesh
  std::optional<Vec3> cog;              ///< hull frame [m]
  std::optional<Vec3> radii_of_gyration;  ///< k_xx, k_yy, k_zz [m]
  // [speed]
  std::optional<double> froude;         ///< Froude number U/√(gL), L the hull length (not with speed)
  std::optional<double> speed;          ///< [m/s]
  bool steady_disturbance = true;       ///< at speed: the steady disturbance U n_x (false: left out, m-terms kept)
  // [wave]
  WaveSpec wave;                        ///< the incident wave ([wave])
  // [time]
  double dt = 0.0;                      ///< time step Δt [s] (required)
  double duration = 0.0;                ///< simulated time [s] (required, ≥ dt)
  std::string integrator = "rk4";       ///< "rk4", "euler" (forward, the paper's) or "semi_implicit_euler"
  double ramp = 0.0;                    ///< wave ramp-up time [s]
  // [dofs]
  /// Free degrees of freedom, surge … yaw (default heave and pitch); the others are held at 0.
  std::array<bool, 6> free{false, false, true, false, true, false};
  // [output]
  std::optional<Vec3> probe;            ///< hull-frame point for relative motion (default: FP keel)
  double slam_coefficient = 1.0;        ///< k_s of p_s = ½ k_s ρ V_R²
  double transient = -1.0;              ///< analysis starts after this time [s] (< 0: half the run)
  // [environment]
  double rho = 1025.0;                  ///< water density ρ [kg/m³]
  double g = 9.81;                      ///< gravitational acceleration g [m/s²]
  // [nonlinear] (levels 3–4)
  std::optional<double> memory_length;  ///< T_mem [s] of the memory sums (absent: the whole history)
  std::optional<double> far_history_lag;  ///< T_far [s] of the far-history coarsening (absent: off)
  int far_history_stride = 3;           ///< steps per far-history block (odd, 1 … 99)
  std::optional<double> reference_lag;  ///< T_ref [s] of the far history on the mean surface (absent: off)
  int carry_neighbours = 6;             ///< neighbours of the fit that carries φ between steps (3 … 32)
  std::string dry_points = "zero";      ///< "zero" (the paper's φ = 0) or "continued"
  bool convective_term = true;          ///< −V·∇φ of eq. (20) at levels 3–4
  bool quadratic_pressure = false;      ///< ∇φ_I·∇φ + ½|∇φ|² of eq. (15) at levels 3–4
};

/// One key that the case-file parser accepts, with what docs/case-file.md says about it (that page
/// is tested against this table, and the parser checks keys against it, so neither can drift).
struct CaseKey {
  std::string_view table;          ///< "" for the top level, else the [table] it belongs to
  std::string_view key;            ///< name inside the table; a top-level key of type "table" names a table
  std::string_view type;           ///< "string", "integer", "number", "array of 3 numbers", "array of strings" or "table"
  std::string_view unit;           ///< SI unit, "" when dimensionless
  /// The parser's default as a TOML literal (setting the key to it changes nothing); "" when the key
  /// has no default or a derived one (see default_note).
  std::string_view default_value;
  std::string_view default_note;   ///< the default in words where there is no literal ("required", ...)
  std::string_view valid;          ///< what is accepted (by the parser or, where stated, by the run)
  std::string_view description;    ///< what the key sets, in words (the "meaning" column of docs/case-file.md)
};

/// Every key the parser accepts, table by table ("" first), in documentation order.
const std::vector<CaseKey>& case_keys();

/// "table.key", or "key" at the top level.
std::string dotted_name(const CaseKey& key);

/// Reads a case file; `overrides` are `key=value` strings with dotted keys (e.g. `level=2`,
/// `wave.length_ratio=1.5`) applied before the case is checked; the value is TOML (numbers, strings
/// in quotes or bare words, arrays). Throws seakeep::InputError naming the file and line (or the
/// override) and the valid keys or values.
Case read_case(const std::string& path, const std::vector<std::string>& overrides = {});

/// The same from TOML text (for tests); `source` names it in messages.
Case parse_case(const std::string& text, const std::string& source, const std::vector<std::string>& overrides = {});

}  // namespace seakeep::io
