// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Error types thrown across layer boundaries; messages name the file, line, panel or value and
/// say what would be valid.
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace seakeep {

/// Base class of every error seakeep throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Malformed input file: carries the file name and 1-based line number (0 when not line-based).
class InputError : public Error {
 public:
  /// Error with the message "file:line: what" ("file: what" when line is 0, `what` alone when
  /// file is empty).
  InputError(std::string file, long line, const std::string& what);
  /// Name of the offending file (empty when none).
  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  /// 1-based line number in file() (0 when the input is not line-based).
  [[nodiscard]] long line() const noexcept { return line_; }

 private:
  std::string file_;
  long line_;
};

/// A mesh that fails a geometric check; carries the offending panel index (-1 when global).
class MeshError : public Error {
 public:
  /// Error with the message "panel N: what" (`what` alone when panel < 0).
  MeshError(long panel, const std::string& what);
  /// Panel index of the failed check (-1 when the check is global).
  [[nodiscard]] long panel() const noexcept { return panel_; }

 private:
  long panel_;
};

/// A parameter outside its valid range (command-line option, case-file value, function argument).
class ParameterError : public Error {
 public:
  using Error::Error;
};

/// An iteration that did not converge (equilibrium, root finding, nonlinear waves).
class ConvergenceError : public Error {
 public:
  using Error::Error;
};

/// A time-domain run stopped by its watchdog (non-finite state, a motion beyond its bound): the
/// message names the time, the step, the degree of freedom and the likely cause; the results
/// written before it stay valid. `seakeep run` exits with status 4 on it.
class DivergenceError : public Error {
 public:
  /// Error at simulation time `time` [s] and time step `step`; `what` is the whole message.
  DivergenceError(double time, int step, const std::string& what)
      : Error(what), time_(time), step_(step) {}
  /// Simulation time [s] of the state at fault: the end of the failing step (0 before time
  /// stepping or outside a time loop).
  [[nodiscard]] double time() const noexcept { return time_; }
  /// 1-based number of the failing time step, the one ending at time() (0: the initial state, or
  /// outside a time loop).
  [[nodiscard]] int step() const noexcept { return step_; }

 private:
  double time_;
  int step_;
};

}  // namespace seakeep

/// Always-on check of user input at a layer boundary: throws seakeep::ParameterError with a
/// fmt-formatted message when `cond` is false.
#define SEAKEEP_VERIFY(cond, ...)                                        \
  do {                                                                   \
    if (!(cond)) throw ::seakeep::ParameterError(fmt::format(__VA_ARGS__)); \
  } while (false)
