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

    // One compared quantity. Errors are in the check's unit (relative: over |BEM value|);
    // < 0: the solver did not estimate it.
    struct Check
    {
      std::string name, unit;
      double bem = 0, fem = 0, difference = 0, tolerance = 0;
      double bem_error = -1, fem_error = -1, interpolation_error = 0;
      bool   scalar = true;
      std::string verdict, note;
      Check(std::string n, std::string u, double b, double f, double d, double t)
        : name(std::move(n)), unit(std::move(u)), bem(b), fem(f), difference(d), tolerance(t)
      {}
      double combined() const
      {
        return bem_error >= 0 && fem_error >= 0 ? bem_error + fem_error + interpolation_error : -1;
      }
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

  std::string roller_attribution(const Scene &scene, const compare::TractionProfile &B,
                                 const compare::TractionProfile &F)
  {
    const double t  = F.contact_half_width / scene.roller_radius;
    const double ea = half_plane_error_a.at(t), ep = half_plane_error_pmax.at(t);
    // Each solver's best value: the extrapolated one where it has error bars.
    auto best = [](const compare::Estimate &e, double raw) { return e.estimated() ? e.value : raw; };
    const double da = best(F.a_over_aH_estimate, F.a_over_aH) / best(B.a_over_aH_estimate, B.a_over_aH) - 1;
    const double dp = best(F.pmax_over_pH_estimate, F.pmax_over_pH()) / best(B.pmax_over_pH_estimate, B.pmax_over_pH()) - 1;
    std::ostringstream o;
    o << std::setprecision(3) << "a/R = " << t << ". ";
    auto share = [](double law, double d) {
      std::ostringstream s;
      s << std::setprecision(3);
      if (d == 0)
        s << "(the difference is 0)";
      else
        s << "(" << std::min(999.0, 100 * law / std::abs(d)) << " % of the difference's size)";
      return s.str();
    };
    if (scene.fem_roller_model == "disc")
      o << "The FEM meshes the disc of radius R, the BEM treats the roller as a half-plane. The half-plane "
           "idealisation alone accounts for about "
        << 100 * ea << " % in a/a_H " << share(ea, da) << " and " << 100 * ep << " % in p_max/p_H "
        << share(ep, dp) << " of the FEM - BEM differences (" << 100 * da << " %, " << 100 * dp
        << " %): the law |disc/half-plane - 1| = 0.38 (a/R)^1.98 (a/a_H), 0.61 (a/R)^2.38 (p_max/p_H) measured by "
           "`stripcheck converge --study roller`; the FEM's a/a_H is smaller and its p_max/p_H larger on the "
           "disc. The rest is the solvers' discretisation (their error bars).";
    else
      o << "Both solvers treat the roller as a half-plane, so none of the FEM - BEM difference is that "
           "idealisation; against the real disc both are off by about "
        << 100 * ea << " % in a/a_H and " << 100 * ep
        << " % in p_max/p_H here (measured law 0.38 (a/R)^1.98, 0.61 (a/R)^2.38, `converge --study roller`; run "
           "with fem/roller model = disc to see it).";
    return o.str();
  }

  ComparisonReport report(const Scene &scene, const Comparison &c)
  {
    const compare::TractionProfile &B = c.bem, &F = c.fem;
    const double bem_spacing = 1.0 / B.extra("elements_per_half_width", 1.0);
    const double fem_spacing = F.extra("element_size_over_aH") / F.a_over_aH; // h/a_fem
    std::vector<Check> checks;
    auto rel = [](double a, double b) { return (b - a) / a; };
    auto err_rel = [](const compare::Estimate &e, double ref) {
      return e.estimated() ? e.error / std::abs(ref) : -1.0;
    };
    auto err_abs = [](const compare::Estimate &e) { return e.estimated() ? e.error : -1.0; };
    auto best = [](const compare::Estimate &e, double raw) { return e.estimated() ? e.value : raw; };
    {
      const double b = best(B.a_over_aH_estimate, B.a_over_aH), f = best(F.a_over_aH_estimate, F.a_over_aH);
      Check ch{"a/a_H", "relative", b, f, rel(b, f), scene.tolerance_a_over_aH};
      ch.bem_error = err_rel(B.a_over_aH_estimate, b);
      ch.fem_error = err_rel(F.a_over_aH_estimate, b);
      checks.push_back(ch);
    }
    {
      const double b = best(B.pmax_over_pH_estimate, B.pmax_over_pH()),
                   f = best(F.pmax_over_pH_estimate, F.pmax_over_pH());
      Check ch{"p_max/p_H", "relative", b, f, rel(b, f), scene.tolerance_peak_pressure};
      ch.bem_error = err_rel(B.pmax_over_pH_estimate, b);
      ch.fem_error = err_rel(F.pmax_over_pH_estimate, b);
      checks.push_back(ch);
    }
    {
      const double b = best(B.e_over_a_estimate, B.e_over_a), f = best(F.e_over_a_estimate, F.e_over_a);
      Check ch{"e/a", "absolute", b, f, f - b, scene.tolerance_eccentricity};
      ch.bem_error = err_abs(B.e_over_a_estimate);
      ch.fem_error = err_abs(F.e_over_a_estimate);
      checks.push_back(ch);
    }
    // Traction norms at the runs' own resolutions; each solver's error bar is the norm of the
    // change from its next coarser level, scaled to the first-order error of the finer
    // (|v - v_c| h/(h_c - h)); the interpolation's own error is added to the combined error.
    // Each profile is placed on its best estimate of the contact (x/a times the extrapolated
    // a): the edge position is judged by a/a_H above, so the norms judge the traction shapes
    // and do not count the raw edge offset twice. A coarser level is placed on the same a.
    auto placed = [](const compare::TractionProfile &P, const compare::TractionProfile &owner) {
      compare::TractionProfile c = P;
      c.coarser.clear();
      if (owner.a_over_aH_estimate.estimated())
        c.a_over_aH = owner.a_over_aH_estimate.value;
      return c;
    };
    const compare::TractionProfile Bp = placed(B, B), Fp = placed(F, F);
    const auto dp = compare::traction_discrepancy(Bp, Fp, false);
    const auto dq = compare::traction_discrepancy(Bp, Fp, true);
    auto own_change = [&](const compare::TractionProfile &P, bool shear) {
      if (P.coarser.empty() || !(P.coarser_h_ratio > 1.0))
        return compare::TractionDiscrepancy{-1, -1, 0, 0, 0};
      compare::TractionDiscrepancy d =
        compare::traction_discrepancy(placed(P, P), placed(P.coarser.front(), P), shear);
      d.l2 /= P.coarser_h_ratio - 1.0;
      d.linf /= P.coarser_h_ratio - 1.0;
      return d;
    };
    const auto bp = own_change(B, false), bq = own_change(B, true), fp = own_change(F, false), fq = own_change(F, true);
    auto norm_check = [&](const std::string &name, double diff, double tol, double be, double fe, double interp,
                          const compare::TractionDiscrepancy &d) {
      Check ch{name, "p_H", 0, 0, diff, tol};
      ch.scalar              = false;
      ch.bem_error           = be;
      ch.fem_error           = fe;
      ch.interpolation_error = interp;
      if (name.find("Linf") != std::string::npos)
        ch.note = "largest at x/a = " + fmt(d.x_of_linf, 3);
      return ch;
    };
    checks.push_back(norm_check("p: L2", dp.l2, scene.tolerance_pressure_l2, bp.l2, fp.l2, dp.interpolation_error_l2, dp));
    checks.push_back(
      norm_check("p: Linf", dp.linf, scene.tolerance_pressure_linf, bp.linf, fp.linf, dp.interpolation_error, dp));
    checks.push_back(norm_check("q: L2", dq.l2, scene.tolerance_shear_l2, bq.l2, fq.l2, dq.interpolation_error_l2, dq));
    checks.push_back(
      norm_check("q: Linf", dq.linf, scene.tolerance_shear_linf, bq.linf, fq.linf, dq.interpolation_error, dq));
    // Stick-zone boundaries, as positions in x/a of the BEM.
    const auto zb = B.stick_zones;
    // The FEM's zones (its own rule, compare::stick_zones_from_states) in x/a of the BEM.
    const double to_bem = F.contact_half_width / B.contact_half_width;
    auto         zf     = F.stick_zones;
    for (auto &z : zf)
      {
        z.first *= to_bem;
        z.second *= to_bem;
      }
    if (zb.size() != zf.size())
      {
        Check ch{"stick zones", "count", static_cast<double>(zb.size()), static_cast<double>(zf.size()),
                 static_cast<double>(zf.size()) - static_cast<double>(zb.size()), 0.5};
        ch.bem_error = ch.fem_error = -1;
        ch.note = "the solvers find different numbers of stick zones";
        checks.push_back(ch);
      }
    else
      for (std::size_t i = 0; i < zb.size(); ++i)
        for (int end = 0; end < 2; ++end)
          {
            const double xb = end ? zb[i].second : zb[i].first, xf = end ? zf[i].second : zf[i].first;
            const double d = xf - xb;
            Check ch{"stick zone " + std::to_string(i + 1) + (end ? " end" : " start"), "x/a", xb, xf, d,
                     scene.tolerance_stick_boundary};
            if (B.stick_zones_error.size() == zb.size())
              ch.bem_error = end ? B.stick_zones_error[i].second : B.stick_zones_error[i].first;
            if (F.stick_zones_error.size() == zf.size())
              ch.fem_error = to_bem * (end ? F.stick_zones_error[i].second : F.stick_zones_error[i].first);
            ch.note = fmt(d / fem_spacing, 3) + " FEM elements, " + fmt(d / bem_spacing, 3) + " BEM node spacings";
            checks.push_back(ch);
          }

    // Fretting: the energy per cycle W* (normalised, the last cycle, the raw values), relative.
    // Each solver's error bar is its own energy_per_cycle_normalised_error (BEM: second-order
    // Richardson over S/4, S/2, S plus the load-ratio step's error; FEM: first order from its
    // coarser level), else the first-order change from the next coarser level. The loop areas
    // (the second way) are reported beside.
    if (scene.regime == "fretting")
      {
        const std::string key = "energy_per_cycle_normalised";
        const double      b = B.extra(key), f = F.extra(key);
        auto own = [&](const compare::TractionProfile &P) {
          const double e = P.extra(key + "_error", -1.0); // the solver's own bar (run_bem, run_fem)
          if (e >= 0)
            return e / std::abs(b);
          if (P.coarser.empty() || !(P.coarser_h_ratio > 1.0))
            return -1.0;
          return std::abs(P.extra(key) - P.coarser.front().extra(key)) / (P.coarser_h_ratio - 1.0) / std::abs(b);
        };
        Check ch{"W* (energy per cycle)", "relative", b, f, rel(b, f), scene.tolerance_energy};
        ch.bem_error = own(B);
        ch.fem_error = own(F);
        ch.note = "loop areas: BEM " + fmt(B.extra("energy_per_cycle_loop_normalised")) + ", FEM " +
                  fmt(F.extra("energy_per_cycle_loop_normalised"));
        checks.push_back(ch);
      }

    // Verdicts against the error bars (README, "Verdicts").
    auto cost_note = [&](const Check &ch) {
      // The dominating solver, and the resolution that would bring its error below what the
      // tolerance leaves, with the time from its measured cost growth between two levels.
      const bool   bem_dom = ch.bem_error < 0 || (ch.fem_error >= 0 && ch.bem_error >= ch.fem_error);
      const double e       = bem_dom ? ch.bem_error : ch.fem_error;
      const double other   = bem_dom ? std::max(0.0, ch.fem_error) : std::max(0.0, ch.bem_error);
      const compare::TractionProfile &P = bem_dom ? B : F;
      std::string s = (bem_dom ? "BEM" : "FEM") + std::string(" error dominates");
      if (e < 0)
        return s + " (not estimated: enable its 'error estimate' and give it at least 4 elements over the contact)";
      const double target = 0.8 * (ch.tolerance - other - ch.interpolation_error);
      if (!(target > 0))
        return s + "; the other solver's error and the interpolation alone exceed the tolerance";
      const double order  = ch.scalar ? 2.0 : 1.0; // extrapolated headline numbers: the remainder is second order
      const double factor = std::pow(e / target, 1.0 / order);
      const double res    = bem_dom ? 1.0 / bem_spacing : F.extra("element_size_over_aH") > 0
                                                                ? 1.0 / F.extra("element_size_over_aH")
                                                                : 0.0;
      s += std::string("; about ") + (bem_dom ? "S = " : "N = ") + fmt(std::ceil(res * factor), 4);
      if (!bem_dom && std::ceil(res * factor) > fem_max_elements_per_hertz_half_width(scene))
        return s + ", beyond the FEM's cap N = " + fmt(fem_max_elements_per_hertz_half_width(scene), 4) + " (N k <= " +
               fmt(fem_max_elements_per_hertz_half_width(scene) * scene.fem_element_order, 4) + " in regime " +
               scene.regime + "): not resolvable by the FEM on one machine";
      if (!P.coarser.empty() && P.coarser.front().wall_seconds > 0 && P.coarser_h_ratio > 1.0)
        {
          // The solver's own measure where it gives one (the FEM: its coarsest level and the run,
          // timed alike), else the run against its next coarser level.
          const bool   has = P.extra("cost_growth_order", -1.0) > 0 && P.extra("own_solve_seconds") > 0;
          const double own = has ? P.extra("own_solve_seconds") : P.wall_seconds - P.extra("error_estimate_seconds");
          const double q   = has ? P.extra("cost_growth_order")
                                 : std::log(std::max(1e-9, own) / P.coarser.front().wall_seconds) / std::log(P.coarser_h_ratio);
          const double q_c = std::min(4.0, std::max(1.0, q));
          s += ", taking about " + fmt(std::max(1e-3, own) * std::pow(factor, q_c), 2) +
               " s for its own solve (cost growth h^-" + fmt(q_c, 2) + " measured between " +
               (has ? "its coarsest level and the run)" : "its two finest levels)");
        }
      return s + ", would resolve it";
    };
    for (auto &ch : checks)
      {
        const double comb = ch.combined();
        const std::string sep = ch.note.empty() ? "" : "; ";
        if (comb < 0 || comb > ch.tolerance)
          {
            ch.verdict = "unresolved";
            ch.note += sep + (comb < 0 ? "an error bar is missing" : "combined error " + fmt(comb, 2) + " > tolerance") +
                       (ch.interpolation_error > 0.5 * std::max(comb, 0.0) && comb > 0
                          ? " (the traction interpolation's own error dominates)"
                          : "") +
                       ": " + cost_note(ch);
          }
        else if (std::abs(ch.difference) <= ch.tolerance)
          ch.verdict = "agree";
        else
          {
            ch.verdict = "disagree";
            ch.note += sep + (std::abs(ch.difference) > 2 * comb
                                ? "the difference exceeds twice the combined error: a discrepancy beyond numerical error"
                                : "the difference is within twice the combined error");
          }
      }

    ComparisonReport r;
    std::size_t n_unresolved = 0, n_disagree = 0;
    for (const auto &ch : checks)
      {
        n_unresolved += ch.verdict == "unresolved";
        n_disagree += ch.verdict == "disagree";
      }
    r.outcome  = n_disagree ? ComparisonReport::Outcome::disagree
                 : n_unresolved ? ComparisonReport::Outcome::unresolved
                                : ComparisonReport::Outcome::agree;
    r.all_pass = r.outcome == ComparisonReport::Outcome::agree;
    r.n_agree      = checks.size() - n_unresolved - n_disagree;
    r.n_disagree   = n_disagree;
    r.n_unresolved = n_unresolved;

    // FEM - BEM on the traction grid (in x/a of the BEM) with the combined error band: each
    // solver's change from its coarser level scaled to the first-order error of the finer,
    // plus the interpolation's own error (the pointwise form of the norms' error bars).
    {
      const double X = std::max(1.0, Fp.a_over_aH / Bp.a_over_aH);
      const unsigned n = 401;
      std::vector<double> t(n), tf(n);
      for (unsigned k = 0; k < n; ++k)
        {
          t[k]  = -X + 2.0 * X * k / (n - 1);
          tf[k] = t[k] * Bp.a_over_aH / Fp.a_over_aH;
        }
      auto own_band = [&](const compare::TractionProfile &P, const std::vector<double> &tt, bool shear) {
        std::vector<double> band;
        if (P.coarser.empty() || !(P.coarser_h_ratio > 1.0))
          return band;
        const auto d = compare::traction_difference_at(placed(P, P), placed(P.coarser.front(), P), shear, tt);
        for (double v : d.difference)
          band.push_back(std::abs(v) / (P.coarser_h_ratio - 1.0));
        return band;
      };
      std::ostringstream dc;
      dc << std::setprecision(8) << "x_over_a,p_difference,p_band,q_difference,q_band\n";
      compare::TractionDifference d[2];
      std::vector<double>          band[2];
      for (int sh = 0; sh < 2; ++sh)
        {
          d[sh]              = compare::traction_difference_at(Bp, Fp, sh == 1, t);
          const auto bb = own_band(B, t, sh == 1), fb = own_band(F, tf, sh == 1);
          if (!bb.empty() && !fb.empty())
            for (unsigned k = 0; k < n; ++k)
              band[sh].push_back(bb[k] + fb[k] + d[sh].interpolation_error[k]);
        }
      for (unsigned k = 0; k < n; ++k)
        {
          dc << t[k];
          for (int sh = 0; sh < 2; ++sh)
            dc << "," << d[sh].difference[k] << "," << (band[sh].empty() ? std::string("") : json_number(band[sh][k]));
          dc << "\n";
        }
      r.difference_csv = dc.str();
    }
    const std::string overall = n_disagree ? "disagree" : n_unresolved ? "unresolved" : "agree";
    auto json_err = [](double e) { return e >= 0 ? json_number(e) : std::string("null"); };

    // comparison.json
    std::ostringstream j;
    j << "{\n  \"scene\": \"" << scene.name << "\",\n  \"regime\": \"" << scene.regime << "\",\n"
      << "  \"verdict\": \"" << overall << "\",\n"
      << "  \"verdict_rule\": \"agree: |difference| <= tolerance and combined error <= tolerance; disagree: "
         "|difference| > tolerance and combined error <= tolerance; unresolved: combined error > tolerance or "
         "missing. combined error = BEM error + FEM error (+ the traction interpolation's own error for the "
         "norms)\",\n"
      << "  \"bem\": " << indent(compare::summary_json(B), "  ") << ",\n"
      << "  \"fem\": " << indent(compare::summary_json(F), "  ") << ",\n"
      << "  \"resolution\": {\"bem_node_spacing_over_a\": " << json_number(bem_spacing)
      << ", \"fem_element_size_over_a\": " << json_number(fem_spacing) << "},\n"
      << "  \"traction_grid\": \"801 points over both contacts in x/a of the BEM; each profile interpolated "
         "as a monotone cubic of p/sqrt(1-(x/a)^2) in its own x/a and placed on its best estimate of a\",\n"
      << "  \"discrepancies\": [\n";
    for (std::size_t i = 0; i < checks.size(); ++i)
      {
        const auto &ch = checks[i];
        j << "    {\"quantity\": \"" << ch.name << "\", \"unit\": \"" << ch.unit << "\", \"bem\": "
          << (ch.scalar ? json_number(ch.bem) : "null") << ", \"fem\": " << (ch.scalar ? json_number(ch.fem) : "null")
          << ", \"difference\": " << json_number(ch.difference) << ", \"bem_error\": " << json_err(ch.bem_error)
          << ", \"fem_error\": " << json_err(ch.fem_error) << ", \"interpolation_error\": "
          << json_number(ch.interpolation_error) << ", \"combined_error\": " << json_err(ch.combined())
          << ", \"tolerance\": " << json_number(ch.tolerance) << ", \"verdict\": \"" << ch.verdict
          << "\", \"note\": \"" << ch.note << "\"}" << (i + 1 < checks.size() ? "," : "") << "\n";
      }
    j << "  ],\n  \"traction_interpolation_error\": {\"p\": " << json_number(dp.interpolation_error)
      << ", \"q\": " << json_number(dq.interpolation_error) << "},\n"
      << "  \"warnings\": [";
    for (std::size_t i = 0; i < scene.warnings.size(); ++i)
      j << (i ? ", " : "") << "\"" << scene.warnings[i] << "\"";
    j << "],\n"
      << "  \"timing\": {\"bem_seconds\": " << json_number(c.bem_seconds) << ", \"fem_seconds\": "
      << json_number(c.fem_seconds) << ", \"bem_error_estimate_seconds\": "
      << json_number(B.extra("error_estimate_seconds")) << ", \"fem_error_estimate_seconds\": "
      << json_number(F.extra("error_estimate_seconds")) << "},\n"
      << "  \"size\": {\"bem_unknowns\": " << B.n_unknowns << ", \"fem_dofs\": " << F.n_unknowns << "}\n}\n";
    r.json = j.str();

    // comparison.md
    std::ostringstream m;
    auto pm = [&](double v, double e, bool rel_unit) {
      if (e < 0)
        return fmt(v) + " ± ?";
      return fmt(v) + " ± " + fmt(rel_unit ? e * std::abs(v) : e, 2);
    };
    m << "# stripcheck compare: " << scene.name << " (" << scene.regime << ")\n\n"
      << "**Verdict: " << (n_disagree ? "DISAGREE" : n_unresolved ? "UNRESOLVED" : "AGREE") << "** — "
      << checks.size() - n_unresolved - n_disagree << " agree, " << n_disagree << " disagree, " << n_unresolved
      << " unresolved, each judged against its tolerance (`subsection compare` in `parameters.prm`) and the "
         "solvers' own error bars: *agree* when the difference and the combined error are both within the "
         "tolerance, *disagree* when the difference exceeds it although the combined error does not, "
         "*unresolved* when the combined error exceeds the tolerance (the resolution is too coarse to tell).\n\n";
    if (!scene.warnings.empty())
      {
        m << "**Warnings:**\n\n";
        for (const auto &w : scene.warnings)
          m << "- " << w << "\n";
        m << "\n";
      }
    m << "**Roller:** " << roller_attribution(scene, B, F) << "\n\n";
    m << "Same physical load P = " << fmt(B.normal_load, 8) << " (the BEM's load for the scene's b/a, or the "
      << "scene's load). BEM: S = " << fmt(1.0 / bem_spacing) << " (node spacing a/" << fmt(1.0 / bem_spacing) << "), "
      << B.n_unknowns << " unknowns, " << fmt(c.bem_seconds, 3) << " s. FEM: element size " << fmt(fem_spacing, 3)
      << " a, " << F.n_unknowns << " DOFs, " << fmt(c.fem_seconds, 3) << " s.\n\n"
      << "Error bars: BEM — " << (B.error_estimate_method.empty() ? "none" : B.error_estimate_method) << ". FEM — "
      << (F.error_estimate_method.empty() ? "none" : F.error_estimate_method) << ".\n\n"
      << "| quantity | BEM | FEM | difference | combined error | tolerance | verdict | note |\n"
      << "|---|---|---|---|---|---|---|---|\n";
    for (const auto &ch : checks)
      {
        const bool relu = ch.unit == "relative";
        r.table.push_back(
          {ch.name,
           ch.scalar ? pm(ch.bem, ch.bem_error, relu) : "± " + (ch.bem_error >= 0 ? fmt(ch.bem_error, 2) : std::string("?")),
           ch.scalar ? pm(ch.fem, ch.fem_error, relu) : "± " + (ch.fem_error >= 0 ? fmt(ch.fem_error, 2) : std::string("?")),
           fmt(ch.difference, 3) + (relu ? " (rel.)" : ""),
           ch.combined() >= 0 ? fmt(ch.combined(), 2) : std::string("?"), fmt(ch.tolerance, 3), ch.verdict, ch.note});
        const auto &row = r.table.back();
        m << "| " << row[0] << " | " << row[1] << " | " << row[2] << " | " << row[3] << " | " << row[4] << " | "
          << row[5] << " | "
          << (ch.verdict == "agree" ? "agree" : ch.verdict == "disagree" ? "**DISAGREE**" : "*unresolved*") << " | "
          << row[7] << " |\n";
      }
    m << "\nTraction differences are in p_H on a common grid (801 points over both contacts, in the BEM's x/a); each "
         "profile is interpolated as a monotone cubic of p/sqrt(1-(x/a)^2) in its own x/a and placed on its best "
         "estimate of the contact half-width (the edge position is judged by a/a_H). The interpolation's own "
         "error, estimated by interpolating from every other node, is "
      << fmt(dp.interpolation_error, 2) << " (p) and " << fmt(dq.interpolation_error, 2) << " (q).\n\n"
      << "The figures (overlays, differences, ...) are listed below and in report.html.\n\n"
      << "Time: BEM " << fmt(c.bem_seconds, 3) << " s (error bars " << fmt(B.extra("error_estimate_seconds"), 3)
      << " s of it), FEM " << fmt(c.fem_seconds, 3) << " s (error bars " << fmt(F.extra("error_estimate_seconds"), 3)
      << " s of it).\n";
    r.markdown = m.str();

    // Overlay plots in x/a_H (the common physical coordinate of one load).
    auto plot = [&](const std::string &png, int col, const std::string &label) {
      std::ostringstream g;
      g << "set terminal pngcairo size 900,600 font 'Sans,11'\nset output '" << png << "'\n"
        << "set datafile separator ','\nset grid\nset key top right\nset xlabel 'x/a_H'\nset ylabel '" << label << "'\n"
        << "set title '" << scene.name << ": BEM (S = " << fmt(1.0 / bem_spacing) << ") and FEM, " << label << "'\n"
        << "plot 'bem-tractions.csv' skip 1 using ($1*" << json_number(B.a_over_aH) << "):" << col
        << " with linespoints pt 7 ps 0.5 lw 2 lc rgb '#1f77b4' title 'BEM', "
        << "'fem-tractions.csv' skip 1 using ($1*" << json_number(F.a_over_aH) << "):" << col
        << " with linespoints pt 6 ps 0.5 lc rgb '#d62728' title 'FEM', "
        << "'bem-tractions.csv' skip 1 using ($1*" << json_number(B.a_over_aH)
        << "):(strcol(4) eq 'stick' ? 0 : 1/0) with points pt 13 ps 1.2 lc rgb '#1f77b4' title 'BEM stick', "
        << "'fem-tractions.csv' skip 1 using ($1*" << json_number(F.a_over_aH)
        << "):(strcol(4) eq 'stick' ? -0.02 : 1/0) with points pt 12 ps 1.2 lc rgb '#d62728' title 'FEM stick'\n";
      return g.str();
    };
    r.plot_p = plot("overlay_p.png", 2, "p/p_H");
    r.plot_q = plot("overlay_q.png", 3, "q/p_H");
    return r;
  }
} // namespace stripcheck::app
