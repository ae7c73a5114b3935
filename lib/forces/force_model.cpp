// SPDX-License-Identifier: Apache-2.0
#include <seakeep/forces/force_model.hpp>

#include <algorithm>
#include <cmath>

#include <seakeep/core/error.hpp>

namespace seakeep::forces {

namespace {
[[noreturn]] void no_checkpoint(Level level) {
  throw ParameterError(fmt::format("checkpoints: this level {} ({}) force model does not save its state (the built-in "
                                   "models of all four levels do); run it without checkpoint and restart",
                                   static_cast<int>(level), to_string(level)));
}
}  // namespace

void ForceModel::save_state(StateWriter& /*out*/) const { no_checkpoint(level()); }

void ForceModel::restore_state(StateReader& /*in*/) { no_checkpoint(level()); }

Points vertical_stencil(const Points& points, double h) {
  SEAKEEP_VERIFY(std::isfinite(h) && h > 0.0, "field points: vertical step {} m must be positive", h);
  const Index k = points.rows();
  Points out(3 * k, 3);
  out.topRows(k) = points;
  out.middleRows(k, k) = points;
  out.bottomRows(k) = points;
  for (Index i = 0; i < k; ++i) {
    out(k + i, 2) = std::min(points(i, 2) + h, 0.0);
    out(2 * k + i, 2) = points(i, 2) - h;
  }
  return out;
}

void stencil_values(const Points& stencil, const Eigen::VectorXd& phi, Eigen::VectorXd& potential,
                    Eigen::VectorXd& dphi_dz) {
  SEAKEEP_VERIFY(stencil.rows() % 3 == 0 && phi.size() == stencil.rows(),
                 "field points: {} values for a stencil of {} points", phi.size(), stencil.rows());
  const Index k = stencil.rows() / 3;
  potential = phi.head(k);
  dphi_dz.resize(k);
  for (Index i = 0; i < k; ++i) {
    dphi_dz[i] = (phi[k + i] - phi[2 * k + i]) / (stencil(k + i, 2) - stencil(2 * k + i, 2));
  }
}

std::string_view to_string(Level level) {
  switch (level) {
    case Level::linear: return "linear";
    case Level::froude_krylov: return "froude_krylov";
    case Level::body_nonlinear: return "body_nonlinear";
    case Level::body_exact: return "body_exact";
  }
  return "unknown";
}

Mat6 MassProperties::matrix() const {
  Mat6 m = Mat6::Zero();
  m.topLeftCorner<3, 3>() = mass * Mat3::Identity();
  m.bottomRightCorner<3, 3>() = inertia;
  return m;
}

Mat3 inertia_from_radii(double mass, const Vec3& radii) {
  SEAKEEP_VERIFY(radii.allFinite() && (radii.array() > 0.0).all(),
                 "radii of gyration ({}, {}, {}) m must be positive", radii.x(), radii.y(), radii.z());
  return Mat3(mass * radii.array().square().matrix().asDiagonal());
}

MassProperties default_mass_properties(const geometry::HullParticulars& particulars,
                                       const geometry::Hydrostatics& mean_wetted, double rho) {
  SEAKEEP_VERIFY(mean_wetted.volume > 0.0, "mass properties: displaced volume {} m³ must be positive",
                 mean_wetted.volume);
  MassProperties m;
  m.mass = rho * mean_wetted.volume;
  m.cog = Vec3(mean_wetted.centre_of_buoyancy.x(), 0.0, 0.0);
  m.inertia = inertia_from_radii(
      m.mass, Vec3(0.35 * particulars.beam, 0.25 * particulars.length, 0.25 * particulars.length));
  return m;
}

namespace {
Mat3 cross_matrix(const Vec3& r) {
  Mat3 s;
  s << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return s;
}
}  // namespace

Mat6 restoring_about(const geometry::Hydrostatics& h, double mass, const Vec3& cog, double rho, double g,
                     const Vec3& about) {
  const Vec3 on_waterplane(about.x(), about.y(), 0.0);
  const Mat6 c_r = geometry::restoring_matrix(h, mass, cog, rho, g, on_waterplane);
  // Small displacements of R from those of `about`: u_R = u + θ × (R − about) = u + r × θ.
  Mat6 t = Mat6::Identity();
  t.topRightCorner<3, 3>() = cross_matrix(about - on_waterplane);
  return t.transpose() * c_r * t;
}

}  // namespace seakeep::forces
