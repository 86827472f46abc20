// The command-line front end, one file per command (cli_*.cc); main.cc parses the
// arguments, dispatches and maps every failure to its documented exit code.
#pragma once

#include "compare/app/scene.h"
#include "compare/compare.h"

#include <string>
#include <vector>

namespace stripcheck::app::cli
{
  /// The parsed command line.
  struct Args
  {
    std::string              command, scene, solver = "bem", out, study = "resolution";
    bool                     solver_given = false, help = false, figure_given = false;
    bool                     steps = false; // --steps: per-step FEM fields (steps/step-NNN.vtu)
    int                      figure = 0;
    std::vector<std::string> overrides;
  };

  /// What every command needs besides its arguments.
  struct Context
  {
    bool        quiet_rank = false; // a rank other than 0 of a parallel run: compute, write nothing
    std::string command_line;       // recorded in every output folder's marker
  };

  /// The output folder of a command (DIR or the default), refused (OutputRefused, exit 2)
  /// before any solve when it may not be used.
  std::string output_folder(const Args &args, const std::string &default_path);
  /// The scene's warnings that concern the profile's solver, plus what the result shows.
  std::vector<std::string> run_warnings(const Scene &scene, const compare::TractionProfile &profile);
  void                     print_warnings(const std::vector<std::string> &warnings);

  int solve(const Args &args, const Context &ctx);
  int mesh(const Args &args, const Context &ctx);
  int compare(const Args &args, const Context &ctx);
  int converge(const Args &args, const Context &ctx);
  int paper(const Args &args, const Context &ctx);
} // namespace stripcheck::app::cli
