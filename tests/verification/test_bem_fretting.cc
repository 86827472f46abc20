// Verification of the BEM fretting regime (issue 13): the half-plane limit against the 2D
// Mindlin-Deresiewicz energy per cycle (compare::mindlin_deresiewicz_line_energy), its
// second-order convergence in 1/S, the Coulomb bound, slip directions and energy balance on
// every step, the two ways of the energy, the repeat from the second cycle, the stick zones
// at the turning points, and bad input.
#include "bem/bem.h"
#include "compare/compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

using namespace stripcheck::bem;

namespace
{
  Problem fretting(unsigned S, double B, double r, unsigned cycles = 2)
  {
    Problem p;
    p.regime = Regime::fretting;
    p.elements_per_half_width = S;
    p.size = {ContactSize::Kind::b_over_a, B};
    p.friction_coefficient = 0.2;
    p.tangential_load_ratio = r;
    p.n_cycles = cycles;
    p.initial_b_over_a = std::max(20.0, 2.0 * B);
    return p;
  }
  double number(const Solution &s, const std::string &key)
  {
    for (const auto &[k, v] : s.extra_numbers)
      if (k == key)
        return v;
    ADD_FAILURE() << "no " << key;
    return 0;
  }
  std::vector<double> list(const Solution &s, const std::string &key)
  {
    for (const auto &[k, v] : s.extra_lists)
      if (k == key)
        return v;
    ADD_FAILURE() << "no " << key;
    return {};
  }
} // namespace

// b/a = 50 is the half-plane to 1e-4 of W* (measured: b/a = 200 moves W* at S = 80 by 5e-5
// relative). Errors measured against the closed form at r = 0.6, load-ratio step 0.02: S = 20
// 6.9e-3, S = 40 1.8e-3 relative (second order in 1/S; the step's own error is 2.5e-4).
TEST(Fretting, HalfPlaneEnergyMatchesMindlinDeresiewiczAndConverges)
{
  const double exact = stripcheck::compare::mindlin_deresiewicz_line_energy(0.6);
  const Solution s20 = solve(fretting(20, 50.0, 0.6));
  const Solution s40 = solve(fretting(40, 50.0, 0.6));
  const double e20 = std::abs(number(s20, "energy_per_cycle_normalised") / exact - 1);
  const double e40 = std::abs(number(s40, "energy_per_cycle_normalised") / exact - 1);
  // 0.4 %: twice the measured S = 40 error (the step error included).
  EXPECT_LT(e40, 4e-3) << "W* = " << number(s40, "energy_per_cycle_normalised") << " exact " << exact;
  // Second order: the error falls by about 4 per halving of 1/S (measured 3.7); at least 2.5.
  EXPECT_LT(e40, e20 / 2.5) << "S = 20: " << e20 << ", S = 40: " << e40;
  // The two ways agree (the loop area of Q against the shift equals the slip work): to 1e-5
  // relative in the half-plane limit. Not to round-off: the contact moves over the material
  // as e changes (bem/history.cc, u_at_material), and the history is carried to the moved
  // nodes by a linearised shift, whose error leaves the normal load a little work per cycle
  // (measured 2.8e-6 of W at b/a = 50, S = 40; 1e-12 when the contact was held on its
  // material points, the paper's reading, which the FEM does not share).
  EXPECT_NEAR(number(s40, "energy_per_cycle_loop_normalised"), number(s40, "energy_per_cycle_normalised"),
              1e-5 * exact);
}

TEST(Fretting, CoulombBoundSlipDirectionAndEnergyBalanceOnEveryStep)
{
  for (double B : {50.0, 1.0})
    {
      Problem p = fretting(20, B, 0.5);
      double  worst = 0;
      p.step_observer = [&](const StepView &v) {
        double pmax = 0;
        for (double x : v.p)
          pmax = std::max(pmax, x);
        for (std::size_t i = 0; i < v.p.size(); ++i)
          worst = std::max(worst, (std::abs(v.q[i]) - 0.2 * std::max(0.0, v.p[i])) / pmax);
      };
      const Solution s = solve(p);
      // Coulomb bound to round-off (the solver accepts 1e-9 relative).
      EXPECT_LT(worst, 1e-9) << "b/a = " << B;
      EXPECT_EQ(number(s, "n_slip_against_traction_total"), 0.0) << "b/a = " << B;
      const double W = number(s, "energy_per_cycle_normalised");
      for (const auto &r : s.steps)
        {
          // Dissipation never negative (slip increments agree with q's sign); the balance
          // external work = stored-energy change + dissipation holds to the linearised
          // material shift of the moving contact (u_at_material), second order in the step's
          // change of e: measured at most 2.7e-8 W (b/a = 50) and 4.7e-5 W (b/a = 1) a step at
          // S = 20, r = 0.5; bounds 4x those (round-off, 1e-10 W, when the contact stays on its
          // material points).
          const double bound = (B > 10 ? 1e-7 : 2e-4) * W;
          EXPECT_GE(r.dissipation, -1e-12 * W) << "b/a = " << B << " Q/fP = " << r.load_ratio;
          EXPECT_LT(r.balance_residual, bound) << "b/a = " << B << " Q/fP = " << r.load_ratio;
        }
      EXPECT_LT(number(s, "energy_balance_residual_max_normalised"), (B > 10 ? 1e-7 : 2e-4) * W);
    }
}

TEST(Fretting, LoopRepeatsFromTheSecondCycleAndStickZonesMatchCattaneo)
{
  const Solution s = solve(fretting(20, 50.0, 0.5, 3));
  const auto     W = list(s, "energy_per_cycle_by_cycle");
  ASSERT_EQ(W.size(), 3u);
  // From the second cycle on the loop repeats: to 3e-5 (measured 7e-6 at b/a = 50, S = 20;
  // the linearised material shift of the moving contact drifts a little each cycle, as the
  // balance below; round-off when the contact stays on its material points).
  EXPECT_NEAR(W[2], W[1], 3e-5 * W[1]);
  // In the half-plane the first cycle is already the steady loop (Masing), up to the edge
  // slip locked in by the indentation (measured 4.8e-4 relative at b/a = 50, S = 20, r = 0.5).
  EXPECT_NEAR(W[0], W[1], 2e-3 * W[1]);
  // Stick zones at the turning points: Cattaneo's |x| < c = a sqrt(1 - r) = 0.7071 a, to the
  // S = 20 resolution (sub-node boundaries; 0.01 a, a fifth of the node spacing).
  const double c = std::sqrt(0.5);
  EXPECT_NEAR(number(s, "stick_at_plus_Q_start"), -c, 0.01);
  EXPECT_NEAR(number(s, "stick_at_plus_Q_end"), c, 0.01);
  EXPECT_NEAR(number(s, "stick_at_minus_Q_start"), -c, 0.01);
  EXPECT_NEAR(number(s, "stick_at_minus_Q_end"), c, 0.01);
  // Every reverse-slip zone starts at zero width: the first step after each reversal keeps a
  // stick zone reaching to within one node spacing of both edges.
  for (std::size_t i = 1; i < s.steps.size(); ++i)
    if (s.steps[i].slip_direction != s.steps[i - 1].slip_direction && s.steps[i - 1].slip_direction != 0)
      {
        EXPECT_LT(s.steps[i].stick_start, -1.0 + 1.0 / 20) << "step " << i;
        EXPECT_GT(s.steps[i].stick_end, 1.0 - 1.0 / 20) << "step " << i;
      }
}

TEST(Fretting, BadInputIsRefusedWithTheRule)
{
  Problem p = fretting(10, 50.0, 0.5, 0);
  try
    {
      solve(p);
      FAIL() << "cycles = 0 accepted";
    }
  catch (const InvalidArgument &e)
    {
      EXPECT_NE(std::string(e.what()).find("cycles = 0"), std::string::npos) << e.what();
    }
  p = fretting(10, 50.0, 0.0);
  EXPECT_THROW(solve(p), InvalidArgument);
  p = fretting(10, 50.0, 1.0);
  EXPECT_THROW(solve(p), InvalidArgument);
}
