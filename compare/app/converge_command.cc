// `stripcheck converge`: the speed/accuracy trade, measured. Each run is the scene with a
// few entries overridden (S, FEM resolution, domain factors, penalty, load increment),
// timed, and compared with a reference (stated in the table).
#include "compare/app/converge_command.h"

#include "compare/app/run_bem.h"
#include "compare/app/run_fem.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace stripcheck::app
{
  namespace
  {
    struct Run
    {
      std::string solver, parameter;
      double value = 0;
      compare::TractionProfile profile;
      double seconds = 0;
    };

    std::string fmt(double v, int digits = 6)
    {
      std::ostringstream s;
      s << std::setprecision(digits) << v;
      return s.str();
    }

    bool history(const Scene &s) { return s.regime == "adhesive" || s.regime == "frictional" || s.regime == "mindlin"; }

    Run run_one(const std::string &solver, const std::string &scene_file, std::vector<std::string> overrides,
                const std::string &parameter, double value, double load)
    {
      const Scene scene = read_scene(scene_file, overrides);
      Run r{solver, parameter, value, {}, 0};
      const auto t0 = std::chrono::steady_clock::now();
      if (solver == "bem")
        r.profile = run_bem(scene);
      else
        r.profile = run_fem_at(scene, load).profile;
      r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      compare::check_finite(r.profile);
      return r;
    }

    double stick_end(const compare::TractionProfile &p)
    {
      return p.stick_zones.empty() ? std::nan("") : p.stick_zones.front().second;
    }
  } // namespace

  ConvergenceStudy converge(const std::string &scene_file, const std::vector<std::string> &overrides,
                            const std::string &solvers, const std::string &study)
  {
    const Scene base = read_scene(scene_file, overrides);
    const bool want_bem = solvers == "bem" || solvers == "both";
    const bool want_fem = solvers == "fem" || solvers == "both";
    if (!want_bem && !want_fem)
      throw InputError("option --solver = " + solvers + ": must be bem, fem or both");
    // One physical load for every run: the scene's, or the BEM's for its b/a.
    const double load = scene_normal_load(base);
    auto with = [&](std::vector<std::string> extra) {
      std::vector<std::string> o = overrides;
      o.insert(o.end(), extra.begin(), extra.end());
      return o;
    };
    ConvergenceStudy cs;
    std::vector<Run> runs;
    std::string reference_rule;
    if (study == "resolution")
      {
        if (want_bem)
          for (unsigned S = 5; S <= (history(base) ? 80u : 640u); S *= 2)
            runs.push_back(run_one("bem", scene_file, with({"bem/elements per half-width=" + std::to_string(S)}), "S",
                                   S, load));
        if (want_fem)
          for (unsigned N = 2; N <= 32; N *= 2)
            runs.push_back(run_one("fem", scene_file, with({"fem/elements per hertz half-width=" + std::to_string(N)}),
                                   "elements per a_H", N, load));
        reference_rule = want_bem ? "Richardson extrapolation of the two finest BEM runs, 2 X(2S) - X(S) (the BEM "
                                    "error is O(1/S)); tractions against the finest BEM run"
                                  : "the finest FEM run";
      }
    else if (study == "increments")
      {
        if (!history(base) || want_bem == want_fem)
          throw InputError("option --study = increments: needs --solver bem or --solver fem and a history regime "
                           "(adhesive, frictional, mindlin)");
        if (want_bem)
          {
            for (double step : {0.04, 0.02, 0.01, 0.005, 0.0025})
              runs.push_back(run_one("bem", scene_file, with({"bem/b over a step=" + fmt(step)}), "b/a step", step, load));
            reference_rule = "the finest increment (0.0025)";
          }
        else
          {
            // The FEM's normal-load steps (and, mindlin, its Q steps in proportion).
            for (unsigned n : {10u, 20u, 40u, 80u, 160u})
              runs.push_back(run_one("fem", scene_file,
                                     with({"fem/load increments=" + std::to_string(n),
                                           "fem/tangential increments=" + std::to_string(std::max(1u, n / 2))}),
                                     "load increments", n, load));
            reference_rule = "the finest increments (160 normal-load steps, 80 tangential)";
          }
      }
    else if (study == "domain" || study == "penalty")
      {
        if (!want_fem || want_bem)
          throw InputError("option --study = " + study + ": needs --solver fem");
        if (study == "domain")
          for (double k : {0.5, 1.0, 2.0, 4.0})
            runs.push_back(run_one("fem", scene_file,
                                   with({"fem/strip length factor=" + fmt(k * base.fem_strip_length_factor),
                                         "fem/roller size factor=" + fmt(k * base.fem_roller_size_factor)}),
                                   "domain factor", k, load));
        else
          {
            for (double eps : {1e1, 1e2, 1e3, 1e4, 1e5, 1e6})
              runs.push_back(run_one("fem", scene_file,
                                     with({"fem/contact method=penalty", "fem/penalty factor=" + fmt(eps)}),
                                     "penalty factor", eps, load));
            runs.push_back(run_one("fem", scene_file, with({"fem/contact method=augmented lagrangian"}),
                                   "augmented lagrangian", 0, load));
          }
        reference_rule = study == "domain" ? "the largest domain (factor 4)" : "the augmented-Lagrangian run";
      }
    else
      throw InputError("option --study = " + study + ": must be resolution, increments, domain or penalty");

    // The reference.
    double A_ref, p_ref, c_ref;
    const compare::TractionProfile *profile_ref;
    if (study == "resolution" && want_bem)
      {
        std::vector<const Run *> bem;
        for (const auto &r : runs)
          if (r.solver == "bem")
            bem.push_back(&r);
        const auto &f = bem.back()->profile, &g = bem[bem.size() - 2]->profile;
        A_ref = 2 * f.a_over_aH - g.a_over_aH;
        p_ref = 2 * f.pmax_over_pH() - g.pmax_over_pH();
        c_ref = 2 * stick_end(f) - stick_end(g);
        profile_ref = &f;
      }
    else
      {
        const auto &f = runs.back().profile;
        A_ref = f.a_over_aH;
        p_ref = f.pmax_over_pH();
        c_ref = stick_end(f);
        profile_ref = &f;
      }

    std::ostringstream csv, md;
    csv << "solver,parameter,value,n_unknowns,wall_seconds,a_over_aH,error_a_over_aH,order_a,pmax_over_pH,"
           "error_pmax,order_pmax,stick_end,error_stick_end,traction_l2_vs_reference\n";
    md << "# stripcheck converge: " << base.name << " (" << base.regime << "), study: " << study << "\n\n"
       << "Reference: " << reference_rule << ". Errors are relative for a/a_H and p_max/p_H, in x/a for the stick "
       << "boundary; the traction L2 is the RMS difference of p/p_H against the reference profile. Order: "
       << "log2 of the error ratio between successive rows of one solver (where the parameter doubles).\n\n"
       << "| solver | " << (runs.empty() ? "" : runs.front().parameter)
       << " | unknowns | time [s] | a/a_H | error | order | p_max/p_H | error | order | stick end | error | p L2 |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    csv << std::setprecision(10);
    double prev_ea = 0, prev_ep = 0;
    std::string prev_solver;
    for (const auto &r : runs)
      {
        const auto &p = r.profile;
        const double ea = p.a_over_aH / A_ref - 1, ep = p.pmax_over_pH() / p_ref - 1;
        const double ec = stick_end(p) - c_ref;
        const double l2 = compare::traction_discrepancy(*profile_ref, p, false).l2;
        const bool same = r.solver == prev_solver;
        const double oa = same && ea != 0 ? std::log2(std::abs(prev_ea / ea)) : std::nan("");
        const double op = same && ep != 0 ? std::log2(std::abs(prev_ep / ep)) : std::nan("");
        auto cell = [](double v) { return std::isfinite(v) ? fmt(v, 4) : std::string(""); };
        csv << r.solver << "," << r.parameter << "," << r.value << "," << p.n_unknowns << "," << r.seconds << ","
            << p.a_over_aH << "," << ea << "," << cell(oa) << "," << p.pmax_over_pH() << "," << ep << "," << cell(op)
            << "," << cell(stick_end(p)) << "," << cell(ec) << "," << l2 << "\n";
        md << "| " << r.solver << " | " << fmt(r.value) << " | " << p.n_unknowns << " | " << fmt(r.seconds, 3) << " | "
           << fmt(p.a_over_aH, 7) << " | " << fmt(ea, 3) << " | " << cell(oa) << " | " << fmt(p.pmax_over_pH(), 7)
           << " | " << fmt(ep, 3) << " | " << cell(op) << " | " << cell(stick_end(p)) << " | " << cell(ec) << " | "
           << fmt(l2, 3) << " |\n";
        prev_ea = ea;
        prev_ep = ep;
        prev_solver = r.solver;
        cs.summary.push_back(r.solver + " " + r.parameter + " = " + fmt(r.value) + ": " + fmt(r.seconds, 3) +
                             " s, error in a/a_H " + fmt(ea, 3));
      }
    if (!(study == "resolution" && want_bem))
      md << "\nThe reference is itself the last row (error 0 by construction).\n";
    md << "\n![error against time](converge.png)\n";
    cs.csv = csv.str();
    cs.markdown = md.str();
    std::ostringstream gp;
    gp << "set terminal pngcairo size 900,600 font 'Sans,11'\nset output 'converge.png'\nset datafile separator ','\n"
       << "set logscale xy\nset grid\nset key top right\nset xlabel 'wall time [s]'\n"
       << "set ylabel '|error in a/a_H| (relative)'\nset title '" << base.name << ": error against time (" << study
       << ")'\n"
       << "plot 'converge.csv' skip 1 using ($5):(strcol(1) eq 'bem' && $7 != 0 ? abs($7) : 1/0) with linespoints pt 7 "
          "title 'BEM', "
       << "'' skip 1 using ($5):(strcol(1) eq 'fem' && $7 != 0 ? abs($7) : 1/0) with linespoints pt 5 title 'FEM'\n";
    cs.plot = gp.str();
    return cs;
  }
} // namespace stripcheck::app
