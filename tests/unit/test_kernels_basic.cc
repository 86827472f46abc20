// Basic properties of the influence table: parity and the signs of the strip corrections.
#include "bem/bem.h"

#include <gtest/gtest.h>

using namespace stripcheck::bem;

TEST(InfluenceTable, CorrectionSigns)
{
  // Cp > 0 and Sc > 0 for every beta, so delta_gp = int Cp sinc^2 2 sin^2 dbeta/beta > 0, and
  // gc > 0 where sin(2 z j beta) > 0 over the dominant range beta < ~3 (small z j). Gq has no
  // fixed sign: Cq changes sign at beta = 1.28 (note 2.2), so it is not asserted here.
  const StripCorrections g = compute_strip_corrections(10, 0.2);
  for (unsigned j = 1; j <= 20; ++j)
    {
      EXPECT_GT(g.delta_gp[j], 0.0);
      if (j <= 2)
        {
          EXPECT_GT(g.gc[j], 0.0);
        }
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
