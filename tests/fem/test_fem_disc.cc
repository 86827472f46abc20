// The disc roller (fem/roller model = disc, issue 14): the mesh, agreement with the
// half-plane roller at small a/R within the FEM's own error bars, the disc's diameter change
// against Johnson's closed form in the thick-strip limit, every regime, and the scene entry.
#include "fem/fem.h"
#include "meshes/meshes.h"

#include "stripcheck_cli.h"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>
#include <tuple>
#include <string>

using namespace stripcheck;
using namespace stripcheck::testing;

namespace
{
  constexpr double mu = 1, nu = 0.3;

  // The load whose Hertz half-width is aH on a roller of radius R.
  double load_for_aH(double aH, double R) { return M_PI * mu * aH * aH / (4 * (1 - nu) * R); }

  fem::Problem disc_problem(double R, double b, double aH, double N)
  {
    fem::Problem p;
    p.strip                         = {mu, nu};
    p.roller                        = p.strip;
    p.roller_radius                 = R;
    p.strip_semi_thickness          = b;
    p.normal_load                   = load_for_aH(aH, R);
    p.elements_per_hertz_half_width = N;
    p.roller_model                  = meshes::Roller::disc;
    return p;
  }

  double json_number(const std::string &json, const std::string &key)
  {
    std::smatch m;
    if (!std::regex_search(json, m, std::regex("\"" + key + "\": ([-+0-9.eE]+)")))
      return std::nan("");
    return std::stod(m[1]);
  }
} // namespace

// The mesh at R/a_H = 1000, N = 8: the paired rim covers the contact zone, the cells grow
// to about R/10 and no further, a few thousand cells; and the FEM pairs every strip-top node
// of the contact zone with its roller partner (order 2: 2 x 10 elements + 1 = 21 nodes in
// 0 <= x <= 1.25 a_H), so the node-to-node contact works as on the half-plane roller.
TEST(FemDisc, MeshGradesToTheFarCellSizeAndPairsTheContactZone)
{
  meshes::Spec s;
  s.roller               = meshes::Roller::disc;
  s.roller_radius        = 1000;
  s.hertz_half_width     = 1;
  s.strip_semi_thickness = 1;
  s.elements_per_hertz_half_width = 8;
  const meshes::Info info = meshes::write_vtu(s, scratch("disc-mesh.vtu").string());
  EXPECT_GE(info.contact_zone_end, 1.25);
  EXPECT_DOUBLE_EQ(info.hub_radius, 100);
  EXPECT_DOUBLE_EQ(info.roller_size, 1000);
  // The far cells: arc and radial sizes capped at max element factor R = 100, so the
  // diagonal is at most about 141 (x 1.1: the straight chords and the scaled last cells).
  EXPECT_LT(info.largest_roller_cell, 1.1 * 100 * std::sqrt(2.0));
  EXPECT_GT(info.largest_roller_cell, 100);
  EXPECT_LT(info.n_roller_cells, 5000u);
  EXPECT_EQ(info.n_cells, info.n_strip_cells + info.n_roller_cells);

  fem::Problem p = disc_problem(1000, 1, 1, 8);
  const auto   r = fem::solve(p);
  unsigned int n_zone = 0;
  for (const auto &n : r.nodes)
    n_zone += n.x <= 1.25 * r.hertz_half_width * (1 + 1e-9);
  EXPECT_EQ(n_zone, 21u);
  // Equilibrium to round-off: 1e-8, as measured 1.2e-9 here and 3.7e-9 on the default scene
  // (the half-plane roller: 8e-12): the disc's thin cells near the hub, where the rays of
  // the contact zone converge (width h r_h/R), cost the direct solve about 500x in
  // conditioning.
  EXPECT_NEAR(r.contact_force, p.normal_load, 1e-8 * p.normal_load);
  EXPECT_LT(r.max_penetration, 1e-10 * r.hertz_half_width);
}

// At a/R = 1e-3 the disc and the half-plane roller agree within the FEM's own error bars
// (solve's summary.json: a_over_aH_error, pmax_over_pH_error), on the default scene (b/a = 1)
// at N = 8. The rule: |disc - half-plane| <= the sum of the two bars (each bar bounds its own
// run's discretisation error; the half-plane idealisation's error at a/R = 1e-3 is far
// smaller, measured 1e-6 in a/a_H, `converge --study roller`).
TEST(FemDisc, AgreesWithHalfPlaneAtSmallAOverRWithinErrorBars)
{
  const std::string scene = scene_path("default");
  auto solve = [&](const std::string &model) {
    const fs::path out = scratch("disc-agree-" + model);
    fs::remove_all(out);
    const RunResult r = run("solve " + scene + " --solver fem --out " + out.string() +
                            " --set \"fem/elements per hertz half-width=8\" --set \"fem/roller model=" + model + "\"");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return slurp(out / "summary.json");
  };
  const std::string hp = solve("half-plane"), disc = solve("disc");
  for (const std::string key : {"a_over_aH", "pmax_over_pH"})
    {
      const double vh = json_number(hp, key), vd = json_number(disc, key);
      const double eh = json_number(hp, key + "_error"), ed = json_number(disc, key + "_error");
      ASSERT_TRUE(std::isfinite(vh) && std::isfinite(vd) && eh > 0 && ed > 0) << key;
      EXPECT_LE(std::abs(vd - vh), eh + ed) << key << ": disc " << vd << " +- " << ed << ", half-plane " << vh
                                             << " +- " << eh;
    }
  // The disc's own outputs are there and finite.
  EXPECT_LT(json_number(disc, "disc_diameter_change"), 0);
  EXPECT_LT(json_number(disc, "disc_hub_approach"), 0);
}

// The disc's diameter change against Johnson (Contact Mechanics, 1985, eq. 5.36): the
// approach of a cylinder's centre to its line contact under a diametral load is
// d = P (1 - nu^2)/(pi E) (2 ln(4R/a) - 1) per body (derived there, and checked here by hand,
// from the Hertz field on the axis plus the diametral disc's Flamant fields and uniform
// tension P/(pi R)). The FEM loads the disc through its hub instead; by Betti's theorem
// (hub load x diametral displacements = diametral load x hub-load displacements) the
// change of the vertical diameter under the hub load equals the centre's approach under
// the diametral load of a disc with the same rigid hub. The hub itself stiffens the disc:
// measured second order in r_h/R (differences 8.7e-6, 2.3e-6, 0.6e-6 P/mu... at r_h/R = 0.1,
// 0.05, 0.025, 0.0125: ratios 3.8, 3.8), so two hub sizes extrapolate (ratio 4) to r_h -> 0.
// Thick-strip limit b/a = 200 (the pressure is Hertzian: a/a_H - 1 = 1.5e-4 measured), a/R =
// 1e-3, a = a_H in the formula. Tolerance 2e-4 relative: 10x the largest remaining term
// (a/a_H - 1 gives 2 x 1.5e-4 / (2 ln 4000 - 1) = 2e-5; N = 4 against 8 changes the
// diameter by 3e-6; the hub extrapolation's remainder ~1e-5; (a/R)^2 = 1e-6).
TEST(FemDisc, DiameterChangeMatchesJohnsonThickStrip)
{
  const double R = 1000, aH = 1, b = 200;
  auto change = [&](double hub) {
    fem::Problem p      = disc_problem(R, b, aH, 4);
    p.hub_radius_factor = hub;
    const auto r        = fem::solve(p);
    EXPECT_NEAR(r.contact_force, p.normal_load, 1e-8 * p.normal_load); // round-off, as above
    return std::make_pair(r.disc_diameter_change, p.normal_load);
  };
  const auto [d1, P] = change(0.05);
  const auto d2      = change(0.025).first;
  const double d0    = d2 + (d2 - d1) / 3; // second order in r_h
  const double johnson = -P * (1 - nu * nu) / (M_PI * 2 * mu * (1 + nu)) * (2 * std::log(4 * R / aH) - 1);
  EXPECT_NEAR(d0 / johnson, 1.0, 2e-4) << "FEM " << d0 << " (hub 0.05: " << d1 << ", 0.025: " << d2
                                         << "), Johnson " << johnson;
  // The hub's effect is small and shrinks: the two sizes differ by less than 0.2 %.
  EXPECT_LT(std::abs(d1 / d2 - 1), 2e-3);
}

// Every regime runs on the disc (the history code's hub pins, the full model's closed ring):
// mindlin and sliding on the full model, adhesive on the half model, coarse (N = 4) and at
// a/R = 0.01; equilibrium and Coulomb hold, the tangential load is the one asked for.
TEST(FemDisc, EveryRegimeRunsOnTheDisc)
{
  for (auto regime : {fem::Regime::adhesive, fem::Regime::frictional, fem::Regime::sliding, fem::Regime::mindlin})
    {
      fem::Problem p          = disc_problem(100, 1, 1, 4);
      p.regime                = regime;
      p.friction_coefficient  = 0.3;
      p.tangential_load_ratio = 0.5;
      p.load_increments       = 16;
      p.tangential_increments = 8;
      const auto r            = fem::solve(p);
      const auto &last        = r.steps.back();
      EXPECT_LT(last.normal_equilibrium, 1e-8) << static_cast<int>(regime); // round-off, as above
      EXPECT_LT(r.max_coulomb_violation, 1e-6) << static_cast<int>(regime);
      EXPECT_GT(r.contact_half_width, 0.5 * r.hertz_half_width);
      EXPECT_LT(r.contact_half_width, 1.1 * r.hertz_half_width);
      if (regime == fem::Regime::mindlin)
        {
          EXPECT_NEAR(r.tangential_load, 0.5 * 0.3 * p.normal_load, 1e-9 * p.normal_load);
        }
      if (regime == fem::Regime::sliding)
        {
          EXPECT_NEAR(r.tangential_load, 0.3 * p.normal_load, 1e-6 * p.normal_load);
        }
      EXPECT_LT(r.disc_diameter_change, 0);
    }
}

// The scene entry: a bad value, and the disc where a_H/R is too large, exit 2 naming the
// entry, the value and the rule, nothing written.
TEST(FemDisc, SceneEntryIsValidated)
{
  const std::string scene = scene_path("default");
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
    {"fem/roller model=disk", "roller model", "disk"},
    {"fem/hub radius factor=0.7", "fem/hub radius factor", "0 < r_h/R <= 0.5"},
    {"geometry/roller radius=2", "fem/roller model", "a_H/R <= 0.25"}};
  for (const auto &[set, entry, rule] : cases)
    {
      const fs::path out = scratch("disc-rejected");
      fs::remove_all(out);
      const RunResult r = run("solve " + scene + " --solver fem --out " + out.string() +
                              " --set \"fem/roller model=disc\" --set \"" + set + "\"");
      EXPECT_EQ(r.exit_code, 2) << set << "\n" << r.err;
      EXPECT_NE(r.err.find(entry), std::string::npos) << r.err;
      EXPECT_NE(r.err.find(rule), std::string::npos) << r.err;
      EXPECT_FALSE(fs::exists(out)) << set;
    }
}

// `converge --study roller` at N = 8 (18 s): five a/R rows, every number finite, the plot
// made, and the fitted growth of the a/a_H difference second order in a/R (exponent 1.5 ..
// 2.5; measured 1.96 at N = 8, 1.98 +- 0.006 at N = 16): the disc departs from the
// half-plane through terms of relative order (a/R)^2 (the circle's gap against the
// parabola, x^4/(8R^3) over x^2/(2R), and the disc's finite compliance), and the fit is made
// from the data, not assumed. The 0.1 % crossing lies between a/R = 0.01 and 0.1.
TEST(FemDisc, RollerStudyFindsSecondOrderGrowth)
{
  const fs::path out = scratch("roller-study");
  fs::remove_all(out);
  const RunResult r = run("converge " + scene_path("default") + " --solver fem --study roller --out " + out.string() +
                          " --set \"fem/elements per hertz half-width=8\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "converge.png"));
  const std::string csv = slurp(out / "converge.csv");
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  std::istringstream lines(csv);
  std::string        line;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("a_over_R,R,P,", 0), 0u) << line;
  unsigned int n_rows = 0;
  while (std::getline(lines, line))
    n_rows += !line.empty();
  EXPECT_EQ(n_rows, 5u);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m,
                                std::regex("a/a_H: \\|difference\\| = ([0-9.e+-]+) \\(a/R\\)\\^([0-9.e+-]+).*passes "
                                           "0.1 % at a/R = ([0-9.e+-]+)")))
    << r.out;
  const double k = std::stod(m[2]), t1 = std::stod(m[3]);
  EXPECT_GT(k, 1.5) << r.out;
  EXPECT_LT(k, 2.5) << r.out;
  EXPECT_GT(t1, 0.01) << r.out;
  EXPECT_LT(t1, 0.1) << r.out;
}
