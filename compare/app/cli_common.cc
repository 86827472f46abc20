// Shared by the commands: output folders and warnings.
#include "compare/app/cli.h"

#include "bem/bem.h"
#include "compare/app/compare_command.h"
#include "compare/app/converge_command.h"
#include "compare/app/paper.h"
#include "compare/app/run_bem.h"
#include "compare/app/run_fem.h"
#include "fem/fem.h"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace stripcheck::app::cli
{
  /// The output folder of a command: refused (exit 2) before any solve when it may not
  /// be used, so that a long run is not wasted on a folder it could not write.
  std::string output_folder(const Args &args, const std::string &default_path)
  {
    const std::string out = args.out.empty() ? default_path : args.out;
    compare::check_output_target(out);
    return out;
  }

  /// The scene's warnings that concern `solver` ("bem" drops the FEM's), plus what the
  /// result shows: a stick zone narrower than three node spacings of the solver.
  std::vector<std::string> run_warnings(const Scene &scene, const compare::TractionProfile &p)
  {
    std::vector<std::string> w = p.warnings; // the run's own (run_fem_at: an automatic N short of its target)
    for (const auto &s : scene.warnings)
      if (p.solver == "fem" || s.rfind("FEM: ", 0) != 0)
        w.push_back(s);
    double node = 0; // node spacing in x/a
    if (p.solver == "bem" && p.extra("elements_per_half_width") > 0)
      node = 1.0 / p.extra("elements_per_half_width");
    if (p.solver == "fem" && p.a_over_aH > 0)
      node = p.extra("element_size_over_aH") / p.a_over_aH / std::max(1u, scene.fem_element_order);
    // Indentation (adhesive, frictional) and Mindlin have one stick zone; several mean the
    // load steps were too coarse for the mesh (at N = 32, 40 steps split b/a = 1.5 into 5).
    if (p.stick_zones.size() > 1 && is_history_regime(scene.regime))
      w.push_back(std::string(p.solver == "bem" ? "BEM" : "FEM") + ": " + std::to_string(p.stick_zones.size()) +
                  " stick zones where the regime has one: the load increments are too coarse for the mesh" +
                  (p.solver == "fem" ? " (raise fem/load increments, or set it to 0 for max(40, 4N))"
                   : scene.regime == "mindlin" || scene.regime == "fretting"
                     ? " (lower bem/load ratio step, the Q increments, or set it to 0 for min(0.02, " +
                         compare::json_number(automatic_load_ratio_spacings(scene.regime)) + "/S))"
                     : std::string(" (lower bem/b over a step)")));
    for (const auto &[x1, x2] : p.stick_zones)
      if (node > 0 && x2 - x1 < 3 * node)
        w.push_back(std::string(p.solver == "bem" ? "BEM" : "FEM") + ": a stick zone [" + compare::json_number(x1) +
                    ", " + compare::json_number(x2) + "] is narrower than three node spacings (" +
                    compare::json_number(node) + " a each): its boundaries are not resolved; refine");
    return w;
  }

  void print_warnings(const std::vector<std::string> &w)
  {
    for (const auto &s : w)
      std::cerr << "stripcheck: warning: " << s << "\n";
  }


} // namespace stripcheck::app::cli
