// report.html of `stripcheck compare` (issue 12, item 1): the verdict table with both
// solvers' error bars, the overlays and differences, the stick zones through the load
// history, the slip, the FEM mesh and stress near the contact, resolutions and times, and
// the scene. Plain HTML and CSS, PNGs beside it; no script, nothing fetched.
#include "compare/app/report_html.h"

#include "compare/app/run_fem.h"
#include "fem/fem.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace stripcheck::app
{
  namespace
  {
    std::string fmt(double v, int digits = 5)
    {
      std::ostringstream s;
      s << std::setprecision(digits) << v;
      return s.str();
    }

    std::string escape(const std::string &s)
    {
      std::string o;
      for (char c : s)
        switch (c)
          {
            case '&': o += "&amp;"; break;
            case '<': o += "&lt;"; break;
            case '>': o += "&gt;"; break;
            case '"': o += "&quot;"; break;
            default: o += c;
          }
      return o;
    }

    const char *bem_colour = "#1f77b4", *fem_colour = "#d62728"; // one colour per solver throughout

    std::string header(const std::string &png, int width = 900, int height = 520)
    {
      std::ostringstream g;
      g << "set terminal pngcairo size " << width << "," << height << " font 'Sans,11'\nset output '" << png
        << "'\nset datafile separator ','\nset grid\n";
      return g.str();
    }

    // The FEM's cells near the contact as two data files: cells for pm3d (each cell one
    // 2x2 scan, von Mises / p_H at its corners) and outlines (closed polygons) for the
    // mesh; both in x/a_H, (y - b)/a_H, mirrored to x < 0 on a half model. Returns the
    // largest von Mises / p_H within the contact region |x|, |y - b| <= 1.5 a (the colour
    // scale: far cells, e.g. the corners of the truncated roller, do not set it).
    double stress_files(const std::vector<fem::StripRollerModel::CellStress> &cells, double aH, double pH, double b,
                        double a, std::string &pm3d, std::string &outline)
    {
      bool half = true;
      for (const auto &c : cells)
        for (double x : c.x)
          half = half && x > -1e-12 * aH;
      std::ostringstream p, o;
      p << std::setprecision(6);
      o << std::setprecision(6);
      double vmax = 0;
      for (int side = 0; side < (half ? 2 : 1); ++side)
        for (const auto &c : cells)
          {
            const double sx = side ? -1.0 : 1.0;
            auto X = [&](int k) { return sx * c.x[k] / aH; };
            auto Y = [&](int k) { return (c.y[k] - b) / aH; };
            // Corners 0 1 2 3 counter-clockwise from (0,0): scans (0, 1) and (3, 2).
            p << X(0) << ' ' << Y(0) << ' ' << c.von_mises[0] / pH << '\n'
              << X(1) << ' ' << Y(1) << ' ' << c.von_mises[1] / pH << "\n\n"
              << X(3) << ' ' << Y(3) << ' ' << c.von_mises[3] / pH << '\n'
              << X(2) << ' ' << Y(2) << ' ' << c.von_mises[2] / pH << "\n\n\n";
            for (int k = 0; k <= 4; ++k)
              o << X(k % 4) << ' ' << Y(k % 4) << ' ' << c.body << '\n';
            o << '\n';
            for (int k = 0; k < 4; ++k)
              if (std::abs(c.x[k]) <= 1.5 * a && std::abs(c.y[k] - b) <= 1.5 * a)
                vmax = std::max(vmax, c.von_mises[k] / pH);
          }
      pm3d    = p.str();
      outline = o.str();
      return vmax;
    }
  } // namespace

  ReportFiles report_figures(const Scene &scene, const Comparison &c, const ComparisonReport &r)
  {
    ReportFiles  files;
    const auto  &B = c.bem, &F = c.fem;
    const double aH  = fem::hertz_half_width(B.normal_load, scene.roller_radius, scene.shear_modulus,
                                            scene.poisson_ratio);
    const double pH  = 2.0 * B.normal_load / (M_PI * aH);
    const double b   = scene.strip_semi_thickness;

    // FEM - BEM with the combined error band.
    files.data.emplace_back("difference.csv", r.difference_csv);
    {
      std::ostringstream g;
      const int n_panels = scene.regime == "frictionless" ? 1 : 2; // frictionless: no shear
      g << header("difference.png", 1000, n_panels == 2 ? 760 : 440) << "set multiplot layout " << n_panels
        << ",1 title '" << scene.name
        << ": FEM - BEM on the common grid (each on its best estimate of a), with the combined error band'\n"
        << "set xlabel 'x/a (BEM)'\nset key top right\nset autoscale xfix\n";
      for (int sh = 0; sh < n_panels; ++sh)
        {
          const int col = sh ? 4 : 2;
          g << "set ylabel '" << (sh ? "q" : "p") << "_{FEM} - " << (sh ? "q" : "p") << "_{BEM}  [p_H]'\n"
            << "plot 'difference.csv' skip 1 using 1:(-column(" << col + 1 << ")):(column(" << col + 1
            << ")) with filledcurves lc rgb '#cccccc' title 'combined error (both solvers + interpolation)', "
            << "'' skip 1 using 1:" << col << " with lines lw 2 lc rgb '" << fem_colour << "' title 'FEM - BEM', "
            << "0 with lines lc rgb 'black' notitle\n";
        }
      g << "unset multiplot\n";
      files.figures.push_back({"difference.png", g.str(),
                               "FEM − BEM of p and q (in p_H) on the comparison's traction grid, each profile "
                               "placed on its best estimate of a, with the combined error band: each solver's "
                               "change from its coarser level scaled to its first-order error, plus the "
                               "interpolation's own error. Where the curve leaves the band, the solvers differ "
                               "by more than their errors."});
    }

    const bool history = is_history_regime(scene.regime);
    if (history)
      {
        // Stick zones through the load history, both solvers, each in its own x/a.
        std::ostringstream g;
        const bool mindlin = scene.regime == "mindlin" || scene.regime == "fretting";
        g << header("stick_history.png", mindlin ? 1200 : 900, 560)
          << (mindlin ? "set multiplot layout 1,2 title '" + scene.name +
                          ": stick zone through the load history'\nset title 'normal loading'\n"
                      : "set title '" + scene.name + ": stick zone through the normal loading'\n")
          << "set ylabel 'stick boundary x/a (each solver''s own a)'\nset yrange [-1.05:1.05]\nset key bottom "
             "left\nset logscale x\nset xrange [*:*] reverse\nset xlabel 'b/a (loading runs to the right)'\n";
        // Both steps.csv share the first columns' names: BEM 2 b_over_a, 8 load_ratio, 9-10
        // stick_start/end; FEM 2 b_over_a, 4 load_ratio, 5-6 stick_start/end, 10 n_stick.
        g << "plot 'bem-steps.csv' skip 1 using 2:($8 == 0 ? $9 : 1/0) with lines lw 2 lc rgb '" << bem_colour
          << "' title 'BEM start', '' skip 1 using 2:($8 == 0 ? $10 : 1/0) with lines lw 2 dt 2 lc rgb '"
          << bem_colour << "' title 'BEM end', "
          << "'fem-steps.csv' skip 1 using 2:($4 == 0 && $10 > 0 ? $5 : 1/0) with linespoints pt 6 ps 0.6 lc rgb '"
          << fem_colour << "' title 'FEM start', '' skip 1 using 2:($4 == 0 && $10 > 0 ? $6 : 1/0) with linespoints "
          << "pt 4 ps 0.6 lc rgb '" << fem_colour << "' title 'FEM end'\n";
        if (scene.regime == "fretting")
          // The two hysteresis loops overlaid: Q/fP against the roller's translation (BEM -delta_t,
          // minus column 11, note 1; FEM column 7; 2R/a_H^2 with the same a_H, the load being the same), each centred on the
          // middle of its own range because the 2D shift's origin is arbitrary (README,
          // Fretting); the area of each loop is its solver's loop energy per cycle.
          g << "unset logscale x\nset xrange [*:*] noreverse\nset yrange [*:*]\nset key top left\n"
            << "set xlabel 'roller translation 2R/a_H^2 less its linear fit in Q'\nset ylabel 'Q/(fP)'\n"
            << "set title 'last cycle (W*: BEM " << fmt(B.extra("energy_per_cycle_normalised", 0), 4)
            << ", FEM " << fmt(F.extra("energy_per_cycle_normalised", 0), 4) << ")'\n"
            << "stats 'bem-steps.csv' skip 1 using ($15 == " << scene.n_cycles << " ? $8 : 1/0):(-$11) nooutput name 'B'\n"
            << "stats 'fem-steps.csv' skip 1 using ($21 == " << scene.n_cycles << " ? $4 : 1/0):7 nooutput name 'F'\n"
            << "plot 'bem-steps.csv' skip 1 using ($15 == " << scene.n_cycles
            << " ? -$11 - (B_slope * $8 + B_intercept) : 1/0):8 with lines lw 2 lc rgb '" << bem_colour
            << "' title 'BEM', 'fem-steps.csv' skip 1 using ($21 == " << scene.n_cycles
            << " ? $7 - (F_slope * $4 + F_intercept) : 1/0):4 with linespoints pt 6 ps 0.6 lc rgb '" << fem_colour
            << "' title 'FEM'\nunset multiplot\n";
        else if (mindlin)
          g << "unset logscale x\nset xrange [0:*] noreverse\nset xlabel 'Q/fP'\nset title 'tangential loading'\n"
            << "plot 'bem-steps.csv' skip 1 using 8:($8 > 0 ? $9 : 1/0) with lines lw 2 lc rgb '" << bem_colour
            << "' title 'BEM start', '' skip 1 using 8:($8 > 0 ? $10 : 1/0) with lines lw 2 dt 2 lc rgb '"
            << bem_colour << "' title 'BEM end', 'fem-steps.csv' skip 1 using 4:($4 > 0 && $10 > 0 ? $5 : 1/0) "
            << "with linespoints pt 6 ps 0.6 lc rgb '" << fem_colour
            << "' title 'FEM start', '' skip 1 using 4:($4 > 0 && $10 > 0 ? $6 : 1/0) with linespoints pt 4 ps "
               "0.6 lc rgb '"
            << fem_colour << "' title 'FEM end'\nunset multiplot\n";
        files.figures.push_back(
          {"stick_history.png", g.str(),
           std::string("The stick zone's boundaries through the load history, both solvers, each in its own x/a") +
             (scene.regime == "fretting"
                ? ": against b/a during the normal loading; then the hysteresis loops of both solvers, Q/fP "
                  "against the roller's translation (BEM: -delta_t) over the last cycle, each less its own straight-line fit in Q over the "
                  "cycle: the 2D shift has no origin and its part linear in Q depends on the reference point "
                  "(README, Fretting), so what is left is the loop's nonlinear part, whose area is the loop "
                  "energy. The headline W* is the slip work, not this area: the BEM's loop area equals it up to the "
                  "normal load's small work; the FEM's leaves out the work of the strip's end tractions, so its "
                  "loop is narrower at finite b/a (README, Fretting). (The translation also walks a little from "
                  "cycle to cycle in both solvers at finite b/a.)"
                : mindlin ? ": against b/a during the normal loading, then against Q/fP." : ", against b/a.") +
             " Per step each solver's own rule (BEM: its nodes' states; FEM: its stick nodes, from steps.csv); the "
             "final boundaries in the table are located between nodes."});

        std::ostringstream s;
        s << header("slip.png") << "set title '" << scene.name << ": slip u_{rel} at the end of the history'\n"
          << "set xlabel 'x/a'\nset ylabel 'u_{rel}  [a_H^2/(2R)]'\nset key top left\n"
          << "plot 'bem-tractions.csv' skip 1 using 1:5 with linespoints pt 7 ps 0.5 lw 2 lc rgb '" << bem_colour
          << "' title 'BEM', 'fem-tractions.csv' skip 1 using 1:5 with linespoints pt 6 ps 0.5 lc rgb '" << fem_colour
          << "' title 'FEM'\n";
        files.figures.push_back({"slip.png", s.str(),
                                 "The relative tangential displacement u_rel = u_roller − u_strip of both solvers "
                                 "in the same unit, a_H²/(2R), in each solver's x/a. The BEM's is in the stick "
                                 "frame (net of the rigid shift δ_t); the FEM's is from the unloaded state, so "
                                 "under a tangential load the two may differ by a constant."});
      }

    // Subsurface stresses (the FEM's files fem-subsurface_*.csv) beside the half-plane.
    if (c.fem_model)
      {
        files.figures.push_back(
          {"fem-subsurface.png", subsurface_plot_script("fem-", scene.name, b / aH),
           "The FEM's stresses along the line of symmetry x = 0 (through strip and roller) and along the strip-base "
           "interface, in p_H (fem-subsurface_axis.csv, fem-subsurface_base.csv), beside the half-plane (McEwen) "
           "field of the same load (Hertz pressure on a_H" +
             std::string(scene.regime == "mindlin"   ? " with the Cattaneo-Mindlin shear"
                         : scene.regime == "sliding" ? " with q = f p"
                                                     : "") +
             "). How the strip changes them: on the strip's axis the largest von Mises is " +
             fmt(F.extra("axis_max_von_mises_over_pH"), 3) + " p_H at depth " +
             fmt(F.extra("axis_max_von_mises_depth_over_aH"), 3) + " a_H; the half-plane's over the same depths is " +
             fmt(F.extra("half_plane_axis_max_von_mises_over_pH"), 3) + " p_H at " +
             fmt(F.extra("half_plane_axis_max_von_mises_depth_over_aH"), 3) + " a_H."});
      }

    // FEM mesh and stress near the contact.
    if (c.fem_model)
      {
        const double a      = F.contact_half_width;
        const double c0     = -F.e_over_a * a; // the contact centre (the roller axis at x = 0)
        const double window = 3.0 * std::max(a, aH);
        std::string  pm3d, outline;
        const double vmax =
          stress_files(c.fem_model->cells_near_contact(window), aH, pH, b, a, pm3d, outline);
        files.data.emplace_back("fem-near-contact-stress.dat", pm3d);
        files.data.emplace_back("fem-near-contact-mesh.dat", outline);
        const double W = window / aH;
        const double ylo = std::max(-W, -b / aH);
        std::ostringstream m;
        m << header("fem_mesh.png", 900, 620) << "set datafile separator whitespace\nunset grid\n"
          << "set title '" << scene.name << ": FEM mesh near the contact (strip blue, roller red; contact edges dashed)'\n"
          << "set xlabel 'x/a_H'\nset ylabel '(y - b)/a_H'\nset size ratio -1\nset xrange [" << -W << ":" << W
          << "]\nset yrange [" << ylo << ":" << W << "]\n"
          << "set arrow from " << (c0 + a) / aH << "," << ylo << " to " << (c0 + a) / aH << "," << W
          << " nohead dt 2 lc rgb 'black'\nset arrow from " << (c0 - a) / aH << "," << ylo << " to " << (c0 - a) / aH
          << "," << W << " nohead dt 2 lc rgb 'black'\n"
          << "plot 'fem-near-contact-mesh.dat' using 1:($3 == 0 ? $2 : 1/0) with lines lw 0.6 lc rgb '" << bem_colour
          << "' title 'strip', '' using 1:($3 == 1 ? $2 : 1/0) with lines lw 0.6 lc rgb '" << fem_colour
          << "' title 'roller'\n";
        files.figures.push_back({"fem_mesh.png", m.str(),
                                 "The FEM mesh near the contact (element size " +
                                   fmt(F.extra("element_size_over_aH"), 3) +
                                   " a_H at the contact, order " + fmt(F.extra("element_order"), 1) +
                                   "); the dashed lines are the FEM's contact edges."});
        std::ostringstream st;
        st << header("fem_stress.png", 900, 620) << "set datafile separator whitespace\nunset grid\n"
           << "set title '" << scene.name << ": FEM von Mises stress / p_H near the contact'\n"
           << "set xlabel 'x/a_H'\nset ylabel '(y - b)/a_H'\nset size ratio -1\nset view map\n"
           << "set pm3d map corners2color mean interpolate 2,2\nset palette defined (0 '#ffffff', 0.25 '#fee391', "
              "0.5 '#fe9929', 0.75 '#cc4c02', 1 '#662506')\n"
           << "set cbrange [0:" << (vmax > 0 ? vmax : 1.0) << "]\nset cblabel 'von Mises / p_H'\nset xrange [" << -W
           << ":" << W << "]\nset yrange [" << ylo << ":" << W << "]\n"
           << "splot 'fem-near-contact-stress.dat' using 1:2:3 with pm3d notitle\n";
        files.figures.push_back(
          {"fem_stress.png", st.str(),
           "The FEM's von Mises stress / p_H in the final state, from each cell's own field (no smoothing across "
           "cells). The colour scale is set by the contact region (|x|, |y − b| ≤ 1.5 a: largest value " +
             fmt(vmax, 3) +
             " p_H); stresses beyond it, e.g. at the corners of the truncated roller (a model artefact), are "
             "clipped to its top colour."});
      }
    return files;
  }

  std::string report_html(const Scene &scene, const Comparison &c, const ComparisonReport &r,
                          const std::vector<std::pair<ReportFigure, bool>> &figures, const ReportTiming &timing)
  {
    const auto        &B = c.bem, &F = c.fem;
    using Outcome        = ComparisonReport::Outcome;
    const std::string verdict =
      r.outcome == Outcome::agree ? "AGREE" : r.outcome == Outcome::disagree ? "DISAGREE" : "UNRESOLVED";
    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>stripcheck compare: "
      << escape(scene.name) << "</title>\n<style>\n"
      << "body{font-family:sans-serif;max-width:1100px;margin:1.5em auto;padding:0 1em;color:#222;line-height:1.4}\n"
      << "h1{font-size:1.6em}h2{font-size:1.25em;border-bottom:1px solid #ccc;margin-top:1.6em}\n"
      << "table{border-collapse:collapse;margin:0.6em 0;font-size:0.92em}\n"
      << "td,th{border:1px solid #bbb;padding:0.25em 0.5em;vertical-align:top;text-align:left}\n"
      << "th{background:#f0f0f0}.agree{background:#e3f4e3}.disagree{background:#f9d6d5}"
         ".unresolved{background:#fdf1d0}\n"
      << ".banner{font-size:1.3em;font-weight:bold;padding:0.4em 0.8em;display:inline-block;border-radius:4px}\n"
      << "figure{margin:1em 0}figure img{max-width:100%;border:1px solid #ddd}figcaption{font-size:0.9em;color:#444}\n"
      << "pre{background:#f7f7f7;padding:0.6em;overflow-x:auto;font-size:0.85em}.warn{color:#8a4b00}\n"
      << "</style>\n</head>\n<body>\n"
      << "<h1>stripcheck compare: " << escape(scene.name) << " (" << escape(scene.regime) << ")</h1>\n"
      << "<p><span class=\"banner " << (r.outcome == Outcome::agree      ? "agree"
                                         : r.outcome == Outcome::disagree ? "disagree"
                                                                          : "unresolved")
      << "\">Verdict: " << verdict << "</span> &nbsp; " << r.n_agree << " agree, " << r.n_disagree << " disagree, "
      << r.n_unresolved << " unresolved.</p>\n"
      << "<p>Each quantity is judged against its tolerance (<code>subsection compare</code> of the scene) and both "
         "solvers' own error bars: <b>agree</b> when the difference and the combined error are both within the "
         "tolerance; <b>disagree</b> when the difference exceeds it although the combined error does not; "
         "<b>unresolved</b> when the combined error exceeds the tolerance (the resolution is too coarse to "
         "tell). The same table is in <code>comparison.md</code> and <code>comparison.json</code>.</p>\n";
    if (!scene.warnings.empty())
      {
        h << "<h2>Warnings</h2>\n<ul>\n";
        for (const auto &w : scene.warnings)
          h << "<li class=\"warn\">" << escape(w) << "</li>\n";
        h << "</ul>\n";
      }
    h << "<h2>Roller</h2>\n<p>" << escape(roller_attribution(scene, B, F)) << "</p>\n";
    h << "<h2>Verdicts</h2>\n<p>Same physical load P = " << fmt(B.normal_load, 8)
      << " (scene units). Relative quantities: error bars and differences over the BEM value. Traction norms in "
         "p_H.</p>\n<table>\n<tr><th>quantity</th><th>BEM</th><th>FEM</th><th>difference</th><th>combined "
         "error</th><th>tolerance</th><th>verdict</th><th>note</th></tr>\n";
    for (const auto &row : r.table)
      {
        h << "<tr class=\"" << escape(row[6]) << "\">";
        for (std::size_t i = 0; i < row.size(); ++i)
          h << "<td>" << escape(row[i]) << "</td>";
        h << "</tr>\n";
      }
    h << "</table>\n<p>Error bars: BEM — "
      << escape(B.error_estimate_method.empty() ? "none" : B.error_estimate_method) << ". FEM — "
      << escape(F.error_estimate_method.empty() ? "none" : F.error_estimate_method) << ".</p>\n";

    h << "<h2>Figures</h2>\n";
    for (const auto &[fig, made] : figures)
      {
        if (made)
          h << "<figure><img src=\"" << escape(fig.png) << "\" alt=\"" << escape(fig.png) << "\"><figcaption>"
            << escape(fig.caption) << "</figcaption></figure>\n";
        else
          h << "<p class=\"warn\">" << escape(fig.png) << " was not made (gnuplot failed): " << escape(fig.caption)
            << "</p>\n";
      }

    h << "<h2>Resolutions and times</h2>\n<table>\n<tr><th></th><th>resolution</th><th>unknowns</th><th>time "
         "[s]</th><th>of which</th></tr>\n"
      << "<tr><td>BEM</td><td>S = " << fmt(B.extra("elements_per_half_width")) << " elements per half-width</td><td>"
      << B.n_unknowns << "</td><td>" << fmt(timing.bem, 3) << "</td><td>error bars "
      << fmt(B.extra("error_estimate_seconds"), 3) << " s</td></tr>\n"
      << "<tr><td>FEM</td><td>h = " << fmt(F.extra("element_size_over_aH"), 3) << " a_H (N = "
      << fmt(F.extra("element_size_over_aH") > 0 ? 1.0 / F.extra("element_size_over_aH") : 0.0, 4)
      << " per a_H), order " << fmt(F.extra("element_order"), 1) << ", " << fmt(F.extra("n_cells")) << " cells</td><td>"
      << F.n_unknowns << "</td><td>" << fmt(timing.fem, 3) << "</td><td>assembly "
      << fmt(F.extra("assembly_seconds"), 3) << " s, factorization " << fmt(F.extra("factorization_seconds"), 3)
      << " s, solves " << fmt(F.extra("solve_seconds"), 3) << " s (primary solve); error bars "
      << fmt(F.extra("error_estimate_seconds"), 3) << " s</td></tr>\n"
      << "<tr><td>output</td><td colspan=\"2\">files and plots (before this page)</td><td>" << fmt(timing.output, 3)
      << "</td><td></td></tr>\n</table>\n";

    h << "<h2>Scene</h2>\n<p>The fully resolved scene (also <code>parameters.prm</code>):</p>\n<pre>"
      << escape(scene.resolved_prm) << "</pre>\n</body>\n</html>\n";
    return h.str();
  }
} // namespace stripcheck::app
