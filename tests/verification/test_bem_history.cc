// Verification of the BEM history regimes (adhesive, frictional, Mindlin): limits,
// invariants on every converged step, extremes, and convergence in the b/a increment and S.
#include "bem/bem.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace stripcheck::bem;

namespace
{
  Problem problem(Regime r, unsigned S, double B, double f = 0.2, double ratio = 0.0)
  {
    Problem p;
    p.regime = r;
    p.elements_per_half_width = S;
    p.size = {ContactSize::Kind::b_over_a, B};
    p.friction_coefficient = f;
    p.tangential_load_ratio = ratio;
    p.initial_b_over_a = std::max(20.0, 2.0 * B);
    return p;
  }

  double max_abs(const std::vector<double> &v)
  {
    double m = 0;
    for (double x : v)
      m = std::max(m, std::abs(x));
    return m;
  }

  // Invariants every converged step must satisfy (note 8, issue 3): the Coulomb bound at
  // every node (to round-off: 1e-9 relative, the solver's own acceptance allowance), and
  // tangential equilibrium sum q = Q = r f P.
  // The index of the first Q increment of a Mindlin run's observed steps (after the normal
  // loading, whose last step is the pre-Q state).
  std::size_t first_q_increment(const std::vector<StepView> &views)
  {
    std::size_t k0 = 0;
    while (k0 < views.size() && views[k0].load_ratio == 0.0)
      ++k0;
    return k0;
  }

  void expect_step_invariants(const StepView &v, double f)
  {
    const double pscale = max_abs(v.p);
    double sum_p = 0, sum_q = 0;
    for (std::size_t i = 0; i < v.p.size(); ++i)
      {
        sum_p += v.p[i];
        sum_q += v.q[i];
        ASSERT_LE(std::abs(v.q[i]), f * std::max(0.0, v.p[i]) * (1 + 1e-9) + 1e-12 * pscale)
          << "node " << i << " at b/a = " << v.b_over_a << " Q/fP = " << v.load_ratio;
      }
    ASSERT_NEAR(sum_q, v.load_ratio * f * sum_p, 1e-10 * sum_p) << "b/a = " << v.b_over_a;
  }
} // namespace

TEST(Adhesive, ShearVanishesAtLargeStripThickness)
{
  // Two identical half-planes do not couple (note 2.3), so q -> 0 as b/a -> inf.
  const Solution s20 = solve(problem(Regime::adhesive, 20, 20.0));
  const Solution s40 = solve(problem(Regime::adhesive, 20, 40.0));
  EXPECT_LT(s20.qmax_over_pH(), 0.01);
  EXPECT_LT(s40.qmax_over_pH(), 0.6 * s20.qmax_over_pH());
  EXPECT_NEAR(s40.a_over_aH, 1.00587, 2e-3); // Hertz with the S = 20 bias (note 5.2)
}

TEST(Adhesive, SymmetryAndSigns)
{
  // Note 7: e = 0, p even, q odd, q < 0 for x > 0 (strip pulled to the centre), U(a) < 0.
  const Solution s = solve(problem(Regime::adhesive, 10, 0.5));
  const std::size_t n = s.p_over_pH.size();
  EXPECT_NEAR(s.e_over_a, 0.0, 1e-12);
  const auto &u = s.extra_columns.at(0).second;
  for (std::size_t i = 0; i < n; ++i)
    {
      EXPECT_NEAR(s.p_over_pH[i], s.p_over_pH[n - 1 - i], 1e-10);
      EXPECT_NEAR(s.q_over_pH[i], -s.q_over_pH[n - 1 - i], 1e-10);
      if (s.x_over_a[i] > 0 && s.x_over_a[i] < 1)
        {
          EXPECT_LT(s.q_over_pH[i], 0.0);
        }
    }
  EXPECT_LT(u.back(), 0.0);
  ASSERT_EQ(s.stick_zones.size(), 1u);
  EXPECT_EQ(s.stick_zones[0].first, -1.0);
  EXPECT_EQ(s.stick_zones[0].second, 1.0);
}

TEST(Adhesive, StuckPointsKeepTheirRelativeDisplacement)
{
  // A point keeps the u_rel it had when it entered the contact: the final u(x) inside the
  // contact equals the history of the edge values u(a_k) (paper Fig. 5c). The records are
  // 1 % apart in a; quadratic interpolation of them errs by ~(0.01 x)^3 |u'''|/15 ~ 1e-7 u,
  // so 1e-6 max|u| bounds the check's own error (u is odd: x < 0 uses -u(|x|)).
  std::vector<double> edge_x, edge_u;
  Problem p = problem(Regime::adhesive, 20, 0.4);
  p.step_observer = [&](const StepView &v) {
    edge_x.push_back(v.x_over_b.back());
    edge_u.push_back(v.u_rel.back());
  };
  const Solution s = solve(p);
  const double scale = max_abs(edge_u);
  const double a_over_b = 1.0 / s.b_over_a, aH_over_b = a_over_b / s.a_over_aH;
  int n_checked = 0;
  for (std::size_t i = 0; i < s.x_over_a.size(); ++i)
    {
      const double x = std::abs(s.x_over_a[i]) * a_over_b;
      if (x <= edge_x[1] || x >= edge_x[edge_x.size() - 2])
        continue;
      std::size_t k = std::upper_bound(edge_x.begin(), edge_x.end(), x) - edge_x.begin();
      k = std::min(k, edge_x.size() - 2);
      double u_hist = 0;
      for (std::size_t a = k - 1; a <= k + 1; ++a)
        {
          double l = edge_u[a];
          for (std::size_t b = k - 1; b <= k + 1; ++b)
            if (b != a)
              l *= (x - edge_x[b]) / (edge_x[a] - edge_x[b]);
          u_hist += l;
        }
      if (s.x_over_a[i] < 0)
        u_hist = -u_hist;
      // The final state's u in the same fixed scale (undo the Hertz normalisation).
      const double u_final = s.extra_columns[0].second[i] * aH_over_b * aH_over_b;
      EXPECT_NEAR(u_final, u_hist, 1e-6 * scale) << "x/a = " << s.x_over_a[i];
      ++n_checked;
    }
  EXPECT_GE(n_checked, 30);
}

TEST(Frictional, WholeContactSticksAtLargeStripThickness)
{
  // Slip starts only where the full-stick edge value of q/p reaches f (note 8): at b/a >= 2
  // with f = 0.2 it has not (paper: "effectively Hertzian for b/a >= 2").
  Problem p = problem(Regime::frictional, 20, 2.0);
  int n_steps = 0;
  p.step_observer = [&](const StepView &v) {
    ++n_steps;
    for (auto st : v.state)
      ASSERT_EQ(st, NodeState::stick) << "b/a = " << v.b_over_a;
  };
  const Solution s = solve(p);
  EXPECT_GT(n_steps, 200);
  EXPECT_EQ(s.stick_zones[0].second, 1.0);
}

TEST(Frictional, InvariantsOnEveryStep)
{
  const double f = 0.2;
  Problem p = problem(Regime::frictional, 20, 0.3, f);
  StepView prev;
  int n_steps = 0, n_stick_checked = 0;
  p.step_observer = [&](const StepView &v) {
    expect_step_invariants(v, f);
    // Symmetric problem: the stick zone is symmetric and the slip zones carry q = -sgn(x) f p.
    const std::size_t n = v.state.size();
    for (std::size_t i = 0; i < n; ++i)
      ASSERT_EQ(v.state[i], v.state[n - 1 - i]);
    // Stick nodes inside the previous stick zone keep u_rel: compare with the previous
    // profile interpolated linearly; its own error is bounded by |second difference|/8
    // of that profile (x 1.5 for the neighbouring interval), plus round-off.
    if (n_steps++ > 0)
      {
        double c_prev = 0;
        for (std::size_t i = n / 2; i < n; ++i)
          if (prev.state[i] == NodeState::stick)
            c_prev = prev.x_over_b[i];
        const double scale = max_abs(v.u_rel);
        for (std::size_t i = 1; i + 1 < n; ++i)
          {
            const double x = v.x_over_b[i];
            if (v.state[i] != NodeState::stick || std::abs(x) >= c_prev)
              continue;
            const auto k = std::upper_bound(prev.x_over_b.begin(), prev.x_over_b.end(), x) - prev.x_over_b.begin();
            if (k < 2 || k + 1 >= static_cast<long>(n))
              continue;
            // Only where the previous profile is smooth: all four nodes stuck (u has a kink
            // at the stick/slip boundary that the second-difference bound does not see).
            bool smooth = true;
            for (long j = k - 2; j <= k + 1; ++j)
              smooth = smooth && prev.state[j] == NodeState::stick;
            if (!smooth)
              continue;
            const double t = (x - prev.x_over_b[k - 1]) / (prev.x_over_b[k] - prev.x_over_b[k - 1]);
            const double interp = (1 - t) * prev.u_rel[k - 1] + t * prev.u_rel[k];
            const double d2 = std::max(std::abs(prev.u_rel[k - 2] - 2 * prev.u_rel[k - 1] + prev.u_rel[k]),
                                       std::abs(prev.u_rel[k - 1] - 2 * prev.u_rel[k] + prev.u_rel[k + 1]));
            ASSERT_NEAR(v.u_rel[i], interp, 1.5 * d2 / 8 + 1e-10 * scale) << "b/a = " << v.b_over_a << " x/b = " << x;
            ++n_stick_checked;
          }
      }
    prev = v;
  };
  const Solution s = solve(p);
  EXPECT_GT(n_stick_checked, 1000);
  EXPECT_NEAR(s.e_over_a, 0.0, 1e-10);
}

TEST(Frictional, SlipAgainstTractionStaysRareAndFallsWithS)
{
  // Note 8: on steps where the stick zone shrinks, a few nodes just outside it may slip
  // against their traction (no nodal configuration satisfies both conditions). The march
  // sticks a slipping node once its slip would oppose its traction, so such node-steps are
  // left only where the Coulomb bound forbids the sticking: measured 1.8, 1.7, 2.4, 1.3 and
  // 0.4 % of all slipping node-steps at S = 10-160 (2026-12-22; the largest valid zone of
  // the earlier search left 17, 5.7 and 4.1 % at S = 10-40). Bound: 3 % at every S, the
  // largest measured with a margin of a quarter; and the finest at most a third of the
  // coarsest (they fall with S, though not at every doubling).
  std::vector<double> share;
  for (unsigned S : {10u, 20u, 40u, 80u, 160u})
    {
      Problem p = problem(Regime::frictional, S, 0.3);
      unsigned against = 0, slipping = 0;
      p.step_observer = [&](const StepView &v) {
        for (std::size_t k = 1; k + 1 < v.state.size(); ++k)
          slipping += v.state[k] == NodeState::slip;
      };
      const Solution s = solve(p);
      for (const auto &r : s.steps)
        against += r.n_slip_against_traction;
      ASSERT_GT(slipping, 0u) << "S = " << S;
      share.push_back(static_cast<double>(against) / slipping);
      EXPECT_LT(share.back(), 0.03) << "S = " << S;
    }
  EXPECT_LT(share.back(), share.front() / 3);
}

TEST(Frictional, SmallFrictionTendsToFrictionless)
{
  // q = -sgn(x) f p almost everywhere, so a/a_H and p_max/p_H differ from frictionless by
  // O(f) (measured 7.7e-5 relative at f = 0.001, 7.7e-4 at f = 0.01).
  Problem fp;
  fp.size = {ContactSize::Kind::b_over_a, 0.5};
  const Solution ref = solve(fp);
  double prev = 1.0;
  for (double f : {0.01, 0.001})
    {
      const Solution s = solve(problem(Regime::frictional, 20, 0.5, f));
      const double d = std::abs(s.a_over_aH / ref.a_over_aH - 1);
      EXPECT_LT(d, 0.1 * f);
      EXPECT_LT(d, 0.2 * prev);
      prev = d;
      EXPECT_LE(s.max_q_over_p(), f * (1 + 1e-9));
    }
}

TEST(Frictional, LargeFrictionIsAdhesive)
{
  // max q/p in full stick is ~0.33 (paper: 0.328 at S = 10), so f = 2 never slips.
  const Solution a = solve(problem(Regime::adhesive, 20, 0.5));
  const Solution f = solve(problem(Regime::frictional, 20, 0.5, 2.0));
  EXPECT_NEAR(f.a_over_aH, a.a_over_aH, 1e-12);
  for (std::size_t i = 0; i < a.q_over_pH.size(); ++i)
    EXPECT_NEAR(f.q_over_pH[i], a.q_over_pH[i], 1e-12);
}

TEST(History, ThinStripsWithoutBreakdown)
{
  // Down to b/a = 0.05: finite, with a/a_H between the thin limit and Hertz. Adhesive at
  // b/a = 0.05 is still visibly above 1/sqrt(2) (note 7: the edge layer keeps q/p ~ 0.3).
  for (Regime r : {Regime::adhesive, Regime::frictional})
    {
      const Solution s = solve(problem(r, 20, 0.05));
      EXPECT_GT(s.a_over_aH, 1 / std::sqrt(2.0));
      EXPECT_LT(s.a_over_aH, 0.75);
      EXPECT_LT(s.pmax_over_pH(), std::sqrt(2.0) * 1.02);
      EXPECT_GT(s.pmax_over_pH(), 1.35);
    }
}

TEST(History, ConvergesAsTheIncrementShrinks)
{
  // Adhesive, b/a = 0.343, S = 10: successive changes of max q/p as the step halves
  // (0.04 .. 0.0025) shrink by a factor >= 4 (second order or better; measured 9, 5, 6).
  double v[5];
  int i = 0;
  for (double step : {0.04, 0.02, 0.01, 0.005, 0.0025})
    {
      Problem p = problem(Regime::adhesive, 10, 0.343);
      p.b_over_a_step = step;
      v[i++] = solve(p).max_q_over_p();
    }
  for (int k = 0; k + 2 < 5; ++k)
    EXPECT_GT(std::abs(v[k] - v[k + 1]) / std::abs(v[k + 1] - v[k + 2]), 3.5) << "k = " << k;
  EXPECT_LT(std::abs(v[3] - v[4]), 1e-7);
}

TEST(History, ConvergesAsSDoubles)
{
  // a/a_H is first order in 1/S as for frictionless (note 5.2): differences halve.
  double A[4];
  int i = 0;
  for (unsigned S : {10u, 20u, 40u, 80u})
    A[i++] = solve(problem(Regime::adhesive, S, 0.5)).a_over_aH;
  for (int k = 0; k + 2 < 4; ++k)
    EXPECT_NEAR((A[k] - A[k + 1]) / (A[k + 1] - A[k + 2]), 2.0, 0.2);
}

TEST(Mindlin, CattaneoStickZoneAtLargeStripThickness)
{
  // b/a = 100: frictional indentation is full stick and the strip is a half-plane, so the
  // Mindlin stick zone is Cattaneo's |x| < c, c/a = sqrt(1 - Q/(fP)). Tolerance: the nodal
  // rule places each boundary half-way between nodes (+-0.5/S), plus 0.2 % for the strip
  // at b/a = 100. (At b/a = 20 the strip's coupling shifts the zone by +0.025 a, the same at
  // S = 20, 40, 80: a real effect, not a discretisation one.)
  const unsigned S = 40;
  for (double r : {0.3, 0.5, 0.75, 0.9, 0.95})
    {
      const Solution s = solve(problem(Regime::mindlin, S, 100.0, 0.2, r));
      const auto [x1, x2] = s.stick_zones.at(0);
      EXPECT_NEAR((x2 - x1) / 2, std::sqrt(1 - r), 0.5 / S + 0.002) << "Q/fP = " << r;
      EXPECT_NEAR((x2 + x1) / 2, 0.0, 0.5 / S + 1e-12) << "Q/fP = " << r;
    }
}

TEST(Mindlin, InvariantsOnEveryIncrement)
{
  const double f = 0.2;
  Problem p = problem(Regime::mindlin, 20, 1.0, f, 0.8);
  std::vector<StepView> views;
  p.step_observer = [&](const StepView &v) { views.push_back(v); };
  const Solution s = solve(p);
  const std::size_t k0 = first_q_increment(views);
  ASSERT_GT(k0, 0u);
  ASSERT_EQ(views.size() - k0, 40u); // 0.8 / 0.02
  const StepView &pre = views[k0 - 1];
  int prev_n_stick = 1 << 30;
  for (std::size_t k = k0; k < views.size(); ++k)
    {
      const StepView &v = views[k];
      expect_step_invariants(v, f);
      // Nodes are fixed; stick nodes keep u_rel = U_m0 + delta_t (u_rel here is net of delta_t).
      const double scale = max_abs(pre.u_rel);
      int n_stick = 0;
      for (std::size_t i = 1; i + 1 < v.state.size(); ++i)
        if (v.state[i] == NodeState::stick)
          {
            ++n_stick;
            EXPECT_NEAR(v.u_rel[i], pre.u_rel[i], 1e-10 * scale);
          }
      EXPECT_LE(n_stick, prev_n_stick); // the stick zone only recedes
      prev_n_stick = n_stick;
    }
  EXPECT_GT(s.steps.back().stick_end, s.steps.back().stick_start);
}

TEST(Mindlin, RatioNearOneShrinksTheStickZoneWithoutBreakdown)
{
  double prev_width = 2.0;
  for (double r : {0.9, 0.95, 0.99})
    {
      const Solution s = solve(problem(Regime::mindlin, 20, 1.0, 0.2, r));
      const double w = s.stick_zones[0].second - s.stick_zones[0].first;
      EXPECT_LT(w, prev_width);
      EXPECT_GT(w, 0.0);
      prev_width = w;
    }
  EXPECT_LT(prev_width, 0.2);
  EXPECT_THROW(solve(problem(Regime::mindlin, 20, 1.0, 0.2, 1.0)), InvalidArgument);
}

// MindlinContact::moving (the default of the front end's scenes): the contact moves over the
// material as e shifts, a stuck point is a material point.
TEST(MindlinMoving, CattaneoStickZoneAtLargeStripThickness)
{
  // As for the fixed contact above: at b/a = 100 e is 2e-4 a, so the two readings coincide
  // and the stick zone is Cattaneo's, c/a = sqrt(1 - Q/(fP)). The boundaries are located
  // between nodes (sub_node_boundary, from the nodal f p - |q|): within half a node spacing
  // as the nodal rule above (S = 40: largest miss 0.47/S, at Q/fP = 0.9), plus the strip's
  // 0.2 %.
  const unsigned S = 40;
  for (double r : {0.3, 0.5, 0.75, 0.9})
    {
      Problem p         = problem(Regime::mindlin, S, 100.0, 0.2, r);
      p.mindlin_contact = MindlinContact::moving;
      const Solution s  = solve(p);
      const auto [x1, x2] = s.stick_zones.at(0);
      EXPECT_NEAR(x1, -std::sqrt(1 - r), 0.5 / S + 0.002) << "Q/fP = " << r;
      EXPECT_NEAR(x2, std::sqrt(1 - r), 0.5 / S + 0.002) << "Q/fP = " << r;
    }
}

TEST(MindlinMoving, InvariantsOnEveryIncrementAndTheFrettingFirstLeg)
{
  const double f = 0.2;
  Problem p         = problem(Regime::mindlin, 20, 1.0, f, 0.8);
  p.mindlin_contact = MindlinContact::moving;
  std::vector<StepView> views;
  p.step_observer = [&](const StepView &v) { views.push_back(v); };
  const Solution    s  = solve(p);
  const std::size_t k0 = first_q_increment(views);
  ASSERT_EQ(views.size() - k0, 40u); // 0.8 / 0.02
  for (std::size_t k = k0; k < views.size(); ++k)
    expect_step_invariants(views[k], f);
  // Every slip node slips along its traction on every step (the increment re-sticks any that
  // would slip back).
  for (const StepRecord &r : s.steps)
    if (r.load_ratio > 0)
      {
        EXPECT_EQ(r.n_slip_against_traction, 0u) << "Q/fP = " << r.load_ratio;
      }
  EXPECT_GT(s.stick_zones.at(0).second, s.stick_zones.at(0).first);
  // The fretting regime's first leg is the same loading (issue 13: its legs move the contact
  // over the material; W* checked against Mindlin-Deresiewicz and the FEM): at Q*/(fP) = 0.8
  // its step is this run's last, to round-off (the same increments and solves).
  Problem pr  = problem(Regime::fretting, 20, 1.0, f, 0.8);
  pr.n_cycles = 1;
  const Solution fr = solve(pr);
  const StepRecord *leg = nullptr;
  for (const StepRecord &r : fr.steps)
    if (r.cycle == 0 && std::abs(r.load_ratio - 0.8) < 1e-12)
      leg = &r;
  ASSERT_NE(leg, nullptr);
  const StepRecord &m = s.steps.back();
  EXPECT_NEAR(m.a_over_aH, leg->a_over_aH, 1e-12);
  EXPECT_NEAR(m.pmax_over_pH, leg->pmax_over_pH, 1e-10);
  EXPECT_NEAR(m.qmax_over_pH, leg->qmax_over_pH, 1e-10);
  EXPECT_NEAR(m.stick_start, leg->stick_start, 1e-10);
  EXPECT_NEAR(m.stick_end, leg->stick_end, 1e-10);
  EXPECT_NEAR(m.tangential_shift, leg->tangential_shift, 1e-10 * std::abs(leg->tangential_shift));
}

// The moving contact's stick rows change K's e column every increment; the reused
// factorisation takes that column as a free column (bem/reused_factorisation.h), so the
// tangential increments cost the fixed contact's factorisations, not one per increment (33
// against 10 at S = 160 before, 2026-12-21). A count, not a time: the same problem at the
// front end's automatic b/a step, both readings.
TEST(MindlinMoving, TheIncrementsReuseTheFactorisationAsTheFixedContactDoes)
{
  auto n_factorisations = [](MindlinContact contact, unsigned S) {
    Problem p         = problem(Regime::mindlin, S, 1.0, 0.2, 0.5);
    p.initial_b_over_a = 20.0;
    p.b_over_a_step   = 0.04;
    p.mindlin_contact = contact;
    return solve(p).extra("n_factorisations", -1.0);
  };
  for (unsigned S : {40u, 80u})
    {
      const double moving = n_factorisations(MindlinContact::moving, S);
      const double fixed  = n_factorisations(MindlinContact::fixed, S);
      ASSERT_GT(fixed, 0.0);
      ASSERT_GT(moving, 0.0);
      // Two more than the fixed contact's at most: a re-stick or a longer run of slipped rows
      // may outgrow a reference once more (measured 10 and 10 at S = 40 and 160).
      EXPECT_LE(moving, fixed + 2) << "S = " << S;
    }
}
