// The comparator's metrics on synthetic profiles with known discrepancies.
#include "compare/compare.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace stripcheck::compare;

namespace
{
  // A Hertz-like profile p = p0 sqrt(1 - (x/a)^2) on n nodes, with a/a_H = A.
  TractionProfile hertz(double A, double p0, unsigned n, double q_factor = 0.0)
  {
    TractionProfile t;
    t.a_over_aH = A;
    for (unsigned i = 0; i < n; ++i)
      {
        const double x = -1.0 + 2.0 * i / (n - 1);
        t.x_over_a.push_back(x);
        t.p_over_pH.push_back(p0 * std::sqrt(std::max(0.0, 1 - x * x)));
        t.q_over_pH.push_back(q_factor * x * t.p_over_pH.back());
        t.state.push_back("slip");
      }
    return t;
  }
} // namespace

TEST(Metrics, IdenticalProfilesHaveNoDiscrepancy)
{
  const TractionProfile a = hertz(1.0, 1.0, 41, 0.2);
  for (bool shear : {false, true})
    {
      const TractionDiscrepancy d = traction_discrepancy(a, a, shear);
      EXPECT_EQ(d.l2, 0.0);
      EXPECT_EQ(d.linf, 0.0);
    }
}

TEST(Metrics, ScaledProfile)
{
  // p2 = 1.01 p1 on the same nodes: the interpolant is linear in the data, so the
  // difference is 0.01 p1 everywhere: Linf = 0.01 max p = 0.01 and L2 = 0.01 RMS(p), with
  // RMS of sqrt(1 - x^2) over [-1, 1] = sqrt(2/3). The edge-factored interpolant reproduces
  // sqrt(1 - x^2) exactly (g = 1), so only the grid's trapezoid error remains (< 1e-7).
  const TractionProfile a = hertz(1.0, 1.0, 41), b = hertz(1.0, 1.01, 41);
  const TractionDiscrepancy d = traction_discrepancy(a, b, false, 4001);
  EXPECT_NEAR(d.linf, 0.01, 1e-12);
  EXPECT_NEAR(d.l2, 0.01 * std::sqrt(2.0 / 3.0), 1e-7);
  EXPECT_LT(d.interpolation_error, 1e-12);
}

TEST(Metrics, ShiftedContactWidth)
{
  // b is 2 % wider (a/a_H 1.02 vs 1) with the same peak: in x/a_ref its profile is
  // sqrt(1 - (x/1.02)^2). The exact L2 (per unit width 2) by a fine independent sum; the
  // interpolation of 401-node profiles must reproduce it to its stated error estimate.
  const TractionProfile a = hertz(1.0, 1.0, 401), b = hertz(1.02, 1.0, 401);
  double sum = 0;
  const int m = 2000000;
  for (int i = 0; i < m; ++i)
    {
      const double x = -1.02 + 2.04 * (i + 0.5) / m;
      const double pa = std::sqrt(std::max(0.0, 1 - x * x)), pb = std::sqrt(std::max(0.0, 1 - x * x / (1.02 * 1.02)));
      sum += (pa - pb) * (pa - pb) * 2.04 / m;
    }
  const double exact_l2 = std::sqrt(sum / 2.0);
  const TractionDiscrepancy d = traction_discrepancy(a, b, false, 8001);
  EXPECT_NEAR(d.l2, exact_l2, d.interpolation_error + 1e-4);
  EXPECT_NEAR(d.linf, std::sqrt(1 - 1 / (1.02 * 1.02)), 0.03); // at the reference's edge
  EXPECT_GT(std::abs(d.x_of_linf), 0.95);
  EXPECT_LT(d.interpolation_error, d.linf); // the interpolation resolves what it measures
}

TEST(Metrics, TruncatedProfile)
{
  // b = a for |x| < 0.8 and 0 beyond (on the same nodes): Linf = p(0.8 + one node) ~ 0.6.
  const TractionProfile a = hertz(1.0, 1.0, 101);
  TractionProfile b = a;
  for (std::size_t i = 0; i < b.x_over_a.size(); ++i)
    if (std::abs(b.x_over_a[i]) > 0.8 + 1e-12)
      b.p_over_pH[i] = 0.0;
  const TractionDiscrepancy d = traction_discrepancy(a, b, false, 4001);
  EXPECT_NEAR(d.linf, std::sqrt(1 - 0.82 * 0.82), 1e-12); // the first zeroed node, x = 0.82
  EXPECT_GT(std::abs(d.x_of_linf), 0.8);
}

TEST(Metrics, InterpolationIsMonotoneAndExactForLines)
{
  const std::vector<double> x = {0, 0.1, 0.5, 0.7, 1.0};
  const std::vector<double> line = {1, 1.2, 2.0, 2.4, 3.0};
  for (double t = 0; t <= 1.0; t += 0.01)
    EXPECT_NEAR(interpolate(x, line, t), 1 + 2 * t, 1e-12);
  const std::vector<double> step = {0, 0, 1, 1, 1};
  for (double t = 0; t <= 1.0; t += 0.01)
    {
      const double v = interpolate(x, step, t);
      EXPECT_GE(v, -1e-15);
      EXPECT_LE(v, 1 + 1e-15);
    }
  EXPECT_EQ(interpolate(x, line, -0.1), 0.0);
  EXPECT_EQ(interpolate(x, line, 1.1), 0.0);
}

TEST(Metrics, InterpolationErrorEstimateShrinksWithResolution)
{
  // A profile that is not exactly elliptic, p = sqrt(1 - x^2)(1 + 0.3 x^2 + 0.2 x): the
  // smooth factor is a polynomial; the interior cubic is third order, the linear extension
  // of the factor to the edges second order, so the estimate must fall by > 4 per doubling
  // (measured 5.6).
  double prev = 1.0;
  for (unsigned n : {21u, 41u, 81u})
    {
      TractionProfile a = hertz(1.0, 1.0, n);
      for (std::size_t i = 0; i < n; ++i)
        {
          const double x = a.x_over_a[i];
          a.p_over_pH[i] *= 1 + 0.3 * x * x + 0.2 * x;
        }
      const double e = traction_discrepancy(a, a, false).interpolation_error;
      EXPECT_LT(e, prev / 4.0);
      prev = e;
    }
  EXPECT_LT(prev, 5e-4);
}

TEST(Metrics, StickBoundaryExtraction)
{
  const std::vector<double> x = {-1, -0.5, 0, 0.5, 1};
  EXPECT_TRUE(stick_zones_from_states(x, {"slip", "slip", "slip", "slip", "slip"}).empty());
  const auto one = stick_zones_from_states(x, {"slip", "stick", "stick", "slip", "slip"});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_DOUBLE_EQ(one[0].first, -0.75);
  EXPECT_DOUBLE_EQ(one[0].second, 0.25);
  const auto full = stick_zones_from_states(x, {"stick", "stick", "stick", "stick", "stick"});
  ASSERT_EQ(full.size(), 1u);
  EXPECT_DOUBLE_EQ(full[0].first, -1);
  EXPECT_DOUBLE_EQ(full[0].second, 1);
  const auto two = stick_zones_from_states(x, {"stick", "slip", "open", "stick", "stick"});
  ASSERT_EQ(two.size(), 2u);
  EXPECT_DOUBLE_EQ(two[0].second, -0.75);
  EXPECT_DOUBLE_EQ(two[1].first, 0.25);
  // Full stick up to an open node outside the contact: the zone ends at the edge x/a = 1.
  const std::vector<double> xo = {-1.1, -0.55, 0, 0.55, 1.1};
  const auto edge = stick_zones_from_states(xo, {"open", "stick", "stick", "stick", "open"});
  ASSERT_EQ(edge.size(), 1u);
  EXPECT_DOUBLE_EQ(edge[0].first, -1);
  EXPECT_DOUBLE_EQ(edge[0].second, 1);
}
