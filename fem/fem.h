// stripcheck::fem — the deal.II finite-element model of the roller–strip scene: plane strain,
// small strain, isotropic linear elasticity, frictionless node-to-node contact by penalty or
// by augmented Lagrangian (Alart–Curnier semismooth Newton = primal-dual active set).
// This header is plain C++: deal.II stays inside the library (pimpl).
//
// Units: any consistent set, as in the scene: lengths (b, R, x) in one unit, moduli in
// force/length^2, the normal load P per unit length of roller (force/length), pressures in
// force/length^2.
//
// Model (half model x >= 0, symmetric scenes):
//   * strip 0 < y < b on a rigid frictionless base (u_y = 0, no shear at y = 0), u_x = 0 on
//     x = 0 (symmetry) and on its far end x = L_strip;
//   * roller: the truncated half-plane y > b (the BEM's roller) meshed over a square of side
//     L_roller, u_x = 0 on x = 0; on its far boundary it carries the traction of the
//     half-plane (Flamant) stress field of the point load P at the contact centre, so the
//     truncation leaves the contact field undisturbed (the residual error is of order
//     (a/L_roller)^4 in the gap curvature). The roller is otherwise free: force control.
//   * initial gap g0(x) = x^2/(2R) (the BEM's parabola), small-strain contact in the
//     reference configuration: gap g = g0 + u_y(roller) - u_y(strip) >= 0 at each matched pair.
//
// Signs: p > 0 is compression; the origin is the contact centre; y is up (into the roller).
//
// Prepared for friction and load history (next issue): each contact pair already carries its
// tangential dofs (strip_x, roller_x); a stick pair becomes a second condensed constraint
// u_x(roller) - u_x(strip) = frozen slip (as the normal one), a slip pair a tangential force
// f*lambda*sign on both nodes; the half model is only for symmetric scenes (Q = 0).
#pragma once

#include "meshes/meshes.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace stripcheck::fem
{
  /// An input outside its domain; the message names the field, its value and the rule.
  class InvalidArgument : public std::invalid_argument
  {
  public:
    using std::invalid_argument::invalid_argument;
  };

  /// The contact iteration (or the iterative linear solver) did not settle.
  class NoConvergence : public std::runtime_error
  {
  public:
    NoConvergence(const std::string &what, unsigned int n_iterations, double residual,
                  unsigned int n_active, unsigned int n_open);
    unsigned int n_iterations;
    double       residual;  // see Result::contact_residual (or the linear residual)
    unsigned int n_active;  // contact pairs in the active set at the last iterate
    unsigned int n_open;    // contact-surface pairs not in the active set
  };

  /// Isotropic linear elastic material of one body.
  struct Material
  {
    double shear_modulus = 1.0; // mu > 0
    double poisson_ratio = 0.3; // 0 <= nu < 0.5
    double youngs_modulus() const { return 2.0 * shear_modulus * (1.0 + poisson_ratio); }
  };

  enum class ContactMethod
  {
    penalty,              // springs eps = penalty factor * E/h per unit area on active pairs
    augmented_lagrangian  // exact non-penetration: multipliers condensed into the pairs
  };
  enum class LinearSolver
  {
    direct, // Trilinos Amesos (KLU) sparse LU
    amg_cg  // conjugate gradients preconditioned by Trilinos ML AMG
  };

  struct Problem
  {
    Material strip, roller;           // same mu and nu in this build (the scene has one material)
    double   roller_radius        = 1000.0; // R > 0
    double   strip_semi_thickness = 1.0;    // b > 0
    double   normal_load          = 1.0;    // P > 0 per unit length of roller

    unsigned int element_order                 = 2;  // Lagrange degree, 1..4
    double       elements_per_hertz_half_width = 8;  // N: h = a_H/N in the contact zone
    double       strip_length_factor           = 8;  // L_strip = 1.25 a_H + factor b
    double       roller_size_factor            = 16; // L_roller = factor a_H
    double       grading_ratio                 = 1.25; // cell growth away from the contact

    ContactMethod method         = ContactMethod::augmented_lagrangian;
    double        penalty_factor = 1e3;   // penalty: eps = factor * E / h (E of the strip)
    double        tolerance      = 1e-10; // max penetration / a_H allowed at convergence
    unsigned int  max_iterations = 50;    // active-set iterations
    LinearSolver  linear_solver  = LinearSolver::direct;
    /// Correct the contact half-width for the discrete edge offset (see Result); false
    /// reports the uncorrected bracket estimate (used to calibrate the offset table).
    bool edge_correction = true;
    /// Pressure recovery: false (default) p = M_AA^{-1} lambda_A with M_AA the consistent
    /// mass matrix of the active part of the contact surface (exact for uniform and, k >= 2,
    /// quadratic pressures), except at the last active pair (its element holds the edge)
    /// where p = lambda / w; true: p_i = lambda_i / w_i everywhere (w_i = int phi_i ds, the
    /// tributary weight; exact for a uniform pressure only).
    bool lumped_pressure = false;
    /// flamant: the scene (parabolic gap, half-plane traction on the roller's far sides).
    /// uniform_pressure: the patch test — a flat roller block (no gap) as wide as the strip,
    /// free sides, uniform pressure P/(2 L) on its top; the exact contact pressure is uniform.
    enum class Loading
    {
      flamant,
      uniform_pressure
    } loading = Loading::flamant;
  };

  /// One matched pair of contact-surface nodes (strip top / roller bottom), x >= 0.
  struct ContactNode
  {
    double x;        // position
    double pressure; // recovered nodal pressure (see Problem::lumped_pressure)
    double gap;      // g = g0 + u_y(roller) - u_y(strip) (negative: penetration)
    bool   active;   // in the converged active set
  };

  struct Result
  {
    double normal_load;         // P (as given)
    double hertz_half_width;    // a_H = sqrt(4 (1-nu) P R / (pi mu)) (strip material)
    double hertz_peak_pressure; // p_H = 2P / (pi a_H)
    /// The FEM's own contact half-width. Rule: with the converged active set {.., k} frozen,
    /// the discrete solution is affine in P; the last active node's force vanishes at a load
    /// P_k (smooth edge at x_k) and the first open node closes at P_{k+1} (smooth edge at
    /// x_{k+1}); a^2 is interpolated linearly in P between (P_k, x_k^2) and (P_{k+1}, x_{k+1}^2)
    /// (a^2 proportional to P is exact for Hertz).
    /// Node collocation places the discrete smooth edge a fixed fraction of an element
    /// inside the true one (an O(h) offset that depends only on where the edge falls within
    /// its element, by the local sqrt asymptotics of every smooth edge): the reported a is the
    /// bracket estimate minus beta_k(xi) h, with beta_k tabulated per element order k from
    /// Hertz runs (tests/benchmarks/calibrate_fem_edge regenerates it; the heavy test FemEdge.OffsetTableReproducesHeavy checks it off the calibration points).
    double contact_half_width;
    double contact_half_width_uncorrected; // the bracket estimate
    double edge_offset;                    // beta_k(xi) h subtracted
    double pmax;                // max nodal pressure (at x = 0)
    std::vector<ContactNode> nodes; // every strip-top node, by x

    double contact_force;         // 2 sum lambda (both halves), equals P at equilibrium
    double max_penetration;       // max(-g, 0) over the pairs (scene length unit)
    double contact_residual;      // max |lambda - max(0, lambda - k g)| / (P/2) at the end
    unsigned int nonlinear_iterations = 0;
    std::vector<unsigned int> active_set_sizes; // per iteration
    unsigned int n_dofs = 0, n_cells = 0;
    double h = 0, strip_length = 0, roller_size = 0; // mesh as built
    double wall_seconds = 0;
  };

  /// The model in deal.II tutorial structure (make_grid / setup_system / assemble_system /
  /// solve / output_results / run). Library code never prints; errors are exceptions.
  class StripRollerModel
  {
  public:
    explicit StripRollerModel(const Problem &problem); // throws InvalidArgument
    ~StripRollerModel();
    StripRollerModel(const StripRollerModel &) = delete;
    StripRollerModel &operator=(const StripRollerModel &) = delete;

    /// Mesh, assemble, iterate the contact to convergence (throws NoConvergence).
    const Result &run();
    /// After run(): displacement, stresses, von Mises, contact state/pressure as
    /// `directory/stem.vtu` and `directory/stem.pvd`.
    void output_results(const std::string &directory, const std::string &stem = "fields") const;

  private:
    struct Impl;
    Impl *impl_;
  };

  /// Convenience: run one problem.
  Result solve(const Problem &problem);

  /// Hertz half-width of P for roller on half-plane, similar materials, plane strain.
  /// The mesh of a problem (sized from b, its load's a_H and the domain factors).
  meshes::Spec mesh_spec(const Problem &problem);

  double hertz_half_width(double normal_load, double roller_radius, double shear_modulus,
                          double poisson_ratio);
} // namespace stripcheck::fem
