// `stripcheck compare`: both solvers, the verdicts, the report.
#include "compare/app/cli.h"

#include "bem/bem.h"
#include "compare/app/compare_command.h"
#include "compare/app/converge_command.h"
#include "compare/app/report_html.h"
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
    if (scene.fem_automatic_resolution) // the echo and the report give the N the FEM used
      scene = with_fem_resolution(scene, c.fem.extra("elements_per_hertz_half_width"));
    if (c.bem.extra("load_ratio_step_halvings") > 0) // the echo gives the Q/(fP) step the BEM used
      scene = with_bem_load_ratio_step(scene, c.bem.extra("load_ratio_step"));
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
    folder.write("parameters.prm", scene.resolved_prm);
    folder.write("bem-summary.json", compare::summary_json(c.bem));
    folder.write("fem-summary.json", compare::summary_json(c.fem));
    folder.write("bem-tractions.csv", compare::tractions_csv(c.bem));
    folder.write("fem-tractions.csv", compare::tractions_csv(c.fem));
    // Each solver's files with its prefix on the file name (steps/step-001.csv ->
    // steps/fem-step-001.csv).
    auto prefixed = [](const std::string &prefix, const std::string &name) {
      const std::size_t slash = name.rfind('/');
      return slash == std::string::npos ? prefix + name : name.substr(0, slash + 1) + prefix + name.substr(slash + 1);
    };
    for (const auto &[name, content] : c.bem.extra_files)
      folder.write(prefixed("bem-", name), content);
    for (const auto &[name, content] : c.fem.extra_files)
      folder.write(prefixed("fem-", name), content);
    c.fem_model->output_results(folder.path().string(), "fem-fields", args.steps);
    // The report's figures: the overlays, then the rest (report_html.h).
    std::vector<std::pair<ReportFigure, bool>> figures;
    figures.push_back({{"overlay_p.png", r.plot_p,
                        "Pressure p/p_H of both solvers against x/a_H (the common physical coordinate of one "
                        "load), each at its own resolution; stick nodes marked."},
                       false});
    figures.push_back({{"overlay_q.png", r.plot_q,
                        "Shear q/p_H of both solvers against x/a_H, each at its own resolution; stick nodes "
                        "marked."},
                       false});
    const ReportFiles extra = report_figures(scene, c, r);
    for (const auto &[name, content] : extra.data)
      folder.write(name, content);
    for (const auto &f : extra.figures)
      figures.push_back({f, false});
    std::vector<std::pair<std::string, std::string>> scripts;
    for (const auto &[f, made] : figures)
      scripts.emplace_back(f.png.substr(0, f.png.size() - 4) + ".gp", f.script);
    const std::vector<bool> made_all = compare::run_gnuplot(folder, scripts);
    bool                    plotted  = true;
    for (std::size_t i = 0; i < figures.size(); ++i)
      {
        figures[i].second = made_all[i];
        plotted           = plotted && made_all[i];
      }
    const double t_out = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // comparison.json last, with the output time of everything above in its timing.
    std::string json = r.json;
    const std::string timing_key = "\"timing\": {";
    json.insert(json.find(timing_key) + timing_key.size(), "\"output_seconds\": " + compare::json_number(t_out) + ", ");
    folder.write("comparison.json", json);
    // comparison.md says what the page says: the figures with their captions, and the times.
    std::string md = r.markdown + "\n## Figures\n\n";
    for (const auto &[f, made] : figures)
      md += made ? "![" + f.png + "](" + f.png + ")\n\n" + f.caption + "\n\n"
                 : f.png + " was not made (gnuplot failed): " + f.caption + "\n\n";
    md += "Output (files and plots): " + compare::json_number(t_out) + " s.\n";
    folder.write("comparison.md", md);
    folder.write("report.html", report_html(scene, c, r, figures, {c.bem_seconds, c.fem_seconds, t_out}));
    folder.commit();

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
              << "  report in " << out << "/report.html and comparison.md"
              << (plotted ? "" : " (gnuplot failed: some PNGs missing)") << "\n";
    return r.outcome == Outcome::agree ? 0 : r.outcome == Outcome::disagree ? 1 : 4;
  }

} // namespace stripcheck::app::cli
