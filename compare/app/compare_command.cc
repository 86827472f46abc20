// `stripcheck compare`: one scene through the BEM and the FEM at the same physical load,
// the discrepancies against the scene's tolerances, and the report.
#include "compare/app/compare_command.h"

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
    using compare::json_number;
    using Clock = std::chrono::steady_clock;

    double seconds_since(Clock::time_point t0)
    {
      return std::chrono::duration<double>(Clock::now() - t0).count();
    }

    double extra(const compare::TractionProfile &p, const std::string &key, double fallback = 0.0)
    {
      for (const auto &[k, v] : p.extra_numbers)
        if (k == key)
          return v;
      return fallback;
    }

    struct Check
    {
      std::string name, unit;
      double bem = 0, fem = 0, difference = 0, tolerance = 0;
      bool pass = true;
      std::string note;
      bool resolved = true; // false: a solver cannot resolve the quantity; reported, not judged
    };

    std::string fmt(double v, int digits = 5)
    {
      std::ostringstream s;
      s << std::setprecision(digits) << v;
      return s.str();
    }

    std::string indent(const std::string &json, const std::string &pad)
    {
      std::string out;
      for (char c : json)
        {
          out += c;
          if (c == '\n')
            out += pad;
        }
      while (!out.empty() && (out.back() == ' ' || out.back() == '\n'))
        out.pop_back();
      return out;
    }
  } // namespace

  Comparison compare_scene(const Scene &scene)
  {
    Comparison c;
    auto t0 = Clock::now();
    c.bem = run_bem(scene);
    c.bem_seconds = seconds_since(t0);
    // The FEM at the BEM's load: for a b/a scene that is the load the BEM finds for b/a.
    t0 = Clock::now();
    FemRun fem = run_fem_at(scene, c.bem.normal_load);
    c.fem_seconds = seconds_since(t0);
    c.fem = std::move(fem.profile);
    c.fem_model = std::move(fem.model);
    return c;
  }

  ComparisonReport report(const Scene &scene, const Comparison &c)
  {
    const compare::TractionProfile &B = c.bem, &F = c.fem;
    const double bem_spacing = 1.0 / extra(B, "elements_per_half_width", 1.0);
    const double fem_spacing = extra(F, "element_size_over_aH") / F.a_over_aH; // h/a_fem
    std::vector<Check> checks;
    auto rel = [](double a, double b) { return (b - a) / a; };
    checks.push_back({"a/a_H", "relative", B.a_over_aH, F.a_over_aH, rel(B.a_over_aH, F.a_over_aH),
                      scene.tolerance_a_over_aH, true, ""});
    checks.push_back({"p_max/p_H", "relative", B.pmax_over_pH(), F.pmax_over_pH(),
                      rel(B.pmax_over_pH(), F.pmax_over_pH()), scene.tolerance_peak_pressure, true, ""});
    checks.push_back({"e/a", "absolute", B.e_over_a, F.e_over_a, F.e_over_a - B.e_over_a, scene.tolerance_eccentricity,
                      true, ""});
    const auto dp = compare::traction_discrepancy(B, F, false);
    const auto dq = compare::traction_discrepancy(B, F, true);
    auto traction_note = [](const compare::TractionDiscrepancy &d) {
      return d.interpolation_error > 0.5 * d.linf && d.linf > 0
               ? "the interpolation's own error (" + fmt(d.interpolation_error, 2) +
                   ") is comparable to the difference: not resolved"
               : "at x/a = " + fmt(d.x_of_linf, 3) + "; interpolation error <= " + fmt(d.interpolation_error, 2);
    };
    checks.push_back({"p: L2", "p_H", 0, 0, dp.l2, scene.tolerance_pressure_l2, true, ""});
    checks.push_back({"p: Linf", "p_H", 0, 0, dp.linf, scene.tolerance_pressure_linf, true, traction_note(dp)});
    checks.push_back({"q: L2", "p_H", 0, 0, dq.l2, scene.tolerance_shear_l2, true, ""});
    // Stick-zone boundaries, as positions in x/a of the BEM.
    const auto zb = B.stick_zones;
    // The FEM's zones (its own rule, compare::stick_zones_from_states) in x/a of the BEM.
    auto zf = F.stick_zones;
    for (auto &z : zf)
      {
        z.first *= F.contact_half_width / B.contact_half_width;
        z.second *= F.contact_half_width / B.contact_half_width;
      }
    if (zb.size() != zf.size())
      checks.push_back({"stick zones", "count", static_cast<double>(zb.size()), static_cast<double>(zf.size()),
                        static_cast<double>(zf.size()) - zb.size(), 0.5, false,
                        "the solvers disagree on the number of stick zones"});
    else
      for (std::size_t i = 0; i < zb.size(); ++i)
        for (int end = 0; end < 2; ++end)
          {
            const double xb = end ? zb[i].second : zb[i].first, xf = end ? zf[i].second : zf[i].first;
            const double d = xf - xb;
            Check ch{"stick zone " + std::to_string(i + 1) + (end ? " end" : " start"), "x/a", xb, xf, d,
                     scene.tolerance_stick_boundary, true,
                     fmt(d / fem_spacing, 3) + " FEM elements, " + fmt(d / bem_spacing, 3) + " BEM node spacings"};
            // A zone spanning at most three nodes of a solver (FEM node spacing h/(k a), BEM
            // a/S) is below that solver's resolution: its boundary is one node's rounding.
            const double wb = zb[i].second - zb[i].first, wf = zf[i].second - zf[i].first;
            const double fem_node = fem_spacing / std::max(1.0, extra(F, "element_order", 1.0));
            if (wb <= 3 * bem_spacing || wf <= 3 * fem_node)
              {
                ch.resolved = false;
                ch.note = "not resolved: the stick zone spans " + fmt(wb / bem_spacing, 2) + " BEM and " +
                          fmt(wf / fem_node, 2) + " FEM node spacings (at most 3: below a solver's resolution; refine)";
              }
            checks.push_back(ch);
          }
    for (auto &ch : checks)
      if (ch.unit != "count")
        ch.pass = !ch.resolved || std::abs(ch.difference) <= ch.tolerance;

    ComparisonReport r;
    r.all_pass = true;
    std::size_t n_unresolved = 0;
    for (const auto &ch : checks)
      n_unresolved += !ch.resolved;
    for (const auto &ch : checks)
      r.all_pass = r.all_pass && ch.pass;

    // comparison.json
    std::ostringstream j;
    j << "{\n  \"scene\": \"" << scene.name << "\",\n  \"regime\": \"" << scene.regime << "\",\n"
      << "  \"verdict\": \"" << (r.all_pass ? "pass" : "fail") << "\",\n"
      << "  \"bem\": " << indent(compare::summary_json(B), "  ") << ",\n"
      << "  \"fem\": " << indent(compare::summary_json(F), "  ") << ",\n"
      << "  \"resolution\": {\"bem_node_spacing_over_a\": " << json_number(bem_spacing)
      << ", \"fem_element_size_over_a\": " << json_number(fem_spacing) << "},\n"
      << "  \"traction_grid\": \"801 points over both contacts in x/a of the BEM; each profile interpolated "
         "as a monotone cubic of p/sqrt(1-(x/a)^2) in its own x/a\",\n"
      << "  \"discrepancies\": [\n";
    for (std::size_t i = 0; i < checks.size(); ++i)
      {
        const auto &ch = checks[i];
        j << "    {\"quantity\": \"" << ch.name << "\", \"unit\": \"" << ch.unit << "\", \"bem\": " << json_number(ch.bem)
          << ", \"fem\": " << json_number(ch.fem) << ", \"difference\": " << json_number(ch.difference)
          << ", \"tolerance\": " << json_number(ch.tolerance) << ", \"pass\": " << (ch.pass ? "true" : "false") << ", \"resolved\": " << (ch.resolved ? "true" : "false")
          << ", \"note\": \"" << ch.note << "\"}" << (i + 1 < checks.size() ? "," : "") << "\n";
      }
    j << "  ],\n  \"traction_interpolation_error\": {\"p\": " << json_number(dp.interpolation_error)
      << ", \"q\": " << json_number(dq.interpolation_error) << "},\n"
      << "  \"timing\": {\"bem_seconds\": " << json_number(c.bem_seconds) << ", \"fem_seconds\": "
      << json_number(c.fem_seconds) << "},\n"
      << "  \"size\": {\"bem_unknowns\": " << B.n_unknowns << ", \"fem_dofs\": " << F.n_unknowns << "}\n}\n";
    r.json = j.str();

    // comparison.md
    std::ostringstream m;
    m << "# stripcheck compare: " << scene.name << " (" << scene.regime << ")\n\n"
      << "**Verdict: " << (r.all_pass ? "PASS" : "FAIL") << "** — every discrepancy against the tolerances of "
      << "`subsection compare` in `parameters.prm`"
      << (n_unresolved ? " (" + std::to_string(n_unresolved) + " not resolved by a solver: reported, not judged)" : std::string())
      << ".\n\n"
      << "Same physical load P = " << fmt(B.normal_load, 8) << " (the BEM's load for the scene's b/a, or the "
      << "scene's load). BEM: S = " << fmt(1.0 / bem_spacing) << " (node spacing a/" << fmt(1.0 / bem_spacing) << "), "
      << B.n_unknowns << " unknowns, " << fmt(c.bem_seconds, 3) << " s. FEM: element size " << fmt(fem_spacing, 3)
      << " a, " << F.n_unknowns << " DOFs, " << fmt(c.fem_seconds, 3) << " s.\n\n"
      << "| quantity | BEM | FEM | difference | tolerance | verdict | note |\n|---|---|---|---|---|---|---|\n";
    for (const auto &ch : checks)
      {
        const bool scalar = ch.name.rfind("p:", 0) != 0 && ch.name.rfind("q:", 0) != 0;
        m << "| " << ch.name << " | " << (scalar ? fmt(ch.bem) : "") << " | " << (scalar ? fmt(ch.fem) : "") << " | "
          << fmt(ch.difference, 3) << (ch.unit == "relative" ? " (rel.)" : "") << " | " << fmt(ch.tolerance, 3)
          << " | " << (!ch.resolved ? "not resolved" : ch.pass ? "pass" : "**FAIL**") << " | " << ch.note << " |\n";
      }
    m << "\nTraction differences are in p_H on a common grid (801 points over both contacts, in the BEM's x/a); each "
         "profile is interpolated as a monotone cubic of p/sqrt(1-(x/a)^2) in its own x/a. The interpolation's own "
         "error, estimated by interpolating from every other node, is "
      << fmt(dp.interpolation_error, 2) << " (p) and " << fmt(dq.interpolation_error, 2) << " (q).\n\n"
      << "![p overlay](overlay_p.png)\n\n![q overlay](overlay_q.png)\n\n"
      << "Time: BEM " << fmt(c.bem_seconds, 3) << " s, FEM " << fmt(c.fem_seconds, 3) << " s (assembly and solves).\n";
    r.markdown = m.str();

    // Overlay plots in x/a_H (the common physical coordinate of one load).
    auto plot = [&](const std::string &png, int col, const std::string &label) {
      std::ostringstream g;
      g << "set terminal pngcairo size 900,600 font 'Sans,11'\nset output '" << png << "'\n"
        << "set datafile separator ','\nset grid\nset key top right\nset xlabel 'x/a_H'\nset ylabel '" << label << "'\n"
        << "set title '" << scene.name << ": BEM (S = " << fmt(1.0 / bem_spacing) << ") and FEM, " << label << "'\n"
        << "plot 'bem-tractions.csv' skip 1 using ($1*" << json_number(B.a_over_aH) << "):" << col
        << " with linespoints pt 7 ps 0.5 lw 2 title 'BEM', "
        << "'fem-tractions.csv' skip 1 using ($1*" << json_number(F.a_over_aH) << "):" << col
        << " with linespoints pt 6 ps 0.5 title 'FEM', "
        << "'bem-tractions.csv' skip 1 using ($1*" << json_number(B.a_over_aH)
        << "):(strcol(4) eq 'stick' ? 0 : 1/0) with points pt 13 ps 1.2 lc rgb 'dark-green' title 'BEM stick', "
        << "'fem-tractions.csv' skip 1 using ($1*" << json_number(F.a_over_aH)
        << "):(strcol(4) eq 'stick' ? -0.02 : 1/0) with points pt 12 ps 1.2 lc rgb 'dark-red' title 'FEM stick'\n";
      return g.str();
    };
    r.plot_p = plot("overlay_p.png", 2, "p/p_H");
    r.plot_q = plot("overlay_q.png", 3, "q/p_H");
    return r;
  }
} // namespace stripcheck::app
