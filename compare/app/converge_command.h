// `stripcheck converge`: the speed/accuracy trade of each solver, measured.
#pragma once

#include <string>
#include <vector>

namespace stripcheck::app
{
  struct ConvergenceStudy
  {
    std::string csv, markdown, plot; // converge.csv, converge.md, converge.gp (-> converge.png)
    std::vector<std::string> summary; // one line per run
  };

  /// solvers: bem | fem | both. study: resolution (S = 5 .. 640, or .. 80 for history
  /// regimes; FEM 2 .. 32 elements per a_H), increments (BEM b/a step), domain (FEM domain
  /// factors x 0.5 .. 4) or penalty (FEM penalty factor 1e1 .. 1e6 against augmented
  /// Lagrangian). Every run at one physical load.
  ConvergenceStudy converge(const std::string &scene_file, const std::vector<std::string> &overrides,
                            const std::string &solvers, const std::string &study);
} // namespace stripcheck::app
