// The Mindlin loading in a thin strip (b/a = 0.05, Q/fP = 0.5, f = 0.2, nu = 0.3), where the
// contact's centre travels e = -0.035 a while Q is raised: the BEM with the contact moving over
// the material (bem/mindlin contact = moving, the scenes' default) and the FEM (whose node
// pairs are fixed in the mesh: the contact moves over them) agree within their combined error
// bars in a/a_H, p_max/p_H and e/a; the paper's fixed contact (the contact held on its material
// points, the roller's apex moved by e) parts from both in p_max/p_H by more than 5x those bars
// (measured 2026-12-21: p_max/p_H BEM moving 1.459904, fixed 1.456395, FEM 1.459779 +- 3.6e-4 at
// the automatic N = 55). The truth here is the other solver, independent in method (boundary
// collocation on the strip kernels against plane-strain finite elements of both bodies).
#include "stripcheck_cli.h"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

namespace
{
  using namespace stripcheck::testing;

  std::string solve(const std::string &tag, const std::string &args)
  {
    const fs::path out = scratch("mindlin-contact-" + tag);
    fs::remove_all(out);
    const std::string cmd = "solve " + scene_path("default") + " --out " + out.string() +
                            " --set regime=mindlin --set \"load/b over a=0.05\""
                            " --set \"load/tangential load ratio=0.5\" " + args;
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
  const double bar_p = summary_number(fixed, "pmax_over_pH_error") + summary_number(fem, "pmax_over_pH_error");
  EXPECT_GT(std::abs(summary_number(fixed, "pmax_over_pH") - summary_number(fem, "pmax_over_pH")), 5 * bar_p)
    << "the fixed contact's p_max/p_H " << summary_number(fixed, "pmax_over_pH") << " against the FEM's "
    << summary_number(fem, "pmax_over_pH") << " +- " << summary_number(fem, "pmax_over_pH_error");
  // The two BEM readings at the same S and load: their difference is the model's.
  EXPECT_GT(std::abs(summary_number(fixed, "pmax_over_pH") - summary_number(moving, "pmax_over_pH")), 2e-3);
}
