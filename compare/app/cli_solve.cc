// `stripcheck solve`: one scene through one solver.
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
  int solve(const Args &args, const Context &ctx)
  {
    if (args.scene.empty())
      throw InputError("solve: needs a scene file (stripcheck solve SCENE.prm)");
    if (args.solver != "bem" && args.solver != "fem")
      throw InputError("option --solver = " + args.solver + ": must be bem or fem");
    const Scene  scene = read_scene(args.scene, args.overrides);
    const std::string out   = ctx.quiet_rank ? std::string() : output_folder(args, "out/" + scene.name);
    FemRun              fem_run;
    compare::TractionProfile profile;
    if (args.solver == "fem")
      {
        fem_run = run_fem(scene);
        profile = fem_run.profile;
      }
    else
      profile = run_bem(scene);
    compare::check_finite(profile);
    profile.warnings = run_warnings(scene, profile);

    if (ctx.quiet_rank)
      {
        fem_run.model->output_results("", "fields", args.steps); // collective; rank 0 writes
        return 0;
      }
    compare::OutputFolder folder(out, ctx.command_line);
    if (fem_run.model)
      fem_run.model->output_results(folder.path().string(), "fields", args.steps);
    folder.write("summary.json", compare::summary_json(profile));
    folder.write("tractions.csv", compare::tractions_csv(profile));
    folder.write("parameters.prm", scene.resolved_prm);
    for (const auto &[name, content] : profile.extra_files)
      folder.write(name, content);
    bool plotted = compare::run_gnuplot(folder, "tractions.gp", compare::traction_plot_script(profile, "tractions.png"));
    for (const auto &[name, content] : profile.extra_files)
      if (name == "subsurface_axis.csv")
        plotted = compare::run_gnuplot(folder, "subsurface.gp", subsurface_plot_script("", scene.name, scene.strip_semi_thickness / profile.extra("hertz_half_width", 1.0))) && plotted;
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

} // namespace stripcheck::app::cli
