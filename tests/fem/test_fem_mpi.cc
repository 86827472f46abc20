// The FEM under MPI: `mpirun -np 2 stripcheck solve SCENE --solver fem` gives the summary of
// the serial run. Tolerance: 1e-8 relative (the issue's), with an absolute floor of 1e-12 for
// entries that are round-off by nature (residuals, penetrations ~1e-16: their relative
// difference between two orderings of the same sums means nothing); timings excluded.
#include "stripcheck_cli.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <regex>
#include <string>
#include <utility>
#include <vector>

using namespace stripcheck::testing;

namespace
{
  std::map<std::string, double> numbers(const std::string &json)
  {
    std::map<std::string, double> m;
    const std::regex              re("\"([a-zA-Z_0-9]+)\": (-?[0-9.eE+-]+)[,\\n]");
    for (auto it = std::sregex_iterator(json.begin(), json.end(), re); it != std::sregex_iterator(); ++it)
      m[(*it)[1]] = std::stod((*it)[2]);
    return m;
  }

} // namespace

TEST(FemMpi, TwoRanksGiveTheSerialSummaryHeavy)
{
  for (const std::string scene : {"mindlin-b1-q05", "frictional-f02-b06", "default"})
    {
      const fs::path s1 = scratch("np1-" + scene), s2 = scratch("np2-" + scene);
      fs::remove_all(s1);
      fs::remove_all(s2);
      const auto r1 = run("solve " + scene_path(scene) + " --solver fem --out " + s1.string());
      ASSERT_EQ(r1.exit_code, 0) << r1.err;
      const auto r2 = run_parallel(2, "solve " + scene_path(scene) + " --solver fem --out " + s2.string());
      ASSERT_EQ(r2.exit_code, 0) << r2.err;
      const auto a = numbers(slurp(s1 / "summary.json")), b = numbers(slurp(s2 / "summary.json"));
      ASSERT_GT(a.size(), 10u);
      for (const auto &[k, x] : a)
        {
          if (k.find("seconds") != std::string::npos || k == "cost_growth_order")
            continue; // timings (cost_growth_order is the ratio of two)
          ASSERT_TRUE(b.count(k)) << scene << ": " << k;
          // An error bar is a difference of extrapolations: it amplifies the two direct
          // solvers' round-off (1e-12 relative) by up to 1e5 (measured 5.7e-7 relative on
          // the default scene's pmax_over_pH_error); its own precision matters to 1e-5.
          // So is the levels' mismatch, |N_i - (N0 - k_i/A)| A: a difference of two numbers
          // near 5 that agree to 1e-4 (default scene: 4e-8 relative between serial and np = 2,
          // measured with OpenBLAS under CHOLMOD, 2026-12-16).
          // The parts of a bar (pmax_over_pH_stick_boundary_term, pmax_over_pH_placement_term)
          // are differences of levels too: the stick-boundary term, |p0 - p1|/(r^(1/2) - 1),
          // was 3e-8 relative between serial and np = 2 on mindlin-b1-q05.
          auto ends_with = [&](const std::string &suffix) {
            return k.size() > suffix.size() && k.compare(k.size() - suffix.size(), suffix.size(), suffix) == 0;
          };
          const bool error_bar = ends_with("_error") || ends_with("_term") || k == "error_estimate_level_mismatch";
          const double rel       = error_bar ? 1e-5 : 1e-8;
          EXPECT_LE(std::abs(b.at(k) - x), rel * std::max(std::abs(x), std::abs(b.at(k))) + 1e-12)
            << scene << ": " << k << " serial " << x << ", np = 2 " << b.at(k);
        }
      EXPECT_TRUE(fs::exists(s2 / "fields.vtu")) << scene;
      EXPECT_TRUE(fs::exists(s2 / "tractions.csv")) << scene;
    }
}

// The main solve under mpirun is split by cells between the ranks (fem/schur.cc,
// SplitCholesky): the solution must be the serial one on the models whose parts behave
// differently: the half model (its roller slab floats, held by no pin: the case that hung
// before the split's shift), the full model, and the disc roller (its hub's constraints).
// Without the error bars (the levels run each on one rank, and the test above covers them).
TEST(FemMpi, SplitSolverGivesTheSerialSolutionOnEveryModel)
{
  const std::string disc = " --set \"geometry/roller radius=20\" --set \"fem/roller model=disc\"";
  for (const auto &[scene, sets] : std::vector<std::pair<std::string, std::string>>{
         {"adhesive-b0343", ""}, {"mindlin-b1-q05", ""}, {"mindlin-b1-q05", disc}, {"frictional-f02-b06", disc}})
    {
      const std::string args = " --solver fem --set \"fem/error estimate=false\"" + sets;
      const fs::path    s1 = scratch("split-np1-" + scene), s2 = scratch("split-np2-" + scene);
      fs::remove_all(s1);
      fs::remove_all(s2);
      const auto r1 = run("solve " + scene_path(scene) + args + " --out " + s1.string());
      ASSERT_EQ(r1.exit_code, 0) << r1.err;
      const auto r2 = run_parallel(2, "solve " + scene_path(scene) + args + " --out " + s2.string());
      ASSERT_EQ(r2.exit_code, 0) << scene << sets << ": " << r2.err;
      const auto a = numbers(slurp(s1 / "summary.json")), b = numbers(slurp(s2 / "summary.json"));
      ASSERT_GT(a.size(), 10u);
      for (const auto &[k, x] : a)
        {
          if (k.find("seconds") != std::string::npos)
            continue;
          ASSERT_TRUE(b.count(k)) << scene << ": " << k;
          // Two orderings of the same direct solve: round-off (measured at most 8e-12
          // relative, frictional with the disc, 2026-12-17); the 1e-8.
          EXPECT_LE(std::abs(b.at(k) - x), 1e-8 * std::max(std::abs(x), std::abs(b.at(k))) + 1e-12)
            << scene << sets << ": " << k << " serial " << x << ", np = 2 " << b.at(k);
        }
    }
}

// The error bars' step check (the history marched again with half the increments) can fail
// where the run does not: adhesive b/a = 0.343 with 2 load increments and no cut-backs
// converges, its 1-increment march does not. The run then says the load stepping's error
// was not estimated and carries no step_error_* key; under mpirun that march is rank 1's,
// and its failure reaches rank 0 (the same summary and text).
TEST(FemMpi, AStepCheckThatFailsIsSaidOnEveryRank)
{
  // N = 32 explicit: there the run and its levels converge in 2 increments and only the
  // step check (4 increments, no cut-backs) fails. (The automatic N went 8 -> 32 under the
  // old cap N k <= 64; under N k <= 128 it goes 8 -> 33, where a coarser level fails too
  // and the run has no bars at all: not the case this test is about.)
  const std::string args = " --solver fem --set \"fem/max cutbacks=0\" --set \"fem/load increments=2\""
                           " --set \"fem/elements per hertz half-width=32\"";
  const std::string scene = scene_path("adhesive-b0343");
  const fs::path    s1 = scratch("step-np1"), s2 = scratch("step-np2");
  fs::remove_all(s1);
  fs::remove_all(s2);
  const auto r1 = run("solve " + scene + args + " --out " + s1.string());
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const auto r2 = run_parallel(2, "solve " + scene + args + " --out " + s2.string());
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const std::string j1 = slurp(s1 / "summary.json"), j2 = slurp(s2 / "summary.json");
  const std::string said = "the load stepping's error not estimated: half the increments did not converge";
  EXPECT_NE(j1.find(said), std::string::npos) << j1;
  EXPECT_NE(j2.find(said), std::string::npos) << j2;
  const auto a = numbers(j1), b = numbers(j2);
  EXPECT_EQ(a.count("step_error_a_over_aH"), 0u);
  EXPECT_EQ(b.count("step_error_a_over_aH"), 0u);
  for (const std::string k : {"a_over_aH", "a_over_aH_error", "pmax_over_pH", "pmax_over_pH_error"})
    {
      ASSERT_TRUE(a.count(k) && b.count(k)) << k;
      EXPECT_LE(std::abs(b.at(k) - a.at(k)), 1e-5 * std::abs(a.at(k)) + 1e-12) << k; // bars: round-off x 1e5
    }
}

TEST(FemMpi, OtherCommandsRefuseToRunInParallel)
{
  const fs::path out = scratch("np2-bem");
  fs::remove_all(out);
  const auto r = run_parallel(2, "solve " + scene_path("default") + " --out " + out.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("only 'solve --solver fem', 'converge' and 'paper' run in parallel"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}
