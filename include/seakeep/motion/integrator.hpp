// SPDX-License-Identifier: Apache-2.0
#pragma once
/// Time integrators behind an interface separate from the dynamic system they advance (the split of
/// Chrono's ChIntegrable / ChTimestepper).
#include <memory>
#include <string_view>

#include <Eigen/Dense>

#include <seakeep/core/types.hpp>

namespace seakeep::motion {

/// A first-order system dy/dt = f(t, y) whose state is (positions q, velocities w), q first.
class DynamicSystem {
 public:
  virtual ~DynamicSystem() = default;
  /// Length of y.
  [[nodiscard]] virtual Index size() const = 0;
  /// Length of the position block q (the first entries of y).
  [[nodiscard]] virtual Index position_size() const = 0;
  /// dy/dt at (t, y); t lies in [t_n, t_n + Δt] of the step under way. No side effects.
  virtual void derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) = 0;
  /// dq/dt from the kinematics alone (cheap; no forces), for the semi-implicit Euler scheme.
  virtual void position_rate(const Eigen::VectorXd& y, Eigen::VectorXd& dqdt) = 0;
  /// Called with the accepted state at each grid time t_n = n Δt (t_0 included, before the first step).
  virtual void accept(double /*t*/, const Eigen::VectorXd& /*y*/) {}
};

/// The schemes on offer.
enum class IntegratorKind {
  forward_euler,        ///< y_{n+1} = y_n + Δt f(t_n, y_n): the paper's scheme, order 1
  semi_implicit_euler,  ///< w_{n+1} = w_n + Δt a(t_n, y_n), q_{n+1} = q_n + Δt q̇(w_{n+1}): order 1, symplectic
  rk4,                  ///< classical fourth-order Runge–Kutta (default)
};

/// "forward_euler", "semi_implicit_euler", "rk4".
std::string_view to_string(IntegratorKind kind);

/// One-step integrator.
class Integrator {
 public:
  virtual ~Integrator() = default;
  /// Advances y from t to t + dt.
  virtual void step(DynamicSystem& system, double t, double dt, Eigen::VectorXd& y) = 0;
  /// Nominal order of accuracy in Δt on smooth ODEs.
  [[nodiscard]] virtual int order() const noexcept = 0;
  /// Largest ω Δt accepted for the stiffest free mode (ω from C v = ω² (M + A∞) v):
  ///  - forward Euler amplifies an undamped oscillation by |1 + iωΔt| = √(1 + ω²Δt²) per step
  ///    (unconditionally unstable); a mode of damping ratio ζ is stable for ω Δt ≤ 2ζ. The bound
  ///    0.1 keeps radiation-damped heave and pitch (ζ ≥ 0.05) stable;
  ///  - semi-implicit Euler is stable for ω Δt < 2 undamped; bound 1.8;
  ///  - RK4's stability interval on the imaginary axis is 2√2; bound 2.5.
  /// The margins cover A(ω) < A∞ and the explicit memory term.
  [[nodiscard]] virtual double stability_limit() const noexcept = 0;
  /// Which scheme this is.
  [[nodiscard]] virtual IntegratorKind kind() const noexcept = 0;
};

/// The integrator of a kind.
std::unique_ptr<Integrator> make_integrator(IntegratorKind kind);

/// Runs `steps` steps of Δt from y (calls system.accept at t_0 and after every step).
void integrate(Integrator& integrator, DynamicSystem& system, double t0, double dt, int steps, Eigen::VectorXd& y);

}  // namespace seakeep::motion
