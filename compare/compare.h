// stripcheck::compare — the solver-neutral side of the tool: a traction profile that any
// solver can produce, the output folder contract (summary.json, tractions.csv,
// parameters.prm, plot), and (later) the discrepancy metrics between two profiles.
// It knows neither solver; only the front end (compare/app) wires solvers to it.
//
// Normalisation (same for every solver): x by the contact half-width a; tractions by the
// Hertz peak pressure p_H = 2P/(pi a_H), with a_H = sqrt(4(1-nu)PR/(pi mu)) the Hertz
// half-width of the same load P on a half-plane. Signs: p > 0 compression; q is the shear
// traction the roller exerts on the strip, positive in +x; e is the roller axis position
// relative to the contact centre.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace stripcheck::compare
{
  /// A headline number with its error bar. `value`: the solver's best estimate (extrapolated
  /// where the run extrapolates); `raw`: the value at the run's own resolution; `error`: an
  /// estimate of |value - exact| in the number's unit, < 0 when the run could not estimate it.
  struct Estimate
  {
    double value = 0, raw = 0, error = -1;
    bool   estimated() const { return error >= 0; }
  };

  /// Richardson extrapolation of order p with its own error estimate, from levels (h, v)
  /// ordered coarse to fine (h: the mesh size in any unit, decreasing), for quantities whose
  /// leading error is A h^p. `raw` is the finest level's value.
  /// - two levels: value = the order-p extrapolation; error = |value - v1| (the
  ///   extrapolation's own error cannot be told from two levels, so the bound is the raw
  ///   value's error);
  /// - three levels: value = the extrapolation of the two finest; with v = v* + A h^p +
  ///   B h^(p+1) the extrapolation of (h_c, h_f) is v* + B r(h_c, h_f), r = h_c^p h_f^p (h_f -
  ///   h_c)/(h_c^p - h_f^p), so the two extrapolations give B, and error = 3 |B r(h1, h2)|:
  ///   three times the asymptotic error, a margin for levels not yet fully asymptotic.
  /// Every error is at least 1e-12 max(1, |value|) (round-off). One level: not estimated.
  Estimate richardson(const std::vector<std::pair<double, double>> &levels, double order = 1.0);
  inline Estimate richardson_first_order(const std::vector<std::pair<double, double>> &levels)
  {
    return richardson(levels, 1.0);
  }

  /// Stick-zone boundary errors of a run from a coarser level of the same problem: per
  /// boundary the larger of `rounding` (a boundary read off node states is rounded to half a
  /// node spacing) and the first-order estimate |c(h) - c(h_c)| h/(h_c - h) of the raw value's
  /// error. Empty when the levels do not find the same number of zones.
  std::vector<std::pair<double, double>> stick_zone_errors(const std::vector<std::pair<double, double>> &fine,
                                                           const std::vector<std::pair<double, double>> &coarse,
                                                           double h, double h_coarse, double rounding);

  struct TractionProfile
  {
    std::string solver; // "bem" | "fem"
    std::string regime;
    std::vector<double>      x_over_a;
    std::vector<double>      p_over_pH;
    std::vector<double>      q_over_pH;
    std::vector<std::string> state; // "stick" | "slip" | "open"
    std::vector<std::pair<double, double>> stick_zones; // [x1/a, x2/a]

    double b_over_a = 0, a_over_aH = 0, e_over_a = 0;
    double normal_load = 0;        // P per unit length (scene units)
    double contact_half_width = 0; // a (scene length unit)
    unsigned int n_unknowns = 0;
    double wall_seconds = 0;

    /// Solver-specific scalars for summary.json (e.g. iteration counts).
    std::vector<std::pair<std::string, double>> extra_numbers;
    /// Solver-specific lists for summary.json as JSON arrays (e.g. the energy per cycle).
    std::vector<std::pair<std::string, std::vector<double>>> extra_lists;
    /// Extra per-node columns for tractions.csv (e.g. u_rel in the history regimes).
    std::vector<std::pair<std::string, std::vector<double>>> extra_columns;
    /// Extra files for the output folder (name, content), e.g. the per-step log steps.csv.
    std::vector<std::pair<std::string, std::string>> extra_files;

    /// Error bars of the headline numbers (Estimate): a_over_aH, pmax_over_pH, e_over_a,
    /// from the solver's own refinement levels. The profile itself (x_over_a, p, q, the
    /// fields above) stays at the run's own resolution. Not estimated: error < 0.
    Estimate a_over_aH_estimate, pmax_over_pH_estimate, e_over_a_estimate;
    /// Per stick zone, the estimated error of its [start, end] in x/a (empty: not estimated).
    std::vector<std::pair<double, double>> stick_zones_error;
    /// Where the run leaves the model's assumptions or its resolution (summary.json).
    std::vector<std::string> warnings;
    /// How the estimates were made (levels solved, rule), for the reports.
    std::string error_estimate_method;
    /// The next coarser level of the estimate (empty when not estimated) with its mesh-size
    /// ratio h_coarse/h > 1 and wall time: for the traction-norm error bars and the cost growth.
    std::vector<TractionProfile> coarser;
    double coarser_h_ratio = 0;

    /// Whether pmax_over_pH() locates the peak between nodes (peak_between_nodes: the BEM,
    /// whose nodal values are smooth) or is the largest nodal value (the FEM, whose nodal
    /// pressures vary by about 2e-4 p_H from mesh to mesh, which the parabola amplifies: its
    /// sampling error goes into the error bar instead).
    bool   locate_peak_between_nodes = false;
    double pmax_over_pH() const;
    /// b/a at the run's load, from the best a/a_H: b/a_H is exact at a given load, so
    /// b/a = (b/a_H)/(a/a_H), the value b_over_a a_raw/a_best and the error value
    /// a_error/a_best (first order). raw: b_over_a, the run's own (the BEM's is the scene's
    /// b/a exactly where the scene gives b/a: the load is the one found for it at the run's S).
    Estimate b_over_a_estimate() const;
    /// The solver-specific scalar `key` of extra_numbers, or `fallback` when absent.
    double extra(const std::string &key, double fallback = 0.0) const;
    double qmax_over_pH() const; // max |q|/p_H
    double max_q_over_p() const; // max |q|/p over nodes with p > 0
  };

  /// Thrown when a solution violates the contact conditions (tensile pressure, |q| > f p):
  /// the method does not represent the scene (exit 3); nothing is written.
  class InvalidSolution : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /// Thrown when a result holds a non-finite number: nothing is written.
  class NonFiniteResult : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /// An output folder that stripcheck may not use (exit 2): the message names the folder
  /// and the rule. Nothing has been touched when it is thrown.
  class OutputRefused : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /// The file system failed while writing an output folder (exit 5): disk full, a
  /// permission changed under the run, ... The message names the path and the reason.
  class OutputFailed : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /// The name of the marker file stripcheck leaves in every folder it makes. It names the
  /// command and lists the entries stripcheck wrote there: only those are ever replaced.
  inline constexpr const char *output_marker = ".stripcheck";

  /// Throws OutputRefused when `final_path` may not be used as an output folder:
  /// - the root folder, the home folder ($HOME), the working folder or any of its ancestors;
  /// - an existing file (not a folder), or a path below an existing file;
  /// - an existing folder without stripcheck's marker (a folder stripcheck did not make).
  /// A folder that does not exist yet, or one that stripcheck made, is accepted.
  void check_output_target(const std::filesystem::path &final_path);

  /// A folder written in full or not at all, that never deletes what stripcheck did not
  /// write. Files go to a hidden sibling `.NAME.partial-*`; commit() then
  /// - renames it onto `final_path` when that does not exist yet;
  /// - for a folder stripcheck made earlier (marker present): moves the old entries that
  ///   the marker lists aside, moves the new ones in, then removes the old ones. Entries the
  ///   marker does not list (a user's files, the output of another command nested inside)
  ///   stay where they are; a new entry whose name such an entry holds is refused.
  /// The target is checked (check_output_target) at construction and again at commit.
  /// Dropped uncommitted, the sibling is removed. Folders created on the way to
  /// `final_path` get a marker that lists nothing (stripcheck made them, wrote nothing in).
  class OutputFolder
  {
  public:
    /// `command`: the command line, recorded in the marker.
    OutputFolder(std::filesystem::path final_path, std::string command);
    ~OutputFolder();
    OutputFolder(const OutputFolder &) = delete;
    OutputFolder &operator=(const OutputFolder &) = delete;
    const std::filesystem::path &path() const { return tmp_; }
    const std::filesystem::path &final_path() const { return final_; }
    void write(const std::string &file_name, const std::string &content) const;
    void commit();

  private:
    std::filesystem::path final_, tmp_;
    std::string           command_;
    bool                  committed_ = false;
  };

  /// Throws NonFiniteResult naming the first non-finite entry.
  void check_finite(const TractionProfile &profile);

  std::string summary_json(const TractionProfile &profile);
  std::string tractions_csv(const TractionProfile &profile);

  /// Run gnuplot on `script` inside `folder` (the script writes its PNG there). Returns
  /// false, leaving the script in place, when gnuplot is missing or fails.
  bool run_gnuplot(const OutputFolder &folder, const std::string &script_name,
                   const std::string &script);

  /// Several scripts (name, text) at once: each is written, then gnuplot runs on them side
  /// by side, as many at a time as the machine has hardware threads (each plot is its own
  /// process and independent of the others). Returns per script whether gnuplot succeeded.
  std::vector<bool> run_gnuplot(const OutputFolder &folder,
                                const std::vector<std::pair<std::string, std::string>> &scripts);

  /// The gnuplot script for p/p_H and q/p_H against x/a of one profile (tractions.csv).
  std::string traction_plot_script(const TractionProfile &profile, const std::string &png);

  /// A number in JSON form (finite numbers only; check_finite first).
  std::string json_number(double v);
} // namespace stripcheck::compare

// ------------------------------------------------------------------ discrepancy metrics
namespace stripcheck::compare
{
  /// Stick zones read off the node states: each maximal run of `stick` nodes is one zone;
  /// a boundary sits half-way between the last stick node and the first node that is not
  /// (at the node itself at the end of the profile), except that a stick zone whose
  /// neighbour is open and outside the contact (|x/a| >= 1) ends at the contact edge x/a =
  /// +-1. Boundaries, never node by node.
  std::vector<std::pair<double, double>> stick_zones_from_states(const std::vector<double> &x,
                                                                 const std::vector<std::string> &state);

  /// Stick zones located between nodes from the solution, for boundaries that converge
  /// smoothly under refinement: zones as stick_zones_from_states, then each boundary between
  /// a stick node and a slip node is placed where the margin m = f p - |q| reaches zero,
  /// extrapolating m^2 linearly from the zone's last two nodes (m ~ sqrt(distance) at a
  /// smooth stick/slip transition), clamped to the interval between the two nodes. Zones of
  /// one node, and boundaries at open nodes, keep the rule of stick_zones_from_states.
  /// max_exponent > 1/2: the margin's exponent is fitted instead, m = A |c - x|^alpha through
  /// the zone's last three nodes with a positive margin (falling strictly towards the
  /// boundary), alpha held in [1/2, max_exponent] (at the bound, the last two nodes give c);
  /// 1/2 is the Cattaneo transition of a receding boundary (mindlin, fretting), while the
  /// boundary of frictional indentation is seen with alpha of about 0.7 (README, Error bars).
  std::vector<std::pair<double, double>> stick_zones_between_nodes(const std::vector<double> &x,
                                                                   const std::vector<double> &p,
                                                                   const std::vector<double> &q,
                                                                   const std::vector<std::string> &state,
                                                                   double friction_coefficient,
                                                                   double max_exponent = 0.5);

  /// The peak of a nodal profile y(x) located between nodes: the vertex of the parabola
  /// through the largest nodal value and its two neighbours (the nodal value itself at an end
  /// node or where the three are not concave). An off-centre peak (sliding, mindlin,
  /// fretting) falls between nodes, and the nodal maximum then carries a sawtooth error of
  /// up to |y''| h^2/8 that Richardson in h cannot remove (BEM Mindlin b/a = 1: +-1e-5 p_H at
  /// S = 80..320, not monotone; the vertex converges monotonically at second order). Where
  /// the peak sits on a node by symmetry the two are equal.
  double peak_between_nodes(const std::vector<double> &x, const std::vector<double> &y);

  /// Monotone piecewise-cubic (Fritsch-Carlson) interpolation of (x, y) at t; 0 outside
  /// [x.front(), x.back()] (the contact tractions vanish outside the contact).
  double interpolate(const std::vector<double> &x, const std::vector<double> &y, double t);

  /// A contact traction at t (in the profile's own x/a): the smooth factor
  /// y/sqrt(1 - (x/a)^2) interpolated as above, times sqrt(1 - t^2); 0 for |t| >= 1.
  double interpolate_traction(const std::vector<double> &x, const std::vector<double> &y, double t);

  struct TractionDiscrepancy
  {
    double l2 = 0, linf = 0;    // over the contact of the reference, normalised by p_H
    double x_of_linf = 0;       // x/a_ref where |difference| is largest
    double interpolation_error = 0;    // a-posteriori estimate of the interpolation's own error (largest)
    double interpolation_error_l2 = 0; // the same as an RMS over the contact (for the L2 norm)
  };

  /// Discrepancy between traction columns of two profiles of the same load, on a common
  /// grid of n points over both contacts, in x/a_ref (a_ref: the reference's half-width),
  /// L2 as the RMS per unit reference width 2 a_ref,
  /// both profiles evaluated at the same physical x (through x/a_H). The interpolation
  /// error is estimated by interpolating from every other node: the change is the error at
  /// twice the node spacing, a third of it the error at the spacing (order >= 2).
  TractionDiscrepancy traction_discrepancy(const TractionProfile &reference, const TractionProfile &other,
                                           bool shear, unsigned int n = 801);

  /// other - reference at the points t (in x/a_ref), each profile interpolated as in
  /// traction_discrepancy (so the plots show what the norms measure), with that
  /// interpolation's own error estimate at each point.
  struct TractionDifference
  {
    std::vector<double> difference, interpolation_error;
  };
  TractionDifference traction_difference_at(const TractionProfile &reference, const TractionProfile &other,
                                            bool shear, const std::vector<double> &t_over_reference_a);

  /// Stresses in an elastic half-plane, z >= 0 the depth below its surface, x along it, from
  /// surface tractions (Johnson's convention: compression negative; tau_xz on planes z =
  /// const in +x; a traction q in +x on the surface gives tau_xz(x, 0) = -q).
  struct HalfPlaneStress
  {
    double sigma_x = 0, sigma_z = 0, tau_xz = 0;
  };
  /// McEwen's closed forms (Johnson, Contact Mechanics, eqs. 4.49 and 7.5 with m, n of eq.
  /// 4.50) for the Hertz pressure p(x) = p0 sqrt(1 - x^2/a^2) ...
  HalfPlaneStress half_plane_hertz_pressure(double x, double z, double a, double p0);
  /// ... and for the tangential traction q(x) = q0 sqrt(1 - x^2/a^2) in +x.
  HalfPlaneStress half_plane_hertz_shear(double x, double z, double a, double q0);
  /// The Cattaneo-Mindlin line contact: Hertz pressure p0, a, and the shear f p0 sqrt(1 -
  /// x^2/a^2) - f p0 (c/a) sqrt(1 - x^2/c^2) (stick |x| < c, c/a = sqrt(1 - Q/(f P))), by
  /// superposition; c = a: no shear; c = 0: full sliding q = f p.
  HalfPlaneStress half_plane_cattaneo_mindlin(double x, double z, double a, double p0, double f, double c);

  /// The energy dissipated per cycle by a line (cylinder) contact of similar half-planes held
  /// at P while Q cycles between +Q* and -Q* (Mindlin-Deresiewicz in 2D), normalised as
  /// W* = W pi mu / (4 (1-nu) f^2 P^2):
  ///   W*(r) = r - r^2/2 + (1 - r) ln(1 - r) = sum_{n>=3} r^n/(n (n-1)),  r = Q*/(fP) in [0, 1],
  /// so W* ~ r^3/6 at small amplitude and W*(1) = 1/2 (README, "Fretting", for the derivation).
  /// Throws std::invalid_argument outside [0, 1].
  double mindlin_deresiewicz_line_energy(double r);

  /// The von Mises stress of a plane-strain state (sigma_zz given: nu (sigma_xx + sigma_yy)).
  inline double von_mises(double sxx, double syy, double sxy, double szz)
  {
    return std::sqrt(0.5 * ((sxx - syy) * (sxx - syy) + (syy - szz) * (syy - szz) + (szz - sxx) * (szz - sxx)) +
                     3 * sxy * sxy);
  }

  /// Positions of a profile's nodes in units of the reference's contact half-width.
  std::vector<double> x_over_reference_a(const TractionProfile &profile, const TractionProfile &reference);
} // namespace stripcheck::compare
