// The finite-element model (fem/): patch test, Hertz limit and convergence, equilibrium,
// penalty against augmented Lagrangian, agreement with the BEM, near-incompressibility, the
// domain-size study, the edge-offset table, and the command line for --solver fem / mesh.
#include "bem/bem.h"
#include "fem/fem.h"
#include "scratch.h"

#include <gtest/gtest.h>

#include <tuple>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>
#include <sys/wait.h>

namespace fs = std::filesystem;
using namespace stripcheck;

namespace
{
  constexpr double R = 1000, mu = 1, b = 1;

  // BEM reference at b/a: Richardson extrapolation 2 A(640) - A(320) (first order in 1/S).
  struct Reference
  {
    double a_over_aH, pmax_over_pH;
  };
  Reference bem_reference(double b_over_a)
  {
    static std::map<double, Reference> cache;
    const auto it = cache.find(b_over_a);
    if (it != cache.end())
      return it->second;
    auto at = [&](unsigned S) {
      bem::Problem p;
      p.elements_per_half_width = S;
      p.size                    = {bem::ContactSize::Kind::b_over_a, b_over_a};
      return bem::solve(p);
    };
    const auto s1 = at(320), s2 = at(640);
    const Reference r{2 * s2.a_over_aH - s1.a_over_aH, 2 * s2.pmax_over_pH() - s1.pmax_over_pH()};
    cache[b_over_a] = r;
    return r;
  }

  // The load that gives b/a (with b = 1) according to the reference.
  double load_for(double b_over_a, double nu = 0.3)
  {
    const double aH = (b / b_over_a) / bem_reference(b_over_a).a_over_aH;
    return M_PI * mu * aH * aH / (4 * (1 - nu) * R);
  }

  fem::Problem problem(double P, double nu = 0.3)
  {
    fem::Problem p;
    p.strip                = {mu, nu};
    p.roller               = p.strip;
    p.roller_radius        = R;
    p.strip_semi_thickness = b;
    p.normal_load          = P;
    return p;
  }

  double A(const fem::Result &r) { return r.contact_half_width / r.hertz_half_width; }
  double Pm(const fem::Result &r) { return r.pmax / r.hertz_peak_pressure; }
} // namespace

// A flat block pressed uniformly on the strip: the exact contact pressure is uniform and the
// exact displacements are linear, so every node must carry p = P/(2L) to round-off.
TEST(FemPatch, UniformPressureTransmittedExactly)
{
  for (unsigned int order : {1u, 2u, 3u})
    for (auto method : {fem::ContactMethod::augmented_lagrangian, fem::ContactMethod::penalty})
      {
        fem::Problem p = problem(1e-3);
        p.loading       = fem::Problem::Loading::uniform_pressure;
        p.element_order = order;
        p.method        = method;
        p.elements_per_hertz_half_width = 4;
        const fem::Result r = fem::solve(p);
        const double      pu = p.normal_load / (2 * r.roller_size);
        ASSERT_GT(r.nodes.size(), 10u);
        for (const auto &n : r.nodes)
          {
            ASSERT_TRUE(n.active) << "x = " << n.x;
            EXPECT_NEAR(n.pressure / pu, 1.0, 1e-9) << "order " << order << " x = " << n.x;
          }
        EXPECT_NEAR(r.contact_force / p.normal_load, 1.0, 1e-10);
      }
}

// Hertz: at b/a = 20 (1 - a/a_H = 3e-4 from the strip) the raw a/a_H at the default N = 8 is
// within 1 % (measured +0.89 %: the first-order edge offset, no correction) and p_max/p_H
// within 1e-3 (measured 3.9e-4; 2.5x margin for the BEM reference's own 1e-6 and round-off).
TEST(FemHertz, DefaultResolution)
{
  const Reference   ref = bem_reference(20);
  const fem::Result r   = fem::solve(problem(load_for(20)));
  EXPECT_NEAR(A(r) / ref.a_over_aH, 1.0, 0.01);
  EXPECT_GT(A(r), ref.a_over_aH); // the discrete edge lies outside the true one
  EXPECT_NEAR(Pm(r) / ref.pmax_over_pH, 1.0, 1e-3);
}

TEST(FemHertz, ConvergesWithRefinement)
{
  const Reference ref = bem_reference(20);
  double          prev_a = 0, prev_p = 0;
  for (double N : {4.0, 8.0, 16.0})
    {
      fem::Problem p = problem(load_for(20));
      p.elements_per_hertz_half_width = N;
      const fem::Result r  = fem::solve(p);
      const double      ea = std::abs(A(r) / ref.a_over_aH - 1), ep = std::abs(Pm(r) / ref.pmax_over_pH - 1);
      std::cout << "N = " << N << ": |err a/a_H| = " << ea << ", |err p_max/p_H| = " << ep << "\n";
      // Measured: a/a_H errors 0.0184, 0.0089, 0.0044 (ratios 2.06, 2.04: first order, the raw
      // edge); p_max/p_H 1.2e-3, 3.9e-4, 1.0e-4 (ratios 3.1, 3.7: about second order).
      if (prev_a > 0)
        {
          EXPECT_GT(prev_a / ea, 1.7) << "a/a_H: first order, N = " << N;
          EXPECT_LT(prev_a / ea, 2.4) << "a/a_H: first order, no faster (nothing corrects the edge), N = " << N;
          EXPECT_GT(prev_p / ep, 2.5) << "p_max/p_H: better than first order, N = " << N;
        }
      prev_a = ea;
      prev_p = ep;
    }
}

// Equilibrium, independently of the solved system's rows (whose force balance holds by
// construction): the recovered nodal pressures integrated by the trapezoid rule carry the
// applied P, within the rule's own error at the sqrt edges (0.6 n^-1.5 for n closed nodes,
// as in FemFriction.CoulombComplementarityEquilibriumEveryStep).
TEST(FemEquilibrium, RecoveredPressureCarriesTheLoad)
{
  for (double ba : {0.5, 3.0})
    for (auto method : {fem::ContactMethod::augmented_lagrangian, fem::ContactMethod::penalty})
      {
        fem::Problem p = problem(load_for(ba));
        p.method        = method;
        const fem::Result r = fem::solve(p);
        double   I = 0;
        unsigned n = 0;
        for (std::size_t i = 0; i + 1 < r.nodes.size(); ++i)
          I += (r.nodes[i].pressure + r.nodes[i + 1].pressure) * (r.nodes[i + 1].x - r.nodes[i].x); // 2 x half
        for (const auto &nd : r.nodes)
          n += nd.active;
        n = 2 * n - 1;
        EXPECT_NEAR(I / p.normal_load, 1.0, 0.6 * std::pow(static_cast<double>(n), -1.5)) << "b/a " << ba;
      }
}

// The penalty solution approaches the augmented-Lagrangian one as the penalty grows, and its
// penetration falls like 1/penalty; the augmented Lagrangian does not penetrate.
TEST(FemPenalty, ConvergesToAugmentedLagrangian)
{
  const double      P  = load_for(1);
  const fem::Result al = fem::solve(problem(P));
  EXPECT_LT(al.max_penetration / al.hertz_half_width, 1e-10);
  double prev_d = 1, prev_pen = 1;
  for (double f : {1.0, 10.0, 100.0, 1000.0})
    {
      fem::Problem p   = problem(P);
      p.method         = fem::ContactMethod::penalty;
      p.penalty_factor = f;
      const fem::Result r = fem::solve(p);
      const double d = std::abs(Pm(r) - Pm(al)) + std::abs(A(r) - A(al));
      const double pen = r.max_penetration / r.hertz_half_width;
      std::cout << "penalty factor " << f << ": |diff| = " << d << ", penetration/a_H = " << pen << "\n";
      EXPECT_GT(pen, 0.0);
      EXPECT_LT(d, prev_d);
      EXPECT_LT(pen, prev_pen / 5);
      prev_d = d;
      prev_pen = pen;
    }
  EXPECT_LT(prev_d, 2e-4); // measured 8.1e-5 at factor 1000 (the difference falls like 1/factor)
}

// FEM against the BEM at finite thickness, table-free: the finite element's own edge lies
// outside the true one by an O(h) fraction of an element (+0.84 to +1.9 % at N = 8 for b/a
// 3 .. 0.5, measured 2026-12), so the raw a/a_H is above the BEM's and within 2.5 %; p_max/p_H
// is not edge-limited (measured within 0.1 %; 1 % asserted as the FEM's documented accuracy
// at N = 8). The extrapolated values and their error bars are tested in test_estimates.cc.
TEST(FemVsBem, RawEdgeLiesOutsideByAFirstOrderOffset)
{
  for (double ba : {0.5, 1.0, 3.0})
    {
      const Reference   ref = bem_reference(ba);
      const fem::Result r   = fem::solve(problem(load_for(ba)));
      std::cout << "b/a = " << ba << ": a/a_H " << A(r) << " (BEM " << ref.a_over_aH << "), p_max/p_H " << Pm(r)
                << " (BEM " << ref.pmax_over_pH << ")\n";
      EXPECT_GT(A(r) / ref.a_over_aH, 1.0) << "b/a " << ba;
      EXPECT_LT(A(r) / ref.a_over_aH, 1.025) << "b/a " << ba;
      EXPECT_NEAR(Pm(r) / ref.pmax_over_pH, 1.0, 2e-3) << "b/a " << ba; // measured 3.3e-4 .. 8.4e-4
    }
}

// Nearly incompressible (nu = 0.49, the FEM's limit): quadratic elements do not lock yet.
TEST(FemVsBem, NearlyIncompressible)
{
  const Reference   ref = bem_reference(1);
  const fem::Result r   = fem::solve(problem(load_for(1, 0.49), 0.49));
  // Measured (b/a_H = 0.923, N = 8): raw a/a_H +0.65 % (the edge offset), p_max/p_H +0.19 %.
  EXPECT_NEAR(A(r) / ref.a_over_aH, 1.0, 0.01);
  EXPECT_NEAR(Pm(r) / ref.pmax_over_pH, 1.0, 5e-3);
}

// Domain-size study: doubling the strip length factor or the roller size factor, or refining
// the grading, changes a/a_H and p_max/p_H by less than 1e-5.
TEST(FemDomain, DoublingEachSizeChangesLessThanATenthPercent)
{
  for (double ba : {0.5, 3.0})
    {
      const double      P    = load_for(ba);
      const fem::Result base = fem::solve(problem(P));
      for (int which = 0; which < 3; ++which)
        {
          fem::Problem p = problem(P);
          if (which == 0)
            p.strip_length_factor *= 2;
          else if (which == 1)
            p.roller_size_factor *= 2;
          else
            p.grading_ratio = 1 + (p.grading_ratio - 1) / 2;
          const fem::Result r = fem::solve(p);
          const double da = std::abs(A(r) / A(base) - 1), dp = std::abs(Pm(r) / Pm(base) - 1);
          std::cout << "b/a " << ba << (which == 0 ? " strip x2" : which == 1 ? " roller x2" : " grading /2")
                    << ": d(a/a_H) = " << da << ", d(p_max/p_H) = " << dp << "\n";
          EXPECT_LT(da, 1e-5); // measured <= 2.3e-6 (roller x2, 16 -> 32 a_H: the default was 16 until 2026-12-22), 1.5e-6 (grading /2), 3e-13 (strip x2)
          EXPECT_LT(dp, 1e-5); // measured <= 2.6e-6
        }
    }
}

// Bad fem input is an exception naming the field, its value and the rule.
TEST(FemInput, RejectsBadProblem)
{
  fem::Problem p = problem(1e-3);
  p.element_order = 7;
  try
    {
      fem::StripRollerModel m(p);
      FAIL() << "no exception";
    }
  catch (const fem::InvalidArgument &e)
    {
      EXPECT_NE(std::string(e.what()).find("element order"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("7"), std::string::npos) << e.what();
    }
  p               = problem(1e-3);
  p.grading_ratio = 3;
  EXPECT_THROW(fem::StripRollerModel m(p), fem::InvalidArgument);
  p             = problem(-1);
  EXPECT_THROW(fem::StripRollerModel m(p), fem::InvalidArgument);
}

TEST(FemNoConvergence, TypedErrorWithDiagnostics)
{
  fem::Problem p   = problem(load_for(1));
  p.max_iterations = 1;
  try
    {
      fem::solve(p);
      FAIL() << "no exception";
    }
  catch (const fem::NoConvergence &e)
    {
      EXPECT_EQ(e.n_iterations, 1u);
      EXPECT_GT(e.n_active + e.n_open, 0u);
    }
}

// ---------------------------------------------------------------- command line
namespace
{
  struct RunResult
  {
    int         exit_code;
    std::string out, err;
  };
  std::string slurp(const fs::path &p)
  {
    std::ifstream     f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  }
  fs::path scratch(const std::string &name) { return stripcheck::testing::scratch("fem/" + name); }
  RunResult run(const std::string &args)
  {
    const fs::path    o = scratch("stdout.txt"), e = scratch("stderr.txt");
    const std::string cmd = std::string(STRIPCHECK_EXE) + " " + args + " >" + o.string() + " 2>" + e.string();
    const int         status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(o), slurp(e)};
  }
  const std::string scene = std::string(STRIPCHECK_SOURCE_DIR) + "/compare/scenes/default.prm";
} // namespace

TEST(FemCli, BadFemEntriesExitTwo)
{
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
    {"fem/element order=7", "fem/element order", "1 <= order <= 4"},
    {"fem/elements per hertz half-width=0.5", "fem/elements per hertz half-width", "1 <= N <= 1000"},
    {"fem/grading ratio=3", "fem/grading ratio", "1 < q <= 2"},
    {"fem/roller size factor=1", "fem/roller size factor", ">= 2"},
    {"fem/penalty factor=-1", "fem/penalty factor", "> 0"},
    {"fem/tolerance=2", "fem/tolerance", "0 < tol < 1"},
    {"fem/max iterations=0", "fem/max iterations", "1 <= n <= 10000"},
    {"fem/contact method=lagrange", "contact method", "lagrange"},
    {"fem/linear solver=gmres", "linear solver", "gmres"},
    {"fem/load increments=-1", "fem/load increments", "0 (automatic) <= n <= 100000"},
    {"fem/tangential increments=0", "fem/tangential increments", "1 <= n <= 100000"},
    {"fem/max cutbacks=31", "fem/max cutbacks", "0 <= n <= 30"},
    {"fem/tangential penalty factor=0", "fem/tangential penalty factor", "> 0"}};
  for (const auto &[set, entry, rule] : cases)
    {
      const fs::path out = scratch("rejected");
      fs::remove_all(out);
      const RunResult r = run("solve " + scene + " --solver fem --out " + out.string() + " --set \"" + set + "\"");
      EXPECT_EQ(r.exit_code, 2) << set << "\n" << r.err;
      EXPECT_NE(r.err.find(entry), std::string::npos) << r.err;
      EXPECT_NE(r.err.find(rule), std::string::npos) << r.err;
      EXPECT_FALSE(fs::exists(out)) << set;
    }
}

TEST(FemCli, NoConvergenceExitThreeWritesNothing)
{
  const fs::path out = scratch("noconv");
  fs::remove_all(out);
  const RunResult r = run("solve " + scene + " --solver fem --out " + out.string() + " --set \"fem/max iterations=1\"");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("iterations"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(FemCli, SolveWritesTheContract)
{
  const fs::path out = scratch("solve");
  fs::remove_all(out);
  const RunResult r = run("solve " + scene + " --solver fem --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char *f : {"summary.json", "tractions.csv", "parameters.prm", "fields.vtu", "fields.pvd"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string json = slurp(out / "summary.json");
  for (const char *k : {"\"solver\": \"fem\"", "\"n_dofs\"", "\"n_cells\"", "\"nonlinear_iterations\"",
                        "\"max_penetration_over_aH\"", "\"a_over_aH\"", "\"pmax_over_pH\""})
    EXPECT_NE(json.find(k), std::string::npos) << k << "\n" << json;
  const std::string csv = slurp(out / "tractions.csv");
  EXPECT_EQ(csv.rfind("x_over_a,p_over_pH,q_over_pH,state", 0), 0u) << csv.substr(0, 80);
  EXPECT_NE(csv.find(",slip"), std::string::npos);
  EXPECT_NE(csv.find(",open"), std::string::npos);
  const std::string vtu = slurp(out / "fields.vtu");
  for (const char *field : {"displacement", "stress_xx", "von_mises", "contact_state", "contact_pressure"})
    EXPECT_NE(vtu.find(field), std::string::npos) << field;
}

TEST(FemCli, MeshCommandWritesVtu)
{
  const fs::path out = scratch("mesh");
  fs::remove_all(out);
  const RunResult r = run("mesh " + scene + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "mesh.vtu"));
  EXPECT_NE(r.out.find("cells"), std::string::npos) << r.out;
}
