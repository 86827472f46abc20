// The FEM's friction and load history (fem/history.cc): Cattaneo–Mindlin in the half-plane
// limit, the Coulomb law and complementarity on every converged step, equilibrium, vanishing
// adhesive shear on thick strips, the frictionless limit of the friction path, the
// increment-size study, cutback/no-convergence behaviour, and agreement with the BEM's
// stick-zone boundaries, and the Cholesky condensation against its one-solve-per-force
// definition.
#include "bem/bem.h"
#include "compare/app/run_bem.h"
#include "compare/app/run_fem.h"
#include "compare/app/scene.h"
#include "fem/fem.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace stripcheck;

namespace
{
  constexpr double R = 1000, mu = 1, b = 1, nu = 0.3;

  // The load whose Hertz half-width is b / b_over_aH.
  double load_for_b_over_aH(double b_over_aH)
  {
    const double aH = b / b_over_aH;
    return M_PI * mu * aH * aH / (4 * (1 - nu) * R);
  }

  fem::Problem problem(fem::Regime regime, double P)
  {
    fem::Problem p;
    p.regime               = regime;
    p.strip                = {mu, nu};
    p.roller               = p.strip;
    p.roller_radius        = R;
    p.strip_semi_thickness = b;
    p.normal_load          = P;
    return p;
  }

  // The trapezoid rule's own worst error on a semi-elliptic pressure sampled at n nodes inside
  // the contact: the largest |T - 1| of p = (2/pi) sqrt(1 - x^2) on |x| < 1 (unit load)
  // over every spacing and offset of a uniform node grid leaving exactly n nodes inside. The
  // nodes either side of the contact carry p = 0, so the sqrt caps at the edges, cut by the
  // chords, make most of the error, of order (h/a)^1.5: 0.034 at n = 9, 0.0058 at n = 31. Derived, so it
  // bounds the check's quadrature for a correct pressure on any mesh (a coefficient measured
  // on one mesh, 0.6 n^-1.5, was exceeded by 1.6 % at step 5 when the strip's layers changed).
  double trapezoid_worst_case(unsigned int n)
  {
    double worst = 0;
    for (int ih = 0; ih <= 64; ++ih)
      {
        const double h = 2.0 / (n + 1) + ih / 64.0 * (2.0 / std::max(1u, n - 1) - 2.0 / (n + 1));
        for (int is = 0; is < 64; ++is)
          {
            const double x0 = -1.0 - h + is / 64.0 * h; // the first node, outside the contact
            unsigned int inside = 0;
            double       T = 0, prev = 0;
            for (double x = x0; x <= 1.0 + h; x += h)
              {
                const double px = std::abs(x) < 1 ? 2 / M_PI * std::sqrt(1 - x * x) : 0.0;
                inside += std::abs(x) < 1;
                T += 0.5 * (prev + px) * h;
                prev = px;
              }
            if (inside == n)
              worst = std::max(worst, std::abs(T - 1.0));
          }
      }
    return worst;
  }

  // Stick zone [x1, x2] (model x, scene length) by the half-way rule, full or half model.
  std::pair<double, double> stick_zone(const fem::Result &r)
  {
    double x1 = 1e300, x2 = -1e300;
    const auto &n = r.nodes;
    for (std::size_t i = 0; i < n.size(); ++i)
      if (n[i].state == fem::NodeState::stick)
        {
          const double lo = i == 0 ? n[i].x : 0.5 * (n[i].x + n[i - 1].x);
          const double hi = i + 1 == n.size() ? n[i].x : 0.5 * (n[i].x + n[i + 1].x);
          x1 = std::min(x1, lo);
          x2 = std::max(x2, hi);
        }
    if (!r.full_model)
      x1 = -x2;
    return {x1, x2};
  }
} // namespace

// Thick strip (b/a_H = 100): the contact is Hertzian and the Mindlin stick zone is Cattaneo's
// |x| < c, c/a = sqrt(1 - Q/(fP)), with q/(f p_H) = sqrt(1 - x^2/a^2) - (c/a) sqrt(1 - x^2/c^2)
// inside it and q = f p outside. Expected error: the stick boundary is a node-to-node
// transition, so about one node spacing h/k (0.0625 a at N = 8, k = 2); the strip's own
// coupling shifts the zone by about +0.025 a at b/a = 20 (seen in the BEM at S = 20..80), less here.
TEST(FemFriction, CattaneoMindlinThickStripHeavy)
{
  // q shape: mean absolute deviation from Cattaneo over the contact, in f p_H.
  auto deviation = [](const fem::Result &r, double f, double c, double centre) {
    const double a = r.contact_half_width, pH = r.hertz_peak_pressure;
    double       dev = 0;
    int          n   = 0;
    for (const auto &nd : r.nodes)
      {
        const double x = nd.x - centre;
        if (std::abs(x) >= a)
          continue;
        double q = std::sqrt(1 - x * x / (a * a));
        if (std::abs(x) < c)
          q -= (c / a) * std::sqrt(1 - x * x / (c * c));
        dev += std::abs(nd.shear / (f * pH) - q);
        ++n;
      }
    return dev / n;
  };
  for (double ratio : {0.3, 0.5, 0.8})
    {
      std::vector<double> dev;
      for (double N : {8.0, 16.0})
        {
          fem::Problem p = problem(fem::Regime::mindlin, load_for_b_over_aH(100));
          p.friction_coefficient          = 0.2;
          p.tangential_load_ratio         = ratio;
          p.elements_per_hertz_half_width = N;
          const fem::Result r = fem::solve(p);
          const double a = r.contact_half_width, spacing = r.h / 2;
          const auto [x1, x2] = stick_zone(r);
          const double c = std::sqrt(1 - ratio) * a;
          EXPECT_NEAR(0.5 * (x2 - x1), c, spacing) << "Q/fP = " << ratio << ", N = " << N;
          EXPECT_NEAR(0.5 * (x2 + x1), 0.0, 0.025 * a + spacing) << "Q/fP = " << ratio << ", N = " << N;
          dev.push_back(deviation(r, p.friction_coefficient, c, 0.5 * (x1 + x2)));
        }
      // Bound, not rate: the deviation does not fall monotonically (measured with the strip end
      // held: 0.0104 at N = 8, 0.0133 at
      // N = 16 for Q/fP = 0.3) because the stick boundary jumps from node to node; at
      // b/a_H = 20 it stalls near 0.031 for every N (the shear locked in during the
      // frictional indentation, about 0.5/B p_H, which Cattaneo does not have), so the test
      // sits at b/a_H = 100 where that residual is 5 times smaller.
      for (double d : dev)
        EXPECT_LT(d, 0.03) << "Q/fP = " << ratio << ": deviation " << dev[0] << " (N = 8), " << dev[1] << " (N = 16)";
    }
}

// Every converged step of a frictional and a Mindlin run satisfies the Coulomb law and
// lambda_n >= 0 at every pair and slips along its traction (lambda_t du_rel <= 0 for the
// roller), to round-off; and, independently of the solved system's own rows, the recovered
// tractions integrated by the trapezoid rule carry the applied loads P and Q, within the
// trapezoid rule's own error at the sqrt edges, on every step whose contact spans at least
// 8 nodes.
TEST(FemFriction, CoulombComplementarityEquilibriumEveryStep)
{
  for (auto regime : {fem::Regime::frictional, fem::Regime::mindlin})
    {
      fem::Problem p = problem(regime, load_for_b_over_aH(0.6 / 0.866));
      p.friction_coefficient  = 0.2;
      p.tangential_load_ratio = 0.5;
      p.load_increments       = 20;
      p.tangential_increments = 10;
      const fem::Result r = fem::solve(p);
      ASSERT_GE(r.steps.size(), 20u);
      const double f = p.friction_coefficient;
      for (std::size_t k = 0; k < r.steps.size(); ++k)
        {
          const auto &s = r.steps[k];
          double      Ip = 0, Iq = 0;
          unsigned    n_active = 0;
          for (std::size_t i = 0; i + 1 < s.nodes.size(); ++i)
            {
              const double dx = s.nodes[i + 1].x - s.nodes[i].x;
              Ip += 0.5 * (s.nodes[i].pressure + s.nodes[i + 1].pressure) * dx;
              Iq += 0.5 * (s.nodes[i].shear + s.nodes[i + 1].shear) * dx;
            }
          for (const auto &nd : s.nodes)
            n_active += nd.active;
          if (!r.full_model)
            {
              Ip *= 2; // the half model's x >= 0; q is odd
              n_active = 2 * n_active - 1;
            }
          if (n_active >= 8)
            {
              // Within the trapezoid rule's own worst error over the sqrt edges for n closed
              // nodes (trapezoid_worst_case); the recovered pressures are what is checked.
              const double tol = trapezoid_worst_case(n_active);
              EXPECT_NEAR(Ip / s.normal_load, 1.0, tol) << "step " << s.index << ", " << n_active << " nodes";
              if (r.full_model)
                {
                  // q also has a kink at each stick/slip boundary: twice the bound.
                  EXPECT_NEAR((Iq - s.tangential_load) / (f * s.normal_load), 0.0, 2 * tol) << "step " << s.index;
                }
            }
          for (std::size_t i = 0; i < s.nodes.size(); ++i)
            {
              const auto &nd = s.nodes[i];
              EXPECT_LE(std::abs(nd.tangential_force), f * nd.normal_force * (1 + 1e-10) + 1e-14 * s.normal_load);
              EXPECT_GE(nd.normal_force, -1e-14 * s.normal_load);
              if (nd.state == fem::NodeState::slip && k > 0)
                {
                  EXPECT_LE(nd.tangential_force * (nd.slip - r.steps[k - 1].nodes[i].slip),
                            1e-12 * s.normal_load * r.hertz_half_width)
                    << "step " << s.index << " x = " << nd.x;
                }
            }
        }
      EXPECT_EQ(r.n_cutbacks, 0u);
    }
}

// Thick strip, full stick: no coupling between the identical bodies in the half-plane limit,
// so the adhesive shear vanishes like the strip effect, about 1/(b/a) (the BEM's max |q|/p_H
// falls from 0.05 at b/a = 2 towards 0 as b/a grows).
TEST(FemFriction, AdhesiveShearVanishesOnThickStrips)
{
  double previous = 1;
  for (double B : {2.0, 10.0, 50.0})
    {
      fem::Problem p = problem(fem::Regime::adhesive, load_for_b_over_aH(B));
      const fem::Result r = fem::solve(p);
      double qmax = 0;
      for (const auto &nd : r.nodes)
        qmax = std::max(qmax, std::abs(nd.shear) / r.hertz_peak_pressure);
      EXPECT_LT(qmax, previous) << "b/a_H = " << B;
      previous = qmax;
      if (B >= 10)
        {
          EXPECT_LT(qmax, 0.5 / B) << "b/a_H = " << B;
        }
      for (const auto &nd : r.nodes)
        if (nd.active)
          {
            EXPECT_EQ(nd.state, fem::NodeState::stick);
          }
    }
}

// f = 0 on the friction path is the frictionless problem of the calibrated path: same a,
// p_max and pressures (the same discrete problem, solved by condensation instead).
TEST(FemFriction, FrictionlessLimitOfTheFrictionPath)
{
  const double P  = load_for_b_over_aH(1.0 / 0.92);
  fem::Problem p0 = problem(fem::Regime::frictionless, P);
  fem::Problem p1 = problem(fem::Regime::frictional, P);
  p1.friction_coefficient = 0.0;
  p1.load_increments      = 5;
  const fem::Result r0 = fem::solve(p0), r1 = fem::solve(p1);
  EXPECT_NEAR(r1.contact_half_width / r0.contact_half_width, 1.0, 1e-8);
  EXPECT_NEAR(r1.pmax / r0.pmax, 1.0, 1e-8);
  for (const auto &n1 : r1.nodes)
    for (const auto &n0 : r0.nodes)
      if (std::abs(n0.x - n1.x) < 1e-9 * r0.h)
        {
          EXPECT_NEAR(n1.pressure, n0.pressure, 1e-8 * r0.pmax) << "x = " << n1.x;
          EXPECT_NEAR(n1.shear, 0.0, 1e-12 * r0.pmax);
        }
  // Sliding at f = 0 is frictionless too (full model, both edges).
  fem::Problem p2 = problem(fem::Regime::sliding, P);
  p2.friction_coefficient = 0.0;
  const fem::Result r2 = fem::solve(p2);
  EXPECT_NEAR(r2.contact_half_width / r0.contact_half_width, 1.0, 1e-6);
  EXPECT_NEAR(r2.eccentricity / r0.contact_half_width, 0.0, 1e-9);
}

// Sliding: every closed pair slips in +x with lambda_t = -f lambda_n exactly, and the roller
// axis sits behind the contact centre (e < 0, towards -x: the strip is dragged in +x), small
// at b/a_H = 20 (|e/a| < 0.01; the BEM's asymptote -0.1921 f/B = -0.0029 is compared with the
// FEM's extrapolated e/a, with error bars, by compare: test_compare.cc).
TEST(FemFriction, SlidingSlipsEverywhereAndShiftsTheAxisBack)
{
  const double P  = load_for_b_over_aH(20);
  fem::Problem p  = problem(fem::Regime::sliding, P);
  p.friction_coefficient = 0.3;
  const fem::Result r = fem::solve(p);
  const double E = r.eccentricity / r.contact_half_width;
  EXPECT_LT(E, 0.0);
  EXPECT_GT(E, -0.01);
  unsigned int n_active = 0;
  for (const auto &nd : r.nodes)
    if (nd.active)
      {
        ++n_active;
        EXPECT_EQ(nd.state, fem::NodeState::slip);
        EXPECT_NEAR(nd.tangential_force, -0.3 * nd.normal_force, 1e-12 * P);
      }
  EXPECT_GT(n_active, 10u);
}

// Increment-size study (frictional, f = 0.2, b/a = 0.6): the shear profile converges as the
// normal-load steps are refined (a newly closed pair sticks with the relative displacement
// of the step before, an O(step) error), and the stick boundary stays within one node.
TEST(FemFriction, IncrementRefinementConverges)
{
  std::vector<std::vector<double>> q;
  std::vector<double>              c;
  double                           h = 0, pH = 1;
  for (unsigned n : {10u, 20u, 40u, 80u})
    {
      fem::Problem p = problem(fem::Regime::frictional, load_for_b_over_aH(0.6 / 0.866));
      p.friction_coefficient = 0.2;
      p.load_increments      = n;
      const fem::Result r    = fem::solve(p);
      std::vector<double> s;
      for (const auto &nd : r.nodes)
        s.push_back(nd.shear);
      q.push_back(s);
      c.push_back(stick_zone(r).second);
      h  = r.h;
      pH = r.hertz_peak_pressure;
    }
  std::vector<double> d;
  for (std::size_t k = 1; k < q.size(); ++k)
    {
      double m = 0;
      for (std::size_t i = 0; i < q[k].size(); ++i)
        m = std::max(m, std::abs(q[k][i] - q[k - 1][i]) / pH);
      d.push_back(m);
    }
  for (std::size_t k = 1; k < d.size(); ++k)
    EXPECT_LT(d[k], d[k - 1]) << "max |dq|/p_H between increment levels: " << d[0] << ", " << d[1] << ", " << d[2];
  EXPECT_LT(d.back(), 0.01);
  EXPECT_LE(std::abs(c[3] - c[2]), h / 2 + 1e-12);
}

// A step that cannot converge in its iterations is cut back and retried from the last
// converged state; with no cutbacks allowed the run stops with a typed error.
TEST(FemFriction, CutbackThenTypedError)
{
  fem::Problem p = problem(fem::Regime::frictional, load_for_b_over_aH(0.7));
  p.friction_coefficient = 0.2;
  p.load_increments      = 2;
  p.max_iterations       = 3;
  const fem::Result r = fem::solve(p);
  EXPECT_GT(r.n_cutbacks, 0u);
  EXPECT_GT(r.steps.size(), 2u);
  EXPECT_NEAR(r.steps.back().normal_load, p.normal_load, 1e-12 * p.normal_load);
  for (const auto &s : r.steps)
    EXPECT_LT(s.coulomb_violation, 1e-10);
  p.max_cutbacks = 0;
  try
    {
      fem::solve(p);
      FAIL() << "expected NoConvergence";
    }
  catch (const fem::NoConvergence &e)
    {
      EXPECT_NE(std::string(e.what()).find("cutbacks"), std::string::npos) << e.what();
      EXPECT_GE(e.n_iterations, 1u);
    }
}

// FEM against BEM: stick-zone boundaries of the paper's frictional (f = 0.2, b/a = 0.6) and
// Mindlin (b/a = 1, f = 0.2, Q/fP = 0.5) cases and full stick for adhesive (b/a = 0.343).
// Tolerance: each solver places a boundary half-way between nodes, so each is within half
// its node spacing of its own converged boundary (BEM a/S, FEM h/k), plus the BEM's 1/S
// jitter of one node (formulation note 8): 0.5/S + 1/S + 0.5 h/(k a).
TEST(FemFriction, StickBoundariesAgreeWithBem)
{
  const std::string dir = std::string(STRIPCHECK_SOURCE_DIR) + "/compare/scenes/";
  for (const std::string scene : {"frictional-f02-b06", "mindlin-b1-q05", "adhesive-b0343"})
    {
      const unsigned S = 40;
      const app::Scene s = app::read_scene(dir + scene + ".prm", {"bem/elements per half-width=" + std::to_string(S)});
      const auto       B = app::run_bem(s);
      const auto       F = app::run_fem_at(s, B.normal_load);
      ASSERT_EQ(B.stick_zones.size(), 1u) << scene;
      ASSERT_EQ(F.profile.stick_zones.size(), 1u) << scene;
      double h_fem = 0;
      for (const auto &[k, v] : F.profile.extra_numbers)
        if (k == "element_size_over_aH")
          h_fem = v / F.profile.a_over_aH / s.fem_element_order;
      const double tol = 1.5 / S + 0.5 * h_fem;
      const double scale = F.profile.contact_half_width / B.contact_half_width;
      EXPECT_NEAR(F.profile.stick_zones[0].first * scale, B.stick_zones[0].first, tol) << scene;
      EXPECT_NEAR(F.profile.stick_zones[0].second * scale, B.stick_zones[0].second, tol) << scene;
    }
}

// The penalty method (normal and tangential springs) approaches the augmented Lagrangian as
// the factors grow: the shear difference falls about like 1/factor (the penetration and the
// elastic stick slip are lambda/k), and the stick zone is the same within one node.
TEST(FemFriction, PenaltyApproachesAugmentedLagrangian)
{
  fem::Problem p = problem(fem::Regime::frictional, load_for_b_over_aH(0.6 / 0.866));
  p.friction_coefficient = 0.2;
  p.load_increments      = 20;
  const fem::Result al   = fem::solve(p);
  std::vector<double> d;
  for (double factor : {1e2, 1e3, 1e4})
    {
      fem::Problem q             = p;
      q.method                   = fem::ContactMethod::penalty;
      q.penalty_factor           = factor;
      q.tangential_penalty_factor = factor;
      const fem::Result r        = fem::solve(q);
      double m = 0;
      for (std::size_t i = 0; i < r.nodes.size(); ++i)
        m = std::max(m, std::abs(r.nodes[i].shear - al.nodes[i].shear) / al.hertz_peak_pressure);
      d.push_back(m);
      EXPECT_LT(r.max_coulomb_violation, 1e-10);
      EXPECT_NEAR(stick_zone(r).second, stick_zone(al).second, al.h / 2 + 1e-12) << "factor " << factor;
    }
  EXPECT_LT(d[1], 0.5 * d[0]) << d[0] << ", " << d[1] << ", " << d[2];
  EXPECT_LT(d[2], 0.5 * d[1]) << d[0] << ", " << d[1] << ", " << d[2];
}

// The condensation from the Cholesky factor's trailing block (direct solver: (K^{-1})_cc =
// (L_cc L_cc^T)^{-1}, fem/schur.cc) against its definition, one solve per unit pair force
// (amg cg: AMG-preconditioned CG to a relative residual of 1e-13 per column). Mindlin on the
// full model (normal and tangential pair forces, the rigid translations), N = 4. The two
// differ by the CG's error alone (measured: 1e-12 relative in summary.json and tractions.csv),
// so 1e-9 relative to P (forces) and to h (the edge and the stick boundaries, which must land
// on the same nodes) bounds it with room; a wrong block, sign or pair order would be O(1).
TEST(FemFriction, CholeskyCondensationMatchesColumnSolves)
{
  fem::Problem p = problem(fem::Regime::mindlin, load_for_b_over_aH(1.0));
  p.elements_per_hertz_half_width = 4;
  p.load_increments               = 10;
  p.tangential_increments         = 5;
  const fem::Result direct = fem::solve(p);
  p.linear_solver          = fem::LinearSolver::amg_cg;
  const fem::Result cg     = fem::solve(p);
  ASSERT_EQ(direct.nodes.size(), cg.nodes.size());
  ASSERT_GT(direct.n_candidate_pairs, 0u);
  const double P = p.normal_load;
  for (std::size_t i = 0; i < direct.nodes.size(); ++i)
    {
      EXPECT_EQ(direct.nodes[i].state, cg.nodes[i].state) << "node " << i;
      EXPECT_NEAR(direct.nodes[i].normal_force, cg.nodes[i].normal_force, 1e-9 * P) << "node " << i;
      EXPECT_NEAR(direct.nodes[i].tangential_force, cg.nodes[i].tangential_force, 1e-9 * P) << "node " << i;
    }
  EXPECT_NEAR(direct.contact_half_width, cg.contact_half_width, 1e-9 * direct.h);
  EXPECT_NEAR(stick_zone(direct).first, stick_zone(cg).first, 1e-9 * direct.h);
  EXPECT_NEAR(stick_zone(direct).second, stick_zone(cg).second, 1e-9 * direct.h);
}
