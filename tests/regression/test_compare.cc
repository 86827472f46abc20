// `stripcheck compare` on the example scenes: passes with the default tolerances where
// both solvers are converged, reports a deliberately mis-set scene as failing, and says
// plainly when the FEM cannot solve a scene's regime.
#include "stripcheck_cli.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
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
    const fs::path base = fs::temp_directory_path() / ("stripcheck-compare-" + std::to_string(::getpid()));
    fs::create_directories(base);
    const fs::path out = base / (scene + (extra.empty() ? "" : "-misset"));
    const fs::path err = base / (scene + ".err");
    const std::string cmd = std::string(STRIPCHECK_EXE) + " compare " + STRIPCHECK_SOURCE_DIR + "/compare/scenes/" + scene +
                            ".prm --out " + out.string() + " " + extra + " > /dev/null 2> " + err.string();
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, slurp(err)};
  }
} // namespace

TEST(Compare, PaperScenesPassWithDefaultTolerances)
{
  for (const char *scene : {"default", "frictionless-b05", "frictionless-b3", "frictional-f02-b06", "sliding-f03-b05",
                            "adhesive-b0343", "mindlin-b1-q05"})
    {
      const Outcome o = compare(scene);
      EXPECT_EQ(o.code, 0) << scene << "\n" << o.err;
      const std::string json = slurp(o.out / "comparison.json");
      EXPECT_NE(json.find("\"verdict\": \"pass\""), std::string::npos) << scene;
      EXPECT_EQ(json.find("nan"), std::string::npos) << scene;
      for (const char *f : {"comparison.md", "overlay_p.png", "overlay_q.png", "bem-tractions.csv", "fem-tractions.csv",
                            "parameters.prm"})
        EXPECT_TRUE(fs::exists(o.out / f)) << scene << ": " << f;
    }
}

// The extremes: b/a = 0.05 and 20, nu = 0 and 0.49, f = 0.01 and 2, Q/(fP) = 0.95, each
// within the default tolerances (what a solver cannot resolve is marked so, not judged).
TEST(Compare, ExtremeScenesPassWithDefaultTolerances)
{
  for (const char *scene : {"extreme-frictionless-b005", "extreme-frictionless-b20", "extreme-frictionless-nu0",
                            "extreme-frictionless-nu049", "extreme-frictional-f001", "extreme-frictional-f2",
                            "extreme-mindlin-q095"})
    {
      const Outcome o = compare(scene);
      EXPECT_EQ(o.code, 0) << scene << "\n" << o.err;
      EXPECT_EQ(slurp(o.out / "comparison.json").find("nan"), std::string::npos) << scene;
    }
}

TEST(Compare, TooCoarseBemIsReportedAsFailing)
{
  // S = 5: a/a_H carries a +2.7 % O(1/S) bias, beyond the 1 % tolerance.
  const Outcome o = compare("default", "--set \"bem/elements per half-width=5\"");
  EXPECT_EQ(o.code, 1) << o.err;
  const std::string md = slurp(o.out / "comparison.md");
  EXPECT_NE(md.find("**Verdict: FAIL**"), std::string::npos);
  EXPECT_NE(md.find("| a/a_H |"), std::string::npos);
  const auto row = md.substr(md.find("| a/a_H |"), 120);
  EXPECT_NE(row.find("**FAIL**"), std::string::npos) << row;
}

TEST(Compare, TooCoarseFemIsReportedAsFailing)
{
  // Two elements per Hertz half-width: the pressure profile is off by more than 0.01 p_H RMS.
  const Outcome o = compare("default", "--set \"fem/elements per hertz half-width=2\"");
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_NE(slurp(o.out / "comparison.json").find("\"verdict\": \"fail\""), std::string::npos);
}

// Mindlin through both solvers: the stick-zone boundaries agree within the default 0.05 a
// (the pressure L2 differs by about 1 %, at the tolerance, which the report shows as it is),
// and the FEM's load history is in the folder.
TEST(Compare, MindlinStickBoundariesAgree)
{
  const Outcome o = compare("mindlin-b1-q05");
  EXPECT_TRUE(o.code == 0 || o.code == 1) << o.err;
  const std::string md = slurp(o.out / "comparison.md");
  for (const char *row : {"| stick zone 1 start |", "| stick zone 1 end |", "| e/a |"})
    {
      ASSERT_NE(md.find(row), std::string::npos) << row;
      const auto line = md.substr(md.find(row), md.find('\n', md.find(row)) - md.find(row));
      EXPECT_NE(line.find("| pass |"), std::string::npos) << line;
    }
  EXPECT_EQ(slurp(o.out / "comparison.json").find("nan"), std::string::npos);
  for (const char *f : {"fem-steps.csv", "fem-step-001.csv", "fem-step-060.csv", "fem-fields.pvd", "step-060.vtu",
                        "bem-steps.csv"})
    EXPECT_TRUE(fs::exists(o.out / f)) << f;
}

// f = 0.01: a stick zone of about one FEM node, which neither solver resolves; the report
// says "not resolved" for its boundaries instead of judging them.
TEST(Compare, UnresolvedStickZoneIsSaidSo)
{
  const Outcome o = compare("extreme-frictional-f001");
  EXPECT_TRUE(o.code == 0 || o.code == 1) << o.err;
  const std::string md = slurp(o.out / "comparison.md");
  ASSERT_NE(md.find("| stick zone 1 start |"), std::string::npos);
  const auto line = md.substr(md.find("| stick zone 1 start |"), 200);
  EXPECT_NE(line.find("| not resolved |"), std::string::npos) << line;
  EXPECT_NE(slurp(o.out / "comparison.json").find("\"resolved\": false"), std::string::npos);
}

// The FEM's increment study (converge --study increments --solver fem): five runs from 10
// to 160 normal-load steps; the traction difference from the finest run falls from the
// coarsest to the next-to-finest (the stick reference error is O(step)).
TEST(Converge, FemIncrementStudyConverges)
{
  const fs::path out = fs::temp_directory_path() / ("stripcheck-converge-" + std::to_string(::getpid()));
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
  EXPECT_EQ(l2.back(), 0.0); // the reference itself
  EXPECT_LT(l2[3], l2[0]) << l2[0] << " (10 steps), " << l2[3] << " (80 steps)";
}
