// Front-end wiring of the BEM: scene -> bem::Problem -> solver-neutral TractionProfile.
#pragma once

#include "bem/bem.h"
#include "compare/app/scene.h"
#include "compare/compare.h"

namespace stripcheck::app
{
  bem::Regime parse_regime(const std::string &name);

  /// The dimensionless BEM problem of a scene (b/a, or b/a_H from the load).
  bem::Problem bem_problem(const Scene &scene);

  /// Express a BEM solution in the scene's units as a solver-neutral profile.
  compare::TractionProfile bem_profile(const Scene &scene, const bem::Solution &solution,
                                       double wall_seconds);

  /// The per-step log of a history regime as CSV (steps.csv).
  std::string steps_csv(const std::vector<bem::StepRecord> &steps);

  /// Throws compare::InvalidSolution when a profile violates the contact conditions
  /// (p >= 0, |q| <= f p, to 1e-6 p_H): the formulation does not represent the scene.
  void check_contact_conditions(const Scene &scene, const compare::TractionProfile &profile);

  /// Solve the scene with the BEM (timed).
  compare::TractionProfile run_bem(const Scene &scene);
} // namespace stripcheck::app
