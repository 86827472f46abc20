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
//     x = 0 (symmetry); its far end x = L_strip is free (as the infinite strip's far field);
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
// Friction and load history (fem/history.cc; frictionless runs take this condensed path too,
// as one step, except serial ones with amg cg or the uniform-pressure block, which run the
// step-41 active-set loop on the full system, model.cc):
//   * Coulomb friction at each matched pair, the slip measured incrementally from the last
//     converged step (stick: the pair's relative tangential displacement u_rel = u_x(roller)
//     - u_x(strip) keeps its value of the last converged step; slip: the roller's tangential
//     nodal force is -sign(du_rel) f lambda_n). adhesive: every closed pair sticks (f = inf).
//   * The elastic bodies are condensed onto the candidate contact pairs (|x| <= 1.25 a_H, or
//     the uniform zone at the contact where it reaches further):
//     one sparse factorisation of K (direct solver: a Cholesky with the pairs' DoFs ordered
//     last, whose trailing block L_cc gives their compliance (K^{-1})_cc = (L_cc L_cc^T)^{-1};
//     amg cg: one solve per pair force), one solve per far load, then a small dense contact
//     problem per load step whose unknowns are the pair forces
//     and the roller's rigid translations (normal approach, and delta_t in the full model)
//     closed by the roller's force balance. The active set (open/stick/slip) is found by the
//     Alart–Curnier semismooth Newton prediction; a revisited set switches to one change per
//     iteration (the most violated pair), a failed step is cut back and retried from the
//     last converged state.
//   * Load history: P in `load_increments` steps P_k = P (k/n)^2 (so a grows by a/n a step),
//     then, mindlin, Q in `tangential_increments` equal steps to Q = ratio f P (fretting: the
//     same to Q*, then 2 `tangential_increments` steps per half cycle Q* -> -Q* -> Q*, the
//     Alart–Curnier stick test against the last converged u_rel being the general Coulomb
//     history, reversals included). sliding is the
//     gross-slip state (every closed pair slips in +x, q = f p on the strip, Q = f P), which
//     does not depend on the history, solved at the full load.
//   * Symmetric regimes (adhesive, frictional) use the half model (u_x = 0 on x = 0 of both
//     bodies: q is odd); sliding and mindlin the full model: the roller's far traction is the
//     half-plane field of the contact resultant (Flamant of (-Q, P) plus the couple of an
//     eccentric pressure), its translations are unknowns closed by the force balance, and its
//     tilt is the half-plane's (the surface step of a tangential point force, history.cc).
//   * Signs as the BEM: q > 0 is the shear on the strip in +x; Q > 0 acts on the strip in +x
//     (the roller is pushed in +x on its far boundary); e is the roller axis (parabola apex)
//     relative to the contact centre.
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

  /// The contact reached the last contact candidate (Problem::contact_zone_factor): an
  /// eccentric contact, or a coarse mesh's edge, beyond the uniform cells.
  class CandidateZoneExhausted : public NoConvergence
  {
  public:
    using NoConvergence::NoConvergence;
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
    direct, // sparse LU, Trilinos Amesos (KLU); the history path: sparse Cholesky (CHOLMOD)
    amg_cg  // conjugate gradients preconditioned by Trilinos ML AMG
  };

  enum class Regime
  {
    frictionless, // no shear (model.cc)
    sliding,      // gross slip q = f p
    adhesive,     // full stick, incremental indentation
    frictional,   // Coulomb f, incremental indentation
    mindlin,      // frictional indentation, then tangential load Q = ratio f P
    fretting      // mindlin to Q* = ratio f P, then Q* -> -Q* -> Q* `n_cycles` times (P constant)
  };

  struct Problem
  {
    Regime   regime = Regime::frictionless;
    double   friction_coefficient  = 0.2; // f >= 0 (sliding, frictional, mindlin)
    double   tangential_load_ratio = 0.5; // Q/(fP), mindlin: 0 <= ratio < 1
    unsigned int load_increments       = 40; // normal-load steps (adhesive, frictional, mindlin)
    unsigned int tangential_increments = 20; // Q steps (mindlin; fretting: per quarter cycle)
    unsigned int n_cycles              = 2;  // fretting: full cycles after the loading to Q*, 1..1000
    unsigned int max_cutbacks          = 8;  // consecutive halvings of a failed step before NoConvergence
    double       tangential_penalty_factor = 1e3; // penalty method: k_t = factor E/h per area
    Material strip, roller;           // same mu and nu in this build (the scene has one material)
    double   roller_radius        = 1000.0; // R > 0
    double   strip_semi_thickness = 1.0;    // b > 0
    double   normal_load          = 1.0;    // P > 0 per unit length of roller

    /// half_plane: the truncated half-plane roller with the Flamant far traction (above).
    /// disc: the cylinder of radius R (meshes/meshes.h), pressed by its axle: a rigid hub of
    /// radius hub_radius_factor R at the centre (every hub node moves with one master node, so
    /// the hub translates without rotating: it carries the couple R Q of a tangential load,
    /// a braked roller). The force (-Q, -P) on the roller acts on the hub; the rim is free;
    /// the gap is the circle's, g0 = R - sqrt(R^2 - x^2). A hub rather than a point force
    /// at the centre: a point force in 2D has a logarithmically infinite displacement under
    /// it (the Kelvin solution), a hub a finite one (its radius enters the hub's own approach
    /// logarithmically, not the contact: the hub's field at the contact is that of its
    /// resultant, to O(r_h/R)^2).
    meshes::Roller roller_model       = meshes::Roller::half_plane;
    double         hub_radius_factor  = 0.1; // disc: r_h/R
    double         max_element_factor = 0.1; // disc: far cells about factor R

    unsigned int element_order                 = 2;  // Lagrange degree, 1..4
    double       elements_per_hertz_half_width = 8;  // N: h = a_H/N in the contact zone
    double       strip_length_factor           = 8;  // L_strip = 1.25 a_H + factor b
    double       roller_size_factor            = 32; // L_roller = factor a_H
    double       grading_ratio                 = 1.25; // cell growth away from the contact
    double       contact_zone_offset           = 0;    // full model: the contact zone's nodes moved in x
                                                       // by this (meshes::Spec; |offset| <= h/2)
    double       contact_zone_factor           = 1.25; // the uniform cells and contact candidates reach
                                                       // |x| >= factor a_H (meshes::Spec::uniform_zone_factor)

    ContactMethod method         = ContactMethod::augmented_lagrangian;
    double        penalty_factor = 1e3;   // penalty: eps = factor * E / h (E of the strip)
    double        tolerance      = 1e-10; // max penetration / a_H allowed at convergence
    unsigned int  max_iterations = 50;    // active-set iterations
    LinearSolver  linear_solver  = LinearSolver::direct;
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
    /// Under mpirun -np N > 1: true (default), the model runs on all N ranks (every rank
    /// holds the whole mesh; the direct solver splits the stiffness by cells between them,
    /// amg cg the condensation's column solves; every rank must construct and run it;
    /// output_results writes on rank 0); false, this rank alone solves it (the
    /// model lives on MPI_COMM_SELF and computes exactly what a serial run computes; its
    /// output_results writes from this rank): for independent solves spread over the ranks,
    /// as `converge` does. In a serial run the two are the same.
    bool use_all_ranks = true;
    /// History regimes with more than one step: also march the same condensed system once
    /// more with half the load and tangential increments (at least 1 each), reusing the run's
    /// factorisation, and report it in Result::halved_increments: the load stepping's own
    /// error at the run's mesh, for the front end's error bars. Under mpirun with
    /// use_all_ranks the two marches run on ranks 0 and 1 side by side.
    bool step_check = false;
  };

  enum class NodeState
  {
    open  = 1, // the VTU codes
    stick = 2,
    slip  = 3
  };

  /// One matched pair of contact-surface nodes (strip top / roller bottom); x >= 0 in the
  /// half model, all x in the full model.
  struct ContactNode
  {
    double x;        // position
    double pressure; // recovered nodal pressure (see Problem::lumped_pressure)
    double gap;      // g = g0 + u_y(roller) - u_y(strip) (negative: penetration)
    bool   active;   // in the converged active set
    double shear = 0;          // q: recovered shear traction on the strip in +x
    NodeState state = NodeState::open; // frictionless: closed pairs are slip
    double slip = 0;           // u_rel = u_x(roller) - u_x(strip), relative to the unloaded state
    double normal_force = 0;   // lambda_n: nodal contact force on the roller, +y
    double tangential_force = 0; // lambda_t: nodal contact force on the roller, +x (= -q w)
  };

  /// One converged load step of a history run.
  struct Step
  {
    unsigned int index;          // 1..n_steps
    double normal_load;          // P of the step
    double tangential_load;      // Q of the step (mindlin; sliding: f P)
    double contact_half_width;   // (a_right + a_left)/2, the FE's own edges as Result
    double eccentricity;         // e (full model)
    double tangential_shift;     // delta_t: rigid x translation of the roller (full model)
    unsigned int n_iterations;   // active-set iterations of the accepted attempt
    unsigned int n_cutbacks;     // times this step was cut back (sub-steps taken)
    unsigned int n_cycle_breaks; // iterations that fell back to one change at a time
    unsigned int n_stick, n_slip, n_open;
    double coulomb_violation;    // max (|lambda_t| - f lambda_n)^+ / (f P/2 or P/2)
    double complementarity;      // max |lambda_n g| / (P a_H / 2) and penetration / a_H
    double tangential_equilibrium; // |sum lambda_t + Q(half: 0)| / P
    double normal_equilibrium;   // |sum lambda_n - P| / P
    double seconds;              // wall time of the step
    std::vector<ContactNode> nodes;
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
    /// This is the finite element's own edge, with no correction: node collocation places it
    /// an O(h) fraction of an element inside the true one (first order in h, the constant
    /// depending on where the edge falls in its element). The front end removes that error
    /// by refinement (Richardson between meshes on which the edge sits at the same fraction
    /// of an element) and reports the estimate of what remains.
    double contact_half_width;
    double pmax;                // max nodal pressure (at x = 0)
    std::vector<ContactNode> nodes; // every strip-top node, by x

    double contact_force;         // 2 sum lambda (both halves), equals P at equilibrium
    double max_penetration;       // max(-g, 0) over the pairs (scene length unit)
    double contact_residual;      // max |lambda - max(0, lambda - k g)| / (P/2) at the end
    unsigned int nonlinear_iterations = 0;
    std::vector<unsigned int> active_set_sizes; // per iteration
    unsigned int n_dofs = 0, n_cells = 0;
    double h = 0, strip_length = 0, roller_size = 0; // mesh as built (disc: roller_size = R)
    /// Disc roller only (0 otherwise), final state, scene length unit, y up:
    /// diameter_change = u_y(top of the disc, x = 0) - u_y(roller rim at the contact centre)
    /// (< 0: the vertical diameter shortens); hub_approach = u_y(hub) - u_y(rim at the contact
    /// centre) (< 0). By Betti's theorem the diameter change under the hub load equals the
    /// approach of the centre under a diametral load (Johnson, Contact Mechanics, eq. 5.36:
    /// -(P (1 - nu^2)/(pi E)) (2 ln(4R/a) - 1) for a Hertzian contact pressure), to
    /// O(r_h/R)^2 and O(a/R)^2; the hub's own approach depends on r_h.
    double disc_diameter_change = 0, hub_approach = 0, hub_radius = 0;
    double wall_seconds = 0;
    double assembly_seconds = 0;      // mesh, dofs, stiffness and loads
    double factorization_seconds = 0; // sparse Cholesky of K (history path) or LU of each system
    double solve_seconds = 0;         // solves, the condensation and the contact iterations
    double condensation_seconds = 0;  // of which the condensation onto the pairs (history path)

    // History path (regime != frictionless); frictionless leaves these at their defaults.
    Regime regime = Regime::frictionless;
    bool   full_model = false;
    double eccentricity = 0;          // e (roller axis relative to the contact centre)
    double contact_half_width_left = 0, contact_half_width_right = 0; // edges at -a_l, +a_r
    double tangential_load = 0;       // Q (sum of the shear on the strip)
    double tangential_shift = 0;      // delta_t
    double contact_moment = 0;        // sum x lambda_n / (P a_H): the couple the far field carries (full model)
    unsigned int n_candidate_pairs = 0; // pairs in the condensed contact problem
    unsigned int n_cutbacks = 0;      // over the whole history
    unsigned int n_cycle_breaks = 0;
    double max_coulomb_violation = 0, max_complementarity = 0; // over every step
    std::vector<Step> steps;          // every converged step (history regimes)

    /// Problem::step_check: the final state of the same history marched with half the
    /// increments (computed false where not asked, or not applicable: a one-step regime;
    /// failure holds why it did not converge, its nodes then empty).
    struct HalvedIncrements
    {
      bool computed = false;
      std::string failure;
      double contact_half_width = 0, eccentricity = 0; // as Result's
      double contact_half_width_left = 0, contact_half_width_right = 0;
      std::vector<ContactNode> nodes; // the final step's
      unsigned int n_steps = 0;
      double seconds = 0; // its march alone, on the rank that marched it
      bool concurrent = false; // marched on another rank beside the run's march (mpirun)
    } halved_increments;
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
    /// After run(): displacement, stresses, von Mises, contact state (0 not a contact-surface
    /// node, 1 open, 2 stick, 3 slip), pressure, shear and slip as `directory/stem.vtu`
    /// (compressed binary VTU) and `directory/stem.pvd`. With `steps` a history run also
    /// writes every earlier step as `directory/steps/step-NNN.vtu`, and `stem.pvd` is the
    /// series (its last entry stem.vtu), its time the load parameter: P/P_final during the
    /// normal loading, then 1 + Q/(f P) during the tangential loading.
    void output_results(const std::string &directory, const std::string &stem = "fields", bool steps = false) const;

    /// One cell of the final state, for pictures: its four vertices counter-clockwise (x,
    /// y in the scene's length unit, origin at the contact centre on the base, y up, the
    /// contact surface at y = b) with the stresses at each vertex from the cell's own field
    /// (scene stress unit; compression negative), and its body (0 strip, 1 roller).
    struct CellStress
    {
      double x[4], y[4];
      double stress_xx[4], stress_yy[4], stress_xy[4], von_mises[4];
      unsigned int body;
    };
    /// After run(): the cells whose centre lies within |x| <= half_width and |y - b| <=
    /// half_width, in the final state (on a half model the x < 0 side is not included; the
    /// caller mirrors it).
    std::vector<CellStress> cells_near_contact(double half_width) const;

    /// One stress sample of the final state (scene units; compression negative).
    struct StressSample
    {
      double x, y;
      unsigned int body; // 0 strip, 1 roller
      double stress_xx, stress_yy, stress_xy, stress_zz, von_mises;
    };
    /// After run(): the stresses along the line of symmetry x = 0 through the strip (0 <= y
    /// <= b) and the roller (b <= y <= b + height_above), from the cells on its x >= 0 side,
    /// 5 points per cell edge (each cell's own field: where cells meet both values appear),
    /// ordered by y. With a contact_zone_offset the mesh line that was x = 0 is sampled: it
    /// lies at x = offset (|offset| <= h/2) near the contact, tapering to x = 0 beyond 2.5 a_H
    /// (meshes::axis_line_x); each sample carries its x.
    std::vector<StressSample> stresses_on_symmetry_line(double height_above) const;
    /// After run(): the stresses along the strip-base interface y = 0 for |x| <= half_width
    /// (x >= 0 only on a half model), ordered by x.
    std::vector<StressSample> stresses_on_base(double half_width) const;

  private:
    struct Impl;
    Impl *impl_;
  };

  /// The MPI world of the FEM (initialised on first use): this process's rank and the number
  /// of processes. Under `mpirun -np N` the model runs on all N ranks (each must construct and
  /// run it, and call output_results, which writes on rank 0 only), unless
  /// Problem::use_all_ranks is false (this rank alone).
  unsigned int mpi_rank();
  unsigned int mpi_size();

  /// Convenience: run one problem.
  Result solve(const Problem &problem);

  /// Hertz half-width of P for roller on half-plane, similar materials, plane strain.
  /// The mesh of a problem (sized from b, its load's a_H and the domain factors).
  meshes::Spec mesh_spec(const Problem &problem);

  double hertz_half_width(double normal_load, double roller_radius, double shear_modulus,
                          double poisson_ratio);
} // namespace stripcheck::fem
