// SPDX-License-Identifier: Apache-2.0
#pragma once
/// The watchdog's and the limits' error types (issue 8), each with its own exit status of
/// `seakeep run` (docs/robustness.md, "Exit statuses"). Kept apart from error.hpp, which every
/// file includes, so that only the files that throw or map them depend on them.
#include <string>

#include <seakeep/core/error.hpp>

namespace seakeep {

/// The watchdog found the influence matrix of the run singular or ill-conditioned (duplicate or
/// overlapping panels, a degenerate re-panelisation): carries the panel it points at (-1 when none)
/// and the reciprocal condition estimate. `seakeep run` exits with status 6 on it.
class SingularSystemError : public DivergenceError {
 public:
  /// Error at simulation time `time` [s] and step `step` (both 0 when thrown by the BEM outside a
  /// time loop), pointing at `panel`, with reciprocal condition estimate `rcond`; `what` is the message.
  SingularSystemError(double time, int step, long panel, double rcond, const std::string& what)
      : DivergenceError(time, step, what), panel_(panel), rcond_(rcond) {}
  /// Panel the diagnosis points at (-1 when none); the index counts the hull panels first, then
  /// the interior-lid panels, if any (bem::BemPanels::lid_mesh).
  [[nodiscard]] long panel() const noexcept { return panel_; }
  /// Reciprocal 1-norm condition estimate of the LU-factorised influence matrix (the watchdog's
  /// limit is 1e-12); 0 when duplicated panels were caught before the factorisation.
  [[nodiscard]] double rcond() const noexcept { return rcond_; }

 private:
  long panel_;
  double rcond_;
};

/// The watchdog found the wetted surface gone (the hull out of the water) or without a waterline
/// (the hull under water) at levels 2–3. `seakeep run` exits with status 7 on it.
class WettedSurfaceError : public DivergenceError {
 public:
  /// Same arguments as DivergenceError: the time [s] and step at fault, and the message.
  using DivergenceError::DivergenceError;
};

/// An incident wave whose solution did not converge (the Fenton wave's Newton iteration).
/// `seakeep run` exits with status 8 on it.
class WaveConvergenceError : public ConvergenceError {
 public:
  using ConvergenceError::ConvergenceError;
};

/// A run that would not fit its memory budget, refused before it starts with the numbers.
/// `seakeep run` exits with status 9 on it; a ParameterError, as it was before it had its own type.
class ResourceError : public ParameterError {
 public:
  using ParameterError::ParameterError;
};

/// Exit status of `seakeep run` for an exception: 4 (DivergenceError: non-finite state or forces,
/// a motion beyond its bound), 6 (SingularSystemError), 7 (WettedSurfaceError), 8
/// (WaveConvergenceError), 9 (ResourceError), 2 (any other seakeep::Error), 3 (anything else).
/// 5 is left to `seakeep sweep` (some cases failed).
inline int exit_status(const std::exception& e) noexcept {
  if (dynamic_cast<const SingularSystemError*>(&e) != nullptr) return 6;
  if (dynamic_cast<const WettedSurfaceError*>(&e) != nullptr) return 7;
  if (dynamic_cast<const DivergenceError*>(&e) != nullptr) return 4;
  if (dynamic_cast<const WaveConvergenceError*>(&e) != nullptr) return 8;
  if (dynamic_cast<const ResourceError*>(&e) != nullptr) return 9;
  if (dynamic_cast<const Error*>(&e) != nullptr) return 2;
  return 3;
}

}  // namespace seakeep
