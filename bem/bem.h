// stripcheck::bem — boundary-collocation solver for a plane-strain elastic strip
// (semi-thickness b, on a rigid frictionless base) indented by an elastic roller
// (radius R, same shear modulus and Poisson ratio), after Bentall & Johnson and the
// source paper. Equations are those of ../shared/docs/strip-formulation.md ("the note");
// section numbers below refer to it.
//
// Everything in this interface is dimensionless:
//   * lengths by the contact half-width a (x/a, b/a, e/a) or by the Hertz half-width a_H
//     of the same load on a half-plane (a/a_H, b/a_H);
//   * tractions by the Hertz peak pressure p_H = 2P/(pi a_H) of the same load;
//   * relative displacements by a_H^2/(2R) (note, section 4).
// Normalised results do not depend on nu (note 2.3); nu enters only through a_H, which the
// caller computes from P, R, mu and nu with hertz_half_width().
//
// Signs: x runs along the strip surface; the origin is the centre of the contact.
//   p > 0 is compression.  q is the shear traction the roller exerts on the strip,
//   positive in +x.  e is the position of the roller axis relative to the contact centre.
//   Sliding: the roller moves in +x relative to the strip, so q = +f p.
//   u_rel = u_roller - u_strip (tangential slip of the roller relative to the strip).
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace stripcheck::bem
{
  // ---------------------------------------------------------------- errors
  /// An argument outside its domain; the message names the argument, its value and the rule.
  class InvalidArgument : public std::invalid_argument
  {
  public:
    using std::invalid_argument::invalid_argument;
  };

  /// An iteration that did not settle. Carries what a user needs to judge why.
  class NoConvergence : public std::runtime_error
  {
  public:
    NoConvergence(const std::string &what,
                  unsigned int       n_iterations,
                  double             residual,
                  unsigned int       n_stick_nodes = 0,
                  unsigned int       n_slip_nodes  = 0);
    unsigned int n_iterations;
    double       residual;
    unsigned int n_stick_nodes;
    unsigned int n_slip_nodes;
  };

  // ---------------------------------------------------------------- kernels (note 2-3)
  /// Strip correction coefficients of the transform kernels, beta = 2|xi| b (note 2.2).
  /// Overflow-free for every beta >= 0.
  double strip_cp(double beta);
  double strip_cq(double beta);
  double strip_sc(double beta);

  /// Half-plane log-kernel of a unit triangle, ell(j) = 3/2 - Lam(j) (note 3.1).
  double half_plane_ell(long j);

  /// Strip corrections for triangles of base 2h, h = a/S, on a strip b = B a (note 3.2),
  /// tabulated for j = 0..2S (Gp, Gq even in j, Gc odd):
  ///   delta_gp[j] = Gp(j) - Gp(0) = int Cp sinc^2(z beta) 2 sin^2(z j beta) dbeta/beta
  ///   gc[j]       = Gc(j)         = int Sc sinc^2(z beta) sin(2 z j beta)   dbeta/beta
  ///   gq[j]       = Gq(j)         = -int Cq sinc^2(z beta) 2 sin^2(z j beta) dbeta/beta
  /// with z = 1/(4 S B). Gp(0) only shifts the rigid approach and is not needed.
  /// Composite Gauss-Legendre on [0, beta_max]; panels are narrow enough that the phase
  /// of the fastest oscillation changes by at most `max_phase_per_panel` radians.
  struct QuadratureOptions
  {
    double       beta_max            = 45.0;
    double       max_panel_width     = 0.5;
    double       max_phase_per_panel = 2.0;
    /// 8 Gauss points (exact to degree 15) on panels of width <= 0.5 in beta, against an
    /// integrand analytic in beta that varies on the scale 1: the tables equal those of 16
    /// points, and of 24 points on panels half as wide, to 1e-14 (b/a >= 0.343) .. 2e-11
    /// (b/a = 0.01), measured for S = 5 .. 640 (issue 15: half the kernel time).
    unsigned int points_per_panel    = 8;
  };

  struct StripCorrections
  {
    std::vector<double> delta_gp, gc, gq;
    unsigned int        n_quadrature_points = 0;
  };

  StripCorrections compute_strip_corrections(unsigned int              S,
                                             double                    b_over_a,
                                             const QuadratureOptions  &options = {});

  /// Normalised relative-displacement influence coefficients of unit triangles (note 4):
  ///   W~_m = (1/(4S)) sum_n [P_n kp(m-n) + Q_n kq(m-n)]     (approach)
  ///   U~_m = (1/(4S)) sum_n [P_n kq(m-n) + Q_n ku(m-n)]     (tangential slip u_rel)
  /// kp = 2 ell + Gp - Gp(0), kq = -Gc, ku = -(2 ell + Gq). Constants are absorbed in the
  /// rigid approach and the rigid tangential shift.
  class InfluenceTable
  {
  public:
    InfluenceTable(unsigned int S, double b_over_a, const QuadratureOptions &options = {});
    double kp(long j) const { return kp_[index(j)]; }
    double kq(long j) const { return j >= 0 ? kq_[j] : -kq_[-j]; }
    double ku(long j) const { return ku_[index(j)]; }
    unsigned int elements_per_half_width() const { return S_; }
    double       b_over_a() const { return b_over_a_; }
    unsigned int n_quadrature_points() const { return n_quadrature_points_; }

  private:
    static std::size_t index(long j) { return static_cast<std::size_t>(j < 0 ? -j : j); }
    unsigned int        S_;
    double              b_over_a_;
    unsigned int        n_quadrature_points_;
    std::vector<double> kp_, kq_, ku_; // j = 0..2S
  };

  // ---------------------------------------------------------------- Hertz (note 4)
  /// Hertz half-width a_H = sqrt(4 (1-nu) P R / (pi mu)) of roller on half-plane, similar
  /// materials, plane strain. P per unit length [force/length], R [length], mu [stress].
  double hertz_half_width(double normal_load, double roller_radius, double shear_modulus,
                          double poisson_ratio);
  /// Hertz peak pressure p_H = 2 P / (pi a_H).
  double hertz_peak_pressure(double normal_load, double hertz_half_width);

  // ---------------------------------------------------------------- problems and results
  enum class Regime
  {
    frictionless,
    sliding,
    adhesive,
    frictional,
    mindlin,
    fretting // mindlin's Q raised to Q* = r f P, then cycled Q* -> -Q* -> Q* (n_cycles times)
  };
  std::string to_string(Regime regime);

  enum class NodeState
  {
    open,
    stick,
    slip
  };
  std::string to_string(NodeState state);

  /// What fixes the size of the contact: either b/a directly, or the load through
  /// b/a_H (a_H the Hertz half-width of the load), in which case b/a is found by iteration.
  struct ContactSize
  {
    enum class Kind
    {
      b_over_a,
      b_over_hertz_half_width
    } kind   = Kind::b_over_a;
    double value = 1.0;
  };

  /// A converged step of a history regime in fixed physical scales (lengths by b, tractions
  /// by p* = pi mu b/(2(1-nu)R), u_rel by b^2/(2R)), so that steps can be compared with
  /// each other (the Hertz scales change with the load). For checks and tests.
  struct StepView
  {
    double                 b_over_a;
    double                 load_ratio; // Q/(fP) imposed (mindlin), 0 otherwise
    std::vector<double>    x_over_b, p, q, u_rel;
    std::vector<NodeState> state;
  };

  /// Mindlin: how the contact relates to the material while Q is raised and e changes.
  /// moving: the contact (and its nodes) moves over both bodies' material by -(e - e_prev)
  /// and a stuck point is a material point, as in the fretting legs and in the FEM, whose
  /// node pairs are fixed in the mesh (README, "The contact moves over the material"). fixed:
  /// the paper's reading, the contact held on its material points and the roller's apex
  /// translated by e instead (b/a = 0.05, Q/fP = 0.5, S = 160: p_max/p_H 1.45640 against
  /// 1.45985 moving and the FEM's 1.45978 +- 3.6e-4).
  enum class MindlinContact
  {
    moving,
    fixed
  };

  struct Problem
  {
    Regime       regime                  = Regime::frictionless;
    unsigned int elements_per_half_width = 20; // S: nodes x_n = n a/S, n = -S..S
    ContactSize  size;
    double       friction_coefficient    = 0.2; // f; used by sliding (q = f p)
    double       tangential_load_ratio   = 0.0; // Q/(fP), mindlin only
    double       initial_b_over_a        = 20.0; // history regimes: start of the march
    double       b_over_a_step           = 0.01; // history regimes: relative growth of a per step
    double       load_ratio_step         = 0.02; // mindlin, fretting: increment of Q/(fP)
    unsigned int n_cycles                = 2;    // fretting: full cycles Q* -> -Q* -> Q*, 1..1000
    MindlinContact mindlin_contact       = MindlinContact::fixed; // mindlin (see MindlinContact)
    std::function<void(const StepView &)> step_observer; // called on every converged step
    std::vector<double> waypoints; // history regimes: b/a values the march steps onto exactly
    QuadratureOptions quadrature;
  };

  /// One converged load step of a history regime (adhesive, frictional, mindlin): the
  /// sweeps the paper plots against b/a (Figs. 5b, 7, 10) or Q/(fP) (Fig. 9) come from these.
  struct StepRecord
  {
    double b_over_a;
    double a_over_aH;
    double pmax_over_pH;
    double qmax_over_pH;
    double max_q_over_p;        // over nodes with p > 0
    double x_of_max_q_over_p;   // x/a of that node
    double load_ratio;          // Q/(fP) (mindlin, fretting: signed; 0 otherwise)
    double stick_start, stick_end; // stick zone [x1/a, x2/a] (rule: see Solution); fretting:
                                   // the longest stick zone, boundaries between nodes (margin
                                   // rule, see history.cc); every zone in stick_zones
    std::vector<double> stick_zones; // fretting: every stick zone, [start, end] pairs in x/a,
                                     // left to right; the slip zones are the rest of [-1, 1]
    double tangential_shift;    // delta_t 2R/a_H^2 (mindlin; convention in the note of Solution)
    unsigned int n_solves;      // linear solves spent on this step's stick/slip search
    unsigned int n_slip_against_traction; // slip nodes whose slip increment opposes q
    std::vector<double> x_slip_against_traction; // their positions, x/a
    // fretting only (0 otherwise):
    int    slip_direction = 0;  // sign of dQ on this branch: the sign of q in the slip zones it grows
    int    cycle = 0;           // 0: first loading 0 -> Q*; k >= 1: the k-th cycle Q* -> -Q* -> Q*
    double dissipation = 0;     // work of q on the slip increments of this step, W/(4 f^2 P^2 ...)
                                // normalised as energy_per_cycle_normalised (note in history.cc)
    double loop_work = 0;       // -Q d(delta) of this step, same unit (sum over a cycle = loop area)
    double balance_residual = 0; // |external work - stored-energy change - dissipation| of this
                                 // step, same unit (reciprocity; history.cc)
  };

  struct Solution
  {
    Regime regime;
    unsigned int elements_per_half_width;
    double b_over_a;               // B at the final state
    double a_over_aH;              // A
    double e_over_a;               // E
    double approach_constant;      // X_D = 2 R d / a_H^2 - E^2 A^2 (convention, note 5.3)
    std::vector<double>    x_over_a;  // nodes n = -S..S
    std::vector<double>    p_over_pH;
    std::vector<double>    q_over_pH;
    std::vector<NodeState> state;
    std::vector<std::pair<double, double>> stick_zones; // [x1/a, x2/a]
    unsigned int n_unknowns  = 0;  // size of the (last) linear system
    unsigned int n_size_iterations = 0; // iterations on b/a for a prescribed load (0 if none)
    double size_residual = 0.0;    // |B A - b/a_H| / (b/a_H) at the end of that iteration
    double equilibrium_residual = 0.0; // |sum P_n - 2S| / (2S)
    /// History regimes: every converged step, in order.
    std::vector<StepRecord> steps;
    /// Regime-specific scalars and per-node columns (reported as they are).
    std::vector<std::pair<std::string, double>> extra_numbers;
    std::vector<std::pair<std::string, std::vector<double>>> extra_columns;
    /// Regime-specific lists (fretting: energy per cycle, one per cycle).
    std::vector<std::pair<std::string, std::vector<double>>> extra_lists;

    double pmax_over_pH() const;
    double qmax_over_pH() const;   // max |q|/p_H
    double max_q_over_p() const;   // max |q|/p over nodes with p > 0
    /// The scalar `key` of extra_numbers, or `fallback` when absent.
    double extra(const std::string &key, double fallback = 0.0) const;
  };

  /// Solve one scene. Frictionless and sliding are one linear (2S+2)-system for a
  /// prescribed b/a (note 5.1, 6); for a prescribed load the b/a that makes B A = b/a_H is
  /// found by a safeguarded secant iteration on ln B (each iterate one linear solve).
  Solution solve(const Problem &problem);

  /// The linear frictionless/sliding system at a prescribed B, with a precomputed table.
  Solution solve_frictionless_or_sliding(const InfluenceTable &table, double friction_coefficient);
} // namespace stripcheck::bem
