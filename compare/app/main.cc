// stripcheck: the command-line front end. Exit codes (listed in full in the usage text):
// 0 success, 1 a comparison outside its tolerance, 2 bad input or a refused output folder,
// 3 no convergence, 4 compare unresolved, 5 file-system error, 6 out of memory, 7 internal.
#include "bem/bem.h"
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
      {"solve", R"(  stripcheck solve SCENE.prm [--solver bem|fem] [--out DIR] [--set "path/entry=value"]...
      Solve one scene. Writes DIR/summary.json, DIR/tractions.csv, DIR/parameters.prm
      (the fully resolved scene) and DIR/tractions.png, only when the solve succeeds.
      DIR defaults to ./out/<scene name>/. --set overrides one scene entry, e.g.
      --set "load/b over a=0.343" or --set regime=sliding (repeatable).
)"},
      {"compare", R"(  stripcheck compare SCENE.prm [--out DIR] [--set "path/entry=value"]...
      The scene through the BEM and the FEM at the same physical load (the BEM's load for
      the scene's b/a, or the scene's load). Writes DIR/comparison.json, comparison.md,
      overlay_p.png, overlay_q.png, both solvers' summaries and tractions, fem-fields.vtu
      and parameters.prm. DIR defaults to ./out/<scene name>-compare/. Each quantity is
      judged against its tolerance (subsection compare) and both solvers' error bars:
      exit 0 when all agree, 1 when one disagrees, 4 when none disagrees but one is
      unresolved (its combined error bar exceeds the tolerance).
)"},
      {"converge", R"(  stripcheck converge SCENE.prm --solver bem|fem|both [--study resolution|increments|domain|penalty]
                     [--out DIR] [--set "path/entry=value"]...
      The speed/accuracy trade: every run timed, its error against a stated reference
      (resolution: the Richardson extrapolation of the two finest BEM runs), observed
      orders; resolution = BEM S = 5 .. 640 (.. 80 for history regimes) and FEM 2 .. 32
      elements per a_H; increments = BEM b/a step 0.04 .. 0.0025; domain = FEM domain
      factors x 0.5 .. 4; penalty = FEM penalty factor 1e1 .. 1e6 against augmented
      Lagrangian. Writes DIR/converge.csv, converge.md, converge.png, parameters.prm;
      DIR defaults to ./out/<scene name>-converge/.
)"},
      {"paper", R"(  stripcheck paper [--figure N] [--out DIR]      (N = 3 .. 10)
      Regenerate figure N of the source paper (data CSV and PNG plot) with the paper's S
      and parameters; without --figure, every figure this build has, with an index page.
      DIR defaults to ./out/paper/ (./out/paper/fig-N/ for one figure); a later run of all
      figures leaves the fig-N folders alone.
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
     solution violates the contact conditions (tensile pressure, |q| > f p)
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

  struct Args
  {
    std::string              command, scene, solver = "bem", out, study = "resolution";
    bool                     solver_given = false, help = false, figure_given = false;
    int                      figure = 0;
    std::vector<std::string> overrides;
  };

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

  // Under mpirun -np N > 1 (only `solve --solver fem` runs in parallel): every rank runs the
  // FEM; rank 0 alone writes and prints.
  unsigned int launched_ranks()
  {
    for (const char *v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
      if (const char *s = std::getenv(v))
        return static_cast<unsigned int>(std::max(1, std::atoi(s)));
    return 1;
  }
  bool        quiet_rank = false; // a rank other than 0 of a parallel run
  std::string command_line;       // recorded in every output folder's marker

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
  std::vector<std::string> run_warnings(const app::Scene &scene, const compare::TractionProfile &p)
  {
    std::vector<std::string> w;
    for (const auto &s : scene.warnings)
      if (p.solver == "fem" || s.rfind("FEM: ", 0) != 0)
        w.push_back(s);
    double node = 0; // node spacing in x/a
    for (const auto &[k, v] : p.extra_numbers)
      {
        if (p.solver == "bem" && k == "elements_per_half_width" && v > 0)
          node = 1.0 / v;
        if (p.solver == "fem" && k == "element_size_over_aH" && p.a_over_aH > 0)
          node = v / p.a_over_aH / std::max(1u, scene.fem_element_order);
      }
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

  int solve(const Args &args)
  {
    if (args.scene.empty())
      throw app::InputError("solve: needs a scene file (stripcheck solve SCENE.prm)");
    if (args.solver != "bem" && args.solver != "fem")
      throw app::InputError("option --solver = " + args.solver + ": must be bem or fem");
    const app::Scene  scene = app::read_scene(args.scene, args.overrides);
    const std::string out   = quiet_rank ? std::string() : output_folder(args, "out/" + scene.name);
    app::FemRun              fem_run;
    compare::TractionProfile profile;
    if (args.solver == "fem")
      {
        fem_run = app::run_fem(scene);
        profile = fem_run.profile;
      }
    else
      profile = app::run_bem(scene);
    compare::check_finite(profile);
    profile.warnings = run_warnings(scene, profile);

    if (quiet_rank)
      {
        fem_run.model->output_results("", "fields"); // collective; rank 0 writes
        return 0;
      }
    compare::OutputFolder folder(out, command_line);
    if (fem_run.model)
      fem_run.model->output_results(folder.path().string(), "fields");
    folder.write("summary.json", compare::summary_json(profile));
    folder.write("tractions.csv", compare::tractions_csv(profile));
    folder.write("parameters.prm", scene.resolved_prm);
    for (const auto &[name, content] : profile.extra_files)
      folder.write(name, content);
    const bool plotted = compare::run_gnuplot(folder, "tractions.gp",
                                              compare::traction_plot_script(profile, "tractions.png"));
    folder.commit();
    print_warnings(profile.warnings);

    std::cout << "stripcheck solve " << args.scene << " (" << profile.solver << ", " << profile.regime << ")\n"
              << "  b/a          = " << profile.b_over_a << "\n"
              << "  a/a_H        = " << profile.a_over_aH << "\n"
              << "  p_max/p_H    = " << profile.pmax_over_pH() << "\n"
              << "  e/a          = " << profile.e_over_a << "\n"
              << "  q_max/p_H    = " << profile.qmax_over_pH() << "\n"
              << "  max |q|/p    = " << profile.max_q_over_p() << "\n"
              << "  stick zones  = ";
    if (profile.stick_zones.empty())
      std::cout << "none";
    for (const auto &[x1, x2] : profile.stick_zones)
      std::cout << "[" << x1 << ", " << x2 << "] ";
    std::cout << "\n  normal load P = " << profile.normal_load << ", contact half-width a = "
              << profile.contact_half_width << "\n"
              << "  unknowns     = " << profile.n_unknowns << ", wall time " << profile.wall_seconds << " s\n"
              << "  outputs in   " << out << "/" << (plotted ? "" : " (gnuplot failed: tractions.gp kept, no PNG)") << "\n";
    return 0;
  }

  int mesh(const Args &args)
  {
    if (args.scene.empty())
      throw app::InputError("mesh: needs a scene file (stripcheck mesh SCENE.prm)");
    const app::Scene  scene = app::read_scene(args.scene, args.overrides);
    const std::string out   = output_folder(args, "out/" + scene.name + "-mesh");
    compare::OutputFolder folder(out, command_line);
    const std::string     info = app::write_fem_mesh(scene, (folder.path() / "mesh.vtu").string());
    folder.commit();
    std::cout << "stripcheck mesh " << args.scene << ": " << info << "\n  written to " << out << "/mesh.vtu\n";
    return 0;
  }

  double extra_number(const compare::TractionProfile &p, const std::string &key)
  {
    for (const auto &[k, v] : p.extra_numbers)
      if (k == key)
        return v;
    return 0.0;
  }

  int compare_command(const Args &args)
  {
    if (args.scene.empty())
      throw app::InputError("compare: needs a scene file (stripcheck compare SCENE.prm)");
    app::Scene        scene = app::read_scene(args.scene, args.overrides);
    const std::string out   = output_folder(args, "out/" + scene.name + "-compare");
    app::Comparison   c     = app::compare_scene(scene);
    compare::check_finite(c.bem);
    compare::check_finite(c.fem);
    c.bem.warnings = run_warnings(scene, c.bem);
    c.fem.warnings = run_warnings(scene, c.fem);
    for (const auto &w : c.bem.warnings) // the comparison lists each warning once
      if (std::find(scene.warnings.begin(), scene.warnings.end(), w) == scene.warnings.end())
        scene.warnings.push_back(w);
    for (const auto &w : c.fem.warnings)
      if (std::find(scene.warnings.begin(), scene.warnings.end(), w) == scene.warnings.end())
        scene.warnings.push_back(w);
    const app::ComparisonReport r = app::report(scene, c);

    const auto            t0 = std::chrono::steady_clock::now();
    compare::OutputFolder folder(out, command_line);
    folder.write("comparison.json", r.json);
    folder.write("comparison.md", r.markdown);
    folder.write("parameters.prm", scene.resolved_prm);
    folder.write("bem-summary.json", compare::summary_json(c.bem));
    folder.write("fem-summary.json", compare::summary_json(c.fem));
    folder.write("bem-tractions.csv", compare::tractions_csv(c.bem));
    folder.write("fem-tractions.csv", compare::tractions_csv(c.fem));
    for (const auto &[name, content] : c.bem.extra_files)
      folder.write("bem-" + name, content);
    for (const auto &[name, content] : c.fem.extra_files)
      folder.write("fem-" + name, content);
    c.fem_model->output_results(folder.path().string(), "fem-fields");
    const bool plotted = compare::run_gnuplot(folder, "overlay_p.gp", r.plot_p) &&
                         compare::run_gnuplot(folder, "overlay_q.gp", r.plot_q);
    folder.commit();
    const double t_out = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    print_warnings(scene.warnings);
    using Outcome = app::ComparisonReport::Outcome;
    auto with_error = [](const compare::Estimate &e, double raw) {
      std::ostringstream s;
      s << (e.estimated() ? e.value : raw);
      if (e.estimated())
        s << " ± " << std::setprecision(2) << e.error;
      else
        s << " (no error bar)";
      return s.str();
    };
    std::cout << "stripcheck compare " << args.scene << " (" << scene.regime << "): "
              << (r.outcome == Outcome::agree ? "AGREE" : r.outcome == Outcome::disagree ? "DISAGREE" : "UNRESOLVED")
              << "\n"
              << "  a/a_H      BEM " << with_error(c.bem.a_over_aH_estimate, c.bem.a_over_aH) << "  FEM "
              << with_error(c.fem.a_over_aH_estimate, c.fem.a_over_aH) << "\n"
              << "  p_max/p_H  BEM " << with_error(c.bem.pmax_over_pH_estimate, c.bem.pmax_over_pH()) << "  FEM "
              << with_error(c.fem.pmax_over_pH_estimate, c.fem.pmax_over_pH()) << "\n"
              << "  time: BEM " << c.bem_seconds << " s, FEM " << c.fem_seconds << " s (assembly "
              << extra_number(c.fem, "assembly_seconds") << " s, factorization "
              << extra_number(c.fem, "factorization_seconds") << " s, solves "
              << extra_number(c.fem, "solve_seconds") << " s), output " << t_out << " s\n"
              << "  report in " << out << "/comparison.md" << (plotted ? "" : " (gnuplot failed: no PNG)") << "\n";
    return r.outcome == Outcome::agree ? 0 : r.outcome == Outcome::disagree ? 1 : 4;
  }

  int converge_command(const Args &args)
  {
    if (args.scene.empty())
      throw app::InputError("converge: needs a scene file (stripcheck converge SCENE.prm --solver bem|fem|both)");
    if (!args.solver_given)
      throw app::InputError("converge: needs --solver bem|fem|both");
    const app::Scene            scene = app::read_scene(args.scene, args.overrides);
    const std::string           out   = output_folder(args, "out/" + scene.name + "-converge");
    const app::ConvergenceStudy cs    = app::converge(args.scene, args.overrides, args.solver, args.study);
    compare::OutputFolder       folder(out, command_line);
    folder.write("converge.csv", cs.csv);
    folder.write("converge.md", cs.markdown);
    folder.write("parameters.prm", scene.resolved_prm);
    const bool plotted = compare::run_gnuplot(folder, "converge.gp", cs.plot);
    folder.commit();
    std::cout << "stripcheck converge " << args.scene << " (" << args.solver << ", " << args.study << ")\n";
    for (const auto &line : cs.summary)
      std::cout << "  " << line << "\n";
    std::cout << "  table in " << out << "/converge.md" << (plotted ? "" : " (gnuplot failed: no PNG)") << "\n";
    return 0;
  }

  int paper(const Args &args)
  {
    if (!args.scene.empty())
      throw app::InputError("paper: takes no scene file");
    if (args.figure_given)
      {
        bool known = false;
        for (int f : app::paper_figures())
          known = known || f == args.figure;
        if (!known)
          {
            std::string list;
            for (int f : app::paper_figures())
              list += (list.empty() ? "" : "|") + std::to_string(f);
            throw app::InputError("option --figure = " + std::to_string(args.figure) + ": must be one of " + list);
          }
        const std::string out = output_folder(args, "out/paper/fig-" + std::to_string(args.figure));
        std::cout << "Fig. " << args.figure << ": " << app::write_paper_figure(args.figure, out, command_line) << "\n"
                  << "  written to " << out << "/\n";
        return 0;
      }
    const std::string out = output_folder(args, "out/paper");
    app::write_all_paper_figures(out, command_line);
    std::cout << "all figures written to " << out << "/ (index.md)\n";
    return 0;
  }
} // namespace

int main(int argc, char **argv)
{
  try
    {
      for (int i = 0; i < argc; ++i)
        command_line += (i ? " " : "") + std::string(i == 0 ? "stripcheck" : argv[i]);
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
          quiet_rank = fem::mpi_rank() != 0;
          if (args.command != "solve" || args.solver != "fem")
            throw app::InputError("command '" + args.command + "' under mpirun -np " + std::to_string(fem::mpi_size()) +
                                  ": only 'solve --solver fem' runs in parallel");
        }
      if (args.command == "solve")
        return solve(args);
      if (args.command == "paper")
        return paper(args);
      if (args.command == "compare")
        return compare_command(args);
      if (args.command == "converge")
        return converge_command(args);
      if (args.command == "mesh")
        return mesh(args);
      if (!args.scene.empty() || !args.overrides.empty() || !args.out.empty())
        throw app::InputError("defaults: takes no scene, --set or --out");
      std::cout << app::default_scene_text();
      return 0;
    }
  catch (const app::InputError &e)
    {
      if (!quiet_rank) std::cerr << "stripcheck: error: " << e.what() << "\n";
      return 2;
    }
  catch (const compare::OutputRefused &e)
    {
      if (!quiet_rank) std::cerr << "stripcheck: error: " << e.what() << "\n";
      return 2;
    }
  catch (const bem::InvalidArgument &e)
    {
      if (!quiet_rank) std::cerr << "stripcheck: error: " << e.what() << "\n";
      return 2;
    }
  catch (const bem::NoConvergence &e)
    {
      if (!quiet_rank) std::cerr << "stripcheck: no convergence: " << e.what() << " (iterations " << e.n_iterations
                << ", residual " << e.residual << ", stick nodes " << e.n_stick_nodes << ", slip nodes "
                << e.n_slip_nodes << "); nothing written\n";
      return 3;
    }
  catch (const fem::InvalidArgument &e)
    {
      if (!quiet_rank) std::cerr << "stripcheck: error: " << e.what() << "\n";
      return 2;
    }
  catch (const fem::NoConvergence &e)
    {
      if (!quiet_rank) std::cerr << "stripcheck: no convergence: " << e.what() << " (iterations " << e.n_iterations
                << ", residual " << e.residual << ", active pairs " << e.n_active << ", open pairs "
                << e.n_open << "); nothing written\n";
      return 3;
    }
  catch (const compare::InvalidSolution &e)
    {
      if (!quiet_rank) std::cerr << "stripcheck: no valid solution: " << e.what() << "; nothing written\n";
      return 3;
    }
  catch (const compare::NonFiniteResult &e)
    {
      if (!quiet_rank) std::cerr << "stripcheck: no convergence: " << e.what() << "\n";
      return 3;
    }
  catch (const compare::OutputFailed &e)
    {
      if (!quiet_rank) std::cerr << "stripcheck: file-system error: " << e.what() << "; nothing written\n";
      return 5;
    }
  catch (const std::filesystem::filesystem_error &e)
    {
      if (!quiet_rank) std::cerr << "stripcheck: file-system error: " << e.what() << "; nothing written\n";
      return 5;
    }
  catch (const std::bad_alloc &)
    {
      if (!quiet_rank) std::cerr << "stripcheck: out of memory: the run needs more memory than this machine gave it "
                                    "(lower the resolution); nothing written\n";
      return 6;
    }
  catch (const std::exception &e)
    {
      if (!quiet_rank) std::cerr << "stripcheck: internal error (please report): " << e.what() << "; nothing written\n";
      return 7;
    }
  catch (...)
    {
      if (!quiet_rank) std::cerr << "stripcheck: internal error (please report): an unknown exception; nothing written\n";
      return 7;
    }
}
