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
  namespace
  {
    // Fretting: the hysteresis loops, Q/(fP) against the roller's translation of steps.csv
    // (2R/a_H^2 units: BEM -delta_t of note 1, FEM the roller's translation) less its linear fit
    // in Q; and, BEM, the slip over the last half cycles at the turning points (tractions.csv).
    std::string fretting_plot_script(const compare::TractionProfile &p, const std::string &name)
    {
      const bool bem = p.solver == "bem";
      std::ostringstream g;
      g << "set terminal pngcairo size " << (bem ? 1400 : 800) << ",600\nset output 'fretting_loop.png'\n"
        << "set datafile separator ','\nset grid\n";
      if (bem)
        g << "set multiplot layout 1,2 title '" << name << " (" << p.solver << "): fretting'\n";
      // Every cycle (cycle >= 1: BEM column 15, FEM 21), Q/fP (8 or 4) against the roller's
      // translation (-delta_t, column 11, or 7) less its straight-line fit in Q over them: the
      // 2D shift's origin and its part linear in Q are arbitrary (README, Fretting), so what
      // is drawn is the loop's nonlinear part, whose area is the loop energy.
      const std::string cyc = bem ? "$15" : "$21", q = bem ? "($8)" : "($4)", x = bem ? "(-$11)" : "($7)";
      std::ostringstream w;
      w.precision(4);
      w << p.extra("energy_per_cycle_normalised");
      g << "set title 'hysteresis loops, every cycle (W* of the last = " << w.str() << ")'\n"
        << "set xlabel 'roller translation 2R/a_H^2" << (bem ? " (BEM: -delta_t)" : "")
        << " less its linear fit in Q'\nset ylabel 'Q/(fP)'\nset key top left\n"
        << "stats 'steps.csv' skip 1 using (" << cyc << " >= 1 ? " << q << " : 1/0):" << x << " nooutput name 'L'\n"
        << "plot 'steps.csv' skip 1 using (" << cyc << " >= 1 ? " << x << " - (L_slope * " << q
        << " + L_intercept) : 1/0):" << q << " with linespoints pt 7 ps 0.4 title '" << p.solver << "'\n";
      if (bem)
        g << "set title 'slip over the last half cycles'\nset xlabel 'x/a'\nset ylabel 'slip u_{rel} 2R/a_H^2'\n"
          << "set key bottom center\nplot 'tractions.csv' every ::1 using 1:6 with linespoints pt 7 ps 0.4 title "
             "'-Q* to +Q*', '' every ::1 using 1:7 with linespoints pt 6 ps 0.4 title '+Q* to -Q*'\n"
          << "unset multiplot\n";
      return g.str();
    }
  } // namespace

  int solve(const Args &args, const Context &ctx)
  {
    if (args.scene.empty())
      throw InputError("solve: needs a scene file (stripcheck solve SCENE.prm)");
    if (args.solver != "bem" && args.solver != "fem")
      throw InputError("option --solver = " + args.solver + ": must be bem or fem");
    Scene        scene = read_scene(args.scene, args.overrides);
    const std::string out   = ctx.quiet_rank ? std::string() : output_folder(args, "out/" + scene.name);
    FemRun              fem_run;
    compare::TractionProfile profile;
    if (args.solver == "fem")
      {
        fem_run = run_fem(scene);
        profile = fem_run.profile;
        if (scene.fem_automatic_resolution) // the echo gives the N the run used
          scene = with_fem_resolution(scene, profile.extra("elements_per_hertz_half_width"));
      }
    else
      {
        profile = run_bem(scene);
        if (profile.extra("load_ratio_step_halvings") > 0) // the echo gives the Q/(fP) step used
          scene = with_bem_load_ratio_step(scene, profile.extra("load_ratio_step"));
      }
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
    std::vector<std::pair<std::string, std::string>> scripts = {
      {"tractions.gp", compare::traction_plot_script(profile, "tractions.png")}};
    if (scene.regime == "fretting")
      scripts.emplace_back("fretting_loop.gp", fretting_plot_script(profile, scene.name));
    for (const auto &[name, content] : profile.extra_files)
      if (name == "subsurface_axis.csv")
        scripts.emplace_back("subsurface.gp",
                             subsurface_plot_script("", scene.name,
                                                    scene.strip_semi_thickness / profile.extra("hertz_half_width", 1.0)));
    const std::vector<bool> made = compare::run_gnuplot(folder, scripts);
    const bool plotted = std::all_of(made.begin(), made.end(), [](bool m) { return m; });
    folder.commit();
    print_warnings(profile.warnings);

    // The best estimate with its error bar and the run's own value, as in summary.json.
    auto with_bar = [](const compare::Estimate &e, double raw) {
      std::ostringstream o;
      if (e.estimated())
        o << e.value << " +- " << e.error << " (raw " << raw << ")";
      else
        o << raw << " (no error bar)";
      return o.str();
    };
    std::cout << "stripcheck solve " << args.scene << " (" << profile.solver << ", " << profile.regime << ")\n"
              << "  b/a          = " << with_bar(profile.b_over_a_estimate(), profile.b_over_a) << "\n"
              << "  a/a_H        = " << with_bar(profile.a_over_aH_estimate, profile.a_over_aH) << "\n"
              << "  p_max/p_H    = " << with_bar(profile.pmax_over_pH_estimate, profile.pmax_over_pH()) << "\n"
              << "  e/a          = " << with_bar(profile.e_over_a_estimate, profile.e_over_a) << "\n"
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
