// `stripcheck compare`: the scene through both solvers at one physical load, and the
// discrepancy report (comparison.json, comparison.md, overlay plots).
#pragma once

#include "compare/app/scene.h"
#include "compare/compare.h"
#include "fem/fem.h"

#include <memory>
#include <string>

namespace stripcheck::app
{
  struct Comparison
  {
    compare::TractionProfile bem, fem;
    double bem_seconds = 0, fem_seconds = 0;
    std::unique_ptr<fem::StripRollerModel> fem_model; // for the FEM's field output
  };

  /// Solve with the BEM, then with the FEM at the BEM's load.
  Comparison compare_scene(const Scene &scene);

  struct ComparisonReport
  {
    /// agree: every quantity agrees (exit 0); disagree: some quantity differs by more than
    /// its tolerance while the error bars are within it (exit 1); unresolved: none
    /// disagrees, but some combined error bar exceeds its tolerance (exit 4).
    enum class Outcome
    {
      agree,
      disagree,
      unresolved
    } outcome = Outcome::agree;
    bool all_pass = false; // outcome == agree
    std::string json, markdown, plot_p, plot_q; // plot_*: gnuplot scripts
  };

  /// The discrepancies against the scene's tolerances (subsection compare) and both
  /// solvers' error bars.
  ComparisonReport report(const Scene &scene, const Comparison &comparison);
} // namespace stripcheck::app
