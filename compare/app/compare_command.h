// `stripcheck compare`: the scene through both solvers at one physical load, and the
// discrepancy report (comparison.json, comparison.md, overlay plots).
#pragma once

#include "compare/app/scene.h"
#include "compare/compare.h"
#include "fem/fem.h"

#include <memory>
#include <string>
#include <vector>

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
    /// The verdict table as comparison.md shows it, one row per quantity: quantity, BEM, FEM,
    /// difference, combined error, tolerance, verdict (agree | disagree | unresolved), note.
    std::vector<std::vector<std::string>> table;
    std::size_t n_agree = 0, n_disagree = 0, n_unresolved = 0;
    /// FEM - BEM on the common traction grid with the combined error band (difference.csv:
    /// x_over_a, p_difference, p_band, q_difference, q_band; bands empty when not estimated).
    std::string difference_csv;
  };

  /// What part of the FEM - BEM discrepancy is the half-plane roller (issue 14): one
  /// paragraph for comparison.md and report.html, from the measured law of `converge --study
  /// roller` (scene.h, HalfPlaneErrorLaw) at the scene's a/R. With fem/roller model = disc the
  /// FEM has the real roller and the BEM the half-plane: that share of the a/a_H and p_max/p_H
  /// differences is expected from the idealisation alone; with the half-plane FEM neither
  /// solver has it, and the same law says how far both may be from the real roller.
  std::string roller_attribution(const Scene &scene, const compare::TractionProfile &bem,
                                 const compare::TractionProfile &fem);

  /// The discrepancies against the scene's tolerances (subsection compare) and both
  /// solvers' error bars.
  ComparisonReport report(const Scene &scene, const Comparison &comparison);
} // namespace stripcheck::app
