// SPDX-License-Identifier: Apache-2.0
#pragma once
/// A fixture for tests/docs: the check must reject the undocumented member below.
namespace seakeep {
/// A documented struct with one undocumented member.
struct Documented {
  double documented_value = 0.0;  ///< Documented [m].
  double undocumented_value = 0.0;
};
}  // namespace seakeep
