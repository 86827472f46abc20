// `stripcheck compare`: both solvers, the verdicts, the report.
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
  int compare(const Args &args, const Context &ctx)
  {
    if (args.scene.empty())
      throw InputError("compare: needs a scene file (stripcheck compare SCENE.prm)");
    Scene        scene = read_scene(args.scene, args.overrides);
    const std::string out   = output_folder(args, "out/" + scene.name + "-compare");
    Comparison   c     = compare_scene(scene);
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
    const ComparisonReport r = report(scene, c);

    const auto            t0 = std::chrono::steady_clock::now();
    compare::OutputFolder folder(out, ctx.command_line);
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
    using Outcome = ComparisonReport::Outcome;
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
              << c.fem.extra("assembly_seconds") << " s, factorization "
              << c.fem.extra("factorization_seconds") << " s, solves "
              << c.fem.extra("solve_seconds") << " s), output " << t_out << " s\n"
              << "  report in " << out << "/comparison.md" << (plotted ? "" : " (gnuplot failed: no PNG)") << "\n";
    return r.outcome == Outcome::agree ? 0 : r.outcome == Outcome::disagree ? 1 : 4;
  }

} // namespace stripcheck::app::cli
