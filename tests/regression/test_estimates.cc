// The error bars on a battery of scenes (every regime, b/a 0.05-20, nu 0-0.49): each
// solver at its base resolution (BEM S = 20, FEM N = 8) and at its defaults (automatic S and
// N) against an independent, much finer value (the BEM extrapolated from S = 640, or 160 in
// the history regimes, at the same load). The true error must lie within the solver's error
// bar (plus the reference's own) every time, and at the defaults the a/a_H and p_max/p_H
// bars are at most 2e-3 (the FEM's automatic N refines to that target). How pessimistic the
// bars are is printed, and each solver's median bar / true error must be at most 10 (README,
// "Error bars": measured 3.4x BEM and 7.1x FEM, up to 60-700x where the true error is below
// 1e-5).
#include "stripcheck_cli.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace
{
  using namespace stripcheck::testing;

  std::vector<double> stick_numbers(const std::string &json, const std::string &key)
  {
    std::vector<double> v;
    const auto at = json.find("\"" + key + "\": [");
    if (at == std::string::npos)
      return v;
    const auto end = json.find("]],", at);
    const std::string body = json.substr(at + key.size() + 4, end == std::string::npos ? 0 : end - at - key.size() - 4);
    const std::regex  num("-?[0-9.]+(e[-+]?[0-9]+)?");
    for (auto it = std::sregex_iterator(body.begin(), body.end(), num); it != std::sregex_iterator(); ++it)
      v.push_back(std::stod(it->str()));
    return v;
  }

  struct Case
  {
    std::string name, regime;
    double      b_over_aH, nu;
    std::string extra;
  };

  std::string solve(const Case &c, const std::string &solver, const std::string &more, std::string tag = "")
  {
    if (tag.empty() && !more.empty())
      tag = "-ref";
    const double aH = 1.0 / c.b_over_aH; // b = 1, R = 1000, mu = 1
    const double P  = M_PI * aH * aH / (4 * (1 - c.nu) * 1000.0);
    std::ostringstream cmd;
    cmd.precision(17);
    const fs::path out = scratch("estimates-" + c.name + "-" + solver + tag);
    fs::remove_all(out);
    cmd << "solve " << scene_path("default") << " --solver " << solver << " --out " << out.string()
        << " --set regime=" << c.regime << " --set \"load/b over a=0\" --set \"load/normal load=" << P
        << "\" --set \"material/poisson ratio=" << c.nu << "\""
        // the solvers' own defaults, not the default scene's raised resolutions
        << " --set \"bem/elements per half-width=20\" --set \"fem/elements per hertz half-width=8\" " << c.extra
        << " " << more;
    const RunResult r = run(cmd.str());
    EXPECT_EQ(r.exit_code, 0) << cmd.str() << "\n" << r.err;
    return slurp(out / "summary.json");
  }
} // namespace

TEST(Estimates, TrueErrorsLieWithinTheErrorBarsHeavy)
{
  const std::vector<Case> cases = {
    {"fl-b005", "frictionless", 0.05 / 0.72, 0.3, ""},
    // b/a = 0.05 itself (b/a_H = 0.0365) at element orders 2 and 4: the FEM's coarse levels
    // do not resolve b there (the 3-level bar alone was 4 % and 2x under the true error).
    {"fl-b005-true", "frictionless", 0.05 * 0.73, 0.3, ""},
    {"fl-b005-order4", "frictionless", 0.05 * 0.73, 0.3, "--set \"fem/element order=4\""},
    {"fl-b05-nu0", "frictionless", 0.5 * 0.855, 0.0, ""},
    {"fl-b1-nu049", "frictionless", 0.923, 0.49, ""},
    {"fl-b3", "frictionless", 3 * 0.987, 0.3, ""},
    {"fl-b20", "frictionless", 20.0, 0.3, ""},
    // Element order 3 in a thick, nearly incompressible strip: its p_max's three levels (N = 4,
    // 5, 8) lined up as a clean second-order sequence that overshot the truth, and the bar
    // (1.9e-5) fell short of the true error (3.2e-5) until the bar at orders 3-4 counted the
    // whole correction (4.9e-5; 2026-12-22).
    {"fl-b10-nu049-order3", "frictionless", 10.0, 0.49, "--set \"fem/element order=3\""},
    {"sl-b05", "sliding", 0.5 * 0.855, 0.3, "--set \"load/friction coefficient=0.3\""},
    // A thick strip's small e/a (-0.0038): at N = 8 the FEM's e/a was 1.6 % off, and the
    // automatic N refines it to 1 % of |e/a| (N = 32, bar 1.1x the true error; 2026-12-17).
    {"sl-b10", "sliding", 10.0, 0.3, "--set \"load/friction coefficient=0.2\""},
    {"fr-b06", "frictional", 0.6 * 0.86, 0.3, ""},
    {"ad-b0343", "adhesive", 0.343 * 0.8, 0.3, ""},
    {"mi-b1", "mindlin", 0.92, 0.3, "--set \"load/tangential load ratio=0.5\""},
    {"mi-b5-nu0", "mindlin", 5.0, 0.0, "--set \"load/tangential load ratio=0.5\""},
    // The thickest strip's e/a (-0.0019): 1.40 % off at N = 8 on the roller-axis mesh, 0.03 %
    // on the mesh centred on the contact (2026-12-22).
    {"mi-b10", "mindlin", 10.0, 0.3, "--set \"load/tangential load ratio=0.5\""}};
  int n_checked = 0;
  // How pessimistic each solver's bars are: bar / true error, the true error taken as at
  // least the reference's own bar (below it the truth is not known better).
  std::map<std::string, std::vector<double>> pessimism;
  for (const auto &c : cases)
    {
      const bool        history = c.regime == "adhesive" || c.regime == "frictional" || c.regime == "mindlin";
      const std::string ref =
        solve(c, "bem", std::string("--set \"bem/elements per half-width=") + (history ? "160" : "640") + "\"");
      for (const std::string run : {"bem", "fem", "bem-defaults", "fem-defaults"})
        {
          const bool        defaults = run.size() > 3;
          const std::string solver   = run.substr(0, 3);
          // The solvers' own defaults: automatic S (raised in thin strips) and automatic N
          // (refined to the target error, scene.h).
          const std::string got =
            defaults ? solve(c, solver, "--set \"bem/elements per half-width=0\" --set \"fem/elements per hertz half-width=0\"",
                             "-defaults")
                     : solve(c, solver, "");
          for (const std::string key : {"a_over_aH", "pmax_over_pH", "e_over_a"})
            {
              const double v = summary_number(got, key), e = summary_number(got, key + "_error");
              const double t = summary_number(ref, key), te = summary_number(ref, key + "_error");
              ASSERT_TRUE(std::isfinite(v) && std::isfinite(e) && std::isfinite(t) && std::isfinite(te))
                << c.name << " " << solver << " " << key;
              const double truth = std::abs(v - t);
              std::cout << c.name << " " << run << " " << key << ": " << v << " ± " << e << ", reference " << t
                        << " ± " << te << ", true error " << truth << ", bar/true "
                        << (truth > 1e-9 ? e / truth : 0.0) << "\n";
              EXPECT_LE(truth, e + te + 1e-9) << c.name << " " << run << " " << key;
              ++n_checked;
              if (!(key == "e_over_a" && c.regime == "frictionless"))
                pessimism[solver].push_back(e / std::max({truth, te, 1e-12}));
              // The aim at the defaults: a/a_H and p_max/p_H bars at most 2e-3 (the
              // FEM's automatic N says when its cap, N k <= 128, stops it short).
              // At element order 4 the cap is N = 32, and at b/a = 0.05 its coarsest level's
              // elements still exceed b (bar 2.05e-3, measured 2026-12-17): the run must say so.
              const bool default_order = c.extra.find("element order") == std::string::npos;
              if (defaults && key != "e_over_a" && (default_order || solver == "bem"))
                {
                  EXPECT_LE(e, 2e-3) << c.name << " " << run << " " << key;
                  if (solver == "fem")
                    {
                      EXPECT_EQ(summary_number(got, "target_met"), 1.0) << c.name;
                    }
                }
              else if (defaults && solver == "fem" && summary_number(got, "target_met") != 1.0)
                {
                  EXPECT_NE(got.find("the target is not met at the cap N = 32"), std::string::npos) << got;
                }
              // The aim at the defaults: the FEM's e/a within 1 % in sliding, where the
              // automatic N refines to an e/a bar of 1 % of |e/a| (fem/eccentricity target).
              if (defaults && solver == "fem" && c.regime == "sliding" && key == "e_over_a")
                {
                  EXPECT_LE(truth, 0.01 * std::abs(t)) << c.name << ": the FEM's e/a at its defaults";
                  if (summary_number(got, "target_met") == 1.0)
                    {
                      EXPECT_LE(e, 0.01 * std::abs(v)) << c.name;
                    }
                }
              // The aim in mindlin: the FEM's e/a within 1 %, at N = 8 and at its
              // defaults, which the mesh centred on the contact gives (0.00-0.31 % on the
              // README's battery, b/a_H 0.16-10; 1.07 % at b/a = 5 and 1.40 % at b/a = 10 on
              // the roller-axis mesh, 2026-12-22).
              if (solver == "fem" && c.regime == "mindlin" && key == "e_over_a")
                {
                  EXPECT_LE(truth, 0.01 * std::abs(t)) << c.name << " " << run << ": the FEM's e/a";
                  // And its bar says so: from d's second-order sequence on the centred mesh it
                  // is a median 0.16 % of |e/a| on the README's battery (at most 0.79 % for
                  // b/a_H >= 0.92, at N = 8); the edges' bars summed, the bar until 2026-12-22, were 54 %
                  // of |e/a| at b/a = 10 and 25 % at b/a = 5, telling the user nothing.
                  EXPECT_LE(e, 0.01 * std::abs(v)) << c.name << " " << run << ": the FEM's e/a bar";
                }
              // The aim at the defaults, met by the FEM's a/a_H where its coarse levels
              // resolve b (b/a_H >= 0.25 here): the strip's layers keep the mesh near the
              // contact the same in units of h on every level (meshes.h). With ceil(b/h) equal
              // layers the bars were up to 7.8e-3 at b/a 0.5-0.6 (measured 2026-12-16, 3e-4 to
              // 1.8e-3 now). Below, the coarse levels' elements exceed b and the bar is the
              // whole correction (README, "Error bars").
              if (!defaults && solver == "fem" && key == "a_over_aH" && c.b_over_aH >= 0.25)
                {
                  EXPECT_LE(e, 2e-3) << c.name << ": the FEM's a/a_H bar at N = 8";
                }
            }
          const auto z = stick_numbers(got, "stick_zones"), ze = stick_numbers(got, "stick_zones_error"),
                     zr = stick_numbers(ref, "stick_zones"), zre = stick_numbers(ref, "stick_zones_error");
          if (!history)
            continue;
          ASSERT_EQ(z.size(), zr.size()) << c.name << " " << run;
          ASSERT_EQ(ze.size(), z.size()) << c.name << " " << run;
          for (std::size_t i = 0; i < z.size(); ++i)
            {
              const double truth = std::abs(z[i] - zr[i]);
              std::cout << c.name << " " << run << " stick boundary " << i << ": " << z[i] << " ± " << ze[i]
                        << ", reference " << zr[i] << ", bar/true " << (truth > 1e-9 ? ze[i] / truth : 0.0) << "\n";
              EXPECT_LE(truth, ze[i] + zre[i] + 1e-9) << c.name << " " << run << " stick boundary " << i;
              ++n_checked;
              pessimism[solver].push_back(ze[i] / std::max({truth, zre[i], 1e-12}));
            }
        }
    }
  EXPECT_GE(n_checked, 140);
  // The "not more than about 10x too pessimistic", read as the median over the
  // battery: a bar is necessarily many times a true error that happens to be tiny (a value
  // that lands on the truth by chance), so single ratios are unbounded, but a solver whose
  // bars were typically 10x its errors would tell its users little. Measured 2026-12-22:
  // median 3.4x for the BEM and 7.1x for the FEM (90th percentiles 8.3x and 29x; the FEM's
  // Mindlin e/a bars were 60-2400x here before they came from d's second-order sequence).
  for (auto &[solver, r] : pessimism)
    {
      std::sort(r.begin(), r.end());
      const double median = r[r.size() / 2], p90 = r[r.size() * 9 / 10];
      std::cout << solver << ": bar / true error over " << r.size() << " numbers: median " << median
                << ", 90th percentile " << p90 << "\n";
      EXPECT_LE(median, 10.0) << solver << ": the bars' median pessimism";
    }
}

// The BEM's Mindlin bars shrink with S and cover the truth at every S. Every level of the
// estimate is solved at the load the run had before Q (the nodes stay fixed during Q and the
// load drifts by -0.45 % here); with the load after Q, each level drifted once more, and its
// physical load differed from the run's at every S: the a/a_H bar stayed at 2.5e-4 to 3.9e-4
// from S = 20 to 160 (measured 2026-12-16). The reference is the same load at S = 320,
// extrapolated; at this load the p_max peak is off-centre (e/a = -0.015) and is located
// between nodes.
TEST(Estimates, BemMindlinBarsShrinkWithS)
{
  const Case c{"mi-b1-s", "mindlin", 0.92, 0.3, "--set \"load/tangential load ratio=0.5\""};
  auto at = [&](int S) {
    return solve(c, "bem", "--set \"bem/elements per half-width=" + std::to_string(S) + "\"");
  };
  const std::string ref = at(320);
  double last_bar = 1.0;
  for (int S : {20, 40, 80})
    {
      const std::string got = at(S);
      for (const std::string key : {"a_over_aH", "pmax_over_pH", "e_over_a"})
        {
          const double v = summary_number(got, key), e = summary_number(got, key + "_error");
          const double t = summary_number(ref, key), te = summary_number(ref, key + "_error");
          ASSERT_TRUE(std::isfinite(v) && std::isfinite(e) && std::isfinite(t) && std::isfinite(te)) << S << " " << key;
          std::cout << "S = " << S << " " << key << ": " << v << " ± " << e << ", reference " << t << " ± " << te
                    << ", true error " << std::abs(v - t) << "\n";
          EXPECT_LE(std::abs(v - t), e + te + 1e-12) << S << " " << key;
          if (key == "a_over_aH")
            {
              // Halving 1/S shrinks the first-order extrapolation's remainder about 4x
              // (measured 4.7x, 4.7x): at least 2x.
              EXPECT_LT(e, 0.5 * last_bar) << S;
              last_bar = e;
            }
        }
    }
}

// Element order 1 keeps its error bars in a thick strip (frictionless b/a_H = 10, N = 8).
// Its raw edge lies 3 % out at N = 8 and 6 % at the coarsest level, N = 4: when that level's
// uniform zone ended just beyond 1.25 a_H (N = 3.96: nodes at 1.01 and 1.26 a_H), the
// candidate zone |x| <= 1.25 a_H ended at 1.01 a_H, the contact reached it, and the run came
// out without bars (README's element-order table: -6.6e-4 with a bar of 1.7e-3 on
// 2026-12-16, no bar on 2026-12-22 before the zone became the whole uniform zone). Against the BEM at
// S = 640, the same load.
TEST(Estimates, OrderOneKeepsItsBarsInAThickStrip)
{
  const Case        c{"order1", "frictionless", 10.0, 0.3, "--set \"fem/element order=1\""};
  const std::string ref = solve(c, "bem", "--set \"bem/elements per half-width=640\"");
  const std::string got = solve(c, "fem", "");
  for (const std::string key : {"a_over_aH", "pmax_over_pH"})
    {
      const double v = summary_number(got, key), e = summary_number(got, key + "_error");
      const double t = summary_number(ref, key), te = summary_number(ref, key + "_error");
      ASSERT_TRUE(std::isfinite(e)) << key << ": no error bar\n" << got;
      std::cout << key << ": FEM order 1 " << v << " +- " << e << ", BEM " << t << " +- " << te << "\n";
      EXPECT_LE(std::abs(v - t), e + te) << key;
      // The 0.1 % in a/a_H and p_max/p_H, met at order 1 with N = 8 (-6.6e-4, -4.4e-5).
      EXPECT_LE(std::abs(v - t), 1e-3 * t) << key;
    }
  EXPECT_EQ(got.find("not estimated"), std::string::npos) << got;
}

// Order 1 on the mesh centred on the contact in a thick strip (Mindlin b/a_H = 5, nu = 0,
// N = 8): the offset moved the uniform zone's last node inside, the centring solves at N = 4
// and the levels reached the last candidate, and the run had no bars; since the FEM widens
// its uniform cells for it (run_fem_once, 2026-12-22) it is centred and has them: a/a_H
// -6.4e-4 from the BEM at S = 320 (bar 1.5e-3), p_max/p_H 1.9e-4 (5.1e-3), e/a 8.9e-6
// (3.5e-5).
TEST(Estimates, OrderOneKeepsItsBarsOnTheCentredMeshInAThickStripHeavy)
{
  const Case        c{"order1-centred", "mindlin", 5.0, 0.0,
               "--set \"load/tangential load ratio=0.5\" --set \"fem/element order=1\""};
  const std::string ref = solve(c, "bem", "--set \"bem/elements per half-width=320\"");
  const std::string got = solve(c, "fem", "");
  EXPECT_EQ(got.find("not estimated"), std::string::npos) << got;
  EXPECT_NE(got.find("the contact centre from"), std::string::npos) << got; // centred
  for (const std::string key : {"a_over_aH", "pmax_over_pH", "e_over_a"})
    {
      const double v = summary_number(got, key), e = summary_number(got, key + "_error");
      const double t = summary_number(ref, key), te = summary_number(ref, key + "_error");
      ASSERT_TRUE(std::isfinite(e)) << key << ": no error bar\n" << got;
      EXPECT_LE(std::abs(v - t), e + te) << key;
    }
}

// The FEM's summary lists the levels its estimate extrapolates over (coarsest first, the run
// last), so a reader can redo it: a/a_H is the mean of the two edges' first-order
// extrapolations over the two finest (the run and its next level), p_max/p_H the second-order
// extrapolation of the same pair (README, "Error bars"). The coarsest level enters only the
// bars. Mindlin b/a_H = 0.92 at N = 8 (full model, both edges).
TEST(Estimates, TheFemSummaryListsItsLevelsAndTheHeadlineValuesFollowFromThem)
{
  const Case        c{"levels", "mindlin", 0.92, 0.3, "--set \"load/tangential load ratio=0.5\""};
  const std::string got = solve(c, "fem", "");
  auto list = [&](const std::string &key) {
    std::vector<double> v;
    const auto          at = got.find("\"" + key + "\": [");
    if (at == std::string::npos)
      return v;
    const auto        start = at + key.size() + 5;
    const std::string body  = got.substr(start, got.find(']', start) - start);
    const std::regex  num("-?[0-9.]+(e[-+]?[0-9]+)?");
    for (auto it = std::sregex_iterator(body.begin(), body.end(), num); it != std::sregex_iterator(); ++it)
      v.push_back(std::stod(it->str()));
    return v;
  };
  const std::vector<double> N = list("error_estimate_level_N"), p = list("error_estimate_level_pmax_over_pH"),
                            right = list("error_estimate_level_right_edge_over_aH"),
                            left  = list("error_estimate_level_left_edge_over_aH");
  ASSERT_EQ(N.size(), 3u);
  ASSERT_EQ(p.size(), 3u);
  ASSERT_EQ(right.size(), 3u);
  ASSERT_EQ(left.size(), 3u);
  EXPECT_DOUBLE_EQ(N[2], summary_number(got, "elements_per_hertz_half_width"));
  EXPECT_LT(N[0], N[1]);
  EXPECT_LT(N[1], N[2]);
  // The run's own values are the raw ones.
  EXPECT_NEAR(p[2], summary_number(got, "pmax_over_pH_raw"), 1e-11);
  EXPECT_NEAR(0.5 * (right[2] + left[2]), summary_number(got, "a_over_aH_raw"), 1e-11);
  // Richardson over h = 1/N at order q from the next level (c) and the run (f).
  auto extrapolate = [&](const std::vector<double> &v, double q) {
    const double wc = std::pow(1.0 / N[1], q), wf = std::pow(1.0 / N[2], q);
    return (v[2] * wc - v[1] * wf) / (wc - wf);
  };
  // The lists carry 12 significant digits and the weights are about 3 (N[1] is about 0.7 N):
  // 1e-10 is round-off. (0.5 is the mean of the two edges, not a tolerance.)
  EXPECT_NEAR(0.5 * (extrapolate(right, 1.0) + extrapolate(left, 1.0)), summary_number(got, "a_over_aH"), 1e-10);
  EXPECT_NEAR(extrapolate(p, 2.0), summary_number(got, "pmax_over_pH"), 1e-10);
}

// Stick boundaries laid down node by node: in frictional indentation both solvers' boundaries
// jitter by about a node spacing from level to level, so their bars are at least one spacing.
// With half a spacing these fell short against the BEM at S = 320 (its own bar added):
// FEM N = 10 0.82x (0.034 a off, bar 0.030 a), BEM S = 80 0.56x (0.0083 a off, bar 0.0063 a),
// frictional b/a_H = 0.43, f = 0.2 (measured 2026-12-22).
TEST(Estimates, FrictionalStickBoundaryBarsCoverTheFineBemHeavy)
{
  const Case        c{"stick-fr", "frictional", 0.43, 0.3, ""};
  const std::string ref = solve(c, "bem", "--set \"bem/elements per half-width=320\"");
  const std::vector<double> want = stick_numbers(ref, "stick_zones"), want_error = stick_numbers(ref, "stick_zones_error");
  ASSERT_EQ(want.size(), 2u) << ref;
  ASSERT_EQ(want_error.size(), 2u) << ref;
  int run_index = 0;
  for (const auto &[solver, more] : std::vector<std::pair<std::string, std::string>>{
         {"fem", "--set \"fem/elements per hertz half-width=10\""},
         {"fem", "--set \"fem/elements per hertz half-width=12\""},
         {"bem", "--set \"bem/elements per half-width=80\""}})
    {
      const std::string got = solve(c, solver, more, "-run" + std::to_string(run_index++));
      const std::vector<double> zone = stick_numbers(got, "stick_zones"), error = stick_numbers(got, "stick_zones_error");
      ASSERT_EQ(zone.size(), 2u) << solver << " " << more << "\n" << got;
      ASSERT_EQ(error.size(), 2u) << solver << " " << more;
      for (std::size_t k = 0; k < 2; ++k)
        {
          std::cout << solver << " " << more << ": boundary " << zone[k] << " ± " << error[k] << ", BEM S = 320 "
                    << want[k] << " ± " << want_error[k] << "\n";
          EXPECT_LE(std::abs(zone[k] - want[k]), error[k] + want_error[k]) << solver << " " << more << " " << k;
        }
    }
}

// Large friction in sliding: e/a = -0.30 puts the contact's far edge at 1.21 a_H, and the
// FEM's coarse levels reached the last contact candidate (1.25 a_H about the roller axis), so
// the run had no error bars until the uniform cells widened for it (run_fem_once, 2026-12-22:
// at the automatic N = 20 the bars are a/a_H 2.4e-4, p_max/p_H 1.2e-3, e/a 3.3e-4, 14-35x
// the true errors). At the defaults the bars exist, cover the BEM at S = 640 and meet the
// targets.
TEST(Estimates, EccentricSlidingKeepsItsErrorBarsHeavy)
{
  const Case        c   = {"sl-b1-f2", "sliding", 0.93, 0.3, "--set \"load/friction coefficient=2\""};
  const std::string ref = solve(c, "bem", "--set \"bem/elements per half-width=640\"");
  const std::string got = solve(c, "fem", "--set \"fem/elements per hertz half-width=0\"", "-defaults");
  EXPECT_GT(summary_number(got, "contact_zone_factor"), 1.25) << got;
  EXPECT_EQ(summary_number(got, "target_met"), 1.0) << got;
  for (const std::string key : {"a_over_aH", "pmax_over_pH", "e_over_a"})
    {
      const double v = summary_number(got, key), e = summary_number(got, key + "_error");
      const double t = summary_number(ref, key), te = summary_number(ref, key + "_error");
      ASSERT_TRUE(std::isfinite(e) && e > 0) << key << ": no error bar\n" << got;
      EXPECT_LE(std::abs(v - t), e + te + 1e-9) << key;
      if (key != "e_over_a")
        {
          EXPECT_LE(e, 2e-3) << key;
        }
      else
        {
          EXPECT_LE(std::abs(v - t), 0.01 * std::abs(t)) << "e/a within 1 %";
        }
    }
}
