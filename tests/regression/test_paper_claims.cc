// The source paper's statements as regression checks, each from one incremental run (the
// way the paper's figures were made), with the tolerance the statement allows.
#include "bem/bem.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace stripcheck::bem;

namespace
{
  Solution march(Regime r, unsigned S, double B_end, double f = 0.2)
  {
    Problem p;
    p.regime = r;
    p.elements_per_half_width = S;
    p.size = {ContactSize::Kind::b_over_a, B_end};
    p.friction_coefficient = f;
    return solve(p);
  }
} // namespace

TEST(PaperClaims, AdhesiveShearLargestNearBOverA035)
{
  // "significant shear tractions at the interface which reach a maximum at b/a ~ 0.35"
  // (S = 10). "~0.35" read as +-0.05.
  const Solution s = march(Regime::adhesive, 10, 0.1);
  const auto best = std::max_element(s.steps.begin(), s.steps.end(), [](const StepRecord &a, const StepRecord &b) {
    return a.qmax_over_pH < b.qmax_over_pH;
  });
  EXPECT_NEAR(best->b_over_a, 0.35, 0.05);
}

TEST(PaperClaims, FrictionalHertzianAboveTwoSlipLargestNearZeroPointSix)
{
  // "for b/a >= 2.0 the contact is effectively Hertzian" (no slip zones), "the slip zones
  // develop, reaching a maximum proportion of the contact at about b/a = 0.6", "as b/a -> 0
  // ... the slip zone rapidly recedes" (f = 0.2, S = 20). "About 0.6" is read off a plot
  // whose nodal boundary jitters by a node (note 8): +-0.15 on a running mean over +-10 steps.
  const Solution s = march(Regime::frictional, 20, 0.05);
  const auto &st = s.steps;
  const int n = static_cast<int>(st.size()), w = 10;
  double c_min = 2, B_min = 0;
  for (int i = 0; i < n; ++i)
    {
      if (st[i].b_over_a >= 2.0)
        {
          EXPECT_EQ(st[i].stick_end, 1.0) << "slip at b/a = " << st[i].b_over_a;
        }
      if (i < w || i >= n - w)
        continue;
      double sum = 0;
      for (int k = i - w; k <= i + w; ++k)
        sum += st[k].stick_end;
      if (sum / (2 * w + 1) < c_min)
        {
          c_min = sum / (2 * w + 1);
          B_min = st[i].b_over_a;
        }
    }
  EXPECT_NEAR(B_min, 0.6, 0.15);
  EXPECT_LT(c_min, 0.6);                     // a substantial slip zone
  EXPECT_GT(st.back().stick_end, c_min + 0.3); // and it recedes again towards b/a = 0.05
}
