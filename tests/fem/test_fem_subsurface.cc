// Subsurface stresses (issue 12, item 4): the FEM's stresses along the line of symmetry
// x = 0 against the half-plane (McEwen) field of the same load, evaluated in closed form
// (compare::half_plane_*, itself checked against integrated Flamant in the unit tests).
// The roller is a half-plane in both models, so there the difference is the discretisation
// alone; in the strip the layer adds a correction of order P/b (its bending), which must
// fall as a/b when the strip thickens: the thick-strip limit.
#include "stripcheck_cli.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <vector>

namespace
{
  using stripcheck::testing::run;
  using stripcheck::testing::scratch;
  using stripcheck::testing::slurp;

  // Largest |FEM - half-plane| per (body, column) over depths 0.05 .. 3 a_H on the axis.
  std::map<std::string, double> deviations(const std::string &scene, const std::string &sets)
  {
    const auto out = scratch("subsurface-" + std::to_string(std::hash<std::string>{}(scene + sets)));
    const auto r   = run("solve " + std::string(STRIPCHECK_SOURCE_DIR) + "/compare/scenes/" + scene +
                         ".prm --solver fem --set \"fem/error estimate=false\" " + sets + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::istringstream csv(slurp(out / "subsurface_axis.csv"));
    std::string        line;
    std::getline(csv, line);
    const std::vector<std::string> head = stripcheck::testing::csv_fields(line);
    std::map<std::string, double> worst;
    std::size_t                   n = 0;
    while (std::getline(csv, line))
      {
        const std::vector<std::string> c = stripcheck::testing::csv_fields(line);
        if (c.size() != head.size())
          continue;
        const double depth = std::stod(c[1]);
        if (depth < 0.05 || depth > 3)
          continue;
        ++n;
        for (std::size_t k = 3; k < 7; ++k)
          {
            const double d   = std::abs(std::stod(c[k]) - std::stod(c[k + 5]));
            double      &w   = worst[c[2] + " " + head[k]];
            w                = std::max(w, d);
          }
      }
    EXPECT_GT(n, 40u) << "samples on the axis";
    return worst;
  }
} // namespace

TEST(FemSubsurface, ThickStripTendsToTheHalfPlaneField)
{
  // Frictionless, N = 16 (the default scene). Measured (p_H): roller sigma_yy 1.33e-3 and
  // 1.12e-3 at b/a = 20, 80; strip sigma_xx 0.0379 and 0.0097 (ratio 3.9: first order in a/b).
  const auto d20 = deviations("default", "--set \"load/b over a=20\"");
  const auto d80 = deviations("default", "--set \"load/b over a=80\"");
  for (const auto *d : {&d20, &d80})
    for (const char *k : {"roller sigma_xx", "roller sigma_yy", "roller von_mises", "strip sigma_yy"})
      EXPECT_LT(d->at(k), 3e-3) << k; // the discretisation alone (2.5x the largest measured)
  const double ratio = d20.at("strip sigma_xx") / d80.at("strip sigma_xx");
  EXPECT_GT(ratio, 3.0) << "the strip's correction must fall about as a/b (x4 from b/a = 20 to 80)";
  EXPECT_LT(ratio, 5.0);
  EXPECT_LT(d80.at("strip sigma_xx"), 0.02);
}

TEST(FemSubsurface, MindlinShearOnTheAxisIsCattaneoMindlin)
{
  // b/a = 20, Q/fP = 0.5, f = 0.2, N = 8: sigma_xy on the axis against the Cattaneo-Mindlin
  // shear's field (its surface value f p_H (1 - c/a) = 0.059 p_H); measured 3.2e-4 (strip)
  // and 4.4e-4 (roller) p_H.
  const auto d = deviations("mindlin-b1-q05", "--set \"load/b over a=20\"");
  EXPECT_LT(d.at("strip sigma_xy"), 1.5e-3);
  EXPECT_LT(d.at("roller sigma_xy"), 1.5e-3);
}
