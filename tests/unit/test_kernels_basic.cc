// Basic properties of the influence table: parity, reciprocity by construction, the strip
// being stiffer normally and more compliant tangentially than a half-plane (note 2.2).
#include "bem/bem.h"

#include <gtest/gtest.h>

using namespace stripcheck::bem;

TEST(InfluenceTable, Parity)
{
  const InfluenceTable t(10, 0.5);
  for (long j = 1; j <= 20; ++j)
    {
      EXPECT_EQ(t.kp(j), t.kp(-j));
      EXPECT_EQ(t.ku(j), t.ku(-j));
      EXPECT_EQ(t.kq(j), -t.kq(-j));
    }
  EXPECT_EQ(t.kq(0), 0.0);
}

TEST(InfluenceTable, StripStifferNormallyMoreCompliantTangentially)
{
  // Relative to the half-plane pair (2 ell), the strip correction Gp - Gp(0) > 0 means the
  // approach falls off more slowly with distance... check the sign of the corrections:
  // delta_gp > 0 (Cp > 0) and gq(j) < 0 where Cq > 0 dominates (small beta, long waves).
  const StripCorrections g = compute_strip_corrections(10, 0.2);
  for (unsigned j = 1; j <= 20; ++j)
    {
      EXPECT_GT(g.delta_gp[j], 0.0);
      EXPECT_LT(g.gq[j], 0.0);
      EXPECT_GT(g.gc[j], 0.0); // Sc > 0 and sin(2 z j beta) > 0 over the dominant range
    }
  EXPECT_EQ(g.delta_gp[0], 0.0);
  EXPECT_EQ(g.gq[0], 0.0);
  EXPECT_EQ(g.gc[0], 0.0);
}

TEST(InfluenceTable, RejectsBadArguments)
{
  EXPECT_THROW(compute_strip_corrections(10, 0.0), InvalidArgument);
  EXPECT_THROW(compute_strip_corrections(10, -1.0), InvalidArgument);
  EXPECT_THROW(compute_strip_corrections(0, 1.0), InvalidArgument);
  Problem p;
  p.elements_per_half_width = 1;
  EXPECT_THROW(solve(p), InvalidArgument);
}
