// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Physical constants and defaults (SI units).

namespace seakeep {

/// Gravitational acceleration used by default [m/s²]; the value of Singh & Sen (2007) and most
/// seakeeping codes (WAMIT's default is 9.80665; pass that explicitly where it matters).
inline constexpr double default_gravity = 9.81;
/// Sea-water density [kg/m³]: 1.025 t/m³, the value of the S175 particulars (ITTC 1983 S175 study).
inline constexpr double default_sea_water_density = 1025.0;
/// π, to double precision.
inline constexpr double pi = 3.14159265358979323846;

}  // namespace seakeep
