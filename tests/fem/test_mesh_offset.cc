// meshes::Spec::contact_zone_offset (the FEM error estimate's levels of an eccentric contact,
// compare/app/run_fem.cc): the contact zone's nodes sit at offset + j h, both bodies' contact
// faces keep their vertices paired in x, the disc's moved rim stays on its circle, no cell
// folds, and the entry is checked.
#include "meshes/meshes.h"

#include <deal.II/grid/tria.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

using namespace stripcheck;

namespace
{
  meshes::Spec full_spec(double offset, meshes::Roller roller)
  {
    meshes::Spec s;
    s.hertz_half_width              = 1;
    s.strip_semi_thickness          = 1;
    s.elements_per_hertz_half_width = 8;
    s.full_width                    = true;
    s.roller                        = roller;
    s.roller_radius                 = 1000;
    s.contact_zone_offset           = offset;
    return s;
  }

  // The x of every vertex on y = b of one body (the strip's top or the roller's bottom; the
  // disc's rim lies a sagitta x^2/(2R) above b, at most 3e-4 a_H within 0.75 a_H here).
  std::vector<double> contact_face_x(const dealii::Triangulation<2> &tria, unsigned int material, double b)
  {
    std::set<double> x;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->material_id() == material)
        for (const unsigned int v : cell->vertex_indices())
          {
            const auto &p = cell->vertex(v);
            if (std::abs(p[0]) <= 0.75 && std::abs(p[1] - b) < 1e-3)
              x.insert(p[0]);
          }
    return {x.begin(), x.end()};
  }
} // namespace

TEST(MeshOffset, ContactZoneNodesMoveAndStayPaired)
{
  for (const auto roller : {meshes::Roller::half_plane, meshes::Roller::disc})
    {
      const double                 h = 1.0 / 8, offset = 0.4 * h;
      dealii::Triangulation<2>     tria;
      const meshes::Spec           s = full_spec(offset, roller);
      meshes::build(s, tria);
      const std::vector<double> xs = contact_face_x(tria, meshes::strip_material, 1.0);
      const std::vector<double> xr = contact_face_x(tria, meshes::roller_material, 1.0);
      // 0.75 a_H each side at h = a_H/8: the 12 nodes x = offset + j h, j = -6..5.
      ASSERT_EQ(xs.size(), 12u);
      ASSERT_EQ(xr.size(), xs.size());
      for (std::size_t i = 0; i < xs.size(); ++i)
        {
          // Node j at offset + j h: the grid's own arithmetic (j h) plus the offset, so to
          // round-off of a_H (1e-14 here).
          const double j = std::round((xs[i] - offset) / h);
          EXPECT_NEAR(xs[i], offset + j * h, 1e-14);
          EXPECT_EQ(xs[i], xr[i]) << "the pair at x = " << xs[i] << " is split"; // moved alike, bit for bit
        }
      for (const auto &cell : tria.active_cell_iterators())
        {
          EXPECT_GT(cell->measure(), 0) << "a folded cell at " << cell->center();
          if (roller == meshes::Roller::disc && cell->material_id() == meshes::roller_material)
            for (const unsigned int v : cell->vertex_indices())
              {
                // The rim vertices near the contact (within 0.01 a_H of y = b: the rim's
                // sagitta is 3e-3 a_H at |x| = 2.5 a_H and the first ring lies h = a_H/8
                // deeper) stay on the circle: the distance to the centre (0, b + R) is R to
                // round-off of R. Moved by 0.05 a_H with y kept, one at x = a_H would be
                // x dx/R = 5e-5 off.
                const auto &p = cell->vertex(v);
                if (std::abs(p[1] - 1.0) < 0.01)
                  {
                    EXPECT_NEAR(std::hypot(p[0], p[1] - (1.0 + 1000.0)), 1000.0, 1e-10) << p;
                  }
              }
        }
    }
}

TEST(MeshOffset, EntryIsChecked)
{
  const double h = 1.0 / 8;
  EXPECT_NO_THROW(meshes::check(full_spec(0.5 * h, meshes::Roller::half_plane)));
  try
    {
      meshes::check(full_spec(0.6 * h, meshes::Roller::half_plane));
      FAIL() << "an offset above h/2 was accepted";
    }
  catch (const std::invalid_argument &e)
    {
      EXPECT_NE(std::string(e.what()).find("'contact zone offset' = 0.075: must satisfy |offset| <= h/2"),
                std::string::npos)
        << e.what();
    }
  meshes::Spec half = full_spec(0.1 * h, meshes::Roller::half_plane);
  half.full_width   = false;
  EXPECT_THROW(meshes::check(half), std::invalid_argument);
}

// The move changes positions, never which face is which: a thin strip's end lies within the
// taper (L_strip = 1.25 a_H + 8 b = 1.57 a_H < 2.5 a_H at b = 0.04 a_H) and moves with it,
// yet every boundary keeps its faces. (Labelled from the moved centres, the ends became
// strip_top: the end tractions were lost and a sliding b/a_H = 0.04 run gave p_max/p_H 2.14
// instead of 1.39.)
TEST(MeshOffset, BoundaryIdsDoNotMoveWithTheNodes)
{
  for (const auto roller : {meshes::Roller::half_plane, meshes::Roller::disc})
    {
      std::map<unsigned int, unsigned int> count[2];
      double                               end_length[2] = {0, 0};
      for (int k = 0; k < 2; ++k)
        {
          meshes::Spec s                = full_spec(k == 0 ? 0.0 : 0.4 / 16, roller);
          s.strip_semi_thickness        = 0.04;
          s.elements_per_hertz_half_width = 16;
          dealii::Triangulation<2> tria;
          meshes::build(s, tria);
          for (const auto &cell : tria.active_cell_iterators())
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary())
                {
                  ++count[k][cell->face(f)->boundary_id()];
                  if (cell->face(f)->boundary_id() == meshes::strip_end)
                    end_length[k] += cell->face(f)->measure();
                }
        }
      EXPECT_EQ(count[0], count[1]);
      // Both ends, each the strip's whole thickness b (to round-off of b).
      EXPECT_NEAR(end_length[1], 2 * 0.04, 1e-14);
      EXPECT_NEAR(end_length[0], 2 * 0.04, 1e-14);
    }
}

// meshes::axis_line_x: the vertices of the mesh line through the roller axis (x = 0 without
// an offset) are where it says, at every height through strip and roller (the FEM samples
// its axis stresses there, fem.h stresses_on_symmetry_line), and no others.
TEST(MeshOffset, TheAxisLineIsWhereTheOffsetMovedIt)
{
  const double h = 1.0 / 8;
  auto on_line = [](const meshes::Spec &s) {
    dealii::Triangulation<2> tria;
    meshes::build(s, tria);
    std::set<double> ys;
    for (const auto &p : tria.get_vertices())
      if (std::abs(p[0] - meshes::axis_line_x(s, p[1])) < 1e-12)
        ys.insert(p[1]);
    return ys;
  };
  const std::set<double> unmoved = on_line(full_spec(0.0, meshes::Roller::half_plane));
  const meshes::Spec     s       = full_spec(0.4 * h, meshes::Roller::half_plane);
  const std::set<double> moved   = on_line(s);
  EXPECT_GT(unmoved.size(), 20u);
  EXPECT_EQ(moved, unmoved) << "the axis line's vertices, by height";
  EXPECT_DOUBLE_EQ(meshes::axis_line_x(s, 1.0), 0.4 * h);        // at the contact face (b = 1)
  EXPECT_DOUBLE_EQ(meshes::axis_line_x(s, 1.0 + 3.0), 0.0);      // beyond 2.5 a_H (a_H = 1)
  EXPECT_DOUBLE_EQ(meshes::axis_line_x(s, 1.0 + 1.875), 0.2 * h); // half way down the taper
}
