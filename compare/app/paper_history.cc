// The paper's figures of the history regimes (Figs. 5-9, and the adhesive curve of Fig. 10).
// Every sweep against b/a or Q/(fP) comes out of one incremental run per regime: the
// snapshots are taken at waypoints that the march steps onto exactly.
#include "compare/app/paper_figures.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

namespace stripcheck::app::paper
{
  Snapshot normalise(const bem::StepView &v)
  {
    const double h = v.x_over_b[1] - v.x_over_b[0];
    double sum = 0;
    for (double p : v.p)
      sum += p;
    const double load = h * sum, aHb = std::sqrt(2 * load), pH = 2 * load / (M_PI * aHb);
    const int S = (static_cast<int>(v.p.size()) - 1) / 2;
    Snapshot s;
    s.b_over_a = v.b_over_a;
    s.load_ratio = v.load_ratio;
    s.a_over_aH = 1.0 / (v.b_over_a * aHb);
    for (int m = -S; m <= S; ++m)
      {
        s.x_over_a.push_back(static_cast<double>(m) / S);
        s.p_over_pH.push_back(v.p[m + S] / pH);
        s.q_over_pH.push_back(v.q[m + S] / pH);
        s.u_rel.push_back(v.u_rel[m + S] / (aHb * aHb));
        s.state.push_back(v.state[m + S]);
      }
    return s;
  }

  HistoryRun run_history(bem::Regime regime, unsigned S, double B_end, double f, double ratio,
                         const std::vector<double> &waypoints, const std::vector<double> &ratio_marks,
                         bem::MindlinContact contact)
  {
    bem::Problem p;
    p.regime = regime;
    p.elements_per_half_width = S;
    p.size = {bem::ContactSize::Kind::b_over_a, B_end};
    p.friction_coefficient = f;
    p.tangential_load_ratio = ratio;
    p.initial_b_over_a = 20.0;
    p.waypoints = waypoints;
    p.mindlin_contact = contact;
    HistoryRun run;
    p.step_observer = [&](const bem::StepView &v) {
      if (v.load_ratio == 0.0)
        {
          for (double w : waypoints)
            if (std::abs(v.b_over_a / w - 1) < 1e-12)
              run.snapshots.push_back(normalise(v));
          if (regime == bem::Regime::mindlin && std::abs(v.b_over_a / B_end - 1) < 1e-12)
            run.snapshots.push_back(normalise(v)); // the pre-Q state, Q/(fP) = 0
        }
      else
        for (double r : ratio_marks)
          if (std::abs(v.load_ratio - r) < 1e-9)
            run.snapshots.push_back(normalise(v));
    };
    run.solution = bem::solve(p);
    return run;
  }

  std::string colour(const std::string &series)
  {
    static const std::map<std::string, std::string> fixed = {
      {"a/a_H", "#1f77b4"},        {"p_max/p_H", "#d62728"},     {"q_max/p_H", "#2ca02c"},
      {"max |q|/p", "#9467bd"},    {"c/a", "#ff7f0e"},           {"Hertz", "#000000"},
      {"b/a = 5", "#1b9e77"},      {"b/a = 2", "#d95f02"},       {"b/a = 1", "#7570b3"},
      {"b/a = 0.6", "#e7298a"},    {"b/a = 0.5", "#66a61e"},     {"b/a = 0.343", "#e6ab02"},
      {"b/a = 0.25", "#a6761d"},   {"b/a = 0.2", "#1f78b4"},     {"b/a = 0.1", "#666666"},
      {"Q/fP = 0", "#000000"},     {"Q/fP = 0.2", "#1b9e77"},    {"Q/fP = 0.4", "#d95f02"},
      {"Q/fP = 0.6", "#7570b3"},   {"Q/fP = 0.8", "#e7298a"},    {"Q/fP = 0.96", "#66a61e"}};
    const auto it = fixed.find(series);
    if (it != fixed.end())
      return it->second;
    static const char *rest[] = {"#8c564b", "#17becf", "#bcbd22", "#7f7f7f", "#e377c2"};
    std::size_t h = 0;
    for (char c : series)
      h = h * 31 + static_cast<unsigned char>(c);
    return rest[h % 5];
  }

  std::string num(double v, int digits)
  {
    std::ostringstream s;
    s << std::setprecision(digits) << v;
    return s.str();
  }

  std::string csv(const std::vector<std::string> &names, const std::vector<std::vector<double>> &cols)
  {
    std::ostringstream s;
    for (std::size_t c = 0; c < names.size(); ++c)
      s << (c ? "," : "") << names[c];
    s << "\n" << std::setprecision(10);
    std::size_t rows = 0;
    for (const auto &c : cols)
      rows = std::max(rows, c.size());
    for (std::size_t r = 0; r < rows; ++r)
      {
        for (std::size_t c = 0; c < cols.size(); ++c)
          {
            s << (c ? "," : "");
            if (r < cols[c].size())
              s << cols[c][r];
          }
        s << "\n";
      }
    return s.str();
  }

  std::string plot_header(const std::string &png, const std::string &title, const std::string &xlabel,
                          const std::string &ylabel)
  {
    return "set terminal pngcairo size 1000,650 font 'Sans,11'\nset output '" + png +
           "'\nset datafile separator ','\nset grid\nset key outside right\nset title '" + title +
           "'\nset xlabel '" + xlabel + "'\nset ylabel '" + ylabel + "'\n";
  }

  namespace
  {
    const std::vector<double> fig5_marks = {2, 1, 0.5, 0.343, 0.2, 0.1};
    const std::vector<double> fig6_marks = {2, 1, 0.6, 0.343, 0.2, 0.1};
    const std::vector<double> fig8_marks = {0.2, 0.4, 0.6, 0.8, 0.96};

    // Traction snapshots: x/a, then p and q (or u) per snapshot.
    void write_snapshots(const compare::OutputFolder &folder, const std::string &stem,
                         const std::vector<Snapshot> &snaps, bool with_u, const std::string &label_key)
    {
      std::vector<std::string> names = {"x_over_a"};
      std::vector<std::vector<double>> cols = {snaps.front().x_over_a};
      for (const auto &s : snaps)
        {
          const std::string tag = label_key == "b/a" ? "b_over_a_" + num(s.b_over_a) : "Q_over_fP_" + num(s.load_ratio);
          names.push_back("p_over_pH_" + tag);
          cols.push_back(s.p_over_pH);
          names.push_back("q_over_pH_" + tag);
          cols.push_back(s.q_over_pH);
          if (with_u)
            {
              names.push_back("u_rel_2R_over_aH2_" + tag);
              cols.push_back(s.u_rel);
            }
        }
      folder.write(stem + ".csv", csv(names, cols));
    }

    std::string snapshot_label(const Snapshot &s, const std::string &key)
    {
      return key == "b/a" ? "b/a = " + num(s.b_over_a) : "Q/fP = " + num(s.load_ratio);
    }
  } // namespace

  FigureReport figure_5(const compare::OutputFolder &folder, Runs &runs)
  {
    const HistoryRun &run = runs.adhesive();
    const auto &snaps = run.snapshots;
    write_snapshots(folder, "fig-5a", snaps, true, "b/a");
    const int stride = 3; // columns per snapshot: p, q, u
    std::ostringstream a, c;
    a << plot_header("fig-5a.png", "Fig. 5(a): adhesive indentation, S = 10 (solid p/p_H, dashed q/p_H)", "x/a",
                     "traction / p_H")
      << "plot ";
    c << plot_header("fig-5c.png", "Fig. 5(c): relative tangential displacement in the contact, S = 10", "x/a",
                     "u_{rel} 2R / a_H^2")
      << "plot ";
    for (std::size_t i = 0; i < snaps.size(); ++i)
      {
        const int col = 2 + stride * static_cast<int>(i);
        const std::string lc = " lc rgb '" + colour(snapshot_label(snaps[i], "b/a")) + "'";
        a << (i ? ", " : "") << "'fig-5a.csv' skip 1 using 1:" << col << " with linespoints pt 7 ps 0.5" << lc
          << " title '" << snapshot_label(snaps[i], "b/a") << "', '' skip 1 using 1:" << col + 1
          << " with linespoints dt 2 pt 5 ps 0.4" << lc << " notitle";
        c << (i ? ", " : "") << "'fig-5a.csv' skip 1 using 1:" << col + 2 << " with linespoints pt 7 ps 0.5" << lc
          << " title '" << snapshot_label(snaps[i], "b/a") << "'";
      }
    a << "\n";
    c << "\n";
    compare::run_gnuplot(folder, "fig-5a.gp", a.str());
    compare::run_gnuplot(folder, "fig-5c.gp", c.str());

    // (b): from the same run, every step.
    std::vector<std::vector<double>> cols(5);
    double q_best = 0, B_q_best = 0, qp_at_0343 = 0, x_at_0343 = 0;
    for (const auto &r : run.solution.steps)
      {
        cols[0].push_back(r.b_over_a);
        cols[1].push_back(r.a_over_aH);
        cols[2].push_back(r.qmax_over_pH);
        cols[3].push_back(r.max_q_over_p);
        cols[4].push_back(r.x_of_max_q_over_p);
        if (r.qmax_over_pH > q_best)
          {
            q_best = r.qmax_over_pH;
            B_q_best = r.b_over_a;
          }
        if (std::abs(r.b_over_a / 0.343 - 1) < 1e-12)
          {
            qp_at_0343 = r.max_q_over_p;
            x_at_0343 = std::abs(r.x_of_max_q_over_p);
          }
      }
    folder.write("fig-5b.csv", csv({"b_over_a", "a_over_aH", "qmax_over_pH", "max_q_over_p", "x_of_max_q_over_p"}, cols));
    std::ostringstream b;
    b << plot_header("fig-5b.png", "Fig. 5(b): adhesive indentation, contact size and maximum shear (one run, S = 10)",
                     "b/a", "a/a_H,  q_{max}/p_H,  max |q|/p")
      << "set logscale x\nplot 'fig-5b.csv' skip 1 using 1:2 with lines lw 2 lc rgb '" << colour("a/a_H")
      << "' title 'a/a_H', '' skip 1 using 1:3 with lines lw 2 lc rgb '" << colour("q_max/p_H")
      << "' title 'q_{max}/p_H', '' skip 1 using 1:4 with lines lw 2 lc rgb '" << colour("max |q|/p")
      << "' title 'max |q|/p'\n";
    compare::run_gnuplot(folder, "fig-5b.gp", b.str());

    FigureReport r;
    r.title = "Fig. 5 — adhesive indentation, nu = 0.3, S = 10";
    r.plots = {"fig-5a.png", "fig-5b.png", "fig-5c.png"};
    r.data = {"fig-5a.csv", "fig-5b.csv"};
    r.paper_says = "Shear tractions reach a maximum at b/a ~ 0.35; with full stick the highest q/p at S = 10 is "
                   "0.328 at b/a = 0.343, |x|/a = 0.9; as b/a -> 0 and b/a -> inf the contact becomes Hertzian.";
    // Thresholds: the peak's b/a within 0.05 of the paper's 0.35; q/p within 0.001 (the
    // paper's last digit) of 0.328; at the paper's node |x|/a = 0.9.
    const bool agrees = std::abs(B_q_best - 0.35) <= 0.05 && std::abs(qp_at_0343 - 0.328) <= 0.001 &&
                        std::abs(x_at_0343 - 0.9) < 1e-9;
    r.we_find = std::string(agrees ? "Confirmed" : "Differs from the paper") +
                " (thresholds: the q_max peak within 0.05 of b/a = 0.35, q/p within 0.001 of 0.328, at |x|/a = "
                "0.9). One incremental run from b/a = 20 to 0.05 (" + num(run.solution.steps.size()) +
                " steps of <= 1 % in a): q_max/p_H peaks at b/a = " + num(B_q_best, 3) + " (q_max/p_H = " +
                num(q_best, 4) + "); at b/a = 0.343 the largest nodal |q|/p is " + num(qp_at_0343, 4) +
                " at |x|/a = " + num(x_at_0343, 2) +
                ". The largest ratio sits at the outermost interior node and grows with S (q/p tends to a finite "
                "nonzero edge value, note 7), so 0.328 is an S = 10 number, not a converged one. As b/a -> 0 the "
                "approach to Hertz is slow: at b/a = 0.05, a/a_H = " +
                num(run.solution.a_over_aH, 4) + " (frictionless limit 0.7071).";
    return r;
  }

  FigureReport figure_6(const compare::OutputFolder &folder, Runs &runs)
  {
    const HistoryRun &run = runs.frictional();
    const auto &snaps = run.snapshots;
    write_snapshots(folder, "fig-6a", snaps, false, "b/a");
    std::ostringstream a;
    a << plot_header("fig-6a.png", "Fig. 6(a): frictional indentation, f = 0.2, S = 20 (solid p/p_H, dashed q/p_H)",
                     "x/a", "traction / p_H")
      << "plot ";
    for (std::size_t i = 0; i < snaps.size(); ++i)
      {
        const int col = 2 + 2 * static_cast<int>(i);
        const std::string lc = " lc rgb '" + colour(snapshot_label(snaps[i], "b/a")) + "'";
        a << (i ? ", " : "") << "'fig-6a.csv' skip 1 using 1:" << col << " with linespoints pt 7 ps 0.5" << lc
          << " title '" << snapshot_label(snaps[i], "b/a") << "', '' skip 1 using 1:" << col + 1
          << " with linespoints dt 2 pt 5 ps 0.4" << lc << " notitle";
      }
    a << "\n";
    compare::run_gnuplot(folder, "fig-6a.gp", a.str());
    std::vector<std::vector<double>> cols(4);
    for (const auto &r : run.solution.steps)
      {
        cols[0].push_back(r.b_over_a);
        cols[1].push_back(r.a_over_aH);
        cols[2].push_back(r.qmax_over_pH);
        cols[3].push_back(r.max_q_over_p);
      }
    folder.write("fig-6b.csv", csv({"b_over_a", "a_over_aH", "qmax_over_pH", "max_q_over_p"}, cols));
    std::ostringstream b;
    b << plot_header("fig-6b.png", "Fig. 6(b): frictional indentation, f = 0.2: contact size and maximum shear (one run)",
                     "b/a", "a/a_H,  q_{max}/p_H")
      << "set logscale x\nplot 'fig-6b.csv' skip 1 using 1:2 with lines lw 2 lc rgb '" << colour("a/a_H")
      << "' title 'a/a_H', '' skip 1 using 1:3 with lines lw 2 lc rgb '" << colour("q_max/p_H")
      << "' title 'q_{max}/p_H'\n";
    compare::run_gnuplot(folder, "fig-6b.gp", b.str());

    // Against adhesive at the same S and b/a: the effect of finite friction.
    const bem::Solution adh = [] {
      bem::Problem p;
      p.regime = bem::Regime::adhesive;
      p.size = {bem::ContactSize::Kind::b_over_a, 0.343};
      p.elements_per_half_width = 20;
      return bem::solve(p);
    }();
    const Snapshot *fr = nullptr;
    for (const auto &s : snaps)
      if (std::abs(s.b_over_a / 0.343 - 1) < 1e-12)
        fr = &s;
    double dp = 0, qa = 0, qf = 0, xa = 0, xf = 0;
    for (std::size_t i = 0; fr && i < fr->p_over_pH.size(); ++i)
      {
        dp = std::max(dp, std::abs(fr->p_over_pH[i] - adh.p_over_pH[i]));
        if (std::abs(adh.q_over_pH[i]) > qa)
          {
            qa = std::abs(adh.q_over_pH[i]);
            xa = std::abs(adh.x_over_a[i]);
          }
        if (std::abs(fr->q_over_pH[i]) > qf)
          {
            qf = std::abs(fr->q_over_pH[i]);
            xf = std::abs(fr->x_over_a[i]);
          }
      }
    FigureReport r;
    r.title = "Fig. 6 — frictional indentation, nu = 0.3, f = 0.2, S = 20";
    r.plots = {"fig-6a.png", "fig-6b.png"};
    r.data = {"fig-6a.csv", "fig-6b.csv"};
    r.paper_says = "The effect of finite friction on the direct traction is very small; there is a more pronounced "
                   "shift of the shear traction distribution towards the centre of contact (cf. Figs. 5(a), 6(a)).";
    r.we_find = std::string(dp < 0.02 && xf < xa ? "Confirmed" : "Not confirmed") +
                " (thresholds: 'very small' = below 0.02 p_H; 'towards the centre' = the peak |q| at a smaller "
                "|x|/a) at b/a = 0.343 against full stick at the same S = 20: max |p_frictional - p_adhesive|/p_H = " +
                num(dp, 3) + "; the peak |q|/p_H moves from |x|/a = " + num(xa, 3) + " (adhesive, " + num(qa, 4) +
                ") to " + num(xf, 3) + " (frictional, " + num(qf, 4) + ").";
    return r;
  }

  FigureReport figure_7(const compare::OutputFolder &folder, Runs &runs)
  {
    const HistoryRun &run = runs.frictional();
    const auto &steps = run.solution.steps;
    // The nodal stick boundary jitters by a node or two (note 8): also give a running mean
    // over +-10 steps (about +-10 % in b/a), from which the extremum is read.
    std::vector<std::vector<double>> cols(4);
    double B_onset = 0, c_min = 2, B_min = 0;
    const int n = static_cast<int>(steps.size()), w = 10;
    for (int i = 0; i < n; ++i)
      {
        double sum = 0;
        int cnt = 0;
        for (int k = std::max(0, i - w); k <= std::min(n - 1, i + w); ++k, ++cnt)
          sum += steps[k].stick_end;
        cols[0].push_back(steps[i].b_over_a);
        cols[1].push_back(steps[i].a_over_aH);
        cols[2].push_back(steps[i].stick_end);
        cols[3].push_back(sum / cnt);
        if (steps[i].stick_end < 1.0 && B_onset == 0)
          B_onset = steps[i].b_over_a;
        if (i >= w && i < n - w && sum / cnt < c_min)
          {
            c_min = sum / cnt;
            B_min = steps[i].b_over_a;
          }
      }
    folder.write("fig-7.csv", csv({"b_over_a", "a_over_aH", "c_over_a", "c_over_a_running_mean"}, cols));
    std::ostringstream gp;
    // The flat minimum: the b/a over which the running mean stays within half a node spacing
    // (0.5/S = 0.025 a, the resolution of c at S = 20) of its minimum, around the minimum.
    double B_flat_lo = B_min, B_flat_hi = B_min;
    {
      int i_min = 0;
      for (int i = 0; i < n; ++i)
        if (steps[i].b_over_a == B_min)
          i_min = i;
      const double band = 0.5 / 20;
      for (int i = i_min; i >= w && cols[3][i] <= c_min + band; --i)
        B_flat_hi = steps[i].b_over_a; // b/a falls along the run: earlier steps have larger b/a
      for (int i = i_min; i < n - w && cols[3][i] <= c_min + band; ++i)
        B_flat_lo = steps[i].b_over_a;
    }
    const bool flat_contains = B_flat_lo <= 0.6 && 0.6 <= B_flat_hi;
    gp << plot_header("fig-7.png", "Fig. 7: frictional indentation, f = 0.2, S = 20: stick zone |x| < c", "b/a",
                      "stick boundary c/a")
       << "set logscale x\nset yrange [0:1.1]\nset y2label 'a/a_H'\nset y2range [0.6:1.05]\nset y2tics\nset ytics nomirror\n"
       << "set object 1 rect from " << B_flat_lo << ", graph 0 to " << B_flat_hi
       << ", graph 1 fc rgb '#eeeeee' fs solid 1.0 noborder behind\n"
       << "plot 'fig-7.csv' skip 1 using 1:3 with steps lc rgb '" << colour("c/a")
       << "' title 'c/a (nodal rule)', '' skip 1 using 1:4 with lines lw 2 lc rgb '#a05000' title 'c/a, running mean', "
       << "'' skip 1 using 1:2 axes x1y2 with lines lw 2 lc rgb '" << colour("a/a_H") << "' title 'a/a_H (right axis)'\n";
    compare::run_gnuplot(folder, "fig-7.gp", gp.str());
    FigureReport r;
    r.title = "Fig. 7 — frictional indentation, nu = 0.3, f = 0.2: stick and slip zones";
    r.plots = {"fig-7.png"};
    r.data = {"fig-7.csv"};
    r.paper_says = "For b/a >= 2.0 the contact is effectively Hertzian; the slip zones reach a maximum proportion of "
                   "the contact at about b/a = 0.6, then rapidly recede so that as b/a -> 0 normal Hertzian conditions "
                   "again apply.";
    r.we_find = "Slip first appears at b/a = " + num(B_onset, 3) +
                (B_onset < 2.0 ? " (full stick above, the threshold for 'effectively Hertzian' being no slip at all: none for b/a >= 2, as the paper says)"
                               : " (slip already at b/a >= 2, unlike the paper)") +
                ". The slip zones are largest (running mean of c/a smallest, " +
                num(c_min, 3) + ") at b/a = " + num(B_min, 3) +
                " (paper: ~0.6); the minimum is flat: the running mean stays within half a node spacing (0.025 a, the threshold) of "
                "it for b/a " + num(B_flat_lo, 3) + " to " + num(B_flat_hi, 3) + " (shaded), which " +
                (flat_contains ? "contains" : "does not contain") +
                " the paper's 0.6. They recede towards b/a -> 0 (c/a = " + num(steps.back().stick_end, 3) +
                " at b/a = 0.05). The stick boundary is placed half-way between the last stick and the first slip "
                "node (at the node when it advances with the limiting traction there); it jitters by a node or two "
                "from step to step (note 8), hence the running mean.";
    return r;
  }

  FigureReport figure_8(const compare::OutputFolder &folder, Runs &runs)
  {
    const HistoryRun &run = runs.mindlin();
    const auto &snaps = run.snapshots;
    write_snapshots(folder, "fig-8", snaps, false, "Q/fP");
    std::ostringstream gp;
    gp << plot_header("fig-8.png", "Fig. 8: Mindlin loading, b/a = 1, f = 0.2, S = 20: shear tractions", "x/a", "q/p_H")
       << "plot ";
    for (std::size_t i = 0; i < snaps.size(); ++i)
      gp << (i ? ", " : "") << "'fig-8.csv' skip 1 using 1:" << 3 + 2 * i << " with linespoints pt 7 ps 0.5 lc rgb '"
         << colour(snapshot_label(snaps[i], "Q/fP")) << "' title '" << snapshot_label(snaps[i], "Q/fP") << "'";
    gp << "\n";
    compare::run_gnuplot(folder, "fig-8.gp", gp.str());
    double dp = 0;
    for (std::size_t i = 0; i < snaps.front().p_over_pH.size(); ++i)
      dp = std::max(dp, std::abs(snaps.back().p_over_pH[i] - snaps.front().p_over_pH[i]));
    const double load_change = run.solution.extra("load_change_during_Q");
    FigureReport r;
    r.title = "Fig. 8 — Mindlin-type contact, b/a = 1, nu = 0.3, f = 0.2: shear tractions";
    r.plots = {"fig-8.png"};
    r.data = {"fig-8.csv"};
    r.paper_says = "For these b/a and f the coupling is so small that the direct tractions are almost identical to the "
                   "case Q = 0, and the variation of a with Q is negligible (a is kept fixed).";
    r.we_find = std::string(dp < 0.05 ? "Confirmed" : "Not confirmed") +
                " (threshold for 'almost identical': below 0.05 p_H): between Q = 0 and Q/fP = " +
                num(snaps.back().load_ratio, 3) +
                " the largest change in p/p_H is " + num(dp, 3) +
                "; with a fixed (as in the paper) the load the contact carries changes by " + num(100 * load_change, 3) +
                " %.";
    return r;
  }

  FigureReport figure_9(const compare::OutputFolder &folder, Runs &runs)
  {
    const HistoryRun &run = runs.mindlin();
    std::vector<std::vector<double>> cols(5);
    const auto &steps = run.solution.steps;
    // From the pre-Q state (the last normal-loading step) through every Q increment.
    std::size_t i_pre = 0;
    for (std::size_t i = 0; i < steps.size(); ++i)
      if (steps[i].load_ratio == 0.0)
        i_pre = i;
    for (std::size_t i = i_pre; i < steps.size(); ++i)
      {
        const auto &r = steps[i];
        cols[0].push_back(r.load_ratio);
        cols[1].push_back(r.stick_start);
        cols[2].push_back(r.stick_end);
        cols[3].push_back(-std::sqrt(1 - r.load_ratio));
        cols[4].push_back(std::sqrt(1 - r.load_ratio));
      }
    folder.write("fig-9.csv", csv({"Q_over_fP", "c1_over_a", "c2_over_a", "cattaneo_c1", "cattaneo_c2"}, cols));
    std::ostringstream gp;
    gp << plot_header("fig-9.png", "Fig. 9: Mindlin loading, b/a = 1, f = 0.2, S = 20: stick zone c1 < x < c2", "Q/(fP)",
                      "x/a")
       << "set yrange [-1.05:1.05]\nplot 'fig-9.csv' skip 1 using 1:2 with steps lw 2 lc rgb '" << colour("c/a")
       << "' title 'c_1/a', '' skip 1 using 1:3 with steps lw 2 lc rgb '#a05000' title 'c_2/a', '' skip 1 using 1:4 "
          "with lines dt 2 lc rgb 'black' title 'Cattaneo (half-planes)', '' skip 1 using 1:5 with lines dt 2 lc rgb "
          "'black' notitle\n";
    compare::run_gnuplot(folder, "fig-9.gp", gp.str());
    const auto &pre = steps[i_pre];
    const auto &half = *std::find_if(steps.begin(), steps.end(), [](const bem::StepRecord &r) {
      return std::abs(r.load_ratio - 0.5) < 1e-9;
    });
    FigureReport r;
    r.title = "Fig. 9 — Mindlin-type contact, b/a = 1, nu = 0.3, f = 0.2: stick and slip zones";
    r.plots = {"fig-9.png"};
    r.data = {"fig-9.csv"};
    r.paper_says = "One stick zone grows considerably at the expense of the other (slip zones of opposite sign exist "
                   "before Q is applied; the depleted one re-sticks at once).";
    const double shift = (half.stick_start + half.stick_end) / 2;
    // Which side re-sticks at the first increment (the depleted slip zone), from the data.
    const auto  &first      = steps[i_pre + 1];
    const double grow_right = first.stick_end - pre.stick_end, grow_left = pre.stick_start - first.stick_start;
    const int    restuck    = grow_right > grow_left ? +1 : -1; // +1: x > 0 re-sticks
    const double slip_left_pre = pre.stick_start + 1, slip_right_pre = 1 - pre.stick_end;
    const double slip_left     = half.stick_start + 1, slip_right = 1 - half.stick_end;
    const bool   towards       = shift * restuck > 0;
    // "Grows considerably": the stick zone's centre moves by more than 0.1 a.
    r.we_find = std::string(std::abs(shift) > 0.1 ? "Confirmed" : "Not confirmed") +
                " (threshold for 'considerably': the stick zone's centre moves by more than 0.1 a). Before Q the stick "
                "zone is [" + num(pre.stick_start, 3) + ", " + num(pre.stick_end, 3) +
                "]; the first increment re-sticks the depleted slip zone at x " + (restuck > 0 ? "> 0" : "< 0") +
                " (c" + (restuck > 0 ? "2 -> " + num(first.stick_end, 3) : "1 -> " + num(first.stick_start, 3)) +
                "), and at Q/fP = 0.5 the stick zone is [" + num(half.stick_start, 3) + ", " + num(half.stick_end, 3) +
                "] against Cattaneo's +-" + num(std::sqrt(0.5), 3) + " for half-planes: its centre moves to x/a = " +
                num(shift, 3) + ", " + (towards ? "towards" : "away from") + " the re-stuck side; the slip zone at x < 0 "
                "goes from " + num(slip_left_pre, 3) + " a to " + num(slip_left, 3) + " a and the one at x > 0 from " +
                num(slip_right_pre, 3) + " a to " + num(slip_right, 3) +
                " a. Sign convention: here Q > 0 is the shear the roller exerts on the strip in +x (q > 0, README). "
                "The paper has the depleted side at x < 0 (after dQ the stick zone is -a < x < c, slip restarting at "
                "x = -a); this run has it at x " + (restuck > 0 ? "> 0, so its x is the paper's -x: mirror the plot "
                                                                  "to compare with the paper's Fig. 9."
                                                                : "< 0, as the paper.");
    // The paper's reading holds the contact on its material points while e changes (used
    // above); the FEM moves the contact over its node pairs, and the scenes' default does
    // likewise (bem::MindlinContact, README "BEM"): say what that changes here.
    const bem::Solution moving =
      run_history(bem::Regime::mindlin, 20, 1.0, 0.2, 0.5, {}, {}, bem::MindlinContact::moving).solution;
    r.we_find += " This figure keeps the paper's reading, the contact held on its material points while e changes; "
                 "with the contact moving over the material instead (as in the FEM, whose results side with it, "
                 "and the scenes' default bem/mindlin contact = moving) the stick zone at Q/fP = 0.5 is [" +
                 num(moving.steps.back().stick_start, 3) + ", " + num(moving.steps.back().stick_end, 3) +
                 "] (boundaries between nodes).";
    return r;
  }

  AdhesiveCurve adhesive_fig10(Runs &runs, std::vector<std::vector<double>> &cols)
  {
    const HistoryRun &run = runs.adhesive();
    cols.assign(4, {});
    AdhesiveCurve c;
    double q_best = 0;
    int    k      = 0;
    for (const auto &r : run.solution.steps)
      {
        cols[0].push_back(r.b_over_a);
        cols[1].push_back(r.b_over_a * r.a_over_aH);
        cols[2].push_back(r.a_over_aH);
        cols[3].push_back(r.pmax_over_pH);
        if (r.pmax_over_pH > c.p_peak)
          {
            c.p_peak  = r.pmax_over_pH;
            c.B_peak  = r.b_over_a;
            c.Bh_peak = r.b_over_a * r.a_over_aH;
          }
        if (r.qmax_over_pH > q_best)
          {
            q_best   = r.qmax_over_pH;
            c.B_qmax = r.b_over_a;
          }
        if (k++ % 25 == 0)
          {
            bem::Problem p;
            p.elements_per_half_width = 10;
            p.size = {bem::ContactSize::Kind::b_over_a, r.b_over_a};
            const bem::Solution f = bem::solve(p);
            c.max_dA = std::max(c.max_dA, std::abs(r.a_over_aH / f.a_over_aH - 1));
            c.max_dp = std::max(c.max_dp, std::abs(r.pmax_over_pH / f.pmax_over_pH() - 1));
          }
      }
    c.p_end = run.solution.steps.back().pmax_over_pH;
    // The peak's resolution: the same incremental run to the peak's b/a at S = 20 and 40.
    for (unsigned S : {20u, 40u})
      {
        bem::Problem p;
        p.regime                  = bem::Regime::adhesive;
        p.elements_per_half_width = S;
        p.size                    = {bem::ContactSize::Kind::b_over_a, c.B_peak};
        p.initial_b_over_a        = 20.0;
        (S == 20 ? c.p_peak_S20 : c.p_peak_S40) = bem::solve(p).pmax_over_pH();
      }
    return c;
  }
} // namespace stripcheck::app::paper
