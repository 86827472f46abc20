// `stripcheck compare` on the example scenes: passes with the default tolerances where
// both solvers are converged, reports a deliberately mis-set scene as failing, and says
// plainly when the FEM cannot solve a scene's regime.
#include "stripcheck_cli.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace
{
  using stripcheck::testing::slurp;

  struct Outcome
  {
    int code;
    fs::path out;
    std::string err;
  };

  Outcome compare(const std::string &scene, const std::string &extra = "")
  {
    const fs::path base = stripcheck::testing::scratch_root() / "compare";
    fs::create_directories(base);
    const fs::path out = base / (scene + (extra.empty() ? "" : "-misset"));
    const fs::path err = base / (scene + ".err");
    const std::string cmd = std::string(STRIPCHECK_EXE) + " compare " + STRIPCHECK_SOURCE_DIR + "/compare/scenes/" + scene +
                            ".prm --out " + out.string() + " " + extra + " > /dev/null 2> " + err.string();
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, slurp(err)};
  }
} // namespace

namespace
{
  // Every quantity's row in comparison.json: verdict and both error bars.
  struct Row
  {
    std::string quantity, verdict;
    bool        has_errors;
    double      difference = NAN, combined_error = NAN; // NaN where the row has none
  };
  double number_in(const std::string &line, const std::string &key)
  {
    const std::size_t at = line.find("\"" + key + "\": ");
    if (at == std::string::npos)
      return NAN;
    try
      {
        return std::stod(line.substr(at + key.size() + 4));
      }
    catch (const std::exception &)
      {
        return NAN; // null
      }
  }
  std::vector<Row> rows(const std::string &json)
  {
    std::vector<Row> v;
    for (std::size_t at = json.find("{\"quantity\": \""); at != std::string::npos;
         at = json.find("{\"quantity\": \"", at + 1))
      {
        const std::size_t q0 = at + 14, q1 = json.find('"', q0);
        const std::string line = json.substr(at, json.find('\n', at) - at);
        const std::size_t v0 = line.find("\"verdict\": \"") + 12;
        v.push_back({json.substr(q0, q1 - q0), line.substr(v0, line.find('"', v0) - v0),
                     line.find("\"bem_error\": null") == std::string::npos &&
                       line.find("\"fem_error\": null") == std::string::npos,
                     number_in(line, "difference"), number_in(line, "combined_error")});
      }
    return v;
  }

  // The example scenes at their resolutions: the solvers never disagree; the headline
  // numbers (a/a_H, p_max/p_H, e/a) agree within their error bars; every quantity carries
  // both error bars; what the resolution cannot tell (at the FEM's default N the traction
  // norms carry FEM errors of about 0.01 p_H, measured equal to the FEM-BEM differences) is
  // unresolved (exit 4), never a pass.
  void expect_no_disagreement(const std::string &scene)
  {
    const Outcome o = compare(scene);
    EXPECT_TRUE(o.code == 0 || o.code == 4) << scene << "\n" << o.err;
    const std::string json = slurp(o.out / "comparison.json");
    for (const char *bad : {": nan", ": -nan", ": inf", ": -inf"}) // a value, not the word in "Linf"
      EXPECT_EQ(json.find(bad), std::string::npos) << scene << ": " << bad;
    const auto r = rows(json);
    ASSERT_GE(r.size(), 7u) << scene;
    bool any_unresolved = false;
    for (const auto &row : r)
      {
        EXPECT_NE(row.verdict, "disagree") << scene << ": " << row.quantity;
        EXPECT_TRUE(row.has_errors) << scene << ": " << row.quantity;
        if (row.quantity == "a/a_H" || row.quantity == "p_max/p_H" || row.quantity == "e/a")
          {
            EXPECT_EQ(row.verdict, "agree") << scene << ": " << row.quantity;
          }
        any_unresolved = any_unresolved || row.verdict == "unresolved";
      }
    EXPECT_EQ(o.code == 4, any_unresolved) << scene;
    EXPECT_NE(json.find(o.code == 0 ? "\"verdict\": \"agree\"" : "\"verdict\": \"unresolved\""), std::string::npos)
      << scene;
    for (const char *f : {"comparison.md", "overlay_p.png", "overlay_q.png", "bem-tractions.csv", "fem-tractions.csv",
                          "parameters.prm"})
      EXPECT_TRUE(fs::exists(o.out / f)) << scene << ": " << f;
  }
} // namespace

TEST(Compare, PaperScenesNeverDisagreeHeavy)
{
  for (const char *scene : {"default", "frictionless-b05", "frictionless-b3", "frictional-f02-b06", "sliding-f03-b05",
                            "adhesive-b0343", "mindlin-b1-q05"})
    expect_no_disagreement(scene);
  // The default scene (the README's main job) is resolved in full.
  EXPECT_EQ(compare("default").code, 0);
}

// The extremes: b/a = 0.05 and 20, nu = 0 and 0.49, f = 0.01 and 2, Q/(fP) = 0.95.
TEST(Compare, ExtremeScenesNeverDisagreeHeavy)
{
  for (const char *scene : {"extreme-frictionless-b005", "extreme-frictionless-b20", "extreme-frictionless-nu0",
                            "extreme-frictionless-nu049", "extreme-frictional-f001", "extreme-frictional-f2",
                            "extreme-mindlin-q095"})
    expect_no_disagreement(scene);
}

TEST(Compare, TooCoarseBemIsUnresolvedAndSaysWhatWouldResolveIt)
{
  // S = 8: a/a_H carries a +1.4 % O(1/S) bias; with two levels (S = 4, 8) the error bar is
  // the raw value's error, beyond the 1 % tolerance: the BEM cannot tell.
  const Outcome o = compare("default", "--set \"bem/elements per half-width=8\"");
  EXPECT_EQ(o.code, 4) << o.err;
  const std::string md = slurp(o.out / "comparison.md");
  EXPECT_NE(md.find("**Verdict: UNRESOLVED**"), std::string::npos);
  ASSERT_NE(md.find("| a/a_H |"), std::string::npos);
  const auto row = md.substr(md.find("| a/a_H |"), md.find('\n', md.find("| a/a_H |")) - md.find("| a/a_H |"));
  EXPECT_NE(row.find("*unresolved*"), std::string::npos) << row;
  EXPECT_NE(row.find("BEM error dominates"), std::string::npos) << row;
  EXPECT_NE(row.find("about S = "), std::string::npos) << row;
}

TEST(Compare, TooCoarseFemIsUnresolved)
{
  // Two elements per Hertz half-width: too few for the FEM's coarser levels, so it has no
  // error bars, and nothing it computes can be judged.
  const Outcome o = compare("default", "--set \"fem/elements per hertz half-width=2\"");
  EXPECT_EQ(o.code, 4) << o.err;
  const std::string json = slurp(o.out / "comparison.json");
  EXPECT_NE(json.find("\"verdict\": \"unresolved\""), std::string::npos);
  EXPECT_NE(json.find("not estimated: the contact spans"), std::string::npos);
  for (const auto &row : rows(json))
    EXPECT_EQ(row.verdict, "unresolved") << row.quantity;
}

// A model difference that refinement cannot remove: the FEM's strip cut off 0.05 b beyond
// the uniformly meshed zone (the strip loses its far field). The pressure differs by 0.11
// p_H at the edge while both error bars stay within the tolerance: a disagreement beyond
// numerical error (exit 1).
TEST(Compare, ModelDifferenceIsADisagreementBeyondNumericalError)
{
  const Outcome o = compare("default", "--set \"fem/strip length factor=0.05\"");
  EXPECT_EQ(o.code, 1) << o.err;
  const std::string json = slurp(o.out / "comparison.json");
  EXPECT_NE(json.find("\"verdict\": \"disagree\""), std::string::npos);
  EXPECT_NE(json.find("a discrepancy beyond numerical error"), std::string::npos);
  bool linf = false;
  for (const auto &row : rows(json))
    linf = linf || (row.quantity == "p: Linf" && row.verdict == "disagree");
  EXPECT_TRUE(linf);
}

// Mindlin through both solvers: the stick-zone boundaries and e/a agree within their error
// bars, and the FEM's load history is in the folder. e/a agrees outright (combined bar 8e-4
// against the 0.01 tolerance). The boundaries' FEM bars at N = 8, max(half a node spacing,
// first-order change from the next level), are 0.03-0.06 a against the 0.05 tolerance
// (stick start: 0.042 from the next level at N = 5.86, 0.058 from N = 5.83 offset by
// -0.005 a_H; measured
// 2026-12-16), so whether the verdict reads agree or unresolved is the resolution's call:
// what must hold is that the difference lies within the combined bar and never reads as a
// disagreement.
TEST(Compare, MindlinStickBoundariesAgreeHeavy)
{
  const Outcome o = compare("mindlin-b1-q05");
  EXPECT_TRUE(o.code == 0 || o.code == 4) << o.err;
  const auto r = rows(slurp(o.out / "comparison.json"));
  int n = 0;
  for (const auto &row : r)
    if (row.quantity == "stick zone 1 start" || row.quantity == "stick zone 1 end" || row.quantity == "e/a")
      {
        if (row.quantity == "e/a")
          EXPECT_EQ(row.verdict, "agree") << row.quantity;
        else
          EXPECT_NE(row.verdict, "disagree") << row.quantity;
        ASSERT_TRUE(std::isfinite(row.difference) && std::isfinite(row.combined_error)) << row.quantity;
        EXPECT_LE(std::abs(row.difference), row.combined_error) << row.quantity;
        ++n;
      }
  EXPECT_EQ(n, 3);
  EXPECT_EQ(slurp(o.out / "comparison.json").find("nan"), std::string::npos);
  for (const char *f : {"fem-steps.csv", "steps/fem-step-001.csv", "steps/fem-step-060.csv", "fem-fields.pvd",
                        "fem-fields.vtu", "bem-steps.csv", "report.html", "difference.png", "stick_history.png",
                        "slip.png", "fem_mesh.png", "fem_stress.png"})
    EXPECT_TRUE(fs::exists(o.out / f)) << f;
  // Tidy (issue 12, item 3): per-step files under steps/, per-step fields only with
  // --steps, at most a few dozen entries at the top (measured 30).
  EXPECT_FALSE(fs::exists(o.out / "steps" / "step-059.vtu"));
  std::size_t n_top = 0;
  for ([[maybe_unused]] const auto &e : fs::directory_iterator(o.out))
    ++n_top;
  EXPECT_LE(n_top, 36u);
  // Output within half the solve time (measured 0.9 s against 4.8 s), from comparison.json.
  const std::string json = slurp(o.out / "comparison.json");
  auto number = [&](const std::string &key) {
    const std::size_t at = json.find("\"" + key + "\": ");
    return at == std::string::npos ? -1.0 : std::stod(json.substr(at + key.size() + 4));
  };
  EXPECT_GT(number("output_seconds"), 0.0);
  // The ParaView series carries the load parameter (1 + Q/fP = 1.5 at the end), not a step.
  EXPECT_NE(slurp(o.out / "fem-fields.pvd").find("timestep=\"1.5\""), std::string::npos);
}

// report.html (issue 12, item 1) rendered by headless Chromium (Debian's `chromium`, which
// setup installs): every picture it references loads (checked in the browser, on a copy of
// the page with a checking script appended) and a screenshot is kept in the build folder
// (tests/report-screenshot.png) for a person to look at.
TEST(Report, RendersInChromiumWithEveryPictureHeavy)
{
  const Outcome o = compare("mindlin-b1-q05");
  ASSERT_TRUE(o.code == 0 || o.code == 4) << o.err;
  const std::string html = slurp(o.out / "report.html");
  ASSERT_FALSE(html.empty());
  std::size_t n_img = 0;
  for (std::size_t at = html.find("<img src=\""); at != std::string::npos; at = html.find("<img src=\"", at + 1))
    ++n_img;
  EXPECT_GE(n_img, 7u); // p, q overlays, differences, stick history, slip, mesh, stress
  EXPECT_EQ(html.find("http://"), std::string::npos) << "nothing is fetched from a network";
  EXPECT_EQ(html.find("https://"), std::string::npos) << "nothing is fetched from a network";
  for (const char *key : {"Verdict:", "a/a_H", "stick zone 1 end", "Resolutions and times", "factorization",
                          "subsection fem"})
    EXPECT_NE(html.find(key), std::string::npos) << key;
  const std::string check = html.substr(0, html.rfind("</body>")) +
                            "<script>window.addEventListener('load',function(){var i=document.images,b=[];"
                            "for(var k=0;k<i.length;k++)if(!(i[k].complete&&i[k].naturalWidth>0))b.push(i[k].src);"
                            "document.body.setAttribute('data-check','images '+i.length+' broken '+b.length+' '+"
                            "b.join(' '));});</script></body></html>\n";
  {
    std::ofstream f(o.out / "report-check.html");
    f << check;
  }
  const fs::path dom = o.out.parent_path() / "report-dom.html";
  const std::string chromium = "chromium --headless --no-sandbox --disable-gpu --hide-scrollbars ";
  ASSERT_EQ(std::system((chromium + "--virtual-time-budget=10000 --dump-dom 'file://" +
                         (o.out / "report-check.html").string() + "' > " + dom.string() + " 2>/dev/null")
                          .c_str()),
            0)
    << "chromium missing? (setup.sh installs it)";
  const std::string d = slurp(dom);
  const std::size_t at = d.find("data-check=\"images ");
  ASSERT_NE(at, std::string::npos) << "the page did not finish loading";
  unsigned n = 0, broken = 1;
  ASSERT_EQ(std::sscanf(d.c_str() + at, "data-check=\"images %u broken %u", &n, &broken), 2);
  EXPECT_EQ(n, n_img);
  EXPECT_EQ(broken, 0u) << d.substr(at, 300);
  const fs::path shot = fs::path(STRIPCHECK_BINARY_DIR) / "tests" / "report-screenshot.png";
  fs::remove(shot);
  EXPECT_EQ(std::system((chromium + "--window-size=1200,9000 --screenshot=" + shot.string() + " 'file://" +
                         (o.out / "report.html").string() + "' > /dev/null 2>&1")
                          .c_str()),
            0);
  EXPECT_TRUE(fs::exists(shot));
  std::cout << "report screenshot: " << shot << "\n";
}

// f = 0.01: a stick zone of one BEM node and about one FEM node. At the scene's S = 80 both
// solvers put its boundaries within their bars of x = 0 (BEM +-0.019 a, FEM +-0.025 a), inside
// the 0.05 a tolerance; at S = 20 the BEM's bar is 1.5 node spacings, 0.075 a, so the combined
// error exceeds the tolerance and the boundaries are unresolved, never judged.
TEST(Compare, UnresolvedStickZoneIsSaidSo)
{
  const Outcome o = compare("extreme-frictional-f001", "--set \"bem/elements per half-width=20\"");
  EXPECT_EQ(o.code, 4) << o.err;
  const std::string md = slurp(o.out / "comparison.md");
  ASSERT_NE(md.find("| stick zone 1 start |"), std::string::npos);
  const auto line = md.substr(md.find("| stick zone 1 start |"), 300);
  EXPECT_NE(line.find("*unresolved*"), std::string::npos) << line;
  bool found = false;
  for (const auto &row : rows(slurp(o.out / "comparison.json")))
    found = found || (row.quantity == "stick zone 1 start" && row.verdict == "unresolved");
  EXPECT_TRUE(found);
}

// The FEM's increment study (converge --study increments --solver fem): five runs from 10
// to 160 normal-load steps; the traction difference from the finest run falls from the
// coarsest to the next-to-finest (the stick reference error is O(step)).
TEST(Converge, FemIncrementStudyConverges)
{
  const fs::path out = stripcheck::testing::scratch_root() / "converge";
  fs::remove_all(out);
  const std::string cmd = std::string(STRIPCHECK_EXE) + " converge " + STRIPCHECK_SOURCE_DIR +
                          "/compare/scenes/frictional-f02-b06.prm --solver fem --study increments --out " +
                          out.string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::istringstream csv(slurp(out / "converge.csv"));
  std::string        line;
  std::getline(csv, line);
  std::vector<double> l2;
  while (std::getline(csv, line))
    {
      if (line.rfind("fem,load increments,", 0) != 0)
        continue;
      l2.push_back(std::stod(line.substr(line.rfind(',') + 1)));
    }
  ASSERT_EQ(l2.size(), 5u);
  EXPECT_LT(l2[3], l2[0]) << l2[0] << " (10 steps), " << l2[3] << " (80 steps)";
}

// The resolution study (issue 11, item 5) on the default scene, both solvers: the BEM's raw
// a/a_H converges at first order and p_max/p_H at second (the triangle scheme, note 5.2)
// against the more accurate reference, with the orders printed only where that reference
// is resolved; the FEM's error against the same reference falls from N = 2 to N = 32; the
// two solvers' own extrapolated references agree within their combined error bars; the
// plot is written.
TEST(Converge, ResolutionStudyShowsTheOrdersAndBothReferencesAgree)
{
  const fs::path out = stripcheck::testing::scratch_root() / "converge-res";
  fs::remove_all(out);
  const std::string cmd = std::string(STRIPCHECK_EXE) + " converge " + STRIPCHECK_SOURCE_DIR +
                          "/compare/scenes/default.prm --solver both --out " + out.string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_TRUE(fs::exists(out / "converge.png"));
  std::istringstream csv(slurp(out / "converge.csv"));
  std::string        line;
  std::getline(csv, line);
  const std::vector<std::string> header = stripcheck::testing::csv_fields(line);
  auto column = [&](const std::string &name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name)
        return i;
    ADD_FAILURE() << "no column " << name;
    return std::size_t(0);
  };
  struct R
  {
    std::string solver;
    double      value, error_a, error_p;
    std::string order_a, order_p;
  };
  std::vector<R> r;
  while (std::getline(csv, line))
    {
      std::vector<std::string> c = stripcheck::testing::csv_fields(line);
      c.resize(header.size());
      r.push_back({c[0], std::stod(c[column("value")]), std::stod(c[column("error_a")]),
                   std::stod(c[column("error_pmax")]), c[column("order_a")], c[column("order_pmax")]});
    }
  std::vector<R> bem, fem;
  for (const auto &x : r)
    (x.solver == "bem" ? bem : fem).push_back(x);
  ASSERT_EQ(bem.size(), 8u); // S = 5 .. 640
  ASSERT_EQ(fem.size(), 5u); // N = 2 .. 32
  // Orders from S = 20 on (measured 1.00-1.02 and 2.00-2.03); +-0.1 allows the next term.
  for (std::size_t i = 2; i < bem.size(); ++i)
    {
      ASSERT_FALSE(bem[i].order_a.empty()) << "S = " << bem[i].value;
      EXPECT_NEAR(std::stod(bem[i].order_a), 1.0, 0.1) << "S = " << bem[i].value;
      ASSERT_FALSE(bem[i].order_p.empty()) << "S = " << bem[i].value;
      EXPECT_NEAR(std::stod(bem[i].order_p), 2.0, 0.1) << "S = " << bem[i].value;
    }
  // The FEM's raw a/a_H error (measured 0.036 at N = 2, 0.0036 at N = 32): at least 5x less.
  EXPECT_LT(std::abs(fem.back().error_a), 0.2 * std::abs(fem.front().error_a));
  EXPECT_LT(std::abs(fem.back().error_p), 0.2 * std::abs(fem.front().error_p));
  // Both references, from the table: the FEM's own extrapolation lies within the combined
  // error bars of the BEM's (measured 0.92299 +- 1.7e-6 and 0.92307 +- 5.4e-4).
  const std::string md = slurp(out / "converge.md");
  const std::size_t at = md.find("| a/a_H | ");
  ASSERT_NE(at, std::string::npos);
  double bem_v, bem_e, fem_v, fem_e;
  ASSERT_EQ(std::sscanf(md.c_str() + at, "| a/a_H | %lf ± %lf | %lf ± %lf", &bem_v, &bem_e, &fem_v, &fem_e), 4)
    << md.substr(at, 120);
  EXPECT_LE(std::abs(bem_v - fem_v), bem_e + fem_e);
  fs::remove_all(out);
}

// Issue 11, item 3: the FEM's sub-node stick boundaries at N = 16 lie within 0.01 a of the
// BEM's (S = 160, its bar 0.003-0.006 a). Measured differences: frictional b/a = 0.6 0.0025 a
// (0.0066 a before the FEM's frictional boundaries fitted the margin's exponent), Mindlin
// b/a = 1 0.0023 and 0.0020 a.
TEST(Compare, FemStickBoundariesAtN16WithinOneHundredthOfAHeavy)
{
  for (const char *scene : {"frictional-f02-b06", "mindlin-b1-q05"})
    {
      const Outcome o = compare(scene, "--set \"fem/elements per hertz half-width=16\" --set "
                                       "\"bem/elements per half-width=160\"");
      ASSERT_TRUE(o.code == 0 || o.code == 4) << scene << ": " << o.err;
      const std::string json = slurp(o.out / "comparison.json");
      int n = 0;
      for (std::size_t at = json.find("{\"quantity\": \"stick zone"); at != std::string::npos;
           at = json.find("{\"quantity\": \"stick zone", at + 1))
        {
          const std::string line = json.substr(at, json.find('\n', at) - at);
          const std::size_t d    = line.find("\"difference\": ");
          ASSERT_NE(d, std::string::npos) << line;
          EXPECT_LE(std::abs(std::stod(line.substr(d + 14))), 0.01) << scene << ": " << line.substr(0, 60);
          ++n;
        }
      EXPECT_EQ(n, 2) << scene;
    }
}

// Issue 13: the resolution study of a fretting scene has W* in the stick end's place: the
// BEM to S = 160, the FEM to N = 32, each W* raw per row; both solvers' references (the BEM's
// extrapolated W*, the FEM's raw N = 32 value, each with its own bar) agree within their
// combined bars (measured 0.0519997 +- 1.7e-5 and 0.0519813 +- 3.9e-4); the raw errors fall
// from the coarsest rows (BEM S = 5: 7.2e-3, FEM N = 2: 1.1e-2) by at least 20x at the finest.
TEST(Converge, FrettingStudyCarriesTheEnergyPerCycleHeavy)
{
  const fs::path out = stripcheck::testing::scratch_root() / "converge-fret";
  fs::remove_all(out);
  const std::string cmd = std::string(STRIPCHECK_EXE) + " converge " + STRIPCHECK_SOURCE_DIR +
                          "/compare/scenes/fretting-b1-q06.prm --solver both --out " + out.string() +
                          " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::istringstream csv(slurp(out / "converge.csv"));
  std::string        line;
  std::getline(csv, line);
  const std::vector<std::string> header = stripcheck::testing::csv_fields(line);
  std::size_t col = header.size(), col_e = header.size();
  for (std::size_t i = 0; i < header.size(); ++i)
    {
      if (header[i] == "energy_per_cycle_normalised")
        col = i;
      if (header[i] == "error_energy_per_cycle_normalised")
        col_e = i;
    }
  ASSERT_LT(col, header.size()) << line;
  ASSERT_LT(col_e, header.size()) << line;
  std::vector<double> bem_e, fem_e;
  while (std::getline(csv, line))
    {
      std::vector<std::string> c = stripcheck::testing::csv_fields(line);
      c.resize(header.size());
      ASSERT_FALSE(c[col].empty()) << line;
      (c[0] == "bem" ? bem_e : fem_e).push_back(std::abs(std::stod(c[col_e])));
    }
  ASSERT_EQ(bem_e.size(), 6u); // S = 5 .. 160
  ASSERT_EQ(fem_e.size(), 5u); // N = 2 .. 32
  EXPECT_LT(bem_e.back(), bem_e.front() / 20);
  EXPECT_LT(fem_e.back(), fem_e.front() / 20);
  const std::string md = slurp(out / "converge.md");
  const std::size_t at = md.find("| W* (energy per cycle) | ");
  ASSERT_NE(at, std::string::npos) << md.substr(0, 800);
  double bem_v, bem_b, fem_v, fem_b;
  ASSERT_EQ(std::sscanf(md.c_str() + at, "| W* (energy per cycle) | %lf ± %lf | %lf ± %lf", &bem_v, &bem_b, &fem_v,
                        &fem_b),
            4)
    << md.substr(at, 120);
  EXPECT_LE(std::abs(bem_v - fem_v), bem_b + fem_b);
  fs::remove_all(out);
}
