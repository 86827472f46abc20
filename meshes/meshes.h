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
// Roller model disc (Spec::roller = disc): the roller is the actual cylinder of radius R,
// centre (0, b + R), meshed as a polar grid (rays from the centre x rings of constant
// depth) between its rim and a rigid hub of radius r_h = hub_radius_factor R at the centre.
// The rays through the rim vertices of the contact zone are placed at the strip's x grid
// (rim vertex (x_i, b + R - sqrt(R^2 - x_i^2))), so the node-to-node pairing in x is kept; the
// ring depths follow the same grid as the half-plane roller's y grid; both then grow by the
// grading ratio up to about max_element_factor R (the far cells) and end at the top of the
// disc and at the hub. Near the contact (depth << R) this is the half-plane roller's
// tensor grid bent onto the circle. The cells are straight-sided (the rim is the polygon
// through the vertices: sagitta h^2/(8R), far cells (R/10)^2/(8R) = R/800).
//
// Grading: cells of size h = a_H / (elements per Hertz half-width) in a uniform square zone
// of side 1.25 a_H at the contact corner (a <= a_H always holds, so the whole contact is
// uniformly resolved), then growing geometrically by `grading_ratio` per cell in x and in y
// up to the far boundaries (tensor-product grading, so the grids of both bodies coincide in x).
// A strip thinner than the uniform zone (b <= about 1.25 a_H) has layers h tall (h/2 where
// b <= a_H/2) from its contact face down, the last one taking the remainder, so the mesh
// near the contact is the same in units of h at every N (the error estimate's levels rely
// on it) and a thin strip's through-thickness field is resolved.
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
    roller_top      = 13, // y = b + roller_size: far boundary, Flamant traction
    roller_hub      = 14  // disc: the circle r = r_h about the roller's centre (the rigid hub)
  };
  enum class Roller
  {
    half_plane, // the truncated half-plane y > b (the BEM's roller)
    disc        // the cylinder of radius R (see the file comment)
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
    double roller_size_factor   = 32;  // L_roller = factor * a_H, factor >= 2
    double grading_ratio        = 1.25; // 1 < q <= 2
    /// false: the half model x >= 0 (symmetric scenes); true: the full model, mirrored
    /// about x = 0 (-strip_length <= x <= strip_length, likewise the roller), with no
    /// symmetry boundaries: both ends of the strip are strip_end, both roller sides roller_side.
    bool full_width = false;
    Roller roller = Roller::half_plane;
    double roller_radius       = 0;    // R (disc): a_H <= R/4 (the contact zone 1.25 a_H within R/2)
    double hub_radius_factor   = 0.1;  // disc: r_h = factor R, 0 < factor <= 0.5
    double max_element_factor  = 0.1;  // disc: far cells grow to about factor R, 0 < factor <= 0.5
    /// Full model only: every vertex within 1.25 a_H of the contact (x and depth) moved by
    /// this in x, the move tapering linearly to none at 2.5 a_H (disc rim vertices kept on
    /// the circle), so the contact zone's nodes sit at offset + j h; |offset| <= h/2. Both
    /// bodies' vertices on the contact face move alike, so the pairing in x holds. (The
    /// error estimate places its coarser levels with it: both edges of an eccentric
    /// contact at the fractions of an element they have on the run's mesh.)
    double contact_zone_offset = 0;
    /// The uniform cells at the contact (the FEM's contact candidates) reach |x| =
    /// ceil(factor N) h >= factor a_H about the roller axis, and the full model's
    /// contact_zone_offset acts within factor a_H (tapering to none at 2 factor a_H). 1.25
    /// holds any centred contact (a <= a_H); an eccentric one can need more (the FEM's front
    /// end widens it for sliding at large f). 1.25 <= factor <= 4.
    double uniform_zone_factor = 1.25;
  };

  /// The mesh as built: actual sizes (the far boundaries fall on the graded grid).
  struct Info
  {
    double       element_size   = 0; // h in the contact zone
    double       strip_length   = 0;
    double       roller_size    = 0; // half-plane: the square's side; disc: R
    double       hub_radius     = 0; // disc: r_h
    double       contact_zone_end = 0; // disc: the paired rim ends at |x| = this (roller_bottom)
    double       uniform_zone_end = 0; // the uniform cells at the contact end at |x| = this,
                                       // ceil(1.25 N) h >= 1.25 a_H (before contact_zone_offset)
    double       largest_roller_cell = 0; // the largest cell diameter of the roller
    unsigned int n_cells        = 0;
    unsigned int n_strip_cells  = 0;
    unsigned int n_roller_cells = 0;
  };

  /// Throws std::invalid_argument naming the field, value and rule.
  void check(const Spec &spec);

  /// Build the mesh into `tria` (which must be empty).
  Info build(const Spec &spec, dealii::Triangulation<2, 2> &tria);

  /// Where the mesh line through the roller axis (x = 0 before contact_zone_offset) lies
  /// at height y: x = offset within 1.25 a_H of the contact face in depth, tapering to 0 at
  /// 2.5 a_H (Spec::contact_zone_offset); 0 without an offset.
  double axis_line_x(const Spec &spec, double y);

  /// Build the mesh and write it as VTU (cells with material and, for each body, its name).
  Info write_vtu(const Spec &spec, const std::string &file_name);
} // namespace stripcheck::meshes
