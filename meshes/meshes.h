// stripcheck::meshes — the finite-element mesh of the roller–strip scene (half model x >= 0),
// built programmatically as deal.II quadrilateral triangulations. No other project library.
//
// Geometry (scene length unit; origin at the contact centre on the base, y up):
//   strip  : 0 <= x <= strip_length, 0 <= y <= b            (material id 0)
//   roller : 0 <= x <= roller_size,  b <= y <= b + roller_size (material id 1)
// The roller is the truncated half-plane y > b of the BEM (its curvature enters the contact
// as the initial gap x^2/(2R), not as geometry). The two bodies share no vertices: the strip
// top and the roller bottom are separate, coincident boundaries whose vertices (and hence
// Lagrange support points) are matched pairwise in x, which makes node-to-node contact exact.
//
// Grading: cells of size h = a_H / (elements per Hertz half-width) in a uniform square zone
// of side 1.25 a_H at the contact corner (a <= a_H always holds, so the whole contact is
// uniformly resolved), then growing geometrically by `grading_ratio` per cell in x and in y
// up to the far boundaries (tensor-product grading, so the grids of both bodies coincide in x).
#pragma once

#include <string>

namespace dealii
{
  template <int dim, int spacedim>
  class Triangulation;
}

namespace stripcheck::meshes
{
  /// Boundary ids of the mesh.
  enum BoundaryId : unsigned int
  {
    strip_symmetry = 0, // x = 0 of the strip: u_x = 0
    strip_base     = 1, // y = 0: rigid frictionless base, u_y = 0
    strip_end      = 2, // x = +-strip_length: the free end (tractions of Q/2 in the full model)
    strip_top      = 3, // y = b: contact surface of the strip (free outside the contact)
    roller_symmetry = 10, // x = 0 of the roller: u_x = 0
    roller_bottom   = 11, // y = b: contact surface of the roller
    roller_side     = 12, // x = roller_size: far boundary, half-plane (Flamant) traction
    roller_top      = 13  // y = b + roller_size: far boundary, Flamant traction
  };
  enum MaterialId : unsigned int
  {
    strip_material  = 0,
    roller_material = 1
  };

  /// What the mesh is sized from. All lengths in the scene unit.
  struct Spec
  {
    double strip_semi_thickness = 1.0; // b > 0
    double hertz_half_width     = 1.0; // a_H > 0 of the load
    double elements_per_hertz_half_width = 8; // N: h = a_H / N, 1 <= N <= 1000
    double strip_length_factor  = 8;   // L_strip = 1.25 a_H + factor * b, factor > 0
    double roller_size_factor   = 16;  // L_roller = factor * a_H, factor >= 2
    double grading_ratio        = 1.25; // 1 < q <= 2
    /// false: the half model x >= 0 (symmetric scenes); true: the full model, mirrored
    /// about x = 0 (-strip_length <= x <= strip_length, likewise the roller), with no
    /// symmetry boundaries: both ends of the strip are strip_end, both roller sides roller_side.
    bool full_width = false;
  };

  /// The mesh as built: actual sizes (the far boundaries fall on the graded grid).
  struct Info
  {
    double       element_size   = 0; // h in the contact zone
    double       strip_length   = 0;
    double       roller_size    = 0;
    unsigned int n_cells        = 0;
    unsigned int n_strip_cells  = 0;
    unsigned int n_roller_cells = 0;
  };

  /// Throws std::invalid_argument naming the field, value and rule.
  void check(const Spec &spec);

  /// Build the mesh into `tria` (which must be empty).
  Info build(const Spec &spec, dealii::Triangulation<2, 2> &tria);

  /// Build the mesh and write it as VTU (cells with material and, for each body, its name).
  Info write_vtu(const Spec &spec, const std::string &file_name);
} // namespace stripcheck::meshes
