// `stripcheck converge`: the speed/accuracy trade, measured. Each run is the scene with a
// few entries overridden (S, FEM resolution, domain factors, penalty, load increment),
// timed, and compared with a reference (stated in the table).
#include "compare/app/converge_command.h"

#include "compare/app/ranks.h"
#include "compare/app/run_bem.h"
#include "compare/app/run_fem.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <tuple>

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

    /// One timed run. estimate = false: the raw solve at this resolution (its own "error
    /// estimate" off, so the time is the one solve); true: with the solver's error bars, the
    /// time still the primary solve's (wall time less error_estimate_seconds).
    Run run_one(const std::string &solver, const std::string &scene_file, std::vector<std::string> overrides,
                const std::string &parameter, double value, double load, bool estimate = false)
    {
      overrides.push_back(solver + "/error estimate=" + std::string(estimate ? "true" : "false"));
      Scene scene = read_scene(scene_file, overrides);
      // Each solve on its own rank (under mpirun the study's solves are spread over the ranks).
      scene.fem_on_all_ranks = false;
      // A study prescribes its resolution: an automatic FEM N (not refined: a study's runs
      // are compared at one N) is its first N in the studies other than resolution.
      if (solver == "fem" && scene.fem_automatic_resolution)
        scene = with_fem_resolution(scene, automatic_start_elements(scene, load));
      Run r{solver, parameter, value, {}, 0};
      const auto t0 = std::chrono::steady_clock::now();
      if (solver == "bem")
        r.profile = run_bem(scene);
      else
        r.profile = run_fem_at(scene, load).profile;
      r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() -
                  r.profile.extra("error_estimate_seconds", 0.0);
      compare::check_finite(r.profile);
      return r;
    }

    double stick_end(const compare::TractionProfile &p)
    {
      return p.stick_zones.empty() ? std::nan("") : p.stick_zones.front().second;
    }

    /// The resolution study's third quantity: the stick zone's end, or in fretting the energy
    /// per cycle W* (the raw value at the run's own resolution).
    double third(const compare::TractionProfile &p)
    {
      if (p.regime == "fretting")
        return p.extra("energy_per_cycle_normalised", std::nan(""));
      return stick_end(p);
    }

    /// One solve of a study, described before any is run, so that a study's solves can be
    /// spread over MPI ranks (ranks.h): serially they run in the order given, as before.
    struct Job
    {
      std::string              solver;
      std::vector<std::string> overrides;
      std::string              parameter;
      double                   value = 0, load = 0;
      bool                     estimate = false;
      /// The relative cost, for the deal over ranks only (it changes no result): see cost().
      double cost = 1;
      /// The untimed warm-up solve (an index into the warm-ups) that a rank runs before its
      /// first job of this kind, so that the process's start-up stays out of the timing.
      int warm_up = -1;
    };

    /// A rough cost of a solve in seconds, for the deal over ranks only (it changes no number
    /// in a table, only which rank runs what). From this study's own timings on the 2-core
    /// machine of the README (2026-12-17, Mindlin b/a = 1): the BEM about 1 s at S = 640
    /// frictionless and 4.5 s at S = 320 in a history regime (its prescribed load aimed,
    /// run_bem.cc), the FEM about 1.1 s (frictionless) and 1.7 s (history) at N = 32, each
    /// growing about as S^3 (dense LU) and N^2.4 (sparse direct; 0.32 s at N = 16); the
    /// finest level's error estimate adds its coarser solves: about +20 % for the BEM (S/2,
    /// S/4, the march check), about x 2 for the FEM (two passes of matched levels just below
    /// N). (Until 2026-12-17: 45 s and 9 s, from before the BEM's and FEM's speed-ups, which
    /// dealt the BEM's finest to one rank and everything else to the other.)
    double cost(const std::string &solver, double level, bool history_regime, bool estimate)
    {
      if (solver == "bem")
        return (history_regime ? 4.5 * std::pow(level / 320.0, 3) : std::pow(level / 640.0, 3)) *
               (estimate ? 1.2 : 1.0);
      return (history_regime ? 1.7 : 1.1) * std::pow(level / 32.0, 2.4) * (estimate ? 2.0 : 1.0);
    }

    void pack_run(ranks::Packer &p, const Run &r)
    {
      p.put(r.solver);
      p.put(r.parameter);
      p.put(r.value);
      p.put(r.seconds);
      ranks::pack(p, r.profile);
    }
    Run unpack_run(ranks::Unpacker &u)
    {
      Run r;
      r.solver    = u.text();
      r.parameter = u.text();
      r.value     = u.real();
      r.seconds   = u.real();
      r.profile   = ranks::unpack_profile(u);
      return r;
    }

    /// Every job's Run, in job order, the jobs spread over the ranks under mpirun.
    std::vector<Run> run_jobs(const std::string &scene_file, const std::vector<Job> &jobs,
                              const std::vector<Job> &warm_ups = {})
    {
      std::vector<double> costs;
      for (const auto &j : jobs)
        costs.push_back(j.cost);
      std::vector<bool> warmed(warm_ups.size(), false); // on this rank
      auto run = [&](const Job &j) {
        return run_one(j.solver, scene_file, j.overrides, j.parameter, j.value, j.load, j.estimate);
      };
      return ranks::spread<Run>(
        costs,
        [&](std::size_t i) {
          const Job &j = jobs[i];
          if (j.warm_up >= 0 && !warmed[j.warm_up])
            {
              run(warm_ups[j.warm_up]); // untimed
              warmed[j.warm_up] = true;
            }
          return run(j);
        },
        pack_run, unpack_run);
    }
  } // namespace

  namespace
  {
    /// A reference value with its own error bar and where it came from.
    struct Reference
    {
      double      value = std::nan(""), error = std::nan("");
      std::string source;
      bool        usable() const { return std::isfinite(value) && std::isfinite(error); }
    };

    /// The reference of one quantity from a solver's finest run with its own error estimate.
    Reference reference_from(const Run &finest, const compare::Estimate &e, const std::string &what)
    {
      Reference r;
      if (!e.estimated())
        return r;
      r.value  = e.value;
      r.error  = e.error;
      r.source = finest.solver + " " + what + " at " + finest.parameter + " = " + fmt(finest.value) +
                 " (its own extrapolation)";
      return r;
    }

    /// The more accurate of two references (smaller error bar); either may be unusable.
    const Reference &best_of(const Reference &a, const Reference &b)
    {
      if (!a.usable())
        return b;
      if (!b.usable())
        return a;
      return b.error < a.error ? b : a;
    }

    /// The observed order between two rows whose resolution differs by `ratio`, printed only
    /// where the reference is at least 10x more accurate than both errors (else the ratio
    /// measures the reference, not the method).
    double observed_order(double e_coarse, double e_fine, double ratio, const Reference &ref)
    {
      if (!ref.usable() || !(std::abs(e_fine) > 0) || !(std::abs(e_coarse) > 0))
        return std::nan("");
      if (ref.error > 0.1 * std::min(std::abs(e_coarse), std::abs(e_fine)))
        return std::nan("");
      return std::log(std::abs(e_coarse / e_fine)) / std::log(ratio);
    }

    std::string cell(double v, int digits = 4) { return std::isfinite(v) ? fmt(v, digits) : std::string(""); }

    /// The raw (own-resolution) headline values of a run: the estimate's raw where estimated.
    double raw_a(const Run &r)
    {
      return r.profile.a_over_aH_estimate.estimated() ? r.profile.a_over_aH_estimate.raw : r.profile.a_over_aH;
    }
    double raw_p(const Run &r)
    {
      return r.profile.pmax_over_pH_estimate.estimated() ? r.profile.pmax_over_pH_estimate.raw
                                                         : r.profile.pmax_over_pH();
    }

    /// The resolution study (issue 11, item 5): both solvers at doubling resolution, raw
    /// values timed on the solve alone (one untimed warm-up solve first, so the process's
    /// start-up - MPI, Trilinos, first allocation - stays out of the first point), each
    /// solver's finest level run again with its own error estimate to give its extrapolated
    /// reference; every row judged against its own solver's reference, the other's, and the
    /// more accurate of the two (which the plot uses).
    ConvergenceStudy resolution_study(const Scene &base, const std::string &scene_file,
                                      const std::vector<std::string> &overrides, bool want_bem, bool want_fem,
                                      double load)
    {
      auto with = [&](std::vector<std::string> extra) {
        std::vector<std::string> o = overrides;
        o.insert(o.end(), extra.begin(), extra.end());
        return o;
      };
      struct Series
      {
        std::string        solver, parameter;
        std::vector<Run>   runs; // raw, coarse to fine; the last one with its error estimate
        Reference          a, p, c;
      };
      std::vector<Series> all;
      std::vector<Job>    jobs, warm_ups;
      auto series = [&](const std::string &solver, const std::string &parameter, const std::string &entry,
                        std::vector<unsigned> levels) {
        all.push_back(Series{solver, parameter, {}, {}, {}, {}});
        // Every level at the one physical load (the BEM too: at a fixed b/a its load would move
        // with S, and p_max/p_H with it).
        auto o = [&](unsigned n) {
          std::vector<std::string> e{entry + "=" + std::to_string(n)};
          if (solver == "bem")
            e.insert(e.end(), {"load/b over a=0", "load/normal load=" + fmt(load, 17)});
          return with(e);
        };
        // One untimed warm-up solve at the coarsest level before the series (on each rank
        // that runs some of it).
        warm_ups.push_back(Job{solver, o(levels.front()), parameter, double(levels.front()), load, false, 0, -1});
        for (std::size_t i = 0; i < levels.size(); ++i)
          {
            const bool estimate = i + 1 == levels.size();
            jobs.push_back(Job{solver, o(levels[i]), parameter, double(levels[i]), load, estimate,
                               cost(solver, levels[i], is_history_regime(base.regime), estimate), int(warm_ups.size()) - 1});
          }
      };
      if (want_bem)
        {
          std::vector<unsigned> S;
          // Fretting to S = 160: each cycle costs what a Mindlin history does, so S = 320 takes
          // minutes.
          for (unsigned s = 5; s <= (base.regime == "fretting" ? 160u : is_history_regime(base.regime) ? 320u : 640u); s *= 2)
            S.push_back(s);
          series("bem", "S", "bem/elements per half-width", S);
        }
      if (want_fem)
        series("fem", "N", "fem/elements per hertz half-width", {2, 4, 8, 16, 32});
      {
        const std::vector<Run> done = run_jobs(scene_file, jobs, warm_ups);
        std::size_t            next = 0;
        for (auto &sr : all)
          {
            while (next < done.size() && jobs[next].solver == sr.solver)
              sr.runs.push_back(done[next++]);
            const Run &f = sr.runs.back();
            sr.a         = reference_from(f, f.profile.a_over_aH_estimate, "a/a_H");
            sr.p         = reference_from(f, f.profile.pmax_over_pH_estimate, "p_max/p_H");
            if (base.regime == "fretting")
              {
                // W*: the BEM's extrapolated value (second-order Richardson) or the FEM's raw
                // one, each with its own energy_per_cycle_normalised_error.
                const double x = f.profile.extra("energy_per_cycle_normalised_extrapolated",
                                                 f.profile.extra("energy_per_cycle_normalised", std::nan("")));
                sr.c = {x, f.profile.extra("energy_per_cycle_normalised_error", std::nan("")),
                        sr.solver + " W* at " + sr.parameter + " = " + fmt(f.value) +
                          (sr.solver == "bem" ? " (extrapolated" : " (raw") + ", with its own error)"};
              }
            else if (!f.profile.stick_zones.empty() && !f.profile.stick_zones_error.empty())
              sr.c = {f.profile.stick_zones.front().second, f.profile.stick_zones_error.front().second,
                      sr.solver + " stick end at " + sr.parameter + " = " + fmt(f.value) +
                        " (raw, with its own error)"};
          }
      }

      const Reference none;
      auto other = [&](std::size_t i) -> const Series * { return all.size() == 2 ? &all[1 - i] : nullptr; };
      auto best  = [&](Reference Series::*q) -> const Reference & {
        return all.size() == 2 ? best_of(all[0].*q, all[1].*q) : all[0].*q;
      };
      const Reference &best_a = best(&Series::a), &best_p = best(&Series::p), &best_c = best(&Series::c);
      // Traction shapes against the finest run of the solver whose a/a_H is the more accurate.
      const Series &shape_ref =
        all.size() == 2 && best_a.usable() && &best_a == &all[1].a ? all[1] : all[0];
      const compare::TractionProfile &profile_ref = shape_ref.runs.back().profile;

      ConvergenceStudy cs;
      std::ostringstream csv, md;
      csv << std::setprecision(10);
      const bool        fretting = base.regime == "fretting";
      const std::string q3       = fretting ? "energy_per_cycle_normalised" : "stick_end";
      const std::string q3_name  = fretting ? "W* (energy per cycle)" : "stick end c/a";
      csv << "solver,parameter,value,n_unknowns,wall_seconds,a_over_aH,pmax_over_pH," << q3 << ","
          << "error_a_vs_own,error_a_vs_other,error_a,order_a,"
             "error_pmax_vs_own,error_pmax_vs_other,error_pmax,order_pmax,"
          << "error_" << q3 << "_vs_own,error_" << q3 << "_vs_other,error_" << q3 << ",order_" << q3 << ","
          << "traction_l2_vs_reference\n";
      md << "# stripcheck converge: " << base.name << " (" << base.regime << "), study: resolution\n\n"
         << "Each row is one solve at its own resolution (raw values, no extrapolation), timed on the solve "
            "alone after an untimed warm-up solve. Errors are absolute, in the quantity's unit (a/a_H, "
            "p_max/p_H, x/a). Each solver's finest level is run with its own error estimate, which gives "
            "its reference: the extrapolated value with its error bar.\n\n"
         << "References (the `error` columns and the plots use the more accurate of the two, here named):\n\n"
         << "| quantity | BEM reference | FEM reference | used |\n|---|---|---|---|\n";
      auto ref_cell = [](const Reference *r) {
        return r && r->usable() ? fmt(r->value, 8) + " ± " + fmt(r->error, 2) : std::string("—");
      };
      const Series *bem_s = nullptr, *fem_s = nullptr;
      for (const auto &sr : all)
        (sr.solver == "bem" ? bem_s : fem_s) = &sr;
      for (auto [name, q, b] : {std::tuple{"a/a_H", &Series::a, &best_a}, std::tuple{"p_max/p_H", &Series::p, &best_p},
                                 std::tuple{q3_name.c_str(), &Series::c, &best_c}})
        {
          if (!b->usable() && name == q3_name)
            continue;
          md << "| " << name << " | " << ref_cell(bem_s ? &(bem_s->*q) : nullptr) << " | "
             << ref_cell(fem_s ? &(fem_s->*q) : nullptr) << " | " << (b->usable() ? b->source : "none") << " |\n";
        }
      md << "\nOrders: log2 of the error ratio between successive rows (the resolution doubles), against the "
            "reference used, printed only where that reference's error bar is at least 10x smaller than both "
            "errors. Expected: first order in a/a_H and the stick end for both solvers, second in p_max/p_H at a "
            "fixed load" << (fretting ? "; in W*, second order for the BEM (README, Fretting) and first for the FEM" : "")
         << ". The FEM's raw order in a/a_H jumps between rows because the contact edge moves within its element as N doubles (its own estimate uses levels with the edge at the same element fraction instead). `vs own` / `vs other`: against the row's own solver's reference and the other solver's. "
            "p L2: RMS difference of p/p_H from the finest run of the "
         << shape_ref.solver << ".\n\n";
      const bool stick = best_c.usable();
      md << "| solver | resolution | unknowns | time [s] | a/a_H | error (own / other / used) | order | p_max/p_H | "
            "error (own / other / used) | order |"
         << (stick ? " " + std::string(fretting ? "W*" : "stick end") + " | error (own / other / used) | order |" : "")
         << " p L2 |\n"
         << "|---|---|---|---|---|---|---|---|---|---|" << (stick ? "---|---|---|" : "") << "---|\n";
      for (std::size_t si = 0; si < all.size(); ++si)
        {
          const Series &sr = all[si];
          const Series *ot = other(si);
          double        prev[3] = {0, 0, 0};
          for (std::size_t i = 0; i < sr.runs.size(); ++i)
            {
              const Run &r     = sr.runs[i];
              const double v[3] = {raw_a(r), raw_p(r), third(r.profile)};
              const Reference *own[3] = {&sr.a, &sr.p, &sr.c};
              const Reference *oth[3] = {ot ? &ot->a : &none, ot ? &ot->p : &none, ot ? &ot->c : &none};
              const Reference *use[3] = {&best_a, &best_p, &best_c};
              const double     l2     = compare::traction_discrepancy(profile_ref, r.profile, false).l2;
              csv << r.solver << "," << r.parameter << "," << r.value << "," << r.profile.n_unknowns << "," << r.seconds
                  << "," << v[0] << "," << v[1] << "," << cell(v[2], 10);
              md << "| " << r.solver << " | " << r.parameter << " = " << fmt(r.value) << " | " << r.profile.n_unknowns
                 << " | " << fmt(r.seconds, 3) << " |";
              for (int q = 0; q < 3; ++q)
                {
                  const double e_own = v[q] - own[q]->value, e_oth = v[q] - oth[q]->value, e = v[q] - use[q]->value;
                  const double order = i > 0 ? observed_order(prev[q], e, 2.0, *use[q]) : std::nan("");
                  prev[q]            = e;
                  csv << "," << cell(e_own, 10) << "," << cell(e_oth, 10) << "," << cell(e, 10) << ","
                      << cell(order);
                  if (q == 2 && !stick)
                    continue;
                  md << " " << fmt(v[q], q == 2 ? 5 : 7) << " | " << cell(e_own, 2) << " / " << cell(e_oth, 2)
                     << " / " << cell(e, 2) << " | " << cell(order, 3) << " |";
                }
              csv << "," << l2 << "\n";
              md << " " << fmt(l2, 3) << " |\n";
              cs.summary.push_back(r.solver + " " + r.parameter + " = " + fmt(r.value) + ": " + fmt(r.seconds, 3) +
                                   " s, error in a/a_H " + cell(v[0] - best_a.value, 3) + ", in p_max/p_H " +
                                   cell(v[1] - best_p.value, 3));
            }
        }
      md << "\nErrors below the reference's error bar (the dashed lines in the plot) are not resolved: there the "
            "reference, not the method, is being measured.\n\n"
         << "![error against resolution and against wall time](converge.png)\n";
      cs.csv      = csv.str();
      cs.markdown = md.str();

      // The plot: |error| against resolution (with the expected slopes) and against wall time,
      // a/a_H above, p_max/p_H below; the reference's error bar as a dashed line.
      std::ostringstream gp;
      gp << std::setprecision(8);
      gp << "set terminal pngcairo size 1200,900 font 'Sans,10'\nset output 'converge.png'\n"
         << "set datafile separator ','\nset datafile missing ''\nset logscale xy\nset grid\nset key top right\n"
         << "set format y '10^{%L}'\nset samples 400\n"
         << "set multiplot layout 2,2 title '" << base.name << " (" << base.regime
         << "): raw error against the more accurate reference'\n";
      const char *pts[2] = {"pt 7 lc rgb '#1f77b4'", "pt 5 lc rgb '#d62728'"};
      struct Panel
      {
        int         err_column;
        std::string label;
        const Reference *ref;
        double      slope;
      };
      for (const Panel &pn : {Panel{11, "a/a_H", &best_a, 1.0}, Panel{15, "p_{max}/p_H", &best_p, 2.0}})
        for (int xaxis = 0; xaxis < 2; ++xaxis)
          {
            gp << "set xlabel '" << (xaxis == 0 ? "elements per contact half-width (BEM: S per a; FEM: N per a_H)"
                                                : "wall time of the solve [s]")
               << "'\nset ylabel '|error in " << pn.label << "|'\n";
            std::ostringstream plot;
            for (std::size_t si = 0; si < all.size(); ++si)
              {
                const int c = all[si].solver == "bem" ? 0 : 1;
                plot << (plot.tellp() > 0 ? ", " : "") << "'converge.csv' skip 1 using "
                     << (xaxis == 0 ? "3" : "5") << ":(strcol(1) eq '" << all[si].solver << "' && column("
                     << pn.err_column << ") != 0 ? abs(column(" << pn.err_column << ")) : 1/0) with linespoints "
                     << pts[c] << " title '" << (c == 0 ? "BEM" : "FEM") << "'";
                if (xaxis == 0)
                  {
                    // The expected slope through the series' second point.
                    const Run &r1 = all[si].runs.size() > 1 ? all[si].runs[1] : all[si].runs[0];
                    const double e1 = std::abs((pn.slope == 1.0 ? raw_a(r1) : raw_p(r1)) - pn.ref->value);
                    if (std::isfinite(e1) && e1 > 0)
                      plot << ", (x >= " << all[si].runs.front().value << " && x <= " << all[si].runs.back().value
                           << " ? " << e1 << "*(x/" << r1.value << ")**(-" << pn.slope
                           << ") : 1/0) with lines dt 3 lc rgb '"
                           << (c == 0 ? "#1f77b4" : "#d62728") << "' title '" << (c == 0 ? "BEM" : "FEM")
                           << " slope -" << pn.slope << "'";
                  }
              }
            if (pn.ref->usable() && pn.ref->error > 0)
              plot << ", " << pn.ref->error << " with lines dt 2 lc rgb 'black' title 'reference error bar'";
            gp << "plot " << plot.str() << "\n";
          }
      gp << "unset multiplot\n";
      cs.plot = gp.str();
      return cs;
    }
    /// Least-squares line through (log x, log y): y = C x^k; k's standard error from the
    /// residuals (0 with two points).
    struct PowerLaw
    {
      double k = std::nan(""), C = std::nan(""), k_error = std::nan("");
      std::size_t n = 0;
      double at(double x) const { return C * std::pow(x, k); }
      double where(double y) const { return std::pow(y / C, 1.0 / k); }
    };
    PowerLaw fit_power_law(const std::vector<std::pair<double, double>> &xy)
    {
      PowerLaw f;
      f.n = xy.size();
      if (xy.size() < 2)
        return f;
      double sx = 0, sy = 0, sxx = 0, sxy = 0;
      for (const auto &[x, y] : xy)
        {
          const double lx = std::log(x), ly = std::log(y);
          sx += lx;
          sy += ly;
          sxx += lx * lx;
          sxy += lx * ly;
        }
      const double n = static_cast<double>(xy.size()), d = n * sxx - sx * sx;
      f.k = (n * sxy - sx * sy) / d;
      f.C = std::exp((sy - f.k * sx) / n);
      if (xy.size() > 2)
        {
          double ss = 0;
          for (const auto &[x, y] : xy)
            ss += std::pow(std::log(y) - std::log(f.at(x)), 2);
          f.k_error = std::sqrt(ss / (n - 2) * n / d);
        }
      else
        f.k_error = 0;
      return f;
    }

    /// The roller study (issue 14): the FEM with the half-plane roller and with the disc at
    /// a/R = 1e-3 .. 0.2 (R set from the scene's a = b/(b/a); the load scaled as 1/R, which
    /// keeps the BEM's b/a exact), each with its own error bars; the difference disc -
    /// half-plane (the half-plane idealisation's error) in a/a_H and p_max/p_H, resolved where
    /// it exceeds the sum of the two error bars; the growth law |difference| = C (a/R)^k
    /// fitted to the resolved points, and where it passes 0.1 % and 1 %.
    ConvergenceStudy roller_study(const Scene &base, const std::string &scene_file,
                                  const std::vector<std::string> &overrides, double load)
    {
      if (!(base.b_over_a > 0))
        throw InputError("option --study = roller: needs a scene that gives load/b over a (the study sets R from "
                         "a = b/(b/a)); this one gives load/normal load = " + fmt(base.normal_load));
      const double a = base.strip_semi_thickness / base.b_over_a;
      struct Row
      {
        double t, R, P;
        Run    hp, disc;
      };
      std::vector<Row> rows;
      std::vector<Job> jobs;
      for (double t : {1e-3, 1e-2, 0.05, 0.1, 0.2})
        {
          const double R = a / t, P = load * base.roller_radius / R;
          std::vector<std::string> o = overrides;
          o.push_back("geometry/roller radius=" + fmt(R, 17));
          auto with_model = [&](const std::string &m) {
            std::vector<std::string> v = o;
            v.push_back("fem/roller model=" + m);
            return v;
          };
          rows.push_back(Row{t, R, P, {}, {}});
          // The disc meshes the whole cylinder besides the strip: count it twice the cost.
          jobs.push_back(Job{"fem", with_model("half-plane"), "a/R", t, P, true, 1.0, -1});
          jobs.push_back(Job{"fem", with_model("disc"), "a/R", t, P, true, 2.0, -1});
        }
      {
        const std::vector<Run> done = run_jobs(scene_file, jobs);
        for (std::size_t k = 0; k < rows.size(); ++k)
          {
            rows[k].hp   = done[2 * k];
            rows[k].disc = done[2 * k + 1];
          }
      }
      // Relative difference of two estimates and its error bar (the two bars added: the
      // levels share the strip mesh, so this is conservative).
      struct Diff
      {
        double d, err, raw;
        bool   resolved() const { return std::abs(d) > err; }
      };
      auto diff = [](const compare::Estimate &h, const compare::Estimate &c) {
        return Diff{c.value / h.value - 1, (std::abs(h.error) + std::abs(c.error)) / std::abs(h.value),
                    c.raw / h.raw - 1};
      };
      std::vector<std::pair<double, double>> fa, fp;
      std::ostringstream csv, md, gp;
      csv << std::setprecision(10)
          << "a_over_R,R,P,a_over_aH_half_plane,error,a_over_aH_disc,error,difference_a,difference_a_error,"
             "difference_a_raw,pmax_over_pH_half_plane,error,pmax_over_pH_disc,error,difference_pmax,"
             "difference_pmax_error,difference_pmax_raw,n_cells_half_plane,n_cells_disc,seconds_half_plane,"
             "seconds_disc,disc_diameter_change_over_johnson\n";
      for (const auto &r : rows)
        {
          const auto &h = r.hp.profile, &c = r.disc.profile;
          const Diff  da = diff(h.a_over_aH_estimate, c.a_over_aH_estimate);
          const Diff  dp = diff(h.pmax_over_pH_estimate, c.pmax_over_pH_estimate);
          if (da.resolved())
            fa.emplace_back(r.t, std::abs(da.d));
          if (dp.resolved())
            fp.emplace_back(r.t, std::abs(dp.d));
          csv << r.t << "," << r.R << "," << r.P << "," << h.a_over_aH_estimate.value << ","
              << h.a_over_aH_estimate.error << "," << c.a_over_aH_estimate.value << "," << c.a_over_aH_estimate.error
              << "," << da.d << "," << da.err << "," << da.raw << "," << h.pmax_over_pH_estimate.value << ","
              << h.pmax_over_pH_estimate.error << "," << c.pmax_over_pH_estimate.value << ","
              << c.pmax_over_pH_estimate.error << "," << dp.d << "," << dp.err << "," << dp.raw << ","
              << h.extra("n_cells", 0) << "," << c.extra("n_cells", 0) << "," << r.hp.seconds << ","
              << r.disc.seconds << ","
              << c.extra("disc_diameter_change", 0) / c.extra("disc_diameter_change_johnson", 1) << "\n";
        }
      const PowerLaw la = fit_power_law(fa), lp = fit_power_law(fp);
      auto law = [&](const PowerLaw &l, const std::string &what) {
        std::ostringstream o;
        if (l.n < 2)
          o << what << ": fewer than two resolved points, no law fitted";
        else
          o << what << ": |difference| = " << fmt(l.C, 3) << " (a/R)^" << fmt(l.k, 3)
            << (l.n > 2 ? " +- " + fmt(l.k_error, 2) : std::string(" (two points)")) << " (" << l.n
            << " resolved points); passes 0.1 % at a/R = " << fmt(l.where(1e-3), 3) << ", 1 % at a/R = "
            << fmt(l.where(1e-2), 3);
        return o.str();
      };
      ConvergenceStudy cs;
      cs.summary.push_back(law(la, "a/a_H"));
      cs.summary.push_back(law(lp, "p_max/p_H"));
      md << "# stripcheck converge: " << base.name << " (" << base.regime << "), study: roller\n\n"
         << "The FEM with the half-plane roller (the BEM's idealisation) and with the disc of radius R, at the "
         << "scene's b/a and a/R = 1e-3 .. 0.2 (R = a/(a/R), a = b/(b/a) = " << fmt(a) << "; P scaled as 1/R). "
         << "Each value is the FEM's extrapolated one with its own error bar; difference = disc/half-plane - 1 "
         << "(the half-plane's error if the disc is the real roller), its bar the sum of the two (the raw "
         << "difference on the one mesh beside it); resolved where |difference| > bar. The growth law is fitted "
         << "(least squares in log-log) to the resolved points only.\n\n"
         << "| a/R | a/a_H half-plane | a/a_H disc | difference | bar | raw | p_max/p_H half-plane | p_max/p_H disc | "
            "difference | bar | raw | cells hp / disc | time hp / disc [s] |\n"
         << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
      for (const auto &r : rows)
        {
          const auto &h = r.hp.profile, &c = r.disc.profile;
          const Diff  da = diff(h.a_over_aH_estimate, c.a_over_aH_estimate);
          const Diff  dp = diff(h.pmax_over_pH_estimate, c.pmax_over_pH_estimate);
          md << "| " << fmt(r.t) << " | " << fmt(h.a_over_aH_estimate.value, 7) << " +- "
             << fmt(h.a_over_aH_estimate.error, 2) << " | " << fmt(c.a_over_aH_estimate.value, 7) << " +- "
             << fmt(c.a_over_aH_estimate.error, 2) << " | " << fmt(da.d, 3) << (da.resolved() ? "" : " (unresolved)")
             << " | " << fmt(da.err, 2) << " | " << fmt(da.raw, 3) << " | " << fmt(h.pmax_over_pH_estimate.value, 7)
             << " +- " << fmt(h.pmax_over_pH_estimate.error, 2) << " | " << fmt(c.pmax_over_pH_estimate.value, 7)
             << " +- " << fmt(c.pmax_over_pH_estimate.error, 2) << " | " << fmt(dp.d, 3)
             << (dp.resolved() ? "" : " (unresolved)") << " | " << fmt(dp.err, 2) << " | " << fmt(dp.raw, 3) << " | "
             << h.extra("n_cells", 0) << " / " << c.extra("n_cells", 0) << " | " << fmt(r.hp.seconds, 3) << " / "
             << fmt(r.disc.seconds, 3) << " |\n";
        }
      md << "\nGrowth law (fitted to the resolved differences):\n\n* " << law(la, "a/a_H") << "\n* "
         << law(lp, "p_max/p_H") << "\n\n![difference against a/R](converge.png)\n";
      gp << "set terminal pngcairo size 900,600 font 'Sans,11'\nset output 'converge.png'\nset datafile separator ','\n"
         << "set logscale xy\nset grid\nset key top left\nset xlabel 'a/R'\nset xrange [5e-4:0.4]\n"
         << "set ylabel '|disc / half-plane - 1|'\nset format y '%.0e'\n"
         << "set title \"" << base.name << ": the half-plane roller's error against the disc (b/a = " << fmt(base.b_over_a)
         << ")\"\n"
         << "set arrow from 5e-4,1e-3 to 0.4,1e-3 nohead dt 2 lc rgb 'gray'\n"
         << "set arrow from 5e-4,1e-2 to 0.4,1e-2 nohead dt 2 lc rgb 'gray'\n";
      std::string fits;
      if (la.n >= 2)
        fits += ", " + fmt(la.C, 6) + "*x**" + fmt(la.k, 6) + " lc rgb '#1f77b4' dt 3 title 'fit a/a_H: k = " +
                fmt(la.k, 3) + "'";
      if (lp.n >= 2)
        fits += ", " + fmt(lp.C, 6) + "*x**" + fmt(lp.k, 6) + " lc rgb '#d62728' dt 3 title 'fit p_{max}/p_H: k = " +
                fmt(lp.k, 3) + "'";
      gp << "plot 'converge.csv' skip 1 using 1:(abs($8)):9 with yerrorbars pt 7 lc rgb '#1f77b4' title 'a/a_H "
            "(bar: both error bars)', "
         << "'' skip 1 using 1:(abs($10)) with points pt 6 lc rgb '#1f77b4' title 'a/a_H, raw (one mesh)', "
         << "'' skip 1 using 1:(abs($15)):16 with yerrorbars pt 5 lc rgb '#d62728' title 'p_{max}/p_H', "
         << "'' skip 1 using 1:(abs($17)) with points pt 4 lc rgb '#d62728' title 'p_{max}/p_H, raw'" << fits << "\n";
      cs.csv      = csv.str();
      cs.markdown = md.str();
      cs.plot     = gp.str();
      return cs;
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
    if (study == "resolution")
      return resolution_study(base, scene_file, overrides, want_bem, want_fem, load);
    if (study == "roller")
      {
        if (!want_fem || want_bem)
          throw InputError("option --study = roller: needs --solver fem");
        return roller_study(base, scene_file, overrides, load);
      }
    auto with = [&](std::vector<std::string> extra) {
      std::vector<std::string> o = overrides;
      o.insert(o.end(), extra.begin(), extra.end());
      return o;
    };
    ConvergenceStudy cs;
    std::vector<Job> jobs;
    std::string reference_rule;
    if (study == "increments")
      {
        if (!is_history_regime(base.regime) || want_bem == want_fem)
          throw InputError("option --study = increments: needs --solver bem or --solver fem and a history regime "
                           "(adhesive, frictional, mindlin)");
        if (want_bem)
          {
            for (double step : {0.04, 0.02, 0.01, 0.005, 0.0025})
              // The work grows as the number of steps, 1/step.
              jobs.push_back(Job{"bem", with({"bem/b over a step=" + fmt(step)}), "b/a step", step, load, false,
                                 1.0 / step, -1});
            reference_rule = "the finest increment (0.0025)";
          }
        else
          {
            // The FEM's normal-load steps (and, mindlin, its Q steps in proportion).
            for (unsigned n : {10u, 20u, 40u, 80u, 160u})
              jobs.push_back(Job{"fem",
                                 with({"fem/load increments=" + std::to_string(n),
                                       "fem/tangential increments=" + std::to_string(std::max(1u, n / 2))}),
                                 "load increments", double(n), load, false, double(n), -1});
            reference_rule = "the finest increments (160 normal-load steps, 80 tangential)";
          }
      }
    else if (study == "domain" || study == "penalty")
      {
        if (!want_fem || want_bem)
          throw InputError("option --study = " + study + ": needs --solver fem");
        if (study == "domain")
          for (double k : {0.5, 1.0, 2.0, 4.0})
            jobs.push_back(Job{"fem",
                               with({"fem/strip length factor=" + fmt(k * base.fem_strip_length_factor),
                                     "fem/roller size factor=" + fmt(k * base.fem_roller_size_factor)}),
                               "domain factor", k, load, false, 1.0 + std::log2(k + 1.0), -1}); // graded: cells grow as log(size)
        else
          {
            for (double eps : {1e1, 1e2, 1e3, 1e4, 1e5, 1e6})
              jobs.push_back(Job{"fem", with({"fem/contact method=penalty", "fem/penalty factor=" + fmt(eps)}),
                                 "penalty factor", eps, load, false, 1.0, -1});
            jobs.push_back(Job{"fem", with({"fem/contact method=augmented lagrangian"}), "augmented lagrangian", 0,
                               load, false, 1.0, -1});
          }
        reference_rule = study == "domain" ? "the largest domain (factor 4)" : "the augmented-Lagrangian run";
      }
    else
      throw InputError("option --study = " + study + ": must be resolution, increments, domain, penalty or roller");
    const std::vector<Run> runs = run_jobs(scene_file, jobs);

    // The reference.
    double A_ref, p_ref, c_ref;
    const compare::TractionProfile *profile_ref;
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
