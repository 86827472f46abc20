// Internal to `stripcheck paper`: the figure makers and the shared incremental runs.
#pragma once

#include "bem/bem.h"
#include "compare/compare.h"

#include <optional>
#include <string>
#include <vector>

namespace stripcheck::app::paper
{
  struct FigureReport
  {
    std::string title, paper_says, we_find;
    std::vector<std::string> plots, data; // file names in the folder
  };

  /// A converged step in Hertz units (x/a, p/p_H, q/p_H, u_rel 2R/a_H^2).
  struct Snapshot
  {
    double b_over_a = 0, load_ratio = 0, a_over_aH = 0;
    std::vector<double> x_over_a, p_over_pH, q_over_pH, u_rel;
    std::vector<bem::NodeState> state;
  };
  Snapshot normalise(const bem::StepView &v);

  /// One incremental run and the snapshots taken at its waypoints (b/a) or marks (Q/(fP)).
  struct HistoryRun
  {
    bem::Solution solution;
    std::vector<Snapshot> snapshots;
  };
  /// contact: mindlin's reading; the paper's (fixed) unless a figure says otherwise.
  HistoryRun run_history(bem::Regime regime, unsigned S, double B_end, double f, double ratio,
                         const std::vector<double> &waypoints, const std::vector<double> &ratio_marks,
                         bem::MindlinContact contact = bem::MindlinContact::fixed);

  /// The paper's runs, each computed once and shared by the figures that plot it.
  class Runs
  {
  public:
    const HistoryRun &adhesive() // Figs. 5, 10: S = 10, b/a from 20 to 0.05
    {
      if (!adhesive_)
        adhesive_ = run_history(bem::Regime::adhesive, 10, 0.05, 0.0, 0.0, {2, 1, 0.5, 0.343, 0.2, 0.1}, {});
      return *adhesive_;
    }
    const HistoryRun &frictional() // Figs. 6, 7: f = 0.2, S = 20
    {
      if (!frictional_)
        frictional_ = run_history(bem::Regime::frictional, 20, 0.05, 0.2, 0.0, {2, 1, 0.6, 0.343, 0.2, 0.1}, {});
      return *frictional_;
    }
    const HistoryRun &mindlin() // Figs. 8, 9: b/a = 1, f = 0.2, S = 20, Q/(fP) to 0.98
    {
      if (!mindlin_)
        mindlin_ = run_history(bem::Regime::mindlin, 20, 1.0, 0.2, 0.98, {}, {0.2, 0.4, 0.6, 0.8, 0.96});
      return *mindlin_;
    }

  private:
    std::optional<HistoryRun> adhesive_, frictional_, mindlin_;
  };

  /// One colour per series across every figure (issue 12): a b/a or Q/(fP) series by its
  /// label ("b/a = 0.5", "Q/fP = 0.4") and a quantity by its name ("a/a_H", "p_max/p_H",
  /// "q_max/p_H", "max |q|/p", "c/a", "Hertz"); the same label is the same colour everywhere.
  std::string colour(const std::string &series);

  std::string num(double v, int digits = 4);
  std::string csv(const std::vector<std::string> &names, const std::vector<std::vector<double>> &cols);
  std::string plot_header(const std::string &png, const std::string &title, const std::string &xlabel,
                          const std::string &ylabel);

  FigureReport figure_5(const compare::OutputFolder &folder, Runs &runs);
  FigureReport figure_6(const compare::OutputFolder &folder, Runs &runs);
  FigureReport figure_7(const compare::OutputFolder &folder, Runs &runs);
  FigureReport figure_8(const compare::OutputFolder &folder, Runs &runs);
  FigureReport figure_9(const compare::OutputFolder &folder, Runs &runs);
  /// Fig. 10's adhesive curve (columns b/a, b/a_H, a/a_H, p_max/p_H, every step of the S = 10
  /// run) and what it shows: the p_max peak and its resolution (the same b/a at S = 20, 40),
  /// the largest differences from frictionless at the same S and b/a, the q_max peak.
  struct AdhesiveCurve
  {
    double p_peak = 0, B_peak = 0, Bh_peak = 0, p_end = 0, p_peak_S20 = 0, p_peak_S40 = 0;
    double max_dA = 0, max_dp = 0, B_qmax = 0;
  };
  AdhesiveCurve adhesive_fig10(Runs &runs, std::vector<std::vector<double>> &cols);
} // namespace stripcheck::app::paper
