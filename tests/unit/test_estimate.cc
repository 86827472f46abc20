// Error bars (compare.h): Richardson extrapolation with its own error estimate, stick-zone
// errors from a coarser level, and stick boundaries located between nodes.
#include "compare/compare.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace stripcheck::compare;

namespace
{
  std::vector<std::pair<double, double>> levels(double (*v)(double), std::vector<double> hs)
  {
    std::vector<std::pair<double, double>> l;
    for (double h : hs)
      l.emplace_back(h, v(h));
    return l;
  }
} // namespace

// v = 1 + 0.3 h is extrapolated exactly; the error bar is round-off.
TEST(Richardson, FirstOrderIsExtrapolatedExactly)
{
  const auto  l = levels([](double h) { return 1.0 + 0.3 * h; }, {0.2, 0.1, 0.05});
  const auto  e = richardson(l, 1.0);
  EXPECT_NEAR(e.value, 1.0, 1e-14);
  EXPECT_EQ(e.raw, l.back().second);
  EXPECT_LE(e.error, 1e-11);
  EXPECT_TRUE(e.estimated());
}

// With a second-order remainder the error bar is 3x the true error of the extrapolation
// (the stated margin), for unequal level ratios too (the FEM's levels).
TEST(Richardson, SecondOrderRemainderIsCoveredWithTheStatedMargin)
{
  for (const std::vector<double> &hs : {std::vector<double>{0.2, 0.1, 0.05}, std::vector<double>{0.25, 0.19, 0.125}})
    {
      const auto   l     = levels([](double h) { return 2.0 - 0.5 * h + 0.7 * h * h; }, hs);
      const auto   e     = richardson(l, 1.0);
      const double truth = std::abs(e.value - 2.0);
      EXPECT_GT(truth, 1e-4);
      EXPECT_NEAR(e.error / truth, 3.0, 1e-9);
    }
}

// Order 2 (p_max at a fixed load): exact for 1 + c h^2, covered with 3x for a h^3 remainder.
TEST(Richardson, OrderTwo)
{
  auto e = richardson(levels([](double h) { return 1.0 + 4.0 * h * h; }, {0.2, 0.1, 0.05}), 2.0);
  EXPECT_NEAR(e.value, 1.0, 1e-14);
  e = richardson(levels([](double h) { return 1.0 + 4.0 * h * h + 9.0 * h * h * h; }, {0.2, 0.1, 0.05}), 2.0);
  EXPECT_NEAR(e.error / std::abs(e.value - 1.0), 3.0, 1e-9);
}

// Two levels cannot tell the extrapolation's own error: the bar is the raw value's error.
TEST(Richardson, TwoLevelsBoundTheRawError)
{
  const auto e = richardson(levels([](double h) { return 1.0 + h + h * h; }, {0.2, 0.1}), 1.0);
  EXPECT_NEAR(e.error, std::abs(e.value - e.raw), 1e-15);
  EXPECT_FALSE(richardson(levels([](double h) { return h; }, {0.1}), 1.0).estimated());
}

TEST(StickZoneErrors, HalfSpacingOrFirstOrderChange)
{
  // Fine level at h, coarse at 2h: the raw error is estimated as the change itself.
  const auto e = stick_zone_errors({{-0.5, 0.6}}, {{-0.52, 0.6001}}, 0.05, 0.1, 0.01);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NEAR(e[0].first, 0.02, 1e-12);
  EXPECT_NEAR(e[0].second, 0.01, 1e-12); // the floor
  EXPECT_TRUE(stick_zone_errors({{-0.5, 0.6}}, {{-0.5, 0.0}, {0.1, 0.6}}, 0.05, 0.1, 0.01).empty());
}

// A Cattaneo-type stick zone |x| < c with margin f p - |q| = f p* (c) sqrt(c^2 - x^2) inside
// and q = f p outside: the boundary is found between the nodes, converging as the nodes
// are refined (node-snapped it would jump by a spacing), and never outside the bracket.
TEST(StickZonesBetweenNodes, CattaneoBoundaryBetweenNodes)
{
  const double f = 0.3, c = 0.537;
  double       previous_error = 1;
  for (int S : {10, 20, 40, 80})
    {
      std::vector<double>      x, p, q;
      std::vector<std::string> st;
      for (int m = -S; m <= S; ++m)
        {
          const double xm = static_cast<double>(m) / S, pm = std::sqrt(std::max(0.0, 1 - xm * xm));
          const double margin = std::abs(xm) < c ? 0.8 * std::sqrt(c * c - xm * xm) * c : 0.0;
          x.push_back(xm);
          p.push_back(pm);
          q.push_back(f * pm - margin);
          st.push_back(std::abs(m) == S ? "slip" : std::abs(xm) < c ? "stick" : "slip");
        }
      const auto z = stick_zones_between_nodes(x, p, q, st, f);
      ASSERT_EQ(z.size(), 1u);
      const double err = std::abs(z[0].second - c);
      EXPECT_LT(err, 0.5 / S) << "S = " << S;
      EXPECT_NEAR(z[0].first, -z[0].second, 1e-12);
      EXPECT_LT(err, previous_error) << "S = " << S;
      previous_error = err;
      // Node-snapped (half-way) boundaries for comparison: the same zone, a cruder boundary.
      const auto snapped = stick_zones_from_states(x, st);
      EXPECT_LE(err, std::abs(snapped[0].second - c) + 1e-12) << "S = " << S;
    }
}

// The fitted exponent (max_exponent > 1/2): a margin m = A (c - |x|)^alpha sampled at the nodes
// gives c back to round-off for alpha in [1/2, max_exponent], wherever c falls between nodes,
// and the m^2 line (the default) misses it by a fraction of a spacing for alpha > 1/2. Outside
// the bound the exponent is held at the bound (alpha = 1.5 read with alpha = 1: inside c, not
// beyond the first slip node). The Cattaneo case (alpha = 1/2) is the same with either rule.
TEST(StickZonesBetweenNodes, FittedExponentRecoversAPowerLawBoundary)
{
  const double f = 0.2;
  auto profile = [&](int S, double c, double alpha, std::vector<double> &x, std::vector<double> &p,
                     std::vector<double> &q, std::vector<std::string> &st) {
    x.clear(), p.clear(), q.clear(), st.clear();
    for (int m = -S; m <= S; ++m)
      {
        const double xm = static_cast<double>(m) / S, pm = std::sqrt(std::max(0.0, 1 - xm * xm));
        const double margin = std::abs(xm) < c ? 0.1 * std::pow(c - std::abs(xm), alpha) : 0.0;
        x.push_back(xm);
        p.push_back(pm);
        q.push_back(-(xm > 0 ? 1 : -1) * (f * pm - margin));
        st.push_back(std::abs(m) == S ? "slip" : std::abs(xm) < c ? "stick" : "slip");
      }
  };
  std::vector<double>      x, p, q;
  std::vector<std::string> st;
  for (const double alpha : {0.5, 0.7, 1.0})
    for (const double c : {0.5371, 0.5437, 0.5492})
      {
        profile(40, c, alpha, x, p, q, st);
        const auto fitted = stick_zones_between_nodes(x, p, q, st, f, 1.0);
        ASSERT_EQ(fitted.size(), 1u);
        EXPECT_NEAR(fitted[0].second, c, 1e-9) << "alpha = " << alpha << ", c = " << c;
        EXPECT_NEAR(fitted[0].first, -c, 1e-9) << "alpha = " << alpha << ", c = " << c;
        const double sqrt_rule = stick_zones_between_nodes(x, p, q, st, f)[0].second;
        if (alpha == 0.5)
          EXPECT_NEAR(sqrt_rule, c, 1e-9);
        else
          EXPECT_LT(sqrt_rule, c - 1e-3) << "alpha = " << alpha << ", c = " << c; // the m^2 line stops short
      }
  profile(40, 0.5437, 1.5, x, p, q, st);
  const double held = stick_zones_between_nodes(x, p, q, st, f, 1.0)[0].second;
  EXPECT_LT(held, 0.5437);
  EXPECT_GE(held, 0.525); // the last stick node, x = 21/40
}

// Adhesive (f infinite) and zones ending at open nodes keep the node rule; one-node zones too.
TEST(StickZonesBetweenNodes, NodeRuleWhereThereIsNoSlipSide)
{
  const std::vector<double>      x  = {-1.2, -1.0, -0.5, 0.0, 0.5, 1.0, 1.2};
  const std::vector<double>      p  = {0, 0, 0.8, 1, 0.8, 0, 0};
  const std::vector<double>      q  = {0, 0, 0.1, 0, -0.1, 0, 0};
  const std::vector<std::string> st = {"open", "stick", "stick", "stick", "stick", "stick", "open"};
  const auto z = stick_zones_between_nodes(x, p, q, st, 0.2);
  ASSERT_EQ(z.size(), 1u);
  EXPECT_EQ(z[0].first, -1.0);
  EXPECT_EQ(z[0].second, 1.0);
  EXPECT_EQ(stick_zones_between_nodes(x, p, q, st, std::numeric_limits<double>::infinity()), z);
}

// The peak between nodes: exact for a sampled parabola wherever its vertex falls, and
// convergent for a smooth off-centre peak, where the nodal maximum's error (up to
// |p''| h^2/8) depends on where the peak falls between nodes.
TEST(PeakBetweenNodes, ParabolaVertexRecoveredAndOffCentrePeakCloserThanTheNodalMaximum)
{
  // A parabola sampled on an uneven grid: the vertex 1.3 at x = 0.37 exactly (round-off).
  const std::vector<double> x = {-1.0, -0.2, 0.3, 0.6, 1.0};
  std::vector<double>       y;
  for (double t : x)
    y.push_back(1.3 - 2.0 * (t - 0.37) * (t - 0.37));
  EXPECT_NEAR(peak_between_nodes(x, y), 1.3, 1e-14);

  // Symmetric about a node: the nodal value itself.
  EXPECT_DOUBLE_EQ(peak_between_nodes({-1, 0, 1}, {0.5, 1.0, 0.5}), 1.0);
  // The largest value at an end node, or a flat top: the nodal value.
  EXPECT_DOUBLE_EQ(peak_between_nodes({0, 1, 2}, {3.0, 2.0, 1.0}), 3.0);
  EXPECT_DOUBLE_EQ(peak_between_nodes({0, 1, 2}, {1.0, 1.0, 1.0}), 1.0);

  // A Hertz-like peak sqrt(1 - (x - 0.013)^2) on nodes m/S: the nodal maximum is off by
  // up to h^2/8, by an amount that depends on where the peak falls between nodes (8e-5,
  // 7e-5, 1.3e-7, 1.3e-7 at S = 20, 40, 80, 160); the vertex is at least 20x closer at
  // every S and within h^3 (the parabola's own interpolation error is third order).
  auto err = [](int S, bool vertex) {
    std::vector<double> xs, ys;
    for (int m = -S; m <= S; ++m)
      {
        const double t = static_cast<double>(m) / S, d = t - 0.013;
        xs.push_back(t);
        ys.push_back(std::sqrt(std::max(0.0, 1.0 - d * d)));
      }
    const double v = vertex ? peak_between_nodes(xs, ys) : *std::max_element(ys.begin(), ys.end());
    return std::abs(v - 1.0);
  };
  for (int S : {20, 40, 80, 160})
    {
      EXPECT_LT(err(S, true), 0.05 * err(S, false)) << S;
      EXPECT_LT(err(S, true), std::pow(1.0 / S, 3)) << S;
    }
}
