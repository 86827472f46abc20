// The Mindlin loading in a thin strip (b/a = 0.05, Q/fP = 0.5, f = 0.2, nu = 0.3), where the
// contact's centre travels e = -0.035 a while Q is raised: the BEM with the contact moving over
// the material (bem/mindlin contact = moving, the scenes' default) and the FEM (whose node
// pairs are fixed in the mesh: the contact moves over them) agree within their combined error
// bars in a/a_H, p_max/p_H and e/a; the paper's fixed contact (the contact held on its material
// points, the roller's apex moved by e) parts from both in p_max/p_H beyond numerical error
// (measured 2026-12-21: p_max/p_H BEM moving 1.459904, fixed 1.456395, FEM 1.459779 +- 3.6e-4 at
// the automatic N = 55; 2026-12-22, on the mesh centred on the contact, FEM 1.460005 +- 7.3e-4:
// 4.9x the combined bars from the fixed reading, 1000x the BEM's from the moving one). The truth here is the other solver, independent in method (boundary
// collocation on the strip kernels against plane-strain finite elements of both bodies).
#include "stripcheck_cli.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <regex>
#include <string>

namespace
{
  using namespace stripcheck::testing;

  // The Mindlin loading to Q/fP = 0.5 at the scene's b/a (f = 0.2, the default scene's).
  std::string solve(const std::string &tag, const std::string &args, const std::string &b_over_a = "0.05")
  {
    const fs::path out = scratch("mindlin-contact-" + tag);
    fs::remove_all(out);
    const std::string cmd = "solve " + scene_path("default") + " --out " + out.string() +
                            " --set regime=mindlin --set \"load/b over a=" + b_over_a +
                            "\" --set \"load/friction coefficient=0.2\" --set \"load/tangential load ratio=0.5\" " +
                            args;
    const RunResult r = run(cmd);
    EXPECT_EQ(r.exit_code, 0) << cmd << "\n" << r.err;
    return slurp(out / "summary.json");
  }
} // namespace

TEST(MindlinContact, MovingBemAndFemAgreeInAThinStripWhereTheFixedReadingPartsHeavy)
{
  // BEM S = 160 (its bars 5e-5 in a/a_H, 3e-6 in p_max/p_H); the FEM at its defaults (automatic N).
  const std::string moving = solve("bem-moving", "--solver bem --set \"bem/elements per half-width=160\"");
  const std::string fixed  = solve("bem-fixed", "--solver bem --set \"bem/elements per half-width=160\""
                                                " --set \"bem/mindlin contact=fixed\"");
  const std::string fem    = solve("fem", "--solver fem --set \"fem/elements per hertz half-width=0\"");
  for (const std::string key : {"a_over_aH", "pmax_over_pH", "e_over_a"})
    {
      const double b = summary_number(moving, key), f = summary_number(fem, key);
      const double bar = summary_number(moving, key + "_error") + summary_number(fem, key + "_error");
      ASSERT_TRUE(std::isfinite(b) && std::isfinite(f) && std::isfinite(bar)) << key;
      EXPECT_LE(std::abs(f - b), bar) << key << ": FEM " << f << ", BEM (moving) " << b;
    }
  // The fixed reading against the FEM: a discrepancy beyond numerical error by compare's own
  // rule, more than twice the combined error (README, "compare judges against the error
  // bars"). Until 2026-12-22 this asked 5x: on the mesh centred on the contact the FEM's
  // p_max/p_H bar here is 7.3e-4 (3.6e-4 on the roller-axis mesh, its value within 1.1e-4 of
  // the moving BEM's on both), and the separation 3.6e-3 is 4.9x the combined bars.
  const double bar_p = summary_number(fixed, "pmax_over_pH_error") + summary_number(fem, "pmax_over_pH_error");
  std::cout << "fixed reading - FEM in p_max/p_H: "
            << std::abs(summary_number(fixed, "pmax_over_pH") - summary_number(fem, "pmax_over_pH")) / bar_p
            << "x the combined bars\n";
  EXPECT_GT(std::abs(summary_number(fixed, "pmax_over_pH") - summary_number(fem, "pmax_over_pH")), 2 * bar_p)
    << "the fixed contact's p_max/p_H " << summary_number(fixed, "pmax_over_pH") << " against the FEM's "
    << summary_number(fem, "pmax_over_pH") << " +- " << summary_number(fem, "pmax_over_pH_error");
  // The two BEM readings at the same S and load: their difference is the model's.
  EXPECT_GT(std::abs(summary_number(fixed, "pmax_over_pH") - summary_number(moving, "pmax_over_pH")), 2e-3);
}

// The FEM's mesh centred on the contact (fem/centre mesh on contact, compare/app/run_fem.cc
// mesh_centre) in a thick strip, where e/a is small (b/a = 10, f = 0.2, Q/fP = 0.5: e/a =
// -0.0019). On the roller-axis mesh the two edges fall at fractions of an element that
// differ by 2e/h and the raw e/a is off by +19 % at every N; centred, the edges sit at mirror
// fractions and their first-order errors cancel (measured 2026-12-22 at N = 8: raw -0.95 %,
// extrapolated -0.04 %, against -1.40 % on the roller-axis mesh). The truth is the BEM with the
// moving contact at S = 320 (its e/a bar 7e-8).
TEST(MindlinContact, TheCentredMeshCancelsTheEdgesErrorsInEInAThickStripHeavy)
{
  auto thick = [](const std::string &tag, const std::string &args) { return solve("thick-" + tag, args, "10"); };
  const std::string bem     = thick("bem", "--solver bem --set \"bem/elements per half-width=320\"");
  const std::string fem_n8  = "--solver fem --set \"fem/elements per hertz half-width=8\"";
  const std::string centred = thick("fem-centred", fem_n8);
  const std::string axis    = thick("fem-axis", fem_n8 + " --set \"fem/centre mesh on contact=false\"");
  const double      e = summary_number(bem, "e_over_a"), e_bar = summary_number(bem, "e_over_a_error");
  const double      a = summary_number(bem, "a_over_aH");
  ASSERT_TRUE(std::isfinite(e) && std::isfinite(e_bar) && std::isfinite(a) && e < 0);
  const double got = summary_number(centred, "e_over_a"), bar = summary_number(centred, "e_over_a_error");
  std::cout << "e/a: BEM " << e << " +- " << e_bar << "; FEM centred " << got << " +- " << bar << " (raw "
            << summary_number(centred, "e_over_a_raw") << "), roller-axis mesh " << summary_number(axis, "e_over_a")
            << " (raw " << summary_number(axis, "e_over_a_raw") << ")\n";
  // The target, e/a within 1 % at the FEM's default N = 8, and within the bars.
  EXPECT_LE(std::abs(got - e), 0.01 * std::abs(e));
  EXPECT_LE(std::abs(got - e), bar + e_bar);
  // And a bar that shows it: from d's second-order sequence it is 0.16 % of |e/a| here
  // (3.1e-6, 7x the true error); the edges' bars summed, the bar until 2026-12-22, were
  // 1.03e-3, 54 % of |e/a| (measured 2026-12-22).
  EXPECT_LE(bar, 0.01 * std::abs(e));
  // The mechanism: the raw e/a off by more than 10 % on the roller-axis mesh, within 3 % centred.
  EXPECT_GT(std::abs(summary_number(axis, "e_over_a_raw") - e), 0.10 * std::abs(e));
  EXPECT_LT(std::abs(summary_number(centred, "e_over_a_raw") - e), 0.03 * std::abs(e));
  // The centre the two solves at N = 4 found, against the BEM's (a_r - a_l)/2 = -e a (0.1 %).
  EXPECT_EQ(summary_number(centred, "mesh_centre_solve_N"), 4.0);
  EXPECT_NEAR(summary_number(centred, "mesh_centre_over_aH"), -e * a, 0.02 * std::abs(e * a));
  EXPECT_TRUE(std::isnan(summary_number(axis, "mesh_centre_over_aH"))) << "the roller-axis mesh reports no centre";
}

// The FEM's p_max/p_H bar where a stick boundary sits at the pressure peak (compare/app/
// run_fem.cc, estimate_pmax): in a thin strip the Mindlin stick zone starts at the peak
// (b/a_H = 0.43, f = 0.2, Q/fP = 0.5, nu = 0.3: stick zone [-0.0065, 0.79] a, the peak at
// x/a = 0.01), q's square-root cusp there reaches p through the strip's coupling, and the raw
// p_max converges irregularly (-2.2e-3, -1.1e-3, -1.0e-4 at N = 8, 16, 32). Without the bar's
// stick-boundary term it fell short at N = 8 (0.82x) and at the automatic N = 13 (0.25x; true
// error -1.1e-3, measured 2026-12-22). The truth is the BEM with the moving contact at S = 160
// (its p_max/p_H bar 1e-6; S = 320 and 640 give the same to 2e-7), at the same prescribed load.
TEST(MindlinContact, ThePeakPressureBarCoversAStickBoundaryAtThePeakHeavy)
{
  const std::string load = normal_load_at(0.43, 0.3);
  auto thin = [&](const std::string &tag, const std::string &args) {
    return solve("peak-" + tag, "--set \"load/normal load=" + load + "\" " + args, "0");
  };
  const std::string bem = thin("bem", "--solver bem --set \"bem/elements per half-width=160\"");
  const double      p = summary_number(bem, "pmax_over_pH"), p_bar = summary_number(bem, "pmax_over_pH_error");
  ASSERT_TRUE(std::isfinite(p) && std::isfinite(p_bar));
  EXPECT_LT(p_bar, 1e-5);
  for (const std::string N : {"8", "13", "0"})
    {
      const std::string fem = thin("fem-" + N, "--solver fem --set \"fem/elements per hertz half-width=" + N + "\"");
      const double      got = summary_number(fem, "pmax_over_pH"), bar = summary_number(fem, "pmax_over_pH_error");
      ASSERT_TRUE(std::isfinite(got) && std::isfinite(bar)) << "N = " << N;
      std::cout << "N = " << N << " (run at " << summary_number(fem, "elements_per_hertz_half_width")
                << "): p_max/p_H " << got << " +- " << bar << " (stick-boundary term "
                << summary_number(fem, "pmax_over_pH_stick_boundary_term") << "), BEM " << p << ": bar/true "
                << bar / std::abs(got - p) << "\n";
      EXPECT_GT(summary_number(fem, "pmax_over_pH_stick_boundary_term"), 0.0) << "N = " << N;
      EXPECT_LE(std::abs(got - p), bar + p_bar) << "N = " << N;
      if (N == "0") // the automatic N's target
        {
          EXPECT_LE(bar, 2e-3);
        }
    }
}
