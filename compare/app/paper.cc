// The source paper's figures, regenerated with the paper's S and parameters. Each figure
// writes fig-N.csv (data), fig-N.gp and fig-N.png (plot) and returns what the paper says
// of it beside what this run measures, for the index page.
#include "compare/app/paper.h"

#include "bem/bem.h"
#include "compare/app/paper_figures.h"
#include "compare/app/ranks.h"
#include "compare/compare.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <map>
#include <sstream>
#include <unistd.h>

namespace stripcheck::app
{
  namespace
  {
    using paper::csv;
    using paper::FigureReport;
    using paper::num;
    using paper::Runs;

    std::string label(double b_over_a) { return "b/a = " + num(b_over_a); }

    std::string plot_header(const std::string &png, const std::string &title, const std::string &ylabel)
    {
      return paper::plot_header(png, title, "", ylabel);
    }

    bem::Solution solve_at(bem::Regime regime, unsigned int S, double B, double f = 0.0)
    {
      bem::Problem p;
      p.regime                  = regime;
      p.elements_per_half_width = S;
      p.size                    = {bem::ContactSize::Kind::b_over_a, B};
      p.friction_coefficient    = f;
      return bem::solve(p);
    }

    // Fig. 3: frictionless indentation, p/p_H against x/a for several b/a, S = 20.
    FigureReport figure_3(const compare::OutputFolder &folder, Runs &)
    {
      const unsigned int S = 20;
      const std::vector<double> Bs = {5, 2, 1, 0.5, 0.25, 0.1};
      std::vector<std::string> names = {"x_over_a", "hertz_p_over_pH"};
      std::vector<std::vector<double>> cols(2);
      std::ostringstream table;
      for (int m = -static_cast<int>(S); m <= static_cast<int>(S); ++m)
        {
          const double x = static_cast<double>(m) / S;
          cols[0].push_back(x);
          cols[1].push_back(std::sqrt(std::max(0.0, 1.0 - x * x)));
        }
      double A_thin = 2, p_thin = 0, d_prev = 1e300;
      bool monotone = true;    // b/a falls along Bs: a/a_H must fall and p_max/p_H rise
      bool approaching = true; // ... and the distance to the thin-strip limit must shrink
      std::vector<double> A;
      for (double B : Bs)
        {
          const bem::Solution s = solve_at(bem::Regime::frictionless, S, B);
          names.push_back("p_over_pH_b_over_a_" + num(B));
          cols.push_back(s.p_over_pH);
          A.push_back(s.a_over_aH);
          table << "| " << num(B) << " | " << num(s.a_over_aH, 5) << " | " << num(s.pmax_over_pH(), 5) << " |\n";
          monotone = monotone && s.a_over_aH < A_thin && s.pmax_over_pH() > p_thin;
          const double d = std::hypot(s.a_over_aH - M_SQRT1_2, s.pmax_over_pH() - M_SQRT2);
          approaching = approaching && d < d_prev;
          d_prev = d;
          A_thin = s.a_over_aH;
          p_thin = s.pmax_over_pH();
        }
      folder.write("fig-3.csv", csv(names, cols));
      // Against x/a_H (x/a times each run's a/a_H), so the smaller contact shows beside Hertz.
      std::ostringstream gp;
      gp << plot_header("fig-3.png", "Fig. 3: frictionless indentation, S = 20 (p/p_H against x/a_H)", "p/p_H")
         << "set xlabel 'x/a_H'\nplot 'fig-3.csv' skip 1 using 1:2 with lines dt 2 lw 2 lc rgb '" << paper::colour("Hertz")
         << "' title 'Hertz (half-plane)'";
      for (std::size_t i = 0; i < Bs.size(); ++i)
        gp << ", '' skip 1 using ($1*" << A[i] << "):" << i + 3 << " with linespoints pt 7 ps 0.5 lc rgb '"
           << paper::colour(label(Bs[i])) << "' title '" << label(Bs[i]) << "'";
      gp << "\n";
      compare::run_gnuplot(folder, "fig-3.gp", gp.str());
      FigureReport r;
      r.title      = "Fig. 3 — frictionless indentation: direct tractions (S = 20)";
      r.plots      = {"fig-3.png"};
      r.data       = {"fig-3.csv"};
      r.paper_says = "The major effect of the finite thickness is a reduction in contact area compared to the "
                     "Hertzian solution and a corresponding increase in peak pressure; as b/a -> 0 the limit is "
                     "a/a_H = 1/sqrt(2), p_max/p_H = sqrt(2).";
      r.we_find = std::string(monotone ? "Confirmed: a/a_H falls and p_max/p_H rises monotonically"
                                       : "Not confirmed: a/a_H and p_max/p_H are not monotone") +
                  " as b/a decreases (table below, S = 20; a/a_H carries an O(1/S) bias of about +0.5 % at S = 20; "
                  "the plot is against x/a_H, so the smaller contact shows against the Hertz curve). At b/a = 0.1: "
                  "a/a_H = " + num(A_thin, 5) + ", p_max/p_H = " + num(p_thin, 5) + ", " +
                  num(A_thin - M_SQRT1_2, 3) + " and " + num(p_thin - M_SQRT2, 3) +
                  " from the thin-strip limits 0.70711 and 1.41421; the distance to the limit " +
                  (approaching ? "shrinks" : "does not shrink") + " at every step down in b/a." +
                  "\n\n| b/a | a/a_H | p_max/p_H |\n|---|---|---|\n" + table.str();
      return r;
    }

    // Fig. 4: sliding, f = 0.3, nu = 0.3, S = 10: p/p_H and q/p_H against x/a.
    FigureReport figure_4(const compare::OutputFolder &folder, Runs &)
    {
      const unsigned int S = 10;
      const double f = 0.3;
      const std::vector<double> Bs = {5, 1, 0.5, 0.25, 0.1};
      std::vector<std::string> names = {"x_over_a"};
      std::vector<std::vector<double>> cols(1);
      for (int m = -static_cast<int>(S); m <= static_cast<int>(S); ++m)
        cols[0].push_back(static_cast<double>(m) / S);
      std::ostringstream table;
      double max_asym = 0.0, e_max = 0.0;
      int n_negative_e = 0;
      std::vector<double> A;
      for (double B : Bs)
        {
          const bem::Solution s = solve_at(bem::Regime::sliding, S, B, f);
          A.push_back(s.a_over_aH);
          n_negative_e += s.e_over_a < 0;
          names.push_back("p_over_pH_b_over_a_" + num(B));
          cols.push_back(s.p_over_pH);
          names.push_back("q_over_pH_b_over_a_" + num(B));
          cols.push_back(s.q_over_pH);
          double asym = 0.0;
          for (std::size_t i = 0; i < s.p_over_pH.size(); ++i)
            asym = std::max(asym, std::abs(s.p_over_pH[i] - s.p_over_pH[s.p_over_pH.size() - 1 - i]));
          max_asym = std::max(max_asym, asym / s.pmax_over_pH());
          e_max    = std::max(e_max, std::abs(s.e_over_a));
          table << "| " << num(B) << " | " << num(s.a_over_aH, 5) << " | " << num(s.pmax_over_pH(), 5) << " | "
                << num(s.e_over_a, 4) << " | " << num(asym / s.pmax_over_pH(), 3) << " |\n";
        }
      folder.write("fig-4.csv", csv(names, cols));
      std::ostringstream gp;
      gp << plot_header("fig-4.png", "Fig. 4: sliding, f = 0.3, S = 10 (solid p/p_H, dashed q/p_H, against x/a_H)",
                        "traction / p_H")
         << "set xlabel 'x/a_H'\nhertz(x) = abs(x) < 1 ? sqrt(1 - x*x) : 0\nset samples 400\n"
         << "plot [-1.05:1.05] hertz(x) with lines dt 3 lw 2 lc rgb '" << paper::colour("Hertz")
         << "' title 'Hertz p (half-plane)'";
      for (std::size_t i = 0; i < Bs.size(); ++i)
        {
          const std::string lc = " lc rgb '" + paper::colour(label(Bs[i])) + "'";
          gp << ", 'fig-4.csv' skip 1 using ($1*" << A[i] << "):" << 2 * i + 2 << " with linespoints" << lc
             << " pt 7 ps 0.5 title 'p, " << label(Bs[i]) << "', '' skip 1 using ($1*" << A[i] << "):" << 2 * i + 3
             << " with lines" << lc << " dt 2 title 'q'";
        }
      gp << "\n";
      compare::run_gnuplot(folder, "fig-4.gp", gp.str());
      FigureReport r;
      r.title      = "Fig. 4 — sliding contact, f = 0.3, nu = 0.3: surface tractions (S = 10)";
      r.plots      = {"fig-4.png"};
      r.data       = {"fig-4.csv"};
      r.paper_says = "The coupling between shear and direct tractions produces some asymmetry in the results but the "
                     "effect is not large at this value of f; again the contact shrinks and the peak pressure rises.";
      // "Not large": below 15 % of p_max at every b/a shown.
      const std::string e_sign =
        n_negative_e == static_cast<int>(Bs.size())
          ? "e/a < 0 at every b/a: the roller axis trails the contact centre, the contact shifts in the direction "
            "the roller slides"
          : n_negative_e == 0 ? "e/a > 0 at every b/a: the roller axis leads the contact centre, the contact shifts "
                                "against the roller's motion"
                              : "e/a changes sign over these b/a";
      r.we_find = std::string(max_asym < 0.15 ? "Confirmed" : "Not confirmed") +
                  " (threshold for 'not large': an asymmetry below 15 % of p_max): the largest asymmetry "
                  "|p(x) - p(-x)|/p_max over these b/a is " + num(max_asym, 3) + " and |e/a| <= " + num(e_max, 3) +
                  " (" + e_sign + "). Plotted against x/a_H beside the Hertz pressure: the contact shrinks as b/a "
                  "falls.\n\n| b/a | a/a_H | p_max/p_H | e/a | max asymmetry |\n|---|---|---|---|---|\n" +
                  table.str();
      return r;
    }

    // Fig. 10: the paper's figure "for any known load": a/a_H and p_max/p_H of adhesive
    // indentation (the paper's curve, S = 10, one incremental run) against b/a_H, which a
    // known load gives directly; frictionless as a second series (at S = 10 and converged in
    // S, Richardson from S = 40, 80), also against b/a_H.
    FigureReport figure_10(const compare::OutputFolder &folder, Runs &runs)
    {
      // Frictionless: a/a_H falls and p_max/p_H rises monotonically as b/a falls?
      std::vector<std::vector<double>> cols(7);
      double A5 = 0, p5 = 0, bias_min = 1e300, bias_max = -1e300;
      bool   monotone_a = true, monotone_p = true;
      const int n = 31;
      for (int i = n - 1; i >= 0; --i) // b/a from 20 down to 0.05
        {
          const double B = 0.05 * std::pow(20.0 / 0.05, static_cast<double>(i) / (n - 1));
          const bem::Solution s10 = solve_at(bem::Regime::frictionless, 10, B);
          const bem::Solution s40 = solve_at(bem::Regime::frictionless, 40, B);
          const bem::Solution s80 = solve_at(bem::Regime::frictionless, 80, B);
          const double A = 2 * s80.a_over_aH - s40.a_over_aH, P = 2 * s80.pmax_over_pH() - s40.pmax_over_pH();
          if (!cols[0].empty())
            {
              monotone_a = monotone_a && A < cols[4].back();
              monotone_p = monotone_p && P > cols[5].back();
            }
          cols[0].push_back(B);
          cols[1].push_back(B * s10.a_over_aH); // b/a_H of the S = 10 run
          cols[2].push_back(s10.a_over_aH);
          cols[3].push_back(s10.pmax_over_pH());
          cols[4].push_back(A);
          cols[5].push_back(P);
          cols[6].push_back(B * A); // b/a_H, converged
          const double bias = s10.a_over_aH / A - 1.0;
          bias_min = std::min(bias_min, bias);
          bias_max = std::max(bias_max, bias);
        }
      {
        const bem::Solution s40 = solve_at(bem::Regime::frictionless, 40, 5.0);
        const bem::Solution s80 = solve_at(bem::Regime::frictionless, 80, 5.0);
        A5 = 2 * s80.a_over_aH - s40.a_over_aH;
        p5 = 2 * s80.pmax_over_pH() - s40.pmax_over_pH();
      }
      folder.write("fig-10-frictionless.csv",
                   csv({"b_over_a", "b_over_aH_S10", "a_over_aH_S10", "pmax_over_pH_S10", "a_over_aH_converged",
                        "pmax_over_pH_converged", "b_over_aH_converged"},
                       cols));
      // Adhesive (the paper's curve).
      std::vector<std::vector<double>> adh;
      const paper::AdhesiveCurve ac = paper::adhesive_fig10(runs, adh);
      folder.write("fig-10.csv", csv({"b_over_a", "b_over_aH", "a_over_aH", "pmax_over_pH"}, adh));
      std::ostringstream gp;
      gp << plot_header("fig-10.png",
                        "Fig. 10: contact size and peak pressure against b/a_H (adhesive, S = 10; frictionless second)",
                        "a/a_H,  p_{max}/p_H")
         << "set xlabel 'b/a_H (a_H: the Hertz half-width of the load)'\nset logscale x\nset yrange [0.6:1.5]\n"
         << "set key outside right\n"
         << "plot 'fig-10.csv' skip 1 using 2:3 with lines lw 3 lc rgb '" << paper::colour("a/a_H")
         << "' title 'a/a_H, adhesive S = 10', '' skip 1 using 2:4 with lines lw 3 lc rgb '"
         << paper::colour("p_max/p_H") << "' title 'p_{max}/p_H, adhesive S = 10', "
         << "'fig-10-frictionless.csv' skip 1 using 2:3 with points pt 6 ps 0.7 lc rgb '" << paper::colour("a/a_H")
         << "' title 'a/a_H, frictionless S = 10', '' skip 1 using 7:5 with lines dt 2 lc rgb '"
         << paper::colour("a/a_H") << "' title 'a/a_H, frictionless converged', "
         << "'' skip 1 using 2:4 with points pt 4 ps 0.7 lc rgb '" << paper::colour("p_max/p_H")
         << "' title 'p_{max}/p_H, frictionless S = 10', '' skip 1 using 7:6 with lines dt 2 lc rgb '"
         << paper::colour("p_max/p_H") << "' title 'p_{max}/p_H, frictionless converged', "
         << "0.70711 dt 3 lc rgb 'gray40' title '1/sqrt(2), sqrt(2)', 1.41421 dt 3 lc rgb 'gray40' notitle, 1 dt 1 "
            "lc rgb '"
         << paper::colour("Hertz") << "' title 'Hertz'\n";
      compare::run_gnuplot(folder, "fig-10.gp", gp.str());
      FigureReport r;
      r.title      = "Fig. 10 — variation of contact size and peak pressure with strip thickness";
      r.plots      = {"fig-10.png"};
      r.data       = {"fig-10.csv", "fig-10-frictionless.csv"};
      r.paper_says = "Effectively Hertzian (differences negligible) for b/a > 5; the largest discrepancies from "
                     "Hertzian theory occur at b/a ~ 0.4 (Conclusion); Fig. 10 may be used to calculate both "
                     "quantities for any known load (a_H is found from it); the results, given for adhesive "
                     "indentation at S = 10, are almost identical for the other configurations.";
      // Thresholds: "negligible" = within 0.1 % of Hertz; "almost identical" = within 1 %.
      const bool negligible = std::abs(1 - A5) < 1e-3 && std::abs(p5 - 1) < 1e-3;
      std::ostringstream w;
      w << "Plotted against b/a_H, so a reader with a known load reads a/a_H and p_max/p_H off directly. "
        << "Adhesive (S = 10): p_max/p_H " << (ac.p_peak > M_SQRT2 ? "overshoots" : "does not exceed") << " sqrt(2): "
        << "its largest value is " << num(ac.p_peak, 5) << " at b/a = " << num(ac.B_peak, 3) << " (b/a_H = "
        << num(ac.Bh_peak, 3) << "), then it falls to " << num(ac.p_end, 5) << " at b/a = 0.05; that end is "
        << "resolved as follows: at the same b/a, p_max/p_H = " << num(ac.p_peak, 5) << " (S = 10), "
        << num(ac.p_peak_S20, 5) << " (S = 20), " << num(ac.p_peak_S40, 5) << " (S = 40), so the overshoot "
        << (ac.p_peak_S20 > M_SQRT2 && ac.p_peak_S40 > M_SQRT2 ? "persists under refinement"
                                                              : "is an artefact of the coarse S")
        << " and S = 10 is " << num(100 * std::abs(ac.p_peak / ac.p_peak_S40 - 1), 2)
        << " % from S = 40 there. Frictionless (converged): " << (monotone_a ? "a/a_H falls" : "a/a_H is not monotone")
        << " and " << (monotone_p ? "p_max/p_H rises" : "p_max/p_H is not monotone")
        << " monotonically as b/a falls from 20 to 0.05, so for contact size and peak pressure the largest "
           "discrepancy from Hertz is in the thin limit, not at b/a ~ 0.4 (that holds for the interfacial shear: "
           "the adhesive q_max/p_H peaks at b/a = "
        << num(ac.B_qmax, 3) << ", Fig. 5). At b/a = 5 the converged a/a_H = " << num(A5, 5) << " and p_max/p_H = "
        << num(p5, 5) << ": " << num(100 * (1 - A5), 2) << " % and " << num(100 * (p5 - 1), 2) << " % from Hertz, "
        << (negligible ? "negligible" : "not negligible") << " at the 0.1 % threshold (the asymptote 1 - a/a_H = "
           "0.1303 (a/b)^2 gives 0.52 %). 'Almost identical' (threshold 1 %) for adhesive against frictionless at "
           "the same S = 10 and b/a: a/a_H differs by at most "
        << num(100 * ac.max_dA, 2) << " % (" << (ac.max_dA < 0.01 ? "holds" : "does not hold") << ") and p_max/p_H by "
        << num(100 * ac.max_dp, 2) << " % (" << (ac.max_dp < 0.01 ? "holds" : "does not hold")
        << "), both largest at small b/a. The S = 10 frictionless a/a_H lies " << num(100 * bias_min, 2) << " to "
        << num(100 * bias_max, 2) << " % above the converged one (the O(1/S) bias of the triangle scheme).";
      r.we_find = w.str();
      return r;
    }

    // Fig. 11 — beyond the paper (issue 13): the energy a fretting contact dissipates per
    // cycle, W* = W pi mu/(4 (1-nu) f^2 P^2), against the amplitude Q*/(fP), for b/a = 0.5, 1,
    // 2 and the half-plane (the 2D Mindlin-Deresiewicz closed form, and the BEM at b/a = 50 as
    // its check). BEM fretting, f = 0.2, two cycles (the second is the steady loop), S = 40
    // with S = 20 for the error bar (W converges at second order in 1/S: |W40 - W20|/3).
    FigureReport figure_11(const compare::OutputFolder &folder, Runs &)
    {
      const std::vector<double> Bs = {0.5, 1.0, 2.0, 50.0}, rs = {0.3, 0.5, 0.7, 0.9};
      std::vector<std::vector<double>> cols(2 + 2 * Bs.size());
      std::vector<std::string> names = {"load_ratio", "closed_form_half_plane"};
      for (double B : Bs)
        {
          names.push_back("W_b_over_a_" + num(B));
          names.push_back("W_error_b_over_a_" + num(B));
        }
      double worst_half_plane = 0, thin_ratio_min = 1e300, thin_ratio_max = -1e300;
      // The 16 (amplitude, b/a) pairs are independent: spread over the MPI ranks (ranks.h),
      // each pair's S = 40 and S = 20 runs on one rank. The cost, for the deal only: the
      // march's steps, ln(b/a_0 / b/a)/0.01 for the indentation (1 % growth of a per step)
      // and 9 r/0.02 for Q (to Q*, then two cycles of 4 Q*).
      std::vector<double> cost;
      for (double r : rs)
        for (double B : Bs)
          cost.push_back(100 * std::log(std::max(20.0, 2.0 * B) / B) + 450 * r);
      const std::vector<std::vector<double>> energies = ranks::spread<std::vector<double>>(
        cost,
        [&](std::size_t job) {
          const double      r = rs[job / Bs.size()];
          const std::size_t k = job % Bs.size();
          auto W = [&](unsigned S) {
            bem::Problem p;
            p.regime = bem::Regime::fretting;
            p.elements_per_half_width = S;
            p.size = {bem::ContactSize::Kind::b_over_a, Bs[k]};
            p.friction_coefficient = 0.2;
            p.tangential_load_ratio = r;
            p.n_cycles = 2;
            p.initial_b_over_a = std::max(20.0, 2.0 * Bs[k]);
            return bem::solve(p).extra("energy_per_cycle_normalised");
          };
          return std::vector<double>{W(40), W(20)};
        },
        [](ranks::Packer &p, const std::vector<double> &v) { p.put(v); },
        [](ranks::Unpacker &u) { return u.reals(); });
      for (std::size_t ri = 0; ri < rs.size(); ++ri)
        {
          const double r     = rs[ri];
          const double exact = compare::mindlin_deresiewicz_line_energy(r);
          cols[0].push_back(r);
          cols[1].push_back(exact);
          for (std::size_t k = 0; k < Bs.size(); ++k)
            {
              const double w20 = energies[ri * Bs.size() + k][0], w10 = energies[ri * Bs.size() + k][1];
              cols[2 + 2 * k].push_back(w20);
              cols[3 + 2 * k].push_back(std::abs(w20 - w10) / 3.0);
              if (Bs[k] == 50.0)
                worst_half_plane = std::max(worst_half_plane, std::abs(w20 / exact - 1));
              if (Bs[k] == 0.5)
                {
                  thin_ratio_min = std::min(thin_ratio_min, w20 / exact);
                  thin_ratio_max = std::max(thin_ratio_max, w20 / exact);
                }
            }
        }
      folder.write("fig-11.csv", csv(names, cols));
      std::ostringstream gp;
      gp << plot_header("fig-11.png",
                        "Fig. 11 (beyond the paper): fretting energy per cycle, f = 0.2, BEM S = 40",
                        "W* = W pi mu / (4 (1-nu) f^2 P^2)")
         << "set xlabel 'Q*/(fP)'\nset logscale y\nset format y '%g'\nset key inside bottom right\nset xrange [0.25:0.95]\nset yrange [0.002:0.5]\nset samples 200\n"
         << "W(r) = r - r**2/2 + (1-r)*log(1-r)\n"
         << "plot W(x) with lines lw 2 lc rgb '" << paper::colour("Hertz")
         << "' title 'half-plane: Mindlin-Deresiewicz (closed form)', x**3/6 dt 3 lc rgb 'gray40' title 'r^3/6'";
      const char *pts[] = {"7", "5", "9", "6"};
      for (std::size_t k = 0; k < Bs.size(); ++k)
        gp << ", 'fig-11.csv' skip 1 using 1:" << 3 + 2 * k << ":" << 4 + 2 * k << " with yerrorlines pt " << pts[k]
           << " title 'BEM b/a = " << num(Bs[k]) << "'";
      gp << "\n";
      compare::run_gnuplot(folder, "fig-11.gp", gp.str());
      FigureReport rep;
      rep.title = "Fig. 11 — beyond the paper: energy dissipated per fretting cycle against the amplitude";
      rep.plots = {"fig-11.png"};
      rep.data  = {"fig-11.csv"};
      rep.paper_says = "Nothing: the paper does not treat cyclic tangential loading. This figure is a result of this "
                       "tool (issue 13), not a reproduction.";
      std::ostringstream w;
      w << "BEM at b/a = 50 against the 2D Mindlin-Deresiewicz closed form W*(r) = r - r^2/2 + (1-r) ln(1-r): "
           "largest relative difference "
        << num(100 * worst_half_plane, 2) << " % at S = 40 (threshold 1 %: "
        << (worst_half_plane < 0.01 ? "within" : "outside") << "). At b/a = 0.5 W* is " << num(thin_ratio_min, 4)
        << " to " << num(thin_ratio_max, 4)
        << " times the half-plane's over Q*/(fP) = 0.3 .. 0.9 (the BEM keeps a fixed while Q cycles, so P varies "
           "by a few per cent at b/a = 0.5: README, Fretting).";
      rep.we_find = w.str();
      return rep;
    }

    using Maker = std::function<FigureReport(const compare::OutputFolder &, Runs &)>;
    const std::map<int, Maker> &makers()
    {
      static const std::map<int, Maker> m = {{3, figure_3},         {4, figure_4},         {5, paper::figure_5},
                                             {6, paper::figure_6},  {7, paper::figure_7},  {8, paper::figure_8},
                                             {9, paper::figure_9},  {10, figure_10},        {11, figure_11}};
      return m;
    }

    std::string figure_markdown(int number, const FigureReport &r)
    {
      std::ostringstream s;
      s << "## " << r.title << "\n\n";
      for (const auto &png : r.plots)
        s << "![Fig. " << number << "](" << png << ")\n\n";
      s << "Data:";
      for (const auto &f : r.data)
        s << " [" << f << "](" << f << ")";
      s << "\n\n**The paper:** " << r.paper_says << "\n\n**This run:** " << r.we_find << "\n\n";
      return s.str();
    }

    /// Figures that spread their own solves over the ranks (ranks::spread inside): under
    /// mpirun they run on every rank together; the others each on one rank.
    bool spreads_its_solves(int figure) { return figure == 11; }

    /// A private scratch folder of this rank (the system's temp folder), removed with it: the
    /// figures are made into it on ranks other than 0, or by one rank for rank 0 to write.
    struct Scratch
    {
      std::filesystem::path base;
      compare::OutputFolder folder;
      explicit Scratch(int figure)
        : base(make_base(figure)), folder(base / "fig", "stripcheck paper (scratch of rank " +
                                                           std::to_string(ranks::this_rank()) + ")")
      {}
      ~Scratch()
      {
        std::error_code ec;
        std::filesystem::remove_all(base, ec); // our own, fresh folder only
      }
      static std::filesystem::path make_base(int figure)
      {
        const auto b = std::filesystem::temp_directory_path() /
                       ("stripcheck-paper-" + std::to_string(::getpid()) + "-rank-" +
                        std::to_string(ranks::this_rank()) + "-fig-" + std::to_string(figure));
        std::filesystem::remove_all(b);
        std::filesystem::create_directories(b);
        return b;
      }
      /// Every file the figure wrote (name, bytes).
      std::vector<std::pair<std::string, std::string>> files() const
      {
        std::vector<std::pair<std::string, std::string>> v;
        for (const auto &e : std::filesystem::directory_iterator(folder.path()))
          if (e.is_regular_file())
            {
              std::ifstream      f(e.path(), std::ios::binary);
              std::ostringstream c;
              c << f.rdbuf();
              v.emplace_back(e.path().filename().string(), c.str());
            }
        std::sort(v.begin(), v.end());
        return v;
      }
    };

    /// A figure made on one rank: its report and its files, for rank 0 to write.
    struct MadeFigure
    {
      FigureReport                                     report;
      std::vector<std::pair<std::string, std::string>> files;
    };
    void pack_figure(ranks::Packer &p, const MadeFigure &m)
    {
      for (const auto *t : {&m.report.title, &m.report.paper_says, &m.report.we_find})
        p.put(*t);
      for (const auto *l : {&m.report.plots, &m.report.data})
        {
          p.put(static_cast<std::uint64_t>(l->size()));
          for (const auto &x : *l)
            p.put(x);
        }
      p.put(static_cast<std::uint64_t>(m.files.size()));
      for (const auto &[name, content] : m.files)
        {
          p.put(name);
          p.put(content);
        }
    }
    MadeFigure unpack_figure(ranks::Unpacker &u)
    {
      MadeFigure m;
      for (auto *t : {&m.report.title, &m.report.paper_says, &m.report.we_find})
        *t = u.text();
      for (auto *l : {&m.report.plots, &m.report.data})
        {
          l->resize(u.count());
          for (auto &x : *l)
            x = u.text();
        }
      m.files.resize(u.count());
      for (auto &[name, content] : m.files)
        {
          name    = u.text();
          content = u.text();
        }
      return m;
    }
  } // namespace

  std::vector<int> paper_figures()
  {
    std::vector<int> v;
    for (const auto &[k, _] : makers())
      v.push_back(k);
    return v;
  }

  std::string write_paper_figure(int figure, const std::filesystem::path &out, const std::string &command)
  {
    if (ranks::n_ranks() > 1 && spreads_its_solves(figure))
      {
        // Under mpirun a figure that spreads its solves needs every rank: each makes it into
        // its scratch folder; rank 0 then writes its copy (the output folder made only after
        // the last exchange, so that a failure there leaves no rank waiting).
        MadeFigure m;
        {
          Scratch scratch(figure);
          Runs    runs;
          m.report = makers().at(figure)(scratch.folder, runs);
          m.files  = scratch.files();
        }
        if (ranks::this_rank() != 0)
          return m.report.title;
        compare::OutputFolder folder(out, command);
        for (const auto &[name, content] : m.files)
          folder.write(name, content);
        folder.write("fig-" + std::to_string(figure) + ".md",
                     "# stripcheck: the paper's figures\n\n" + figure_markdown(figure, m.report));
        folder.commit();
        return m.report.title;
      }
    if (ranks::n_ranks() > 1 && ranks::this_rank() != 0)
      return ""; // any other figure: rank 0 alone
    compare::OutputFolder folder(out, command);
    Runs runs;
    const FigureReport r = makers().at(figure)(folder, runs);
    folder.write("fig-" + std::to_string(figure) + ".md", "# stripcheck: the paper's figures\n\n" + figure_markdown(figure, r));
    folder.commit();
    return r.title;
  }

  void write_all_paper_figures(const std::filesystem::path &out, const std::string &command)
  {
    if (ranks::n_ranks() > 1)
      {
        // Under mpirun: the figures that do not spread their own solves are dealt out whole
        // (each made by one rank into its scratch folder, its files sent to rank 0), those
        // that share one of the paper's incremental runs (Runs) in one deal, so that no run is
        // made twice; then the figures that spread their solves run on every rank together.
        // Costs: each figure's serial time on the README's machine (2026-12-16, seconds less
        // the process's start-up), for the deal only.
        const std::map<int, double> seconds = {{3, 0.35}, {4, 0.1}, {5, 0.6}, {6, 0.6},
                                               {7, 0.35}, {8, 0.25}, {9, 0.15}, {10, 0.8}};
        // The adhesive run is Figs. 5 and 10's, the frictional 6 and 7's, the Mindlin 8 and 9's.
        const std::map<int, int> shares_runs_with = {{10, 5}, {7, 6}, {9, 8}};
        std::vector<std::vector<int>> dealt;
        std::vector<int>              together;
        std::vector<double>           cost;
        std::map<int, std::size_t>    deal_of;
        for (int k : paper_figures())
          if (spreads_its_solves(k))
            together.push_back(k);
          else
            {
              const double c  = seconds.count(k) ? seconds.at(k) : 1.0;
              const auto   it = shares_runs_with.find(k);
              if (it != shares_runs_with.end() && deal_of.count(it->second))
                {
                  dealt[deal_of.at(it->second)].push_back(k);
                  cost[deal_of.at(it->second)] += c;
                  continue;
                }
              deal_of[k] = dealt.size();
              dealt.push_back({k});
              cost.push_back(c);
            }
        Runs runs; // this rank's, shared by the figures it makes
        using Made = std::vector<MadeFigure>;
        const std::vector<Made> made = ranks::spread<Made>(
          cost,
          [&](std::size_t i) {
            Made v;
            for (int k : dealt[i])
              {
                Scratch    scratch(k);
                MadeFigure m;
                m.report = makers().at(k)(scratch.folder, runs);
                m.files  = scratch.files();
                v.push_back(std::move(m));
              }
            return v;
          },
          [](ranks::Packer &p, const Made &v) {
            p.put(static_cast<std::uint64_t>(v.size()));
            for (const auto &m : v)
              pack_figure(p, m);
          },
          [](ranks::Unpacker &u) {
            Made v(u.count());
            for (auto &m : v)
              m = unpack_figure(u);
            return v;
          });
        std::map<int, MadeFigure> all;
        for (std::size_t i = 0; i < dealt.size(); ++i)
          for (std::size_t f = 0; f < dealt[i].size(); ++f)
            all[dealt[i][f]] = made[i][f];
        for (int k : together)
          {
            Scratch    scratch(k);
            MadeFigure m;
            m.report = makers().at(k)(scratch.folder, runs);
            m.files  = scratch.files();
            all[k]   = std::move(m);
          }
        if (ranks::this_rank() != 0)
          return;
        // The output folder only after the last exchange: a failure to write it leaves no
        // rank waiting.
        compare::OutputFolder folder(out, command);
        for (const auto &[k, m] : all)
          for (const auto &[name, content] : m.files)
            folder.write(name, content);
        std::ostringstream index;
        index << "# stripcheck: the source paper's figures, regenerated\n\n"
              << "Each plot is computed by the BEM of this build with the paper's S and parameters; beside it, "
                 "what the paper says of it and what this run measures.\n\n";
        for (const auto &[k, m] : all)
          index << figure_markdown(k, m.report);
        folder.write("index.md", index.str());
        folder.commit();
        return;
      }
    compare::OutputFolder folder(out, command);
    std::ostringstream index;
    index << "# stripcheck: the source paper's figures, regenerated\n\n"
          << "Each plot is computed by the BEM of this build with the paper's S and parameters; beside it, "
             "what the paper says of it and what this run measures.\n\n";
    Runs runs;
    for (const auto &[k, make] : makers())
      index << figure_markdown(k, make(folder, runs));
    folder.write("index.md", index.str());
    folder.commit();
  }
} // namespace stripcheck::app
