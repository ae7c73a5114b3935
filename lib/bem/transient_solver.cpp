// SPDX-License-Identifier: Apache-2.0
#include <seakeep/bem/transient_solver.hpp>

#include <seakeep/core/error.hpp>
#include <seakeep/core/state_archive.hpp>

#include <utility>

namespace seakeep::bem {

BemPanels TransientSolver::with_lid(const geometry::PanelMesh& wetted, const LidOptions& lid) {
  BemPanels panels = prepare_panels(wetted);
  add_interior_lid(panels, lid);
  return panels;
}

TransientSolver::TransientSolver(const geometry::PanelMesh& wetted, const HistoryOptions& options)
    : panels_(with_lid(wetted, options.lid)),
      rankine_(),
      history_(panels_, options),
      memory_(history_, 1) {
  // The history constructor has checked Δt and the memory budget before this O(N²) assembly.
  rankine_ = assemble_rankine(panels_);
}

Eigen::VectorXd TransientSolver::impulsive_potential(const Eigen::VectorXd& normal_velocity) const {
  return rankine_.potential * rankine_.solve(normal_velocity, Eigen::MatrixXd());
}

Eigen::VectorXd TransientSolver::impulsive_gradient_x(const Eigen::VectorXd& normal_velocity) const {
  return rankine_.gradient_x * rankine_.solve(normal_velocity, Eigen::MatrixXd());
}

StepPotential TransientSolver::step(const Eigen::VectorXd& normal_velocity) {
  const Index n = panels_.size();
  const Index ns = panels_.source_count();
  SEAKEEP_VERIFY(normal_velocity.size() == n, "transient solver: {} normal velocities for {} panels",
                 normal_velocity.size(), n);
  const int M = steps_taken();
  SEAKEEP_VERIFY(M <= history_.options().steps, "transient solver: step {} beyond the history length {}", M,
                 history_.options().steps);
  const bool moving = history_.options().speed != 0.0;
  const double dt = history_.options().dt;
  Eigen::VectorXd memory_n, memory_phi, memory_x;  // memory_phi: body, then lid
  if (history_.options().block_size > 1) {
    const MemorySums& sums = memory_.sums();
    memory_n = sums.normal.col(0);
    memory_phi = sums.potential.col(0);
    if (moving) memory_x = sums.gradient_x.col(0);
  } else {
    // The plain sum: one matrix–vector product per lag (the reference for the blocked one).
    memory_n = Eigen::VectorXd::Zero(n);
    memory_phi = Eigen::VectorXd::Zero(ns);
    memory_x = Eigen::VectorXd::Zero(moving ? n : 0);
    for (int m = 0; m < M; ++m) {
      const double w = (m == 0 ? 0.5 : 1.0) * dt;
      const Eigen::VectorXd& s = sigma_[static_cast<std::size_t>(m)];
      memory_n.noalias() += w * (history_.normal(M - m) * s);
      memory_phi.noalias() += w * (history_.potential(M - m) * s);
      if (moving) memory_x.noalias() += w * (history_.gradient_x(M - m) * s);
    }
  }
  StepPotential out;
  const Eigen::VectorXd sigma_v = rankine_.solve(normal_velocity, Eigen::MatrixXd());
  // Memory part: ∂φ/∂n_mem is cancelled on the body, φ_mem on the lid.
  const Eigen::VectorXd sigma_m = rankine_.solve(-memory_n, -memory_phi.tail(ns - n));
  const Eigen::VectorXd sigma = sigma_v + sigma_m;
  out.sigma = sigma.head(n);
  out.lid_sigma = sigma.tail(ns - n);
  out.impulsive = rankine_.potential * sigma_v;
  out.memory = rankine_.potential * sigma_m + memory_phi.head(n);
  if (moving) out.gradient_x = rankine_.gradient_x * sigma + memory_x;
  if (field_points_.rows() > 0) out.field = field_potential(sigma, M);
  if (history_.options().block_size > 1) {
    memory_.push(sigma, (M == 0 ? 0.5 : 1.0) * dt);
  } else {
    sigma_.push_back(sigma);
  }
  ++steps_;
  return out;
}

void TransientSolver::set_field_points(const Points& points) {
  for (Index i = 0; i < points.rows(); ++i) {
    if (!points.row(i).allFinite() || points(i, 2) > 0.0) {
      throw ParameterError(fmt::format("transient solver: field point {} at ({}, {}, {}) m: must be finite and at or "
                                       "below the mean free surface z = 0",
                                       i, points(i, 0), points(i, 1), points(i, 2)));
    }
  }
  field_points_ = points;
  field_coefficients_.assign(static_cast<std::size_t>(history_.options().steps) + 1, Eigen::MatrixXd());
}

Eigen::VectorXd TransientSolver::field_potential(const Eigen::VectorXd& sigma, int M) {
  const Index n = panels_.size();
  const Index ns = panels_.source_count();
  Eigen::VectorXd phi = rankine_potential_at(panels_.mesh, sigma.head(n), field_points_, false);
  if (ns > n) phi += rankine_potential_at(panels_.lid_mesh, sigma.tail(ns - n), field_points_, false);
  const double dt = history_.options().dt;
  for (int m = 0; m < M; ++m) {
    Eigen::MatrixXd& c = field_coefficients_[static_cast<std::size_t>(M - m)];
    if (c.size() == 0) c = history_.field_potential(field_points_, M - m);
    if (history_.options().block_size > 1) {
      phi.noalias() += c * memory_.weighted(m).col(0);  // w_m σ^m as the memory sums take it
    } else {
      phi.noalias() += (m == 0 ? 0.5 : 1.0) * dt * (c * sigma_[static_cast<std::size_t>(m)]);
    }
  }
  return phi;
}

void TransientSolver::save_state(StateWriter& out) const {
  out.section("bem.transient_solver");
  out.put(static_cast<std::int64_t>(panels_.size()));
  out.put(static_cast<std::int64_t>(panels_.source_count()));
  out.put(static_cast<std::int64_t>(history_.options().steps));
  out.put(history_.options().dt);
  out.put(static_cast<std::int64_t>(steps_));
  out.put(static_cast<std::int64_t>(sigma_.size()));
  for (const Eigen::VectorXd& s : sigma_) out.put(s);
  memory_.save_state(out);
}

void TransientSolver::restore_state(StateReader& in) {
  in.section("bem.transient_solver");
  in.expect("BEM panels", static_cast<std::int64_t>(panels_.size()));
  in.expect("BEM source panels", static_cast<std::int64_t>(panels_.source_count()));
  in.expect("history steps", static_cast<std::int64_t>(history_.options().steps));
  in.expect("dt", history_.options().dt);
  const std::int64_t steps = in.get_int();
  const std::int64_t plain = in.get_int();
  if (steps < 0 || steps > history_.options().steps + 1 || plain < 0 || plain > steps) {
    throw CheckpointError(fmt::format("{}: transient solver at step {} does not fit a history of {} steps", in.what(),
                                      steps, history_.options().steps));
  }
  std::vector<Eigen::VectorXd> sigma;
  sigma.reserve(static_cast<std::size_t>(plain));
  for (std::int64_t m = 0; m < plain; ++m) sigma.emplace_back(in.get_matrix("a step's source strengths", panels_.source_count(), 1));
  memory_.restore_state(in);
  sigma_ = std::move(sigma);
  steps_ = static_cast<int>(steps);
}

}  // namespace seakeep::bem
