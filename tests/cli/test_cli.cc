// The command line as a user meets it: exit codes, error messages that name the entry,
// its value and the rule, and no output folder after a failure.
#include "stripcheck_cli.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <algorithm>
#include <unistd.h>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace
{
  using namespace stripcheck::testing;

  const std::string default_scene = std::string(STRIPCHECK_SOURCE_DIR) + "/compare/scenes/default.prm";

  // A bad value must give exit 2, a message with the entry, the value and the rule, and
  // leave no output folder behind.
  void expect_rejected(const std::string &set, const std::string &entry, const std::string &value,
                       const std::string &rule_fragment)
  {
    const fs::path out = scratch("rejected");
    fs::remove_all(out);
    const RunResult r = run("solve " + default_scene + " --out " + out.string() + " --set \"" + set + "\"");
    EXPECT_EQ(r.exit_code, 2) << set << "\n" << r.err;
    EXPECT_NE(r.err.find(entry), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(value), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(rule_fragment), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << set;
    // No half-written sibling either.
    for (const auto &e : fs::directory_iterator(out.parent_path()))
      EXPECT_EQ(e.path().filename().string().find(".rejected.partial"), std::string::npos);
  }
  // The --set entries of the default scene at b/a_H with the load prescribed.
  std::string load_at(double b_over_aH, double nu)
  {
    return " --set \"load/b over a=0\" --set \"load/normal load=" + normal_load_at(b_over_aH, nu) + "\"";
  }

  // The number of zones in summary.json's "stick_zones": [[x1, x2], ...] line.
  long n_stick_zones(const std::string &summary)
  {
    const auto        at   = summary.find("\"stick_zones\"");
    const std::string line = summary.substr(at, summary.find('\n', at) - at);
    return static_cast<long>(std::count(line.begin(), line.end(), '[')) - 1;
  }

  // Whether the output folder's parameters.prm echoes the BEM's Q/(fP) step as `value`.
  bool load_ratio_step_echoed(const fs::path &out, const std::string &value)
  {
    return std::regex_search(slurp(out / "parameters.prm"), std::regex("set load ratio step +=  *" + value + " "));
  }
} // namespace

TEST(Cli, PoissonRatioOutsideRange)
{
  expect_rejected("material/poisson ratio=0.5", "material/poisson ratio", "0.5", "0 <= nu < 0.5");
  expect_rejected("material/poisson ratio=-0.1", "material/poisson ratio", "-0.1", "0 <= nu < 0.5");
}

TEST(Cli, NegativeThicknessOrRadius)
{
  expect_rejected("geometry/strip semi-thickness=-1", "geometry/strip semi-thickness", "-1", "must be > 0");
  expect_rejected("geometry/roller radius=-2", "geometry/roller radius", "-2", "must be > 0");
}

TEST(Cli, UnknownRegimeOrEntry)
{
  expect_rejected("regime=rolling", "regime", "rolling", "frictionless|sliding|adhesive|frictional|mindlin");
  expect_rejected("load/colour=3", "load/colour", "colour", "not yet declared");
}

TEST(Cli, FrettingEntries)
{
  expect_rejected("load/cycles=0", "load/cycles", "0", "1 <= cycles <= 1000");
  expect_rejected("load/cycles=1001", "load/cycles", "1001", "1 <= cycles <= 1000");
  expect_rejected("bem/load ratio step=0.6", "bem/load ratio step", "0.6", "1e-4 <= step <= 0.5 (or 0: automatic)");
  const fs::path out = scratch("fretting-rejected");
  fs::remove_all(out);
  const RunResult r = run("solve " + default_scene + " --out " + out.string() +
                          " --set regime=fretting --set \"load/tangential load ratio=0\"");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("load/tangential load ratio"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("0 < Q*/(fP) < 1"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// A fretting amplitude whose reverse-slip zones (about a (1 - sqrt(1 - r)) wide) span fewer
// than 4 BEM nodes: the run says so, names the S that would resolve it, and gives no error
// bar for W* (r = 0.05 at S = 20: 0.5 node spacings; measured W* 4.5e-6 against about 2.1e-5).
// The automatic S (0) gives them 8 nodes (r = 0.3: S = 52).
TEST(Cli, UnresolvedFrettingAmplitudeIsSaid)
{
  const fs::path out = scratch("fretting-small-r");
  fs::remove_all(out);
  const RunResult r = run("solve " + default_scene + " --out " + out.string() +
                          " --set regime=fretting --set \"load/tangential load ratio=0.05\""
                          " --set \"bem/elements per half-width=20\" --set \"bem/error estimate=true\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("reverse-slip zones"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("at least 158"), std::string::npos) << r.err;
  const std::string summary = slurp(out / "summary.json");
  EXPECT_EQ(summary.find("energy_per_cycle_normalised_error"), std::string::npos);
  EXPECT_NE(summary.find("\"energy_per_cycle_normalised\""), std::string::npos);
  fs::remove_all(out);
  const RunResult a = run("solve " + default_scene + " --out " + out.string() +
                          " --set regime=fretting --set \"load/tangential load ratio=0.3\""
                          " --set \"bem/elements per half-width=0\" --set \"bem/error estimate=false\"");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_NE(slurp(out / "parameters.prm").find("elements per half-width = 52"), std::string::npos);
  fs::remove_all(out);
}

TEST(Cli, BothLoadEntriesSet)
{
  expect_rejected("load/normal load=2", "load/normal load", "2", "give one of the two");
}

TEST(Cli, TooFewElements)
{
  expect_rejected("bem/elements per half-width=1", "bem/elements per half-width", "1", "2 <= S");
}

TEST(Cli, UnknownEntryInSceneFile)
{
  const fs::path scene = scratch("bad.prm");
  std::ofstream(scene) << "set regime = sliding\nsubsection load\n  set colour = 3\nend\n";
  const fs::path out = scratch("bad-out");
  const RunResult r = run("solve " + scene.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("colour"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Line <3>"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, BadOptions)
{
  EXPECT_EQ(run("solve " + default_scene + " --solver xyz").exit_code, 2);
  EXPECT_EQ(run("solve " + default_scene + " --frobnicate").exit_code, 2);
  EXPECT_EQ(run("solve /nonexistent/scene.prm").exit_code, 2);
  EXPECT_EQ(run("nonsense").exit_code, 2);
  EXPECT_EQ(run("paper --figure 99").exit_code, 2);
}

TEST(Cli, HelpAndDefaults)
{
  const RunResult h = run("--help");
  EXPECT_EQ(h.exit_code, 0);
  for (const char *cmd : {"solve", "paper", "defaults"})
    EXPECT_NE(h.out.find(cmd), std::string::npos) << cmd;
  const RunResult d = run("defaults");
  EXPECT_EQ(d.exit_code, 0);
  for (const char *entry : {"set regime", "set poisson ratio", "set shear modulus", "set roller radius",
                            "set strip semi-thickness", "set b over a", "set normal load",
                            "set friction coefficient", "set tangential load ratio",
                            "set elements per half-width"})
    EXPECT_NE(d.out.find(entry), std::string::npos) << entry;
  // The printed defaults are themselves a valid scene that solves.
  const fs::path scene = scratch("defaults.prm");
  std::ofstream(scene) << d.out;
  EXPECT_EQ(run("solve " + scene.string() + " --out " + scratch("defaults-out").string()).exit_code, 0);
}

TEST(Cli, SolveWritesTheOutputContract)
{
  const fs::path out = scratch("default-out");
  fs::remove_all(out);
  const RunResult r = run("solve " + default_scene + " --out " + out.string() +
                          " --set regime=sliding --set \"bem/elements per half-width=20\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char *f : {"summary.json", "tractions.csv", "parameters.prm", "tractions.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string summary = slurp(out / "summary.json");
  for (const char *key : {"solver", "regime", "b_over_a", "a_over_aH", "pmax_over_pH", "e_over_a", "qmax_over_pH",
                          "max_q_over_p", "stick_zones", "normal_load", "contact_half_width", "n_unknowns",
                          "wall_seconds"})
    EXPECT_NE(summary.find(std::string("\"") + key + "\""), std::string::npos) << key;
  EXPECT_NE(summary.find("\"regime\": \"sliding\""), std::string::npos);
  const std::string csv = slurp(out / "tractions.csv");
  EXPECT_EQ(csv.rfind("x_over_a,p_over_pH,q_over_pH,state", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 41); // header + 2S+1 nodes, S = 20
  for (const std::string &text : {summary, csv})
    {
      EXPECT_EQ(text.find("nan"), std::string::npos);
      EXPECT_EQ(text.find("inf"), std::string::npos);
    }
  EXPECT_NE(slurp(out / "parameters.prm").find("set regime = sliding"), std::string::npos);
}

// Note 2.3: for similar materials in plane strain the normalised results do not depend on
// nu. The BEM never sees nu (its kernels are in normalised form), so the property is tested
// through the FEM, which meshes both bodies with nu: at the same b/a_H, nu = 0 and 0.45 give
// the same a/a_H and p_max/p_H within their error bars, while the raw values (different
// discrete problems) do differ.
TEST(Cli, NuIndependenceThroughTheFem)
{
  double A[2], Ae[2], Araw[2], Pm[2], Pe[2];
  int    i = 0;
  for (const char *nu : {"0", "0.45"})
    {
      const fs::path out = scratch(std::string("fem-nu-") + nu);
      fs::remove_all(out);
      const double one_minus_nu = 1.0 - std::stod(nu);
      // b/a_H = 0.8 with b = 1, R = 1000, mu = 1: P = pi a_H^2 / (4 (1 - nu) R).
      const double aH = 1.0 / 0.8, P = M_PI * aH * aH / (4 * one_minus_nu * 1000.0);
      std::ostringstream cmd;
      cmd.precision(17);
      cmd << "solve " << default_scene << " --solver fem --out " << out.string()
          << " --set \"load/b over a=0\" --set \"load/normal load=" << P << "\" --set \"material/poisson ratio=" << nu
          << "\" --set \"fem/elements per hertz half-width=8\"";
      const RunResult r = run(cmd.str());
      ASSERT_EQ(r.exit_code, 0) << r.err;
      const std::string s = slurp(out / "summary.json");
      auto num = [&](const std::string &k) { return summary_number(s, k); };
      A[i]    = num("a_over_aH");
      Ae[i]   = num("a_over_aH_error");
      Araw[i] = num("a_over_aH_raw");
      Pm[i]   = num("pmax_over_pH");
      Pe[i]   = num("pmax_over_pH_error");
      ++i;
    }
  EXPECT_NE(Araw[0], Araw[1]); // two different discrete problems
  EXPECT_LE(std::abs(A[0] - A[1]), Ae[0] + Ae[1]) << A[0] << " ± " << Ae[0] << " vs " << A[1] << " ± " << Ae[1];
  EXPECT_LE(std::abs(Pm[0] - Pm[1]), Pe[0] + Pe[1]) << Pm[0] << " ± " << Pe[0] << " vs " << Pm[1] << " ± " << Pe[1];
}

// A prescribed load is the final state's in mindlin and fretting (run_bem.cc,
// solve_at_final_load): the BEM's nodes stay fixed while Q is applied and its load drifts
// (load_change_during_Q), so the normal loading is aimed until the load after Q is the
// scene's, the one the FEM holds. Before the aim the final a_H missed the scene's by half the
// drift (about 2.2e-3 here); the aim's tolerance is 1e-3/S^2 in ln b/a_H (2.5e-6 at S = 20).
TEST(Cli, PrescribedLoadIsTheFinalStatesInMindlinAndFretting)
{
  for (const char *regime : {"mindlin", "fretting"})
    {
      const fs::path out = scratch(std::string("final-load-") + regime);
      fs::remove_all(out);
      // b/a_H = 0.92 with b = 1, R = 1000, mu = 1, nu = 0.3: P = pi a_H^2 / (4 (1 - nu) R).
      const double aH = 1.0 / 0.92, P = M_PI * aH * aH / (4 * 0.7 * 1000.0);
      std::ostringstream cmd;
      cmd.precision(17);
      cmd << "solve " << default_scene << " --solver bem --out " << out.string() << " --set regime=" << regime
          << " --set \"load/b over a=0\" --set \"load/normal load=" << P
          << "\" --set \"load/tangential load ratio=0.5\" --set \"bem/elements per half-width=20\""
          << " --set \"bem/error estimate=false\"";
      const RunResult r = run(cmd.str());
      ASSERT_EQ(r.exit_code, 0) << r.err;
      const std::string s = slurp(out / "summary.json");
      auto num = [&](const std::string &k) { return summary_number(s, k); };
      // The drift the aim corrects is there (-0.45 % in mindlin at this b/a).
      EXPECT_GT(std::abs(num("load_change_during_Q")), 1e-3) << regime;
      EXPECT_NEAR(num("normal_load"), P, 1e-11 * P) << regime; // summary.json's 12 digits
      EXPECT_LE(std::abs(num("hertz_half_width") / aH - 1.0), 1e-3 / 400.0 + 1e-12) << regime;
    }
}

TEST(Cli, PaperFigures)
{
  const fs::path one = scratch("paper-fig-5");
  ASSERT_EQ(run("paper --figure 5 --out " + one.string()).exit_code, 0);
  for (const char *f : {"fig-5a.csv", "fig-5a.png", "fig-5b.csv", "fig-5b.png", "fig-5c.png", "fig-5.md"})
    EXPECT_TRUE(fs::exists(one / f)) << f;
  const fs::path all = scratch("paper-all");
  ASSERT_EQ(run("paper --out " + all.string()).exit_code, 0);
  const std::string index = slurp(all / "index.md");
  for (int k = 3; k <= 10; ++k)
    EXPECT_NE(index.find("## Fig. " + std::to_string(k) + " "), std::string::npos) << k;
  EXPECT_EQ(index.find("nan"), std::string::npos);
  // The verdicts are computed and say their thresholds (issue 12, item 2): no fixed claim
  // that the data can contradict, Fig. 10 against b/a_H with the adhesive overshoot, Fig. 9
  // with the measured side and the paper's sign convention.
  std::size_t n_thresholds = 0;
  for (std::size_t at = index.find("threshold"); at != std::string::npos; at = index.find("threshold", at + 1))
    ++n_thresholds;
  EXPECT_GE(n_thresholds, 8u);
  EXPECT_EQ(index.find("grows monotonically"), std::string::npos);
  EXPECT_NE(index.find("Plotted against b/a_H"), std::string::npos);
  EXPECT_TRUE(index.find("overshoots sqrt(2)") != std::string::npos ||
              index.find("does not exceed sqrt(2)") != std::string::npos);
  EXPECT_NE(index.find("Sign convention"), std::string::npos);
  EXPECT_NE(index.find("contains the paper's 0.6"), std::string::npos); // measured: b/a 0.447 to 0.716
  // Every plot labels its y axis.
  for (const auto &e : fs::directory_iterator(all))
    if (e.path().extension() == ".gp")
      {
        const std::string gp = slurp(e.path());
        const std::size_t at = gp.find("set ylabel '");
        ASSERT_NE(at, std::string::npos) << e.path();
        EXPECT_NE(gp[at + 12], '\'') << e.path() << ": empty y label";
      }
}

// Too few load increments for the mesh split the one stick zone of frictional indentation:
// the run says so (stderr and summary.json warnings), as does the increment warning.
TEST(Cli, TooCoarseIncrementsAreWarned)
{
  const fs::path out = scratch("coarse-increments");
  fs::remove_all(out);
  const RunResult r = run("solve " + default_scene + " --solver fem --out " + out.string() +
                          " --set regime=frictional --set \"load/b over a=1.5\" --set \"fem/load increments=5\""
                          " --set \"fem/elements per hertz half-width=16\" --set \"fem/error estimate=false\""
                          " --set \"bem/elements per half-width=20\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("load increments for N = 16 (fewer than 4N)"), std::string::npos) << r.err;
  const std::string summary = slurp(out / "summary.json");
  EXPECT_NE(summary.find("fewer than 4N"), std::string::npos);
  EXPECT_GT(n_stick_zones(summary), 1) << summary; // measured: 3 zones (one split off at each edge) with 5 steps at N = 16
  EXPECT_NE(r.err.find("stick zones where the regime has one"), std::string::npos) << r.err;
  EXPECT_NE(summary.find("stick zones where the regime has one"), std::string::npos);
}

// Near locking a fixed N below 12 is warned: at nu = 0.49, b/a_H = 5, N = 9 and 10 the FEM's
// a/a_H bar fell short of the true error (scene.cc). nu = 0.45 and N = 12 are not warned.
TEST(Cli, NearLockingAtACoarseFixedNIsWarned)
{
  auto warned = [](const std::string &nu, const std::string &N) {
    const fs::path out = scratch("near-locking-" + nu + "-" + N);
    fs::remove_all(out);
    const RunResult r = run("solve " + default_scene + " --solver fem --out " + out.string() +
                            " --set \"material/poisson ratio=" + nu + "\" --set \"fem/elements per hertz half-width=" +
                            N + "\"");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const bool in_summary = slurp(out / "summary.json").find("near locking") != std::string::npos;
    EXPECT_EQ(in_summary, r.err.find("near locking") != std::string::npos) << r.err;
    return in_summary;
  };
  EXPECT_TRUE(warned("0.49", "10"));
  EXPECT_FALSE(warned("0.49", "12"));
  EXPECT_FALSE(warned("0.45", "10"));
}

// The outermost contact node that closed in the last increment sticks whatever the
// increments (its trial force and its cone both come from that one increment): frictional
// b/a_H = 0.92 at N = 20 had a third stick zone [0.9864, 1] a with 4N, 6N and 8N increments.
// It is not a stick zone (the BEM and finer meshes have one), so the run reports one zone and
// no increment warning, counts the node, and tractions.csv keeps its state.
TEST(Cli, AnEdgeNodeStuckOnClosingIsNoStickZone)
{
  const fs::path out = scratch("edge-stuck");
  fs::remove_all(out);
  const RunResult r = run("solve " + default_scene + " --solver fem --out " + out.string() +
                          " --set regime=frictional" + load_at(0.92, 0.3) +
                          " --set \"fem/elements per hertz half-width=20\" --set \"fem/error estimate=false\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string summary = slurp(out / "summary.json");
  EXPECT_EQ(summary_number(summary, "edge_nodes_stuck_on_closing"), 2.0) << summary; // one per edge
  EXPECT_EQ(n_stick_zones(summary), 1) << summary;
  EXPECT_EQ(r.err.find("stick zones where the regime has one"), std::string::npos) << r.err;
  // tractions.csv: the node just inside each edge keeps its solver state, stick.
  std::istringstream csv(slurp(out / "tractions.csv"));
  std::string        row, last_closed;
  std::getline(csv, row);
  while (std::getline(csv, row))
    {
      const auto f = csv_fields(row);
      if (f.size() >= 4 && std::stod(f[0]) > 0 && f[3] != "open")
        last_closed = f[3];
    }
  EXPECT_EQ(last_closed, "stick");
}

// The BEM's automatic Q/(fP) step follows S, min(0.02, 3.2/S): at S = 320 the fixed 0.02
// broke Mindlin f = 0.6, Q/fP = 0.8 at b/a_H = 0.43 into 11 stick zones (a boundary moving
// about 6 node spacings a step); the automatic 0.01 keeps one, and S = 160 keeps 0.02.
TEST(Cli, BemLoadRatioStepFollowsSHeavy)
{
  auto solve_at = [](int S) {
    const fs::path out = scratch("bem-q-step-" + std::to_string(S));
    fs::remove_all(out);
    const RunResult r = run("solve " + default_scene + " --solver bem --out " + out.string() +
                            " --set regime=mindlin" + load_at(0.43, 0.3) +
                            " --set \"load/friction coefficient=0.6\" --set \"load/tangential load ratio=0.8\""
                            " --set \"bem/elements per half-width=" + std::to_string(S) + "\"");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
  };
  const fs::path fine = solve_at(320);
  EXPECT_TRUE(load_ratio_step_echoed(fine, "0.01")) << slurp(fine / "parameters.prm");
  EXPECT_EQ(n_stick_zones(slurp(fine / "summary.json")), 1);
  EXPECT_TRUE(load_ratio_step_echoed(solve_at(160), "0.02"));
}

// Fretting's automatic Q/(fP) step is 4x finer, min(0.02, 0.8/S): its cycles broke the stick
// zone at S = 160 with the step 0.02 (b/a = 0.5, f = 0.3, Q*/fP = 0.6: 8 zones) and 0.01 (2),
// not with 0.005 (measured 2026-12-22).
TEST(Cli, BemFrettingLoadRatioStepFollowsSHeavy)
{
  auto zones_at = [](const std::string &step) {
    const fs::path out = scratch("bem-fretting-q-step-" + step);
    fs::remove_all(out);
    const RunResult r = run("solve " + default_scene + " --solver bem --out " + out.string() +
                            " --set regime=fretting --set \"load/b over a=0.5\" --set \"load/friction coefficient=0.3\""
                            " --set \"load/tangential load ratio=0.6\" --set \"bem/elements per half-width=160\""
                            " --set \"bem/error estimate=false\" --set \"bem/load ratio step=" + step + "\"");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    if (step == "0")
      {
        EXPECT_TRUE(load_ratio_step_echoed(out, "0.005")) << slurp(out / "parameters.prm");
      }
    return n_stick_zones(slurp(out / "summary.json"));
  };
  EXPECT_GT(zones_at("0.02"), 1); // the old automatic step at S = 160 breaks the zone
  EXPECT_EQ(zones_at("0"), 1);
}

// Where the automatic Q/(fP) step still breaks the stick zone the run halves it: Mindlin
// f = 2, b/a = 1 at S = 320 broke into 113 zones at 0.01 and keeps one at 0.005 (measured
// 2026-12-22). The echo and summary.json give the step used.
TEST(Cli, BemHalvesAnAutomaticQStepThatBreaksTheStickZoneHeavy)
{
  const fs::path out = scratch("bem-q-step-halved");
  fs::remove_all(out);
  const RunResult r = run("solve " + default_scene + " --solver bem --out " + out.string() +
                          " --set regime=mindlin --set \"load/b over a=1\" --set \"load/friction coefficient=2\""
                          " --set \"load/tangential load ratio=0.5\" --set \"bem/elements per half-width=320\""
                          " --set \"bem/error estimate=false\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string summary = slurp(out / "summary.json");
  EXPECT_EQ(summary_number(summary, "load_ratio_step_halvings"), 1.0);
  EXPECT_EQ(summary_number(summary, "load_ratio_step"), 0.005);
  EXPECT_EQ(n_stick_zones(summary), 1) << summary;
  EXPECT_TRUE(load_ratio_step_echoed(out, "0.005")) << slurp(out / "parameters.prm");
  EXPECT_EQ(summary.find("stick zones where the regime has one"), std::string::npos);
}

// The BEM's frictional stick boundary converges with S (issue 11, item 3): the march sticks a
// slipping node once its slip would oppose its traction, and its automatic b/a step follows S
// (min(0.01, 0.8/S)), so the boundary's change per doubling falls. Measured at b/a = 1,
// f = 0.2 (2026-12-22): c/a 0.5309, 0.5376, 0.5360, 0.5355 at S = 40-320, changes 6.7e-3,
// 1.6e-3, 5e-4 (the largest valid zone gave 0.5309, 0.5376, 0.5375, 0.5355 and, at
// b/a_H = 0.92, 0.5438 and 0.5421 at S = 160 and 640, 0.5376 at 320). Bounds: each change at
// most half the one before; S = 160 within 0.005 a of the first-order limit from 160 and 320.
TEST(Cli, BemFrictionalStickBoundaryConvergesWithSHeavy)
{
  std::vector<double> c;
  for (const int S : {40, 80, 160, 320})
    {
      const fs::path out = scratch("bem-frictional-c-" + std::to_string(S));
      fs::remove_all(out);
      const RunResult r = run("solve " + default_scene + " --solver bem --out " + out.string() +
                              " --set regime=frictional --set \"load/b over a=1\" --set \"load/friction coefficient=0.2\""
                              " --set \"bem/error estimate=false\" --set \"bem/elements per half-width=" +
                              std::to_string(S) + "\"");
      ASSERT_EQ(r.exit_code, 0) << r.err;
      const std::string summary = slurp(out / "summary.json");
      const std::regex  zone("\"stick_zones\": \\[\\[(-?[0-9.eE+-]+), (-?[0-9.eE+-]+)\\]\\]");
      std::smatch       m;
      ASSERT_TRUE(std::regex_search(summary, m, zone)) << "one stick zone at S = " << S;
      EXPECT_NEAR(std::stod(m[1]), -std::stod(m[2]), 1e-12) << "symmetric at S = " << S;
      c.push_back(std::stod(m[2]));
      if (S == 320)
        {
          EXPECT_TRUE(std::regex_search(slurp(out / "parameters.prm"), std::regex("set b over a step +=  *0.0025 ")));
        }
    }
  for (std::size_t k = 2; k < c.size(); ++k)
    EXPECT_LE(std::abs(c[k] - c[k - 1]), 0.5 * std::abs(c[k - 1] - c[k - 2])) << "S = " << (40 << k);
  const double limit = 2 * c[3] - c[2];
  EXPECT_LT(std::abs(c[2] - limit), 0.005);
}

TEST(Cli, AutomaticFemResolutionEntries)
{
  expect_rejected("fem/elements per hertz half-width=0.5", "fem/elements per hertz half-width", "0.5",
                  "(or 0: automatic)");
  expect_rejected("fem/target error=0", "fem/target error", "0", "1e-6 <= target <= 0.1");
}

// The FEM's automatic N (the entry's default 0): at nu = 0.49 the p_max/p_H bar at the
// starting N = 8 is 7.4e-3 (near-incompressible order-2 elements), above the 2e-3 target, so
// the run refines once (to N = 17, bar 1.1e-3, measured 2026-12-17). The summary says how it
// got there, the echo holds the N it used, and solving the echo gives the same numbers.
TEST(Cli, AutomaticFemResolutionRefinesToTheTargetAndEchoesItsN)
{
  const fs::path out = scratch("fem-auto");
  fs::remove_all(out);
  const double aH = 1.0 / 0.923, P = M_PI * aH * aH / (4 * 0.51 * 1000.0); // b/a_H = 0.923
  std::ostringstream cmd;
  cmd.precision(17);
  cmd << "solve " << default_scene << " --solver fem --out " << out.string() << " --set \"load/b over a=0\""
      << " --set \"load/normal load=" << P << "\" --set \"material/poisson ratio=0.49\""
      << " --set \"fem/elements per hertz half-width=0\"";
  const RunResult r = run(cmd.str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string s = slurp(out / "summary.json");
  const auto num = summary_number;
  EXPECT_EQ(num(s, "target_met"), 1.0) << s;
  EXPECT_EQ(num(s, "target_error"), 2e-3);
  EXPECT_GE(num(s, "resolution_attempts"), 2.0); // N = 8 did not meet it
  const double N = num(s, "elements_per_hertz_half_width");
  EXPECT_GT(N, 8.0);
  EXPECT_LE(N, 64.0); // the cap, N k <= 128
  EXPECT_LE(num(s, "pmax_over_pH_error"), 2e-3);
  EXPECT_LE(num(s, "a_over_aH_error"), 2e-3);
  EXPECT_NE(s.find("automatic N (target error 0.002): N = 8 (bar "), std::string::npos) << s;
  const std::string echo = slurp(out / "parameters.prm");
  std::ostringstream want;
  want << "set elements per hertz half-width = " << N;
  EXPECT_NE(echo.find(want.str()), std::string::npos) << echo;
  // The echo reproduces the run (one solve at that N, no refinement).
  const fs::path again = scratch("fem-auto-again");
  fs::remove_all(again);
  const RunResult r2 = run("solve " + (out / "parameters.prm").string() + " --solver fem --out " + again.string());
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const std::string s2 = slurp(again / "summary.json");
  EXPECT_TRUE(std::isnan(num(s2, "resolution_attempts"))) << s2;
  for (const std::string k : {"a_over_aH", "pmax_over_pH", "a_over_aH_error", "pmax_over_pH_error"})
    EXPECT_NEAR(num(s2, k), num(s, k), 1e-9 * std::abs(num(s, k)) + 1e-12) << k; // the same solve: round-off
}

// bem/mindlin contact: the scenes' default (moving) is the FEM's model; fixed (the paper's
// reading) is accepted, echoed and said to differ from the FEM's model.
TEST(Cli, MindlinContactReadingIsEchoedAndFixedIsSaid)
{
  for (const std::string reading : {"moving", "fixed"})
    {
      const fs::path out = scratch("mindlin-contact-" + reading);
      fs::remove_all(out);
      std::string cmd = "solve " + scene_path("mindlin-b1-q05") + " --solver bem --set \"bem/elements per half-width=20\"" +
                        " --out " + out.string();
      if (reading == "fixed")
        cmd += " --set \"bem/mindlin contact=fixed\"";
      const RunResult r = run(cmd);
      ASSERT_EQ(r.exit_code, 0) << r.err;
      const std::string summary = slurp(out / "summary.json");
      const bool        said    = summary.find("bem/mindlin contact = fixed is the paper's reading") != std::string::npos;
      EXPECT_EQ(said, reading == "fixed") << summary;
      const std::string echo = slurp(out / "parameters.prm");
      EXPECT_TRUE(std::regex_search(echo, std::regex("set mindlin contact *= *" + reading))) << echo;
    }
  const fs::path out = scratch("mindlin-contact-bad");
  fs::remove_all(out);
  const RunResult bad = run("solve " + scene_path("mindlin-b1-q05") + " --solver bem --set \"bem/mindlin contact=sliding\" --out " +
                            out.string());
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("mindlin contact"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(out));
}
