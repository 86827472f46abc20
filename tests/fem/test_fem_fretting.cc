// The FEM's fretting regime (issue 13): the Coulomb bound on every step, the loop repeating
// from the second cycle, and the energy per cycle against the BEM's at the same load.
#include "compare/app/run_bem.h"
#include "compare/app/run_fem.h"
#include "compare/app/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace stripcheck;

namespace
{
  std::vector<double> list(const compare::TractionProfile &p, const std::string &key)
  {
    for (const auto &[k, v] : p.extra_lists)
      if (k == key)
        return v;
    ADD_FAILURE() << "no " << key;
    return {};
  }
} // namespace

TEST(FemFretting, CoulombRepeatAndEnergyAgainstBem)
{
  const std::string scene = std::string(STRIPCHECK_SOURCE_DIR) + "/compare/scenes/fretting-b1-q06.prm";
  const app::Scene  s     = app::read_scene(scene, {"load/b over a=2", "load/cycles=3", "bem/elements per half-width=20",
                                                "bem/error estimate=false", "fem/error estimate=false"});
  const auto B = app::run_bem(s);
  const auto F = app::run_fem_at(s, B.normal_load);
  // Coulomb bound on every step (the solver's own check, relative to f P).
  EXPECT_LT(F.profile.extra("max_coulomb_violation", 1.0), 1e-9);
  const auto Wf = list(F.profile, "energy_per_cycle_by_cycle"), Wb = list(B, "energy_per_cycle_by_cycle");
  ASSERT_EQ(Wf.size(), 3u);
  ASSERT_EQ(Wb.size(), 3u);
  // The loop repeats from the second cycle (measured: identical to 1e-12).
  EXPECT_NEAR(Wf[2], Wf[1], 1e-9 * Wf[1]);
  // b/a = 2: the FEM (N = 8) within 5 % of the BEM (S = 20), the compare tolerance; measured
  // +1.9 % (steady cycle) and +3.3 % (first cycle), and +1.3 % against S = 40, where the
  // combined error bars are 3.8 % (README, Fretting).
  EXPECT_NEAR(Wf[1] / Wb[1], 1.0, 0.05) << Wf[1] << " vs " << Wb[1];
  EXPECT_NEAR(Wf[0] / Wb[0], 1.0, 0.05) << Wf[0] << " vs " << Wb[0];
  // The first cycle undoes the indentation's locked-in edge slip: it dissipates more.
  EXPECT_GT(Wf[0], 1.2 * Wf[1]);
  EXPECT_GT(Wb[0], 1.2 * Wb[1]);
}
