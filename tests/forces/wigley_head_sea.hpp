// SPDX-License-Identifier: Apache-2.0
// The small force-model case of tests/forces: the Wigley hull, 8 × 3 panels a side, in a head regular
// wave of kA 0.08 at λ/L 1.2 (Singh & Sen 2007 Figs. 6–9's wave), with its default mass properties.
#pragma once

#include <memory>

#include <seakeep/forces/potential_force_model.hpp>
#include <seakeep/geometry/hulls.hpp>
#include <seakeep/geometry/hydrostatics.hpp>
#include <seakeep/geometry/panelise.hpp>

#include "../wigley_head_wave.hpp"

namespace seakeep::forces_test {

/// That case at forward speed `speed` [m/s], `steps` steps of `dt` [s], level 1 (set o.level for others).
inline forces::PotentialModelOptions wigley_head_sea(double speed, int steps, double dt) {
  const auto hull = std::make_shared<geometry::WigleyHull>();
  forces::PotentialModelOptions o;
  o.hull = hull;
  o.wave = test::wigley_head_wave(0.08);
  o.wetted_mesh = {8, 3};
  o.fk_mesh = {12, 6};
  o.fk_subdivision = 2;
  o.dt = dt;
  o.steps = steps;
  o.speed = speed;
  const auto h = geometry::compute_hydrostatics(geometry::panelise_wetted(*hull, {8, 3}));
  o.mass = forces::default_mass_properties(hull->particulars(), h, o.rho);
  return o;
}

}  // namespace seakeep::forces_test
