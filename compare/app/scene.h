// Scene files: deal.II ParameterHandler .prm files, parsed here into a plain struct so
// that nothing else in the front end needs deal.II.
//
// Units: any consistent set. Lengths (roller radius R, strip semi-thickness b) in one unit,
// shear modulus mu in force/length^2, normal load P per unit length of roller (force/length).
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace stripcheck::app
{
  /// Bad input: names the entry, its value and the rule. Exit code 2.
  class InputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  struct Scene
  {
    std::string name;   // file stem of the scene, used for the default output folder
    std::string regime; // frictionless | sliding | adhesive | frictional | mindlin | fretting

    double poisson_ratio = 0.3;
    double shear_modulus = 1.0;
    double roller_radius = 1000.0;
    double strip_semi_thickness = 1.0;

    double b_over_a = 1.0;     // target b/a; 0: use normal load
    double normal_load = 0.0;  // P per unit length; 0: use b over a
    double friction_coefficient = 0.2;
    double tangential_load_ratio = 0.0; // mindlin: Q/(fP); fretting: the amplitude Q*/(fP)
    unsigned int n_cycles = 2;          // fretting: full cycles Q* -> -Q* -> Q*

    unsigned int elements_per_half_width = 20;
    bool         bem_error_estimate      = true; // levels S/2, S/4 for the error bars
    bool         bem_mindlin_fixed_contact = false; // mindlin: the paper's fixed contact (bem::MindlinContact)
    bool         fem_error_estimate      = true; // two coarser meshes for the error bars
    double initial_b_over_a = 20.0;   // history regimes: where the march starts
    double b_over_a_step = 0.01;      // history regimes: relative growth of a per step
    double load_ratio_step = 0.02;    // mindlin, fretting: increment of Q/(fP)
    // The entry's 0: min(0.02, 3.2/S) (fretting 0.8/S), halved by run_bem while the run
    // breaks its stick zone (several zones where the regime has one), at most 3 times.
    bool   bem_automatic_load_ratio_step = false;

    // subsection fem (the finite-element model; see fem/fem.h)
    unsigned int fem_element_order = 2;                // Lagrange degree 1..4
    double fem_elements_per_hertz_half_width = 8;      // N: h = a_H/N in the contact zone
    // The entry's 0: run_fem_at picks N (fem_automatic_resolution_start, then refines until
    // the a/a_H and p_max/p_H error bars are at most fem_target_error); until then N = 8.
    bool   fem_automatic_resolution = false;
    double fem_target_error = 2e-3;                    // automatic N: the bars' target
    double fem_eccentricity_target = 0.01;             // automatic N, sliding: e/a bar / |e/a|
    bool   fem_automatic_load_increments = false;      // the entry's 0: max(40, 4N) at the N used
    double fem_strip_length_factor = 8;                // L_strip = 1.25 a_H + factor b
    double fem_roller_size_factor = 32;                // meshed roller square side = factor a_H
    double fem_grading_ratio = 1.25;                   // cell growth away from the contact
    bool   fem_centre_mesh = true;                     // mindlin, fretting: nodes symmetric about the contact centre
    // Not an entry: the FEM's uniform cells reach |x| >= factor a_H (fem::Problem::
    // contact_zone_factor); run_fem_once widens it where an eccentric contact reached the last
    // candidate.
    double fem_contact_zone_factor = 1.25;
    std::string fem_roller_model = "half-plane";       // | disc (fem/fem.h Problem::roller_model)
    double fem_hub_radius_factor = 0.1;                // disc: r_h/R
    std::string fem_contact_method = "augmented lagrangian"; // | penalty
    double fem_penalty_factor = 1e3;                   // eps = factor E/h
    double fem_tolerance = 1e-10;                      // max penetration / a_H
    unsigned int fem_max_iterations = 50;              // contact active-set iterations
    std::string fem_linear_solver = "direct";          // direct | amg cg
    unsigned int fem_load_increments = 40;             // P steps (history regimes); the entry's 0 = max(40, 4N)
    unsigned int fem_tangential_increments = 20;       // Q steps (mindlin)
    unsigned int fem_max_cutbacks = 8;                 // halvings of a failed step
    double fem_tangential_penalty_factor = 1e3;        // k_t = factor E/h (penalty)

    // subsection compare: tolerances of `stripcheck compare` (relative for a/a_H and
    // p_max/p_H, absolute otherwise; tractions in p_H, positions in x/a)
    double tolerance_a_over_aH = 0.01;
    double tolerance_peak_pressure = 0.01;
    double tolerance_eccentricity = 0.01;
    double tolerance_pressure_l2 = 0.01;
    double tolerance_pressure_linf = 0.05;
    double tolerance_shear_l2 = 0.01;
    double tolerance_shear_linf = 0.05;
    double tolerance_stick_boundary = 0.05;
    double tolerance_energy = 0.05; // fretting: energy per cycle, relative

    std::string resolved_prm; // the fully resolved parameters, as a .prm file
    /// Not a scene entry: the front end's choice under mpirun -np N > 1 (fem::Problem::
    /// use_all_ranks). true: every FEM solve of the scene runs on all ranks together (solve,
    /// compare); false: on the calling rank alone (converge spreads its solves over ranks).
    bool fem_on_all_ranks = true;
    /// Where the scene leaves the model's assumptions or its resolution (stderr, and the
    /// `warnings` of summary.json / comparison.json). Entries that concern only the FEM
    /// start with "FEM: ".
    std::vector<std::string> warnings;
  };

  /// The half-plane roller's error against the real disc, |FEM(disc)/FEM(half-plane) - 1| =
  /// C (a/R)^k, as measured by `stripcheck converge --study roller` (2026-12-16, frictionless,
  /// N = 16, the FEM's extrapolated values; fitted to a/R = 0.05, 0.1, 0.2, where the
  /// difference exceeds both error bars): a/a_H 0.381 (a/R)^1.98 +- 0.006 at b/a = 1 and 3
  /// (0.416 at b/a = 0.5), p_max/p_H 0.61 (a/R)^2.38 +- 0.26 at b/a = 1 (0.49 at 3, 0.70 at
  /// 0.5). The half-plane's a/a_H error passes 0.1 % at a/R = 0.048-0.050 and 1 % at
  /// 0.153-0.159; its p_max/p_H error 0.1 % at 0.064-0.067, 1 % at 0.168-0.180. A measured
  /// law quoted for warnings and the report's attribution, never applied as a correction.
  struct HalfPlaneErrorLaw
  {
    double C, k;
    double at(double a_over_R) const;
  };
  extern const HalfPlaneErrorLaw half_plane_error_a, half_plane_error_pmax;

  /// Fretting: the width of the reverse-slip zones at the amplitude r = Q*/(fP), in units of
  /// a: 1 - sqrt(1 - r), from Cattaneo's stick zone c/a = sqrt(1 - r) (half-plane). With fewer
  /// than `fretting_min_slip_zone_nodes` node spacings across it W* is not resolved (measured
  /// at r = 0.05, b/a = 50: 2 nodes -23 %, 4 nodes -5 %).
  double fretting_slip_zone_width(double tangential_load_ratio);
  /// The FEM's bound of the margin's exponent for stick boundaries located between nodes
  /// (compare::stick_zones_between_nodes): 1 in frictional, whose indentation boundary the
  /// FEM's nodes (a_H/(2N) apart) see with m ~ |c - x|^0.7 (b/a_H = 0.92, N = 16: the m^2 line
  /// 0.015 a inside the BEM's boundary, the fitted exponent 0.003 a; on b/a_H 0.2-1, N = 8-20
  /// the mean error 0.018 -> 0.009 a; README, Error bars); 1/2, the Cattaneo transition, where
  /// Q moves the boundaries (mindlin, fretting: a fitted exponent raised the FEM's median
  /// error from 0.005 to 0.008 a on the Mindlin battery). The BEM keeps 1/2 in every regime:
  /// the fitted exponent moved its frictional boundaries at S = 20-160 towards the S = 640
  /// values by 0.0002-0.011 a at b/a_H 0.2-0.92, but away at b/a = 1 (S = 20: 0.5229 ->
  /// 0.5500 a, the limit 0.5355; S = 160: 0.5360 -> 0.5372), where with 1/2 the change per
  /// doubling falls from S = 40 and with the fitted exponent it does not (measured 2026-12-22).
  double stick_zone_exponent_bound(const std::string &regime);
  /// The BEM's automatic Q/(fP) step is min(0.02, this/S): node spacings a stick boundary may
  /// move per step, 3.2 in mindlin and 0.8 in fretting (scene.cc says why).
  double automatic_load_ratio_spacings(const std::string &regime);
  /// The history regimes (adhesive, frictional, mindlin, fretting): the BEM marches in b/a,
  /// the FEM steps through a load history, and each has stick zones.
  bool is_history_regime(const std::string &regime);
  constexpr double fretting_min_slip_zone_nodes = 4.0;
  /// The a/R above which a scene is warned about the half-plane roller: where the measured
  /// a/a_H error passes 0.1 % (0.38 (a/R)^1.98 = 1e-3 at a/R = 0.050, b/a = 1).
  inline constexpr double half_plane_warning_a_over_R = 0.05;

  /// Parse SCENE.prm, then apply overrides ("path/entry=value"), then check every rule.
  Scene read_scene(const std::string &file, const std::vector<std::string> &overrides);

  /// The FEM's automatic load increments at N elements per a_H: max(40, 4N), so that the
  /// contact edge advances at most a quarter element per step.
  unsigned int automatic_load_increments(double elements_per_hertz_half_width);
  /// The warning of FEM load increments too few for the scene's N (fewer than 4N in a
  /// history regime), or "".
  std::string coarse_increments_warning(const Scene &scene);
  /// The largest N the FEM accepts for the scene's element order (N k <= 128 in every
  /// regime: beyond, minutes and gigabytes on one machine).
  double fem_max_elements_per_hertz_half_width(const Scene &scene);
  /// The scene as run with N elements per a_H (an automatic N resolved): N set, the automatic
  /// load increments at that N, and the echo (resolved_prm) saying so.
  Scene with_fem_resolution(const Scene &scene, double elements_per_hertz_half_width);
  /// The scene with the BEM's Q/(fP) step the run used (run_bem halves an automatic one while
  /// the stick zone breaks), for the echo.
  Scene with_bem_load_ratio_step(const Scene &scene, double load_ratio_step);

  /// A complete scene file with every entry, its default, allowed values and meaning.
  std::string default_scene_text();
} // namespace stripcheck::app
