// stripcheck: the command-line front end. Exit codes (listed in full in the usage text):
// 0 success, 1 a comparison outside its tolerance, 2 bad input or a refused output folder,
// 3 no convergence or no valid solution, 4 compare unresolved, 5 file-system error, 6 out of memory, 7 internal.
#include "bem/bem.h"
#include "compare/app/cli.h"
#include "compare/app/compare_command.h"
#include "compare/app/converge_command.h"
#include "compare/app/paper.h"
#include "compare/app/run_bem.h"
#include "compare/app/run_fem.h"
#include "compare/app/scene.h"
#include "compare/compare.h"
#include "fem/fem.h"

#include <chrono>
#include <cstring>
#include <filesystem>
#include <new>
#include <algorithm>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  using namespace stripcheck;

  // One usage text per command (`stripcheck COMMAND --help`); `stripcheck --help` prints all.
  const std::vector<std::pair<std::string, std::string>> &command_usage()
  {
    static const std::vector<std::pair<std::string, std::string>> u = {
      {"solve", R"(  stripcheck solve SCENE.prm [--solver bem|fem] [--out DIR] [--steps] [--set "path/entry=value"]...
      Solve one scene. Writes DIR/summary.json, DIR/tractions.csv, DIR/parameters.prm
      (the fully resolved scene) and DIR/tractions.png, only when the solve succeeds;
      --solver fem adds fields.vtu/.pvd and, in the history regimes, steps.csv and
      steps/step-NNN.csv (with --steps also every step's fields, steps/step-NNN.vtu).
      DIR defaults to ./out/<scene name>/. --set overrides one scene entry, e.g.
      --set "load/b over a=0.343" or --set regime=sliding (repeatable).
)"},
      {"compare", R"(  stripcheck compare SCENE.prm [--out DIR] [--steps] [--set "path/entry=value"]...
      The scene through the BEM and the FEM at the same physical load (the BEM's load for
      the scene's b/a, or the scene's load). Writes DIR/report.html (the page: verdicts,
      figures, times, scene), comparison.json, comparison.md, the figures' PNGs, both
      solvers' summaries and tractions, fem-fields.vtu and parameters.prm; per-step files
      in DIR/steps/ (--steps: also the FEM's per-step fields). DIR defaults to ./out/<scene name>-compare/. Each quantity is
      judged against its tolerance (subsection compare) and both solvers' error bars:
      exit 0 when all agree, 1 when one disagrees, 4 when none disagrees but one is
      unresolved (its combined error bar exceeds the tolerance).
)"},
      {"converge", R"(  stripcheck converge SCENE.prm --solver bem|fem|both [--study resolution|increments|domain|penalty|roller]
                     [--out DIR] [--set "path/entry=value"]...
      The speed/accuracy trade: every run timed, its error against a stated reference
      (resolution: each solver's finest level with its own error estimate; the errors
      against both and the more accurate, orders where that reference is resolved); resolution = BEM S = 5 .. 640 (.. 320 for history regimes, .. 160 in fretting,
      where W* takes the stick end's place) and FEM 2 .. 32
      elements per a_H; increments = BEM b/a step 0.04 .. 0.0025; domain = FEM domain
      factors x 0.5 .. 4; penalty = FEM penalty factor 1e1 .. 1e6 against augmented
      Lagrangian. Writes DIR/converge.csv, converge.md, converge.png, parameters.prm;
      DIR defaults to ./out/<scene name>-converge/. Under mpirun -np N the solves are
      spread over the ranks (the same table; rank 0 writes).
)"},
      {"paper", R"(  stripcheck paper [--figure N] [--out DIR]      (N = 3 .. 10; 11: fretting, beyond the paper)
      Regenerate figure N of the source paper (data CSV and PNG plot) with the paper's S
      and parameters; without --figure, every figure this build has, with an index page.
      DIR defaults to ./out/paper/ (./out/paper/fig-N/ for one figure); a later run of all
      figures leaves the fig-N folders alone. Under mpirun -np N the figures (and Fig. 11's
      fretting runs) are spread over the ranks (the same files; rank 0 writes).
)"},
      {"mesh", R"(  stripcheck mesh SCENE.prm [--out DIR] [--set "path/entry=value"]...
      Write the finite-element mesh of the scene (subsection fem; sized from b and the
      load's a_H) as DIR/mesh.vtu. DIR defaults to ./out/<scene name>-mesh/.
)"},
      {"defaults", R"(  stripcheck defaults
      Print a complete scene file: every entry, its default, allowed values and meaning.
)"},
    };
    return u;
  }

  const char *usage_head = "stripcheck — cross-check of two solutions of the roller/elastic-strip contact problem\n\nUsage:\n";

  const char *usage_tail = R"(  stripcheck --help | stripcheck COMMAND --help
      This text, or one command's.

Output folders (--out): stripcheck writes a folder in full or not at all, marks it with a
.stripcheck file listing what it wrote, and on a later run replaces only those entries. It
refuses (exit 2, nothing touched) the root, home and working folders and their ancestors,
an existing file, and any existing folder it did not make.

Exit codes:
  0  success (compare: every quantity agrees)
  1  compare: some quantity disagrees (difference > tolerance, error bars within it)
  2  bad input: a scene entry, option or value (the message names the entry, its value and
     the rule), or an output folder stripcheck may not use
  3  a solver did not converge (iterations, residual and set sizes are reported), or its
     solution is not valid (a non-finite value, or a state that violates the contact
     conditions: tensile pressure, |q| > f p)
  4  compare: nothing disagrees, but some quantity is unresolved (its combined error bar
     exceeds its tolerance: the resolution is too coarse to tell)
  5  file-system error while writing the outputs (the message names the path and reason)
  6  out of memory
  7  internal error (a defect of stripcheck: please report the message)
In every failing case nothing is written: no output folder appears or changes.
)";

  std::string usage_text(const std::string &command = "")
  {
    std::string s = usage_head;
    for (const auto &[name, text] : command_usage())
      if (command.empty() || name == command)
        s += text;
    if (command.empty())
      s += usage_tail;
    return s;
  }

  using app::cli::Args;

  Args parse_args(int argc, char **argv)
  {
    Args a;
    if (argc < 2)
      throw app::InputError("no command given: see 'stripcheck --help'");
    a.command = argv[1];
    auto value = [&](int &i, const std::string &opt) -> std::string {
      if (i + 1 >= argc)
        throw app::InputError("option " + opt + ": needs a value");
      return argv[++i];
    };
    for (int i = 2; i < argc; ++i)
      {
        const std::string s = argv[i];
        if (s == "--solver")
          {
            a.solver       = value(i, s);
            a.solver_given = true;
          }
        else if (s == "--study")
          a.study = value(i, s);
        else if (s == "--out")
          a.out = value(i, s);
        else if (s == "--set")
          a.overrides.push_back(value(i, s));
        else if (s == "--figure")
          {
            const std::string v = value(i, s);
            try
              {
                std::size_t used = 0;
                a.figure         = std::stoi(v, &used);
                a.figure_given   = true;
                if (used != v.size())
                  throw std::invalid_argument(v);
              }
            catch (const std::exception &)
              {
                throw app::InputError("option --figure = " + v + ": must be a figure number");
              }
          }
        else if (s == "--steps")
          a.steps = true;
        else if (s == "--help" || s == "-h")
          a.help = true;
        else if (!s.empty() && s[0] == '-')
          throw app::InputError("option " + s + ": unknown (see 'stripcheck " + a.command + " --help')");
        else if (a.scene.empty())
          a.scene = s;
        else
          throw app::InputError("argument '" + s + "': unexpected (one scene file per command)");
      }
    return a;
  }

  // Under mpirun -np N > 1: `solve --solver fem` runs its one FEM model on every rank (the
  // condensation's columns split between them); `converge` and `paper` spread their
  // independent solves over the ranks (compare/app/ranks.h). Rank 0 alone writes and prints.
  unsigned int launched_ranks()
  {
    for (const char *v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
      if (const char *s = std::getenv(v))
        return static_cast<unsigned int>(std::max(1, std::atoi(s)));
    return 1;
  }
  app::cli::Context ctx;

} // namespace

int main(int argc, char **argv)
{
  try
    {
      for (int i = 0; i < argc; ++i)
        ctx.command_line += (i ? " " : "") + std::string(i == 0 ? "stripcheck" : argv[i]);
      if (argc >= 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0 ||
                        std::strcmp(argv[1], "help") == 0))
        {
          const std::string which = argc >= 3 ? argv[2] : "";
          if (!which.empty() && usage_text(which) == usage_head)
            throw app::InputError("help " + which + ": no such command (solve | compare | converge | mesh | paper | defaults)");
          std::cout << usage_text(which);
          return 0;
        }
      const Args args = parse_args(argc, argv);
      const bool known = std::any_of(command_usage().begin(), command_usage().end(),
                                     [&](const auto &u) { return u.first == args.command; });
      if (!known)
        throw app::InputError("command '" + args.command + "': unknown (solve | compare | converge | mesh | paper | defaults | --help)");
      if (args.help)
        {
          std::cout << usage_text(args.command);
          return 0;
        }
      if (launched_ranks() > 1)
        {
          ctx.quiet_rank = fem::mpi_rank() != 0;
          const bool parallel = (args.command == "solve" && args.solver == "fem") || args.command == "converge" ||
                                args.command == "paper";
          if (!parallel)
            throw app::InputError("command '" + args.command + "'" +
                                  (args.command == "solve" ? " --solver " + args.solver : std::string()) +
                                  " under mpirun -np " + std::to_string(fem::mpi_size()) +
                                  ": only 'solve --solver fem', 'converge' and 'paper' run in parallel");
        }
      if (args.command == "solve")
        return app::cli::solve(args, ctx);
      if (args.command == "paper")
        return app::cli::paper(args, ctx);
      if (args.command == "compare")
        return app::cli::compare(args, ctx);
      if (args.command == "converge")
        return app::cli::converge(args, ctx);
      if (args.command == "mesh")
        return app::cli::mesh(args, ctx);
      if (!args.scene.empty() || !args.overrides.empty() || !args.out.empty())
        throw app::InputError("defaults: takes no scene, --set or --out");
      std::cout << app::default_scene_text();
      return 0;
    }
  catch (const app::InputError &e)
    {
      if (!ctx.quiet_rank) std::cerr << "stripcheck: error: " << e.what() << "\n";
      return 2;
    }
  catch (const compare::OutputRefused &e)
    {
      if (!ctx.quiet_rank) std::cerr << "stripcheck: error: " << e.what() << "\n";
      return 2;
    }
  catch (const bem::InvalidArgument &e)
    {
      if (!ctx.quiet_rank) std::cerr << "stripcheck: error: " << e.what() << "\n";
      return 2;
    }
  catch (const bem::NoConvergence &e)
    {
      if (!ctx.quiet_rank) std::cerr << "stripcheck: no convergence: " << e.what() << " (iterations " << e.n_iterations
                << ", residual " << e.residual << ", stick nodes " << e.n_stick_nodes << ", slip nodes "
                << e.n_slip_nodes << "); nothing written\n";
      return 3;
    }
  catch (const fem::InvalidArgument &e)
    {
      if (!ctx.quiet_rank) std::cerr << "stripcheck: error: " << e.what() << "\n";
      return 2;
    }
  catch (const fem::NoConvergence &e)
    {
      if (!ctx.quiet_rank) std::cerr << "stripcheck: no convergence: " << e.what() << " (iterations " << e.n_iterations
                << ", residual " << e.residual << ", active pairs " << e.n_active << ", open pairs "
                << e.n_open << "); nothing written\n";
      return 3;
    }
  catch (const compare::InvalidSolution &e)
    {
      if (!ctx.quiet_rank) std::cerr << "stripcheck: no valid solution: " << e.what() << "; nothing written\n";
      return 3;
    }
  catch (const compare::NonFiniteResult &e)
    {
      if (!ctx.quiet_rank) std::cerr << "stripcheck: no valid solution: " << e.what() << "\n";
      return 3;
    }
  catch (const compare::OutputFailed &e)
    {
      if (!ctx.quiet_rank) std::cerr << "stripcheck: file-system error: " << e.what() << "; nothing written\n";
      return 5;
    }
  catch (const std::filesystem::filesystem_error &e)
    {
      if (!ctx.quiet_rank) std::cerr << "stripcheck: file-system error: " << e.what() << "; nothing written\n";
      return 5;
    }
  catch (const std::bad_alloc &)
    {
      if (!ctx.quiet_rank) std::cerr << "stripcheck: out of memory: the run needs more memory than this machine gave it "
                                    "(lower the resolution); nothing written\n";
      return 6;
    }
  catch (const std::exception &e)
    {
      if (!ctx.quiet_rank) std::cerr << "stripcheck: internal error (please report): " << e.what() << "; nothing written\n";
      return 7;
    }
  catch (...)
    {
      if (!ctx.quiet_rank) std::cerr << "stripcheck: internal error (please report): an unknown exception; nothing written\n";
      return 7;
    }
}
