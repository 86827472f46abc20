// Verification of the frictionless and sliding BEM against independent truths: Hertz,
// the thin-strip limit, the pure half-plane triangle scheme (note 5.2), symmetry,
// equilibrium, the large-b/a eccentricity asymptote (note 6) and convergence in S.
#include "bem/bem.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace stripcheck::bem;

namespace
{
  Solution frictionless(unsigned S, double B)
  {
    return solve_frictionless_or_sliding(InfluenceTable(S, B), 0.0);
  }
  Solution sliding(unsigned S, double B, double f)
  {
    return solve_frictionless_or_sliding(InfluenceTable(S, B), f);
  }
  // Richardson extrapolation for an O(1/S) error (note 5.2).
  double richardson(double x_S, double x_2S) { return 2.0 * x_2S - x_S; }
} // namespace

TEST(HertzLimit, ThickStripIsHertzianAtS160)
{
  // b/a = 1000: the strip correction to a/a_H is 0.13/B^2 ~ 1e-7; the triangle scheme's own
  // O(1/S) bias is 0.115/S = 7e-4 at S = 160, so 1e-3 is met at S = 160 (not at S = 80).
  const Solution s = frictionless(160, 1000.0);
  EXPECT_NEAR(s.a_over_aH, 1.0, 1e-3);
  EXPECT_NEAR(s.pmax_over_pH(), 1.0, 1e-3);
}

TEST(HertzLimit, PureHalfPlaneTriangleSchemeMatchesNoteTable)
{
  // Note 5.2: two half-planes, A(S) tabulated to 5 decimals (abs tolerance: half a unit of
  // the last printed digit plus round-off).
  const double table_A[] = {1.02497, 1.01197, 1.00587, 1.00290, 1.00145};
  const double table_p[] = {1.00548, 1.00131, 1.00032, 1.00008, 1.00002};
  unsigned int S = 5;
  for (int i = 0; i < 5; ++i, S *= 2)
    {
      const Solution s = frictionless(S, 1e6);
      EXPECT_NEAR(s.a_over_aH, table_A[i], 5e-6 + 1e-12) << "S = " << S;
      EXPECT_NEAR(s.pmax_over_pH(), table_p[i], 5e-6 + 1e-12) << "S = " << S;
    }
}

TEST(HertzLimit, AsymptoteInOneOverBSquared)
{
  // Note 10.1: 1 - A ~ kappa/(32 B^2) = 0.1303/B^2 for large B (converged values).
  // Between B = 10 and 20 the next term is O(B^-3)~1e-4 relative; allow 10 % of the deficit.
  for (double B : {10.0, 20.0})
    {
      const double A = richardson(frictionless(160, B).a_over_aH, frictionless(320, B).a_over_aH);
      const double predicted = 0.1303 / (B * B);
      EXPECT_NEAR(1.0 - A, predicted, 0.1 * predicted) << "B = " << B;
    }
}

TEST(ThinLimit, TrendTowardsTwoCylinderHertz)
{
  // B -> 0: A -> 1/sqrt(2), p_max/p_H -> sqrt(2) (note 10.2), slowly (like B ln(1/B)).
  // Converged values (Richardson from S = 40, 80).
  const double Bs[] = {1.0, 0.3, 0.1, 0.05, 0.02, 0.01};
  double prev_dA = 1.0, prev_dp = 1.0, dA_005 = 0.0;
  for (double B : Bs)
    {
      const Solution s40 = frictionless(40, B), s80 = frictionless(80, B);
      const double A = richardson(s40.a_over_aH, s80.a_over_aH);
      const double p = richardson(s40.pmax_over_pH(), s80.pmax_over_pH());
      const double dA = A - 1.0 / std::sqrt(2.0), dp = std::sqrt(2.0) - p;
      EXPECT_GT(dA, 0.0) << "B = " << B;
      EXPECT_LT(dA, prev_dA) << "B = " << B;
      EXPECT_GT(dp, 0.0) << "B = " << B;
      EXPECT_LT(dp, prev_dp) << "B = " << B;
      prev_dA = dA;
      prev_dp = dp;
      if (B == 0.05)
        {
          dA_005 = dA;
          // "At B = 0.05, A is still about 0.03 above 1/sqrt(2)" (note 10.2).
          EXPECT_NEAR(dA, 0.03, 0.005);
        }
      if (B == 0.01)
        {
          // B ln(1/B) predicts dA(0.01)/dA(0.05) = 0.307; allow the slowly varying
          // prefactor +-30 %.
          EXPECT_NEAR(dA / dA_005, 0.307, 0.1);
          EXPECT_LT(dA, 0.01);
          EXPECT_LT(dp, 0.01);
        }
    }
}

TEST(Symmetry, FrictionlessIsEvenWithZeroEccentricity)
{
  for (double B : {0.05, 1.0, 20.0})
    {
      const Solution s = frictionless(20, B);
      EXPECT_NEAR(s.e_over_a, 0.0, 1e-12) << "B = " << B;
      const std::size_t n = s.p_over_pH.size();
      for (std::size_t i = 0; i < n; ++i)
        EXPECT_NEAR(s.p_over_pH[i], s.p_over_pH[n - 1 - i], 1e-12) << "B = " << B;
      EXPECT_DOUBLE_EQ(s.p_over_pH.front(), 0.0);
      EXPECT_DOUBLE_EQ(s.p_over_pH.back(), 0.0);
    }
}

// The contact pressure is compressive at every node over thicknesses and friction (the
// solver imposes equilibrium, not the sign: this is a property of the solution).
TEST(Sliding, PressureIsCompressiveEverywhere)
{
  for (double B : {0.05, 0.5, 5.0})
    for (double f : {0.0, 0.3, 2.0})
      {
        const Solution s = sliding(20, B, f);
        for (double p : s.p_over_pH)
          EXPECT_GE(p, 0.0) << "B = " << B << " f = " << f;
      }
}

TEST(Sliding, ReversingFrictionMirrorsTheSolution)
{
  const Solution a = sliding(20, 0.5, 0.3), b = sliding(20, 0.5, -0.3);
  EXPECT_NEAR(a.e_over_a, -b.e_over_a, 1e-12);
  EXPECT_NEAR(a.a_over_aH, b.a_over_aH, 1e-12);
  const std::size_t n = a.p_over_pH.size();
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_NEAR(a.p_over_pH[i], b.p_over_pH[n - 1 - i], 1e-12);
}

TEST(Sliding, LargeStripEccentricityAsymptote)
{
  // Note 6: E ~ -sig_c f/(8B) = -0.1921 f/B to first order in 1/B; at B = 20 the next order
  // is ~1/B = 5 % relative, at B = 40 ~2.5 %.
  const double f = 0.3;
  for (double B : {20.0, 40.0})
    {
      const double E = richardson(sliding(40, B, f).e_over_a, sliding(80, B, f).e_over_a);
      const double predicted = -0.1921 * f / B;
      EXPECT_NEAR(E, predicted, 2.0 / B * std::abs(predicted)) << "B = " << B;
    }
}

TEST(Sliding, ContactSizeChangesOnlyAtSecondOrderInF)
{
  // A(f) - A(0) is even in f (mirror symmetry), so it is O(f^2): doubling f quadruples it.
  const double A0 = frictionless(20, 0.5).a_over_aH;
  const double d1 = sliding(20, 0.5, 0.1).a_over_aH - A0;
  const double d2 = sliding(20, 0.5, 0.2).a_over_aH - A0;
  EXPECT_NEAR(d2 / d1, 4.0, 0.1);
}

TEST(Convergence, ContactSizeIsFirstOrderInOneOverS)
{
  // Note 5.2: A = A_inf + c/S + O(1/S^2): successive differences halve as S doubles.
  for (double B : {0.3, 1.0, 5.0})
    {
      double A[5];
      unsigned S = 10;
      for (int i = 0; i < 5; ++i, S *= 2)
        A[i] = frictionless(S, B).a_over_aH;
      for (int i = 1; i < 4; ++i)
        {
          const double ratio = (A[i - 1] - A[i]) / (A[i] - A[i + 1]);
          EXPECT_NEAR(ratio, 2.0, 0.15) << "B = " << B << " S = " << 10 * (1 << i);
        }
    }
}

TEST(Convergence, PeakPressureOrders)
{
  // Half-plane limit: the nodal peak converges at second order (note 5.2: ratio 4).
  {
    double p[4];
    unsigned S = 10;
    for (int i = 0; i < 4; ++i, S *= 2)
      p[i] = frictionless(S, 1e6).pmax_over_pH() - 1.0;
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(p[i] / p[i + 1], 4.0, 0.2);
  }
  // Finite strip: the O(1/S) bias in a shifts the effective b/a, so p_max picks up a first-
  // order term c (dp_max/dln B)/S, small at B = 1 and masked by the O(1/S^2) term below
  // S ~ 80; from S = 80 on the differences halve.
  double p[4];
  unsigned S = 80;
  for (int i = 0; i < 4; ++i, S *= 2)
    p[i] = frictionless(S, 1.0).pmax_over_pH();
  for (int i = 1; i < 3; ++i)
    EXPECT_NEAR((p[i - 1] - p[i]) / (p[i] - p[i + 1]), 2.0, 0.3);
}

TEST(Load, PrescribedLoadReproducesTheSize)
{
  // b/a_H prescribed (a secant iteration on b/a) equals the direct solve at the b/a it finds.
  for (double b_over_aH : {0.02, 0.4, 3.0, 500.0})
    {
      Problem p;
      p.size = {ContactSize::Kind::b_over_hertz_half_width, b_over_aH};
      const Solution s = solve(p);
      EXPECT_GE(s.n_size_iterations, 2u);
      EXPECT_LE(s.n_size_iterations, 8u); // secant: superlinear from the Hertz guess
      const Solution direct = frictionless(20, s.b_over_a);
      EXPECT_NEAR(direct.a_over_aH, s.a_over_aH, 1e-12);
    }
}

TEST(Load, PrescribedLoadSettlesAtRoundOffOnFineGrids)
{
  // At S = 640 the solve's round-off in ln A (about 1e-12) can exceed the iteration's aim of
  // 1e-13, and the secant wanders there: this sliding load (met by chance in a sweep) failed
  // at S = 640 with "did not settle" after 60 iterations at 9.5e-13 until a stagnated
  // iteration kept its best iterate (at most 1e-10; 2026-12-22).
  for (unsigned int S : {160u, 320u, 640u}) // the run and its error-bar levels
    {
      Problem p;
      p.regime                  = Regime::sliding;
      p.friction_coefficient    = 0.3;
      p.elements_per_half_width = S;
      p.size                    = {ContactSize::Kind::b_over_hertz_half_width, 0.5147429362695509};
      const Solution s = solve(p);
      EXPECT_LE(s.size_residual, 1e-10) << S;
      EXPECT_LE(s.n_size_iterations, 60u) << S;
      // The b/a it found gives that load: the direct solve there has the same a/a_H.
      Problem d = p;
      d.size    = {ContactSize::Kind::b_over_a, s.b_over_a};
      EXPECT_NEAR(solve(d).a_over_aH * s.b_over_a, 0.5147429362695509, 1e-10 * 0.5147429362695509) << S;
    }
}

TEST(Hertz, RelationsSatisfyTheHertzEquations)
{
  // Note 4: 2(1-nu) p0/(mu a) = 1/R and P = pi a p0 / 2, for arbitrary inputs.
  for (double nu : {0.0, 0.3, 0.499})
    for (double P : {1e-3, 2.5})
      {
        const double R = 7.0, mu = 3.0;
        const double a = hertz_half_width(P, R, mu, nu), p0 = hertz_peak_pressure(P, a);
        EXPECT_NEAR(2.0 * (1.0 - nu) * p0 / (mu * a), 1.0 / R, 1e-14);
        EXPECT_NEAR(M_PI * a * p0 / 2.0, P, 1e-14 * P);
      }
}
