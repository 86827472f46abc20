// `converge` and `paper` under `mpirun -np 2` (issue 15): their independent solves are
// spread over the ranks, and the tables must be the serial run's.
//
// Tolerance: 1e-12 relative with an absolute floor of 1e-14. Each solve runs the serial code
// on one rank (the FEM on MPI_COMM_SELF, not the replicated column-split mode of `solve`)
// and its doubles travel between the ranks as their 8 bytes, so the expectation is
// bit-identical numbers; the bound leaves room only for the last of the 10 printed digits,
// while the faults this guards against differ far more: a row put in the wrong place (the
// resolution levels differ by factors), or a FEM solve on the replicated path (its
// round-off differs by up to 1e-8 relative: the FemMpi test). The wall-time columns are
// each solve's own time and are not compared.
#include "stripcheck_cli.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

using namespace stripcheck::testing;

namespace
{
  std::vector<std::vector<std::string>> rows(const std::string &csv)
  {
    std::vector<std::vector<std::string>> r;
    std::istringstream                    in(csv);
    for (std::string line; std::getline(in, line);)
      if (!line.empty())
        r.push_back(csv_fields(line));
    return r;
  }

  bool number(const std::string &s, double &v)
  {
    char *end = nullptr;
    v         = std::strtod(s.c_str(), &end);
    return !s.empty() && end == s.c_str() + s.size();
  }

  /// Every cell of two CSV files equal (numbers within the tolerance above), columns whose
  /// header names seconds skipped; returns the number of numeric cells compared.
  std::size_t expect_same_csv(const fs::path &serial, const fs::path &parallel)
  {
    const auto a = rows(slurp(serial)), b = rows(slurp(parallel));
    EXPECT_GE(a.size(), 2u) << serial;
    EXPECT_EQ(a.size(), b.size()) << parallel;
    if (a.empty() || a.size() != b.size())
      return 0;
    std::size_t n_numbers = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      {
        EXPECT_EQ(a[i].size(), b[i].size()) << parallel << " row " << i;
        for (std::size_t j = 0; j < std::min(a[i].size(), b[i].size()); ++j)
          {
            if (j < a[0].size() && a[0][j].find("seconds") != std::string::npos)
              continue;
            double x, y;
            if (i > 0 && number(a[i][j], x) && number(b[i][j], y))
              {
                EXPECT_LE(std::abs(x - y), 1e-12 * std::max(std::abs(x), std::abs(y)) + 1e-14)
                  << parallel << " row " << i << " column " << a[0][j] << ": serial " << x << ", np = 2 " << y;
                ++n_numbers;
              }
            else
              EXPECT_EQ(a[i][j], b[i][j]) << parallel << " row " << i << " column " << j;
          }
      }
    return n_numbers;
  }

  void expect_same_converge(const std::string &name, const std::string &args)
  {
    const fs::path s1 = scratch("converge-np1-" + name), s2 = scratch("converge-np2-" + name);
    fs::remove_all(s1);
    fs::remove_all(s2);
    const auto r1 = run("converge " + args + " --out " + s1.string());
    ASSERT_EQ(r1.exit_code, 0) << r1.err;
    const auto r2 = run_parallel(2, "converge " + args + " --out " + s2.string());
    ASSERT_EQ(r2.exit_code, 0) << r2.err;
    // Rank 0 alone prints: one summary, as the serial run's.
    EXPECT_EQ(std::count(r2.out.begin(), r2.out.end(), '\n'), std::count(r1.out.begin(), r1.out.end(), '\n'))
      << r2.out;
    const std::size_t n = expect_same_csv(s1 / "converge.csv", s2 / "converge.csv");
    EXPECT_GE(n, 30u) << name << ": the table has too few numbers to tell";
    EXPECT_TRUE(fs::exists(s2 / "converge.md"));
    EXPECT_EQ(slurp(s1 / "parameters.prm"), slurp(s2 / "parameters.prm"));
  }
} // namespace

// The BEM resolution study (S = 5 .. 640, the warm-up and the finest level's error
// estimate), and a FEM study in a history regime (the condensation's columns, which under
// `solve` are split over the ranks, here all on the one rank of each solve).
TEST(StudiesMpi, ConvergeOnTwoRanksGivesTheSerialTableHeavy)
{
  expect_same_converge("bem-resolution", scene_path("default") + " --solver bem");
  expect_same_converge("fem-domain", scene_path("frictional-f02-b06") +
                                       " --solver fem --study domain --set \"fem/elements per hertz half-width=4\"");
}

// A solve that fails on one rank fails the run on every rank with the serial run's exit
// code and message, and nothing is written (no rank is left waiting).
TEST(StudiesMpi, AFailingSolveFailsTheParallelStudyAsTheSerialOne)
{
  const std::string args = "converge " + scene_path("default") +
                           " --solver fem --study penalty --set \"fem/max iterations=1\" --out ";
  const fs::path s1 = scratch("converge-fail-np1"), s2 = scratch("converge-fail-np2");
  fs::remove_all(s1);
  fs::remove_all(s2);
  const auto r1 = run(args + s1.string());
  const auto r2 = run_parallel(2, args + s2.string());
  EXPECT_EQ(r1.exit_code, 3) << r1.err;
  EXPECT_EQ(r2.exit_code, r1.exit_code) << r2.err;
  // The condensed path's message (frictionless runs take it since 2026-12-17): "no
  // convergence: load step to P = .. failed (active set did not settle in 1 iterations) ..".
  EXPECT_NE(r2.err.find("no convergence: "), std::string::npos) << r2.err;
  EXPECT_NE(r2.err.find("active set did not settle"), std::string::npos) << r2.err;
  EXPECT_FALSE(fs::exists(s1));
  EXPECT_FALSE(fs::exists(s2));
}

// Every figure: those dealt out whole to the ranks and Fig. 11, which spreads its fretting
// runs. The data and the index must be the serial run's.
TEST(StudiesMpi, PaperOnTwoRanksGivesTheSerialFiguresHeavy)
{
  const fs::path s1 = scratch("paper-np1"), s2 = scratch("paper-np2");
  fs::remove_all(s1);
  fs::remove_all(s2);
  const auto r1 = run("paper --out " + s1.string());
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const auto r2 = run_parallel(2, "paper --out " + s2.string());
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  std::size_t n_files = 0, n_numbers = 0;
  for (const auto &e : fs::directory_iterator(s1))
    if (e.path().extension() == ".csv")
      {
        ASSERT_TRUE(fs::exists(s2 / e.path().filename())) << e.path().filename();
        n_numbers += expect_same_csv(e.path(), s2 / e.path().filename());
        ++n_files;
      }
  EXPECT_GE(n_files, 9u); // at least one data file per figure 3 .. 11
  EXPECT_GE(n_numbers, 1000u);
  EXPECT_EQ(slurp(s1 / "index.md"), slurp(s2 / "index.md")); // its statements quote the numbers
  for (int k = 3; k <= 11; ++k)
    EXPECT_TRUE(fs::exists(s2 / ("fig-" + std::to_string(k) + ".png")) || !fs::exists(s1 / ("fig-" + std::to_string(k) + ".png")))
      << "fig-" << k << ".png";
  // No scratch folder of a rank left behind.
  for (const auto &e : fs::directory_iterator(fs::temp_directory_path()))
    EXPECT_EQ(e.path().filename().string().rfind("stripcheck-paper-", 0), std::string::npos) << e.path();
}
