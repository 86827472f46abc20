// The robustness battery (issue "Trust", section 5): malformed scenes, command-line misuse,
// odd --out targets and physical extremes over many decades, for every command and both
// solvers. Every case ends in exit 0 with finite, physically sane numbers (p >= 0,
// |q| <= f p, stick zones inside the contact, a/a_H near 1 for large b/a), or in a clear
// refusal (exit 2 or 3, a message that names what is wrong, no output folder); never a
// crash, and never over a minute (each run is under `timeout 60`).
#include "stripcheck_cli.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  using namespace stripcheck::testing;

  const std::string scene = scene_path("default");

  struct Case
  {
    std::string args;  // after `stripcheck`; {out} is replaced by a fresh output path
    int         allowed = -1; // -1: 0, 2 or 3 are all acceptable; else exactly this code
  };

  // The physical sanity of a solve's outputs.
  void expect_sane(const fs::path &out, const std::string &what)
  {
    const std::string summary = slurp(out / "summary.json");
    ASSERT_FALSE(summary.empty()) << what;
    for (const char *bad : {": nan", ": -nan", ": inf", ": -inf"})
      EXPECT_EQ(summary.find(bad), std::string::npos) << what << ": " << bad;
    const double A = summary_number(summary, "a_over_aH"), B = summary_number(summary, "b_over_a");
    EXPECT_TRUE(A > 0.5 && A < 1.5) << what << ": a/a_H = " << A;
    if (B >= 50)
      {
        EXPECT_NEAR(A, 1.0, 0.01) << what << ": a thick strip is Hertzian";
      }
    const double f = std::isnan(summary_number(summary, "friction_coefficient")) ? -1 : summary_number(summary, "friction_coefficient");
    std::istringstream csv(slurp(out / "tractions.csv"));
    std::string        line;
    std::getline(csv, line);
    int n = 0;
    while (std::getline(csv, line))
      {
        std::istringstream l(line);
        std::string        x, p, q;
        std::getline(l, x, ',');
        std::getline(l, p, ',');
        std::getline(l, q, ',');
        const double P = std::stod(p), Q = std::stod(q);
        EXPECT_TRUE(std::isfinite(P) && std::isfinite(Q)) << what << ": " << line;
        EXPECT_GE(P, -1e-6) << what << ": tensile pressure, " << line;
        if (f >= 0 && summary.find("\"regime\": \"adhesive\"") == std::string::npos)
          {
            EXPECT_LE(std::abs(Q), f * std::max(P, 0.0) + 1e-6) << what << ": Coulomb, " << line;
          }
        ++n;
      }
    EXPECT_GT(n, 2) << what;
    const std::regex zone("\\[(-?[0-9.e+-]+), (-?[0-9.e+-]+)\\]");
    const auto       at = summary.find("\"stick_zones\": [");
    const std::string zones = summary.substr(at, summary.find('\n', at) - at);
    for (auto it = std::sregex_iterator(zones.begin(), zones.end(), zone); it != std::sregex_iterator(); ++it)
      {
        const double x1 = std::stod((*it)[1]), x2 = std::stod((*it)[2]);
        EXPECT_TRUE(-1 - 1e-9 <= x1 && x1 <= x2 && x2 <= 1 + 1e-9) << what << ": stick zone " << it->str();
      }
  }

  void run_case(const Case &c, int index)
  {
    const fs::path out = scratch("robust-" + std::to_string(index));
    fs::remove_all(out);
    std::string args = c.args;
    for (std::size_t at; (at = args.find("{out}")) != std::string::npos;)
      args.replace(at, 5, out.string());
    const std::string what = "stripcheck " + args;
    const fs::path    o = scratch("robust-stdout"), e = scratch("robust-stderr");
    const std::string cmd =
      "timeout 60 " + std::string(STRIPCHECK_EXE) + " " + args + " >" + o.string() + " 2>" + e.string();
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << what << ": killed by a signal";
    const int         code = WEXITSTATUS(status);
    const std::string err  = slurp(e);
    ASSERT_NE(code, 124) << what << ": over a minute";
    if (c.allowed >= 0)
      {
        EXPECT_EQ(code, c.allowed) << what << "\n" << err;
      }
    EXPECT_TRUE(code == 0 || code == 1 || code == 2 || code == 3 || code == 4) << what << " exit " << code << "\n" << err;
    if (code == 2 || code == 3)
      {
        EXPECT_NE(err.find("stripcheck: "), std::string::npos) << what;
        EXPECT_EQ(err.find("Stacktrace"), std::string::npos) << what << ": a raw library message\n" << err;
        EXPECT_EQ(err.find("An error occurred in line"), std::string::npos) << what << "\n" << err;
        EXPECT_FALSE(fs::exists(out / "summary.json")) << what << ": a failed run wrote outputs";
      }
    if (code == 0 && fs::exists(out / "summary.json") && fs::exists(out / "tractions.csv"))
      expect_sane(out, what);
  }

  std::vector<Case> battery()
  {
    std::vector<Case> v;
    const std::string S10 = " --set \"bem/elements per half-width=10\"";
    // Command-line misuse.
    for (const std::string &a : std::vector<std::string>{"", "frobnicate", "solve", "solve /nonexistent.prm", "solve " + scene + " " + scene,
                                "solve " + scene + " --out", "solve " + scene + " --set", "solve " + scene + " --solver",
                                "solve " + scene + " --solver xyz", "solve " + scene + " --frobnicate",
                                "converge " + scene, "converge " + scene + " --solver both --study xyz",
                                "paper " + scene, "paper --figure abc", "paper --figure 99", "paper --figure 0",
                                "paper --figure -3", "defaults " + scene, "help frobnicate", "mesh",
                                "solve " + scene + " --set \"=1\"", "solve " + scene + " --set \" =1\"",
                                "solve " + scene + " --set \"a//b=1\"", "solve " + scene + " --set \"regime\"",
                                "solve " + scene + " --set \"load/=1\"", "solve " + scene + " --set \"nosuch/entry=1\""})
      v.push_back({a, 2});
    for (const std::string &c : std::vector<std::string>{"solve", "compare", "converge", "mesh", "paper", "defaults"})
      v.push_back({c + " --help", 0});
    v.push_back({"--help", 0});
    // Malformed scene files (written by the test into scratch files).
    const std::vector<std::pair<std::string, std::string>> files = {
      {"garbage", "this is not a scene\n"},
      {"unknown-subsection", "subsection nosuch\n  set x = 1\nend\n"},
      {"missing-end", "subsection load\n  set b over a = 1\n"},
      {"units", "subsection load\n  set b over a = 1 mm\nend\n"},
      {"nan", "subsection load\n  set b over a = nan\nend\n"},
      {"inf", "subsection load\n  set b over a = inf\nend\n"},
      {"huge", "subsection load\n  set b over a = 1e309\nend\n"},
      {"negative-zero", "subsection load\n  set b over a = -0\nend\n"},
      {"binary", std::string("\x01\x02\xff\xfe", 4)},
      {"bad-regime", "set regime = rolling\n"},
      {"bad-int", "subsection bem\n  set elements per half-width = 2.5\nend\n"},
      {"huge-int", "subsection bem\n  set elements per half-width = 99999999999999999999\nend\n"}};
    for (const auto &[name, text] : files)
      {
        const fs::path f = scratch("scene-" + name + ".prm");
        std::ofstream(f) << text;
        v.push_back({"solve " + f.string() + " --out {out}", 2});
      }
    {
      const fs::path empty = scratch("scene-empty.prm");
      std::ofstream(empty) << "";
      v.push_back({"solve " + empty.string() + " --out {out}", 0}); // every entry at its default
      v.push_back({"solve " + scratch("").string() + " --out {out}", 2}); // a folder as scene
    }
    // Odd --out targets (the full set with a user's file: tests/cli/test_output_folder.cc).
    for (const std::string &o : std::vector<std::string>{"/", ".", "..", "/proc/stripcheck-x", scene})
      v.push_back({"solve " + scene + S10 + " --out " + o, 2});
    // BEM extremes, every regime.
    for (const std::string &regime : std::vector<std::string>{"frictionless", "sliding", "adhesive", "frictional", "mindlin"})
      for (const std::string &ba : std::vector<std::string>{"0.01", "0.05", "0.5", "20", "1000", "1000000"})
        v.push_back({"solve " + scene + S10 + " --set regime=" + regime + " --set \"load/b over a=" + ba +
                       "\" --set \"load/tangential load ratio=0.5\" --out {out}"});
    for (const std::string &nu : std::vector<std::string>{"0", "0.25", "0.49", "0.499", "0.4999", "0.5", "-0.1"})
      v.push_back({"solve " + scene + S10 + " --set \"material/poisson ratio=" + nu + "\" --out {out}",
                   nu == "0.5" || nu == "-0.1" ? 2 : 0});
    for (const std::string &regime : std::vector<std::string>{"sliding", "frictional", "mindlin"})
      for (const std::string &f : std::vector<std::string>{"0", "1e-6", "0.01", "1", "10", "100"})
        v.push_back({"solve " + scene + S10 + " --set regime=" + regime + " --set \"load/friction coefficient=" + f +
                     "\" --set \"load/tangential load ratio=0.5\" --out {out}"});
    for (const std::string &r : std::vector<std::string>{"0", "0.5", "0.99", "0.9999", "1", "1.5"})
      v.push_back({"solve " + scene + S10 + " --set regime=mindlin --set \"load/tangential load ratio=" + r +
                     "\" --out {out}",
                   r == "1" || r == "1.5" ? 2 : -1});
    for (const std::string &S : std::vector<std::string>{"1", "2", "3", "2000", "2001"})
      v.push_back({"solve " + scene + " --set \"bem/elements per half-width=" + S + "\" --out {out}",
                   S == "1" || S == "2001" ? 2 : 0});
    // The history regimes' cap is S = 640 (S = 640 itself takes minutes: not run here).
    for (const std::string &S : std::vector<std::string>{"160", "641"})
      v.push_back({"solve " + scene + " --set regime=adhesive --set \"bem/elements per half-width=" + S +
                     "\" --out {out}",
                   S == "641" ? 2 : 0});
    for (const std::string &step : std::vector<std::string>{"1e-9", "0.001", "0.2", "0.3"})
      v.push_back({"solve " + scene + S10 + " --set regime=frictional --set \"bem/b over a step=" + step +
                     "\" --out {out}",
                   step == "1e-9" || step == "0.3" ? 2 : 0});
    // Loads, moduli and lengths over many decades.
    for (const std::string &P : std::vector<std::string>{"1e-300", "1e-12", "1e-3", "1", "1e6", "1e300"})
      v.push_back({"solve " + scene + S10 + " --set \"load/b over a=0\" --set \"load/normal load=" + P + "\" --out {out}"});
    for (const std::string &mu : std::vector<std::string>{"1e-310", "1e-100", "1e-6", "1e9", "1e100", "1e200"})
      v.push_back({"solve " + scene + S10 + " --set \"material/shear modulus=" + mu + "\" --out {out}"});
    for (const std::string &R : std::vector<std::string>{"1e-100", "1e-3", "1e6", "1e100", "1e308"})
      v.push_back({"solve " + scene + S10 + " --set \"geometry/roller radius=" + R + "\" --out {out}"});
    for (const std::string &b : std::vector<std::string>{"1e-100", "1e-6", "1e6", "1e100"})
      v.push_back({"solve " + scene + S10 + " --set \"geometry/strip semi-thickness=" + b + "\" --out {out}"});
    // The FEM (default resolution N = 8 unless said; each a few seconds).
    const std::string fem = " --solver fem --set \"bem/elements per half-width=20\" --set \"fem/elements per hertz half-width=8\"";
    for (const std::string &regime : std::vector<std::string>{"frictionless", "sliding", "adhesive", "frictional", "mindlin"})
      for (const std::string &ba : std::vector<std::string>{"0.05", "1", "20"})
        v.push_back({"solve " + scene + fem + " --set regime=" + regime + " --set \"load/b over a=" + ba +
                     "\" --set \"load/tangential load ratio=0.5\" --out {out}"});
    for (const std::string &nu : std::vector<std::string>{"0", "0.49", "0.499", "0.4999"})
      v.push_back({"solve " + scene + fem + " --set \"material/poisson ratio=" + nu + "\" --out {out}",
                   nu == "0.499" || nu == "0.4999" ? 2 : 0});
    for (const std::string &e : std::vector<std::string>{"fem/strip length factor=1e308", "fem/roller size factor=1e308",
                                "fem/penalty factor=1e-300", "fem/elements per hertz half-width=0.5",
                                "fem/elements per hertz half-width=1e9", "fem/load increments=-1",
                                "fem/element order=0", "fem/grading ratio=1"})
      v.push_back({"solve " + scene + fem + " --set \"" + e + "\" --out {out}", 2});
    for (const std::string &e : std::vector<std::string>{"fem/elements per hertz half-width=1", "fem/elements per hertz half-width=2",
                                "fem/element order=1", "fem/element order=4", "fem/contact method=penalty",
                                "fem/strip length factor=0.1", "fem/roller size factor=2", "fem/grading ratio=2"})
      v.push_back({"solve " + scene + fem + " --set \"" + e + "\" --out {out}"});
    v.push_back({"mesh " + scene + " --set \"fem/strip length factor=1e308\" --out {out}", 2});
    v.push_back({"mesh " + scene + " --out {out}", 0});
    // compare and converge at extremes (exit 0, 1 or 4 for compare).
    v.push_back({"compare " + scene + " --set \"bem/elements per half-width=20\" --set \"fem/elements per hertz half-width=8\" --set \"load/b over a=0.05\" --out {out}"});
    v.push_back({"compare " + scene + " --set \"load/b over a=0.01\" --out {out}", 2});
    v.push_back({"compare " + scene + " --set \"material/poisson ratio=0.499\" --out {out}", 2});
    return v;
  }
} // namespace

TEST(Robustness, BatteryHeavy)
{
  const auto cases = battery();
  EXPECT_GE(cases.size(), 100u);
  for (std::size_t i = 0; i < cases.size(); ++i)
    {
      SCOPED_TRACE(cases[i].args);
      run_case(cases[i], static_cast<int>(i));
    }
}
