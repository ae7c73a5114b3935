// SPDX-License-Identifier: Apache-2.0
// The incident wave of the Wigley cases of the forces and motion tests: one copy for every test folder.
#pragma once

#include <memory>

#include <seakeep/core/constants.hpp>
#include <seakeep/waves/airy.hpp>

namespace seakeep::test {

/// Head seas (heading π, towards −x) of length λ = 1.2 L = 120 m on the 100 m Wigley hull (Singh &
/// Sen 2007 Figs. 6–9's λ/L) and steepness kA, deep water, phase 0.
inline std::shared_ptr<waves::AiryWave> wigley_head_wave(double ka) {
  const double length = 1.2 * 100.0;
  const double k = 2.0 * pi / length;
  waves::LinearWaveOptions wo;
  wo.heading = pi;
  return std::make_shared<waves::AiryWave>(waves::AiryWave::from_length(ka / k, length, 0.0, wo));
}

}  // namespace seakeep::test
