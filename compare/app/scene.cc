// The only translation unit of the front end that sees deal.II: the scene format.
#include <algorithm>
#include "scene.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace stripcheck::app
{
  namespace
  {
    using dealii::ParameterHandler;
    using dealii::Patterns::Bool;
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;
    using dealii::Patterns::Selection;

    void declare(ParameterHandler &prm)
    {
      prm.declare_entry("regime", "frictionless",
                        Selection("frictionless|sliding|adhesive|frictional|mindlin|fretting"),
                        "Loading regime. frictionless: q = 0. sliding: steady sliding of the "
                        "roller in +x relative to the strip, q = f p everywhere. adhesive: full "
                        "stick during normal loading (incremental). frictional: Coulomb friction "
                        "f during normal loading, stick/slip zones (incremental). mindlin: "
                        "frictional loading, then a tangential force Q = (tangential load ratio) f P. "
                        "fretting: mindlin to Q* = (tangential load ratio) f P, then Q cycled "
                        "Q* -> -Q* -> Q* (load/cycles times) at constant P.");
      prm.enter_subsection("material");
      prm.declare_entry("poisson ratio", "0.3", Double(),
                        "Poisson ratio nu of roller and strip (same material), 0 <= nu < 0.5.");
      prm.declare_entry("shear modulus", "1", Double(),
                        "Shear modulus mu of roller and strip, > 0, in force/length^2.");
      prm.leave_subsection();
      prm.enter_subsection("geometry");
      prm.declare_entry("roller radius", "1000", Double(), "Roller radius R, > 0, length unit.");
      prm.declare_entry("strip semi-thickness", "1", Double(),
                        "Strip semi-thickness b, > 0 (strip 0 < y < b on a rigid frictionless "
                        "base; equivalently thickness 2b between two rollers).");
      prm.leave_subsection();
      prm.enter_subsection("load");
      prm.declare_entry("b over a", "1", Double(),
                        "Target b/a (a: contact half-width) at the end of normal loading; 0: "
                        "use normal load instead. Exactly one of the two must be > 0.");
      prm.declare_entry("normal load", "0", Double(),
                        "Normal load P per unit length (force/length); 0: use b over a.");
      prm.declare_entry("friction coefficient", "0.2", Double(),
                        "Coulomb friction coefficient f >= 0 (sliding, frictional, mindlin).");
      prm.declare_entry("tangential load ratio", "0", Double(),
                        "Q/(fP): mindlin 0 <= Q/(fP) < 1 (1 or more is gross sliding); fretting: the "
                        "amplitude Q*/(fP), 0 < ratio < 1.");
      prm.declare_entry("cycles", "2", Integer(),
                        "fretting: full load cycles Q* -> -Q* -> Q* after the first loading to Q*, "
                        "1 <= cycles <= 1000 (from the second on the loop repeats).");
      prm.leave_subsection();
      prm.enter_subsection("bem");
      prm.declare_entry("elements per half-width", "0", Integer(),
                        "S: the BEM uses 2S-1 nodal tractions over -a < x < a, 2 <= S <= 2000 "
                        "(<= 640 in the history regimes adhesive, frictional, mindlin, fretting). "
                        "0: automatic, 20, raised in strips thinner than b/a = 0.4 to 8 a/b (a "
                        "multiple of 4; a from b/a, or a_H when the scene gives the load) so that the "
                        "error estimate's coarsest level S/4 has a node spacing of at most b/2, and in "
                        "fretting with at least 8 nodes across the reverse-slip zones (about a (1 - sqrt(1 - "
                        "r)) wide); at most 640, 160 in the history regimes. The echo shows the S used.");
      prm.declare_entry("error estimate", "true", Bool(),
                        "Estimate the error of a/a_H, p_max/p_H, e/a and the stick-zone boundaries "
                        "from the same problem at S/2 and S/4 (first-order Richardson), and in the "
                        "history regimes the march's step error from S/2 at twice the b/a step "
                        "(adds about 15-40 % to their cost). false: no error bars (compare "
                        "then reports every quantity as unresolved).");
      prm.declare_entry("mindlin contact", "moving", Selection("moving|fixed"),
                        "mindlin: moving: as Q is raised and the contact's centre e shifts, the contact "
                        "moves over both bodies' material and a stuck point is a material point (as "
                        "in the fretting legs and in the FEM). fixed: the paper's reading, the contact "
                        "held on its material points and the roller's apex moved by e instead; it "
                        "differs from moving by about 0.24 % in p_max/p_H at b/a = 0.05 and by the "
                        "FEM's resolution at b/a >= 0.5 (README, BEM). `stripcheck paper` uses fixed.");
      prm.declare_entry("initial b over a", "20", Double(),
                        "History regimes: the b/a at which the incremental march starts "
                        "(there the contact is Hertzian and u_rel is linear in x). A target b/a at or above it "
                        "starts the march at 1.5 x the target instead (summary.json: march_start_b_over_a).");
      prm.declare_entry("load ratio step", "0", Double(),
                        "mindlin, fretting: the increment of Q/(fP) (each quarter cycle of fretting "
                        "in equal steps no larger), 1e-4 <= step <= 0.5. 0: automatic, min(0.02, 3.2/S) "
                        "in mindlin, so that a stick boundary moves by at most about three node spacings "
                        "a step (at S = 320 the step 0.02 broke thin strips' stick zone into 11 to 37 "
                        "zones), and min(0.02, 0.8/S) in fretting, whose cycles broke it at S = 160 with "
                        "0.02 and 0.01; the echo shows the step used.");
      prm.declare_entry("b over a step", "0", Double(),
                        "History regimes: relative growth of the contact half-width a per "
                        "load step, 0.001 <= step <= 0.2. 0: automatic, 0.04 in mindlin and "
                        "fretting (between steps of 0.0025 and 0.04 the normal loading's step "
                        "moves a/a_H, p_max/p_H, e/a, q_max and W* by at most 2e-6 and a stick "
                        "boundary by at most 3e-4 a), 0.01 in adhesive (0.04 moves q_max by 1e-4 p_H there), "
                        "min(0.01, max(0.0025, 0.8/S)) in frictional (its stick boundary lags by about the "
                        "step's advance: 0.006 a at b/a_H = 0.2, S = 160 with 0.01). The error bars add the march's own error from one more solve "
                        "at S/2 with twice the step; the echo shows the step used.");
      prm.leave_subsection();
      prm.enter_subsection("fem");
      prm.declare_entry("element order", "2", Integer(),
                        "Degree of the Lagrange elements (Q_k quadrilaterals), 1 <= k <= 4.");
      prm.declare_entry("elements per hertz half-width", "0", Double(),
                        "N: element size h = a_H/N in the uniformly meshed contact zone "
                        "(1.25 a_H square at the contact), 1 <= N <= 1000 (N k <= 128). 0 (default): automatic: N = max(8, 2 a_H/b), so that the error "
                        "estimate's coarsest level (about N/2) has h <= b, then refined until the a/a_H "
                        "and p_max/p_H error bars are at most the target error, up to that cap (each "
                        "refinement a new run; summary.json: resolution_attempts, target_met; the echo "
                        "shows the N used).");
      prm.declare_entry("target error", "0.002", Double(),
                        "Automatic N only: the largest a/a_H and p_max/p_H error bar it refines to, "
                        "1e-6 <= target <= 0.1.");
      prm.declare_entry("eccentricity target", "0.01", Double(),
                        "Automatic N only, sliding: it also refines until the e/a error bar is at most "
                        "this fraction of |e/a| (the Mindlin regime's e/a bar is too pessimistic to "
                        "refine on: README, Error bars), 0 <= target <= 1; 0: e/a is not refined on.");
      prm.declare_entry("strip length factor", "8", Double(),
                        "The meshed strip is 0 <= x <= L (half model) with L = 1.25 a_H + factor b; "
                        "its end x = L is free (the full model: -L <= x <= L, ends free). > 0.");
      prm.declare_entry("roller size factor", "32", Double(),
                        "The roller (a half-plane, as in the BEM) is meshed over a square of side "
                        "factor a_H loaded on its far sides by the half-plane (Flamant) traction of P. >= 2. "
                        "The default 32: at 16 the truncation moved p_max/p_H by 8e-6 and a/a_H by 1.2e-5 "
                        "(Mindlin b/a = 10, N = 18), beyond the error bars of a thick strip; from 32 to 64 by "
                        "2e-7, and 16 -> 32 costs about 1 % in time.");
      prm.declare_entry("roller model", "half-plane", Selection("half-plane|disc"),
                        "half-plane: the roller is the truncated half-plane of the BEM (square of side "
                        "roller size factor a_H, Flamant traction on its far sides, gap x^2/(2R)). disc: "
                        "the actual cylinder of radius R, pressed by P through a rigid hub (hub radius "
                        "factor) at its centre (the hub translates, does not rotate), free rim, gap R - "
                        "sqrt(R^2 - x^2); cells graded from h at the contact to about R/10. Needs "
                        "a_H <= R/4.");
      prm.declare_entry("hub radius factor", "0.1", Double(),
                        "disc: radius of the rigid hub r_h = factor R, 0 < factor <= 0.5. The hub's "
                        "rigidity stiffens the disc slightly: the diameter change approaches Johnson's "
                        "closed form as (r_h/R)^2 (measured) as r_h -> 0.");
      prm.declare_entry("grading ratio", "1.25", Double(),
                        "Growth of the cell size per cell away from the contact zone, 1 < q <= 2.");
      prm.declare_entry("centre mesh on contact", "true", Bool(),
                        "mindlin, fretting: place the contact zone's nodes symmetric about the "
                        "contact's centre, found by two solves at N/2 (or, with automatic N, from the "
                        "previous run's extrapolated edges), so that both edges fall at mirror "
                        "fractions of an element and their O(h) errors cancel in e. false: nodes "
                        "symmetric about the roller axis (x = 0). (sliding keeps the roller-axis mesh.)");
      prm.declare_entry("contact method", "augmented lagrangian", Selection("penalty|augmented lagrangian"),
                        "augmented lagrangian: Alart-Curnier semismooth Newton (primal-dual active "
                        "set), exact non-penetration. penalty: springs eps = (penalty factor) E/h.");
      prm.declare_entry("penalty factor", "1000", Double(),
                        "Penalty stiffness per unit area eps = factor E/h (penalty method; the "
                        "augmented Lagrangian uses it only to predict the active set), > 0.");
      prm.declare_entry("tolerance", "1e-10", Double(),
                        "Augmented Lagrangian: largest penetration allowed at convergence, relative "
                        "to a_H, 0 < tol < 1.");
      prm.declare_entry("max iterations", "50", Integer(),
                        "Most contact (active-set) iterations before giving up (exit 3), 1..10000.");
      prm.declare_entry("error estimate", "true", Bool(),
                        "Estimate the error of a/a_H, p_max/p_H, e/a and the stick-zone boundaries "
                        "from two coarser meshes (about 2/3 and 1/2 of N) on which the contact edge "
                        "sits at the same fraction of an element, by first-order Richardson "
                        "extrapolation; the headline numbers are the extrapolated ones. false: "
                        "the raw values only, no error bars.");
      prm.declare_entry("linear solver", "direct", Selection("direct|amg cg"),
                        "direct: sparse LU (Trilinos Amesos KLU), on the condensed history path "
                        "(every regime but a serial frictionless run) a sparse Cholesky (CHOLMOD). "
                        "amg cg: conjugate gradients with "
                        "Trilinos ML algebraic multigrid (for large meshes).");
      prm.declare_entry("load increments", "0", Integer(),
                        "adhesive, frictional, mindlin: normal-load steps P_k = P (k/n)^2 (a grows by "
                        "about a/n per step); the slip is measured from the last converged step. 0 (default): "
                        "max(40, 4N), so that the edge advances at most a quarter element per step (fewer "
                        "split one stick zone into several at N = 32); else 1..100000.");
      prm.declare_entry("tangential increments", "20", Integer(),
                        "mindlin: equal steps of Q up to Q = (tangential load ratio) f P. 1..100000.");
      prm.declare_entry("max cutbacks", "8", Integer(),
                        "A load step that fails is halved and retried from the last converged state (the "
                        "sub-step doubles again after a success), at most this many times in a row before the run stops (exit 3). 0..30.");
      prm.declare_entry("tangential penalty factor", "1000", Double(),
                        "Penalty method: tangential stick stiffness per unit area k_t = factor E/h, > 0.");
      prm.leave_subsection();
      prm.enter_subsection("compare");
      prm.declare_entry("a over aH tolerance", "0.01", Double(),
                        "compare: largest accepted relative difference in a/a_H between the solvers, > 0.");
      prm.declare_entry("peak pressure tolerance", "0.01", Double(),
                        "compare: largest accepted relative difference in p_max/p_H, > 0.");
      prm.declare_entry("eccentricity tolerance", "0.01", Double(),
                        "compare: largest accepted difference in e/a, > 0.");
      prm.declare_entry("pressure L2 tolerance", "0.01", Double(),
                        "compare: largest accepted RMS difference of p/p_H over the contact, > 0.");
      prm.declare_entry("pressure Linf tolerance", "0.05", Double(),
                        "compare: largest accepted max difference of p/p_H (largest at the edges), > 0.");
      prm.declare_entry("shear L2 tolerance", "0.01", Double(),
                        "compare: largest accepted RMS difference of q/p_H over the contact, > 0.");
      prm.declare_entry("shear Linf tolerance", "0.05", Double(),
                        "compare: largest accepted difference of q/p_H anywhere in the contact, > 0.");
      prm.declare_entry("stick boundary tolerance", "0.05", Double(),
                        "compare: largest accepted difference of each stick-zone boundary, in x/a, > 0.");
      prm.declare_entry("energy tolerance", "0.05", Double(),
                        "compare (fretting): largest accepted relative difference in the energy per cycle, > 0.");
      prm.leave_subsection();
    }

    // deal.II exception texts carry file/line/function boilerplate; keep the part a user
    // needs ("Additional information"), folded to one line.
    std::string message_of(const dealii::ExceptionBase &e)
    {
      std::string s = e.what();
      const auto  k = s.find("Additional information:");
      if (k != std::string::npos)
        s = s.substr(k + 23);
      std::string out;
      bool        space = false;
      for (char c : s)
        {
          if (c == '\n' || c == ' ' || c == '\t')
            space = !out.empty();
          else
            {
              if (space)
                out += ' ';
              out += c;
              space = false;
            }
        }
      for (const char *tail : {"--------", "Stacktrace:"})
        {
          const auto k2 = out.find(tail);
          if (k2 != std::string::npos)
            out = out.substr(0, k2);
        }
      while (!out.empty() && out.back() == ' ')
        out.pop_back();
      return out;
    }

    std::string fmt(double v)
    {
      std::ostringstream s;
      s << v;
      return s.str();
    }

    std::string current_section; // read_scene's current subsection, for the messages

    // ParameterHandler's own conversion errors (a denormal or out-of-range number, a huge
    // integer) become an input error naming the entry and its value.
    double read_double(ParameterHandler &prm, const std::string &entry)
    {
      try
        {
          return prm.get_double(entry);
        }
      catch (const dealii::ExceptionBase &)
        {
          throw InputError("entry '" + current_section + entry + "' = " + prm.get(entry) +
                           ": not a representable number (a double between 1e-300 and 1e300 in magnitude, or 0)");
        }
    }
    long read_integer(ParameterHandler &prm, const std::string &entry)
    {
      try
        {
          return prm.get_integer(entry);
        }
      catch (const dealii::ExceptionBase &)
        {
          throw InputError("entry '" + current_section + entry + "' = " + prm.get(entry) + ": not a representable integer");
        }
    }

    void require(bool ok, const std::string &entry, const std::string &value, const std::string &rule)
    {
      if (!ok)
        throw InputError("entry '" + entry + "' = " + value + ": " + rule);
    }

    void apply_override(ParameterHandler &prm, const std::string &assignment)
    {
      const auto eq = assignment.find('=');
      if (eq == std::string::npos)
        throw InputError("--set '" + assignment + "': must have the form \"path/entry=value\"");
      auto trim = [](std::string t) {
        const auto b = t.find_first_not_of(" \t");
        const auto e = t.find_last_not_of(" \t");
        return b == std::string::npos ? std::string() : t.substr(b, e - b + 1);
      };
      const std::string path  = trim(assignment.substr(0, eq));
      const std::string value = trim(assignment.substr(eq + 1));
      std::vector<std::string> parts;
      std::stringstream        ss(path);
      for (std::string item; std::getline(ss, item, '/');)
        parts.push_back(trim(item));
      if (parts.empty() || std::any_of(parts.begin(), parts.end(), [](const std::string &p) { return p.empty(); }))
        throw InputError("--set '" + assignment + "': the entry name '" + path +
                         "' is empty or has an empty part; the form is \"path/entry=value\"");
      unsigned int depth = 0;
      try
        {
          for (std::size_t i = 0; i + 1 < parts.size(); ++i, ++depth)
            prm.enter_subsection(parts[i]);
          prm.set(parts.back(), value);
        }
      catch (const dealii::ExceptionBase &e)
        {
          for (; depth > 0; --depth)
            prm.leave_subsection();
          throw InputError("--set '" + assignment + "': " + message_of(e));
        }
      for (; depth > 0; --depth)
        prm.leave_subsection();
    }
  } // namespace

  Scene read_scene(const std::string &file, const std::vector<std::string> &overrides)
  {
    if (!std::filesystem::is_regular_file(file))
      throw InputError("scene file '" + file + "': does not exist or is not a file");
    ParameterHandler prm;
    declare(prm);
    try
      {
        prm.parse_input(file, "", false, false);
      }
    catch (const dealii::ExceptionBase &e)
      {
        throw InputError("scene '" + file + "': " + message_of(e));
      }
    for (const auto &o : overrides)
      apply_override(prm, o);

    Scene s;
    s.name   = std::filesystem::path(file).stem().string();
    s.regime = prm.get("regime");
    prm.enter_subsection("material");
    current_section = "material/";
    s.poisson_ratio = read_double(prm, "poisson ratio");
    s.shear_modulus = read_double(prm, "shear modulus");
    prm.leave_subsection();
    current_section.clear();
    prm.enter_subsection("geometry");
    current_section = "geometry/";
    s.roller_radius        = read_double(prm, "roller radius");
    s.strip_semi_thickness = read_double(prm, "strip semi-thickness");
    prm.leave_subsection();
    current_section.clear();
    prm.enter_subsection("load");
    current_section = "load/";
    s.b_over_a              = read_double(prm, "b over a");
    s.normal_load           = read_double(prm, "normal load");
    s.friction_coefficient  = read_double(prm, "friction coefficient");
    s.tangential_load_ratio = read_double(prm, "tangential load ratio");
    const long n_cycles     = read_integer(prm, "cycles");
    prm.leave_subsection();
    current_section.clear();
    prm.enter_subsection("bem");
    current_section = "bem/";
    const long S          = read_integer(prm, "elements per half-width");
    s.initial_b_over_a    = read_double(prm, "initial b over a");
    s.bem_error_estimate  = prm.get_bool("error estimate");
    s.bem_mindlin_fixed_contact = prm.get("mindlin contact") == "fixed";
    s.b_over_a_step       = read_double(prm, "b over a step");
    s.load_ratio_step     = read_double(prm, "load ratio step");
    prm.leave_subsection();
    current_section.clear();
    prm.enter_subsection("fem");
    current_section = "fem/";
    const long fem_order                  = read_integer(prm, "element order");
    s.fem_elements_per_hertz_half_width   = read_double(prm, "elements per hertz half-width");
    s.fem_target_error                    = read_double(prm, "target error");
    s.fem_eccentricity_target             = read_double(prm, "eccentricity target");
    s.fem_strip_length_factor             = read_double(prm, "strip length factor");
    s.fem_roller_size_factor              = read_double(prm, "roller size factor");
    s.fem_grading_ratio                   = read_double(prm, "grading ratio");
    s.fem_centre_mesh                     = prm.get_bool("centre mesh on contact");
    s.fem_roller_model                    = prm.get("roller model");
    s.fem_hub_radius_factor               = read_double(prm, "hub radius factor");
    s.fem_contact_method                  = prm.get("contact method");
    s.fem_penalty_factor                  = read_double(prm, "penalty factor");
    s.fem_tolerance                       = read_double(prm, "tolerance");
    const long fem_max_iterations         = read_integer(prm, "max iterations");
    s.fem_linear_solver                   = prm.get("linear solver");
    s.fem_error_estimate                  = prm.get_bool("error estimate");
    const long fem_load_increments        = read_integer(prm, "load increments");
    const long fem_tangential_increments  = read_integer(prm, "tangential increments");
    const long fem_max_cutbacks           = read_integer(prm, "max cutbacks");
    s.fem_tangential_penalty_factor       = read_double(prm, "tangential penalty factor");
    prm.leave_subsection();
    current_section.clear();
    prm.enter_subsection("compare");
    current_section = "compare/";
    s.tolerance_a_over_aH         = read_double(prm, "a over aH tolerance");
    s.tolerance_peak_pressure     = read_double(prm, "peak pressure tolerance");
    s.tolerance_eccentricity      = read_double(prm, "eccentricity tolerance");
    s.tolerance_pressure_l2       = read_double(prm, "pressure L2 tolerance");
    s.tolerance_pressure_linf     = read_double(prm, "pressure Linf tolerance");
    s.tolerance_shear_l2          = read_double(prm, "shear L2 tolerance");
    s.tolerance_shear_linf        = read_double(prm, "shear Linf tolerance");
    s.tolerance_stick_boundary    = read_double(prm, "stick boundary tolerance");
    s.tolerance_energy            = read_double(prm, "energy tolerance");
    prm.leave_subsection();
    current_section.clear();

    auto finite = [](double v) { return std::isfinite(v); };
    require(finite(s.poisson_ratio) && s.poisson_ratio >= 0.0 && s.poisson_ratio < 0.5,
            "material/poisson ratio", fmt(s.poisson_ratio), "must satisfy 0 <= nu < 0.5");
    // Moduli and lengths over 200 decades; beyond that the derived load P = pi mu a_H^2 /
    // (4 (1 - nu) R) leaves double precision.
    require(finite(s.shear_modulus) && s.shear_modulus >= 1e-100 && s.shear_modulus <= 1e100,
            "material/shear modulus", fmt(s.shear_modulus), "must satisfy 1e-100 <= mu <= 1e100 (> 0; rescale the units)");
    require(finite(s.roller_radius) && s.roller_radius >= 1e-100 && s.roller_radius <= 1e100,
            "geometry/roller radius", fmt(s.roller_radius), "must be > 0 and satisfy 1e-100 <= R <= 1e100");
    require(finite(s.strip_semi_thickness) && s.strip_semi_thickness >= 1e-100 && s.strip_semi_thickness <= 1e100,
            "geometry/strip semi-thickness", fmt(s.strip_semi_thickness), "must be > 0");
    require(finite(s.b_over_a) && s.b_over_a >= 0.0, "load/b over a", fmt(s.b_over_a), "must be >= 0");
    require(finite(s.normal_load) && s.normal_load >= 0.0, "load/normal load", fmt(s.normal_load),
            "must be >= 0");
    require(!(s.b_over_a > 0.0 && s.normal_load > 0.0), "load/normal load", fmt(s.normal_load),
            "must be 0 when load/b over a (= " + fmt(s.b_over_a) + ") is > 0: give one of the two");
    require(s.b_over_a > 0.0 || s.normal_load > 0.0, "load/b over a", fmt(s.b_over_a),
            "one of load/b over a and load/normal load must be > 0");
    require(s.b_over_a == 0.0 || (s.b_over_a >= 0.01 && s.b_over_a <= 1e6), "load/b over a",
            fmt(s.b_over_a), "must lie in [0.01, 1e6], the range over which the strip kernels are verified");
    require(finite(s.friction_coefficient) && s.friction_coefficient >= 0.0,
            "load/friction coefficient", fmt(s.friction_coefficient), "must be >= 0");
    require(finite(s.tangential_load_ratio) && s.tangential_load_ratio >= 0.0,
            "load/tangential load ratio", fmt(s.tangential_load_ratio), "must be >= 0");
    if (s.regime == "mindlin")
      require(s.tangential_load_ratio < 1.0, "load/tangential load ratio", fmt(s.tangential_load_ratio),
              "Q/(fP) >= 1 is gross sliding, not a Mindlin problem: use regime = sliding, or a ratio < 1");
    if (s.regime == "fretting")
      require(s.tangential_load_ratio > 0.0 && s.tangential_load_ratio < 1.0, "load/tangential load ratio",
              fmt(s.tangential_load_ratio),
              "fretting needs an amplitude 0 < Q*/(fP) < 1 (0: nothing cycles; 1 or more is gross sliding)");
    require(n_cycles >= 1 && n_cycles <= 1000, "load/cycles", std::to_string(n_cycles),
            "must satisfy 1 <= cycles <= 1000");
    s.n_cycles = static_cast<unsigned int>(n_cycles);
    if (s.regime == "frictional" || s.regime == "mindlin" || s.regime == "fretting")
      require(s.friction_coefficient > 0.0, "load/friction coefficient", fmt(s.friction_coefficient),
              "must be > 0 for regime " + s.regime + " (f = 0 is the frictionless regime)");
    require(S == 0 || (S >= 2 && S <= 2000), "bem/elements per half-width", std::to_string(S),
            "must satisfy 2 <= S <= 2000 (or 0: automatic)");
    s.elements_per_half_width = static_cast<unsigned int>(S);
    require(finite(s.b_over_a_step) && s.b_over_a_step >= 0.0 && s.b_over_a_step <= 0.2,
            "bem/b over a step", fmt(s.b_over_a_step), "must satisfy 0.001 <= step <= 0.2 (or 0: automatic)");
    bool automatic_frictional_step = false;
    if (s.b_over_a_step == 0.0)
      {
        // Measured (README, Benchmarks): in mindlin and fretting the march's step moves a/a_H,
        // p_max, e/a, q_max and W* by at most 2e-6 between 0.0025 and 0.04 (b/a 0.2 .. 50,
        // S = 40 .. 80) and the stick boundaries by at most 3e-4 a (b/a = 50), far inside the
        // discretisation's bars; in frictional and adhesive the stick zone locked during the
        // normal loading carries its history and 0.04 moves q_max by 1e-4 p_H.
        // Frictional: refined with S below, once S is known (automatic_frictional_step).
        s.b_over_a_step = s.regime == "mindlin" || s.regime == "fretting" ? 0.04 : 0.01;
        automatic_frictional_step = s.regime == "frictional";
        prm.enter_subsection("bem");
        prm.set("b over a step", s.b_over_a_step);
        prm.leave_subsection();
      }
    require(finite(s.load_ratio_step) && (s.load_ratio_step == 0.0 || (s.load_ratio_step >= 1e-4 && s.load_ratio_step <= 0.5)),
            "bem/load ratio step", fmt(s.load_ratio_step), "must satisfy 1e-4 <= step <= 0.5 (or 0: automatic)");
    require(finite(s.initial_b_over_a) && s.initial_b_over_a > 0.0 && s.initial_b_over_a <= 1e6,
            "bem/initial b over a", fmt(s.initial_b_over_a), "must satisfy 0 < value <= 1e6");
    // A target at or above the march's start is not refused: the BEM starts the march at
    // 1.5 x the target by itself and reports where it started (march_start_b_over_a).
    const bool history = is_history_regime(s.regime);
    require(s.b_over_a_step >= 1e-3, "bem/b over a step", fmt(s.b_over_a_step),
            "must be >= 0.001 (smaller steps change nothing measurable and make the march take hours)");
    if (history)
      require(S <= 640, "bem/elements per half-width", std::to_string(S),
              "must be <= 640 in the history regimes (adhesive, frictional, mindlin, fretting): each of "
              "their hundreds of load steps solves a dense system of about 4S unknowns (O(S^2) a solve "
              "with the reused factorisation, O(S^3) a refactorisation), so S = 320 takes about 40 s, "
              "S = 640 several minutes and S = 2000 would take hours");

    require(fem_order >= 1 && fem_order <= 4, "fem/element order", std::to_string(fem_order),
            "must satisfy 1 <= order <= 4");
    s.fem_element_order = static_cast<unsigned int>(fem_order);
    require(finite(s.fem_elements_per_hertz_half_width) &&
              (s.fem_elements_per_hertz_half_width == 0 ||
               (s.fem_elements_per_hertz_half_width >= 1 && s.fem_elements_per_hertz_half_width <= 1000)),
            "fem/elements per hertz half-width", fmt(s.fem_elements_per_hertz_half_width),
            "must satisfy 1 <= N <= 1000 (or 0: automatic)");
    require(finite(s.fem_target_error) && s.fem_target_error >= 1e-6 && s.fem_target_error <= 0.1,
            "fem/target error", fmt(s.fem_target_error), "must satisfy 1e-6 <= target <= 0.1");
    require(finite(s.fem_eccentricity_target) && s.fem_eccentricity_target >= 0 && s.fem_eccentricity_target <= 1,
            "fem/eccentricity target", fmt(s.fem_eccentricity_target), "must satisfy 0 <= target <= 1");
    s.fem_automatic_resolution = s.fem_elements_per_hertz_half_width == 0;
    if (s.fem_automatic_resolution)
      s.fem_elements_per_hertz_half_width = 8; // until run_fem_at picks N (scene.h)
    {
      // The cost grows like (N k)^3 (direct factorisation of a 2D mesh): at N k = 128
      // (N = 64, k = 2) Mindlin takes 15 s and 0.93 GB, frictionless 3.6 s and 0.49 GB
      // (fem_max_elements_per_hertz_half_width).
      const double nk  = s.fem_elements_per_hertz_half_width * s.fem_element_order;
      const double cap = fem_max_elements_per_hertz_half_width(s) * s.fem_element_order;
      require(nk <= cap, "fem/elements per hertz half-width", fmt(s.fem_elements_per_hertz_half_width),
              "with element order " + std::to_string(s.fem_element_order) + " must satisfy N k <= " + fmt(cap) +
                " in regime " + s.regime + " (N k = " + fmt(nk) +
                " would take minutes and gigabytes on one machine: Mindlin N k = 128 takes about 15 s and 1 GB)");
    }
    require(finite(s.fem_strip_length_factor) && s.fem_strip_length_factor > 0.0 && s.fem_strip_length_factor <= 1000,
            "fem/strip length factor", fmt(s.fem_strip_length_factor),
            "must satisfy 0 < factor <= 1000 (beyond 1000 b the strip's far end changes nothing)");
    require(finite(s.fem_roller_size_factor) && s.fem_roller_size_factor >= 2.0 && s.fem_roller_size_factor <= 1000,
            "fem/roller size factor",
            fmt(s.fem_roller_size_factor), "must satisfy 2 <= factor <= 1000 (must be >= 2)");
    require(finite(s.fem_hub_radius_factor) && s.fem_hub_radius_factor > 0.0 && s.fem_hub_radius_factor <= 0.5,
            "fem/hub radius factor", fmt(s.fem_hub_radius_factor), "must satisfy 0 < r_h/R <= 0.5");
    require(finite(s.fem_grading_ratio) && s.fem_grading_ratio > 1.0 && s.fem_grading_ratio <= 2.0,
            "fem/grading ratio", fmt(s.fem_grading_ratio), "must satisfy 1 < q <= 2");
    require(finite(s.fem_penalty_factor) && s.fem_penalty_factor >= 1.0 && s.fem_penalty_factor <= 1e12,
            "fem/penalty factor", fmt(s.fem_penalty_factor),
            "must be > 0 and satisfy 1 <= factor <= 1e12 (softer springs than the bodies let them "
            "interpenetrate by more than the contact size; stiffer ones ruin the conditioning)");
    require(finite(s.fem_tolerance) && s.fem_tolerance > 0.0 && s.fem_tolerance < 1.0, "fem/tolerance",
            fmt(s.fem_tolerance), "must satisfy 0 < tol < 1");
    require(fem_max_iterations >= 1 && fem_max_iterations <= 10000, "fem/max iterations",
            std::to_string(fem_max_iterations), "must satisfy 1 <= n <= 10000");
    s.fem_max_iterations = static_cast<unsigned int>(fem_max_iterations);
    require(fem_load_increments >= 0 && fem_load_increments <= 100000, "fem/load increments",
            std::to_string(fem_load_increments), "must satisfy 0 (automatic) <= n <= 100000");
    s.fem_automatic_load_increments = fem_load_increments == 0;
    s.fem_load_increments           = fem_load_increments > 0 ? static_cast<unsigned int>(fem_load_increments)
                                                              : automatic_load_increments(s.fem_elements_per_hertz_half_width);
    require(fem_tangential_increments >= 1 && fem_tangential_increments <= 100000, "fem/tangential increments",
            std::to_string(fem_tangential_increments), "must satisfy 1 <= n <= 100000");
    s.fem_tangential_increments = static_cast<unsigned int>(fem_tangential_increments);
    require(fem_max_cutbacks >= 0 && fem_max_cutbacks <= 30, "fem/max cutbacks", std::to_string(fem_max_cutbacks),
            "must satisfy 0 <= n <= 30");
    s.fem_max_cutbacks = static_cast<unsigned int>(fem_max_cutbacks);
    require(finite(s.fem_tangential_penalty_factor) && s.fem_tangential_penalty_factor >= 1.0 &&
              s.fem_tangential_penalty_factor <= 1e12,
            "fem/tangential penalty factor", fmt(s.fem_tangential_penalty_factor),
            "must be > 0 and satisfy 1 <= factor <= 1e12");
    for (const auto &[entry, v] : {std::pair<const char *, double>{"compare/a over aH tolerance", s.tolerance_a_over_aH},
                                   {"compare/peak pressure tolerance", s.tolerance_peak_pressure},
                                   {"compare/eccentricity tolerance", s.tolerance_eccentricity},
                                   {"compare/pressure L2 tolerance", s.tolerance_pressure_l2},
                                   {"compare/pressure Linf tolerance", s.tolerance_pressure_linf},
                                   {"compare/shear L2 tolerance", s.tolerance_shear_l2},
                                   {"compare/shear Linf tolerance", s.tolerance_shear_linf},
                                   {"compare/stick boundary tolerance", s.tolerance_stick_boundary},
                                   {"compare/energy tolerance", s.tolerance_energy}})
      require(finite(v) && v > 0.0, entry, fmt(v), "must be > 0");

    // The contact half-width: a from b/a, or a_H from the load (a_H lies in [a, sqrt(2) a]).
    const double contact_half_width = s.normal_load > 0.0
                                        ? std::sqrt(4.0 * (1.0 - s.poisson_ratio) * s.normal_load *
                                                    s.roller_radius / (M_PI * s.shear_modulus))
                                        : s.strip_semi_thickness / s.b_over_a;
    // Warnings: where the scene leaves the model's assumptions or its resolution.
    {
      const double aH = contact_half_width;
      // The threshold is measured (scene.h, HalfPlaneErrorLaw: `converge --study roller`):
      // above a/R = 0.05 the half-plane roller's error in a/a_H exceeds 0.1 %.
      const double t = aH / s.roller_radius;
      if (t > half_plane_warning_a_over_R)
        s.warnings.push_back(
          "the contact half-width (about " + fmt(aH) + ") is not small against the roller radius " +
          fmt(s.roller_radius) + " (a/R about " + fmt(t) + " > " + fmt(half_plane_warning_a_over_R) + "): " +
          (s.fem_roller_model == "disc"
             ? "the BEM treats the roller as a half-plane (the FEM meshes the disc)"
             : "both solvers treat the roller as a half-plane (fem/roller model = disc meshes the real one)") +
          "; measured against the disc, that idealisation's error is about " +
          fmt(100 * half_plane_error_a.at(t)) + " % in a/a_H and " + fmt(100 * half_plane_error_pmax.at(t)) +
          " % in p_max/p_H here (0.1 % at a/R = 0.05, 1 % at 0.16; converge --study roller)");
      if (s.fem_roller_model == "disc")
        require(aH <= 0.25 * s.roller_radius, "fem/roller model", s.fem_roller_model,
                "needs a_H/R <= 0.25 (the scene has a_H/R about " + fmt(aH / s.roller_radius) +
                  "): the disc's paired rim, holding the contact zone 1.25 a_H, lies within |x| <= R/2");
      // An automatic N gets no thin-strip warning (its own bars decide how far it refines,
      // and say when the cap stops it); its increments are checked at the N it picks
      // (run_fem_at).
      const double b_over_aH = s.strip_semi_thickness / aH;
      const double n_thick   = b_over_aH * s.fem_elements_per_hertz_half_width;
      if (!s.fem_automatic_resolution && n_thick < 4.0)
        s.warnings.push_back("FEM: the strip is " + fmt(n_thick) +
                             " element sizes h = a_H/N thick (fewer than 4: its bending along x is not resolved, "
                             "whatever its layers resolve through the thickness); raise fem/elements per "
                             "hertz half-width to at least " + fmt(std::ceil(4.0 / b_over_aH)));
      // Near locking (lambda/mu = 2 nu/(1 - 2 nu) = 49 at nu = 0.49) the displacement
      // elements carry a second-order error of the strip's bulk besides the edges' first-order
      // one. The error bar's levels (about N/2 and 2N/3) resolve the edges' alike but not the
      // bulk's: at nu = 0.49 the a/a_H estimate sits 1e-4 to 2.6e-4 above the BEM's at N = 8
      // for b/a_H 2-10, and at b/a_H = 5, N = 9 and 10 the levels' edges lay on a straight
      // line in h, so the bar (3.1e-5 to 1.8e-4) fell short of the true error (1.4e-4),
      // frictionless and Mindlin alike. It covered at N = 8 and 11-28 there, at b/a_H 1, 2 and
      // 10, and at nu = 0.45 for b/a_H 1-10, N = 8-12 (measured 2026-12-22 against the BEM at
      // S = 320). The automatic N refines further at nu = 0.49 (its p_max bar is above 2e-3
      // below N = 12), so only a fixed N is warned.
      if (!s.fem_automatic_resolution && s.fem_error_estimate && s.poisson_ratio > 0.45 &&
          s.fem_elements_per_hertz_half_width < 12)
        s.warnings.push_back("FEM: nu = " + fmt(s.poisson_ratio) + " > 0.45 at N = " +
                             fmt(s.fem_elements_per_hertz_half_width) +
                             ": near locking the elements' bulk error is second order and the error bar's coarser "
                             "levels do not always see it (at nu = 0.49, b/a_H = 5, N = 9-10 the a/a_H bar was "
                             "0.2-0.8x the true error, 1.4e-4); raise fem/elements per hertz half-width to 12 or more");
      if (!s.fem_automatic_resolution && !coarse_increments_warning(s).empty())
        s.warnings.push_back(coarse_increments_warning(s));
    }

    if (S == 0)
      {
        // Automatic S: at S = 20 the error estimate's coarsest level (S/4 = 5) has a node
        // spacing a/5, larger than b below b/a = 0.2, where the triangle scheme is not yet
        // asymptotic and the bar is the whole correction (a/a_H bars 4.3e-3 at b/a = 0.2, S =
        // 20; 3.2e-3 at 0.05). 8 a/b elements give S/4 a spacing of b/2, where the three
        // levels are asymptotic (measured bars: b/a = 0.2, S = 40: 1.1e-4; 0.1, S = 80: 9e-5;
        // 0.05, S = 160: 5.2e-5; README, Error bars). The half-width comes from
        // b/a, or is bounded by a_H when the scene gives the load (a <= a_H: more elements,
        // never fewer).
        const double a_over_b = contact_half_width / s.strip_semi_thickness;
        const double cap = history ? 160.0 : 640.0;
        double want = 4.0 * std::ceil(2.0 * a_over_b - 1e-9);
        // Fretting: the reverse-slip zones, about a (1 - sqrt(1 - r)) wide (Cattaneo), get 8
        // nodes (r = 0.05, b/a = 50: W* is 23 % low with 2 nodes there, 5 % with 4).
        if (s.regime == "fretting")
          want = std::max(want, 4.0 * std::ceil(2.0 / fretting_slip_zone_width(s.tangential_load_ratio) - 1e-9));
        s.elements_per_half_width = static_cast<unsigned int>(std::max(20.0, std::min(cap, want)));
        prm.enter_subsection("bem");
        prm.set("elements per half-width", static_cast<long int>(s.elements_per_half_width));
        prm.leave_subsection();
      }
    if (automatic_frictional_step)
      {
        // Frictional: a slipping node sticks once its slip would oppose its traction, so a
        // stick boundary advancing through the contact lags by about the step's advance,
        // (c/a + d(c/a)/d ln a) x step x a, up to step x a: at b/a_H = 0.2 (c/a 0.59 -> 0.60
        // over the last 1 % of a) the boundary at S = 160 was 0.5938 a at the step 0.01 and
        // 0.6000 a at 0.005, 0.0025 and 0.00125 (measured 2026-12-22). 0.8/S keeps the lag
        // under a node spacing: 0.01 up to S = 80 (every automatic S from b/a = 0.1 up),
        // 0.005 at 160, 0.0025 at 320 (S = 320 in 9 s at b/a_H = 0.92), and no finer: at
        // S = 640 the step 0.0025 took 4.3 min (b/a_H = 0.2, bars off) and each halving about doubles
        // it; the lag there, about 1.5 node spacings, is in the march's step error of the bars.
        s.b_over_a_step = std::min(0.01, std::max(0.0025, 0.8 / s.elements_per_half_width));
        prm.enter_subsection("bem");
        prm.set("b over a step", s.b_over_a_step);
        prm.leave_subsection();
      }
    if (s.load_ratio_step == 0.0)
      {
        // Automatic Q/(fP) step: a step dr moves a Cattaneo stick boundary by about
        // dr/(2 c/a) a (c/a = sqrt(1 - Q/(fP))), 0.02 a at dr = 0.02 and c/a = 0.5: 3.2 node
        // spacings at S = 160, where the stick zones stay whole, and 6.4 at S = 320, where
        // Mindlin f = 0.6, Q/fP = 0.8 broke into 11 zones at b/a_H = 0.43 and 37 at 0.2 (and
        // p_max/p_H moved by 2.2e-4); at 0.01 and 0.005 one zone each, p_max/p_H within 2e-6
        // of each other (measured 2026-12-22). So the step keeps the move at 3.2 spacings:
        // unchanged (0.02) up to S = 160, the automatic S's cap in these regimes. The error
        // estimate's levels (S/2, S/4) keep the run's step.
        // Fretting 4x finer, 0.8 spacings: its cycles broke the stick zone at S = 160 with the
        // step 0.02 (b/a = 0.5, f = 0.3, Q*/fP = 0.6: 8 zones; b/a = 1: 2), at 0.01 still at b/a
        // = 0.5 (2 zones), at 0.005 into none; whole at S = 40 and 80 with 0.02, and at S = 320
        // with 0.0025 (measured 2026-12-22). So 0.02 up to S = 40 (the automatic S is 24 at
        // b/a >= 0.5), 0.005 at 160.
        // Where the run still breaks its stick zone (Mindlin f = 2, b/a = 1 at S = 320: 113
        // zones at 0.01, one at 0.005), run_bem halves the step.
        s.load_ratio_step = std::min(0.02, automatic_load_ratio_spacings(s.regime) / s.elements_per_half_width);
        s.bem_automatic_load_ratio_step = true;
        prm.enter_subsection("bem");
        prm.set("load ratio step", s.load_ratio_step);
        prm.leave_subsection();
      }
    if (s.regime == "fretting")
      {
        // The reverse-slip zones start at the edges (scene.h, fretting_slip_zone_width).
        const double width = fretting_slip_zone_width(s.tangential_load_ratio);
        const double n_bem = s.elements_per_half_width * width;
        const double n_fem = s.fem_elements_per_hertz_half_width * s.fem_element_order * width;
        if (n_bem < fretting_min_slip_zone_nodes)
          s.warnings.push_back("BEM: the reverse-slip zones at Q*/(fP) = " + fmt(s.tangential_load_ratio) +
                               " are about " + fmt(width) + " a wide, " + fmt(n_bem) +
                               " node spacings at S = " + std::to_string(s.elements_per_half_width) +
                               ": W* is not resolved (its error bar is left out); raise bem/elements per "
                               "half-width to at least " + fmt(std::ceil(fretting_min_slip_zone_nodes / width)));
        if (n_fem < fretting_min_slip_zone_nodes)
          s.warnings.push_back("FEM: the reverse-slip zones at Q*/(fP) = " + fmt(s.tangential_load_ratio) +
                               " are about " + fmt(width) + " a wide, " + fmt(n_fem) +
                               " node spacings: W* is not resolved; raise fem/elements per hertz half-width to "
                               "at least " + fmt(std::ceil(fretting_min_slip_zone_nodes / (width * s.fem_element_order))));
      }
    if (s.regime == "mindlin" && s.bem_mindlin_fixed_contact)
      s.warnings.push_back("BEM: bem/mindlin contact = fixed is the paper's reading (the contact held on its "
                           "material points while e shifts); the FEM moves the contact over the material, so "
                           "an FEM - BEM difference includes the two models' (p_max/p_H 0.24 % at b/a = 0.05, "
                           "Q/fP = 0.5; README, BEM); moving is the like-for-like choice");
    std::ostringstream out;
    prm.print_parameters(out, ParameterHandler::PRM);
    s.resolved_prm = out.str();
    return s;
  }

  std::string coarse_increments_warning(const Scene &s)
  {
    if (!is_history_regime(s.regime) || s.fem_load_increments >= 4.0 * s.fem_elements_per_hertz_half_width)
      return "";
    return "FEM: " + std::to_string(s.fem_load_increments) + " load increments for N = " +
           fmt(s.fem_elements_per_hertz_half_width) +
           " (fewer than 4N): the contact edge advances more than a quarter element per step, "
           "which can split a stick zone; set fem/load increments = 0 (automatic)";
  }

  unsigned int automatic_load_increments(double N)
  {
    return static_cast<unsigned int>(std::max(40.0, std::ceil(4.0 * N - 1e-9)));
  }

  double fem_max_elements_per_hertz_half_width(const Scene &s)
  {
    // N k <= 128 in every regime: the friction regimes were held to 64 while each load step
    // solved the whole mesh; condensed onto the contact pairs they take 15 s and 0.93 GB at
    // N = 64, k = 2 (Mindlin b/a_H = 0.92 with its error bars; frictionless 3.6 s, 0.49 GB;
    // measured 2026-12-21). Thin strips need it: the automatic N = 2 a_H/b is 50 at
    // b/a_H = 0.04, where the cap at 32 left the coarse levels' h above b.
    return 128.0 / s.fem_element_order;
  }

  namespace
  {
    // The echo (a resolved_prm) with one entry set to the value a run used.
    std::string echo_with(const std::string &resolved_prm, const std::string &subsection, const std::string &entry,
                          double value)
    {
      ParameterHandler prm;
      declare(prm);
      prm.parse_input_from_string(resolved_prm);
      prm.enter_subsection(subsection);
      prm.set(entry, value);
      prm.leave_subsection();
      std::ostringstream out;
      prm.print_parameters(out, ParameterHandler::PRM);
      return out.str();
    }
  } // namespace

  Scene with_fem_resolution(const Scene &scene, double N)
  {
    Scene s                             = scene;
    s.fem_elements_per_hertz_half_width = N;
    s.fem_automatic_resolution          = false;
    if (s.fem_automatic_load_increments)
      s.fem_load_increments = automatic_load_increments(N);
    // load increments 0 stays in the echo: max(40, 4N) at this N
    s.resolved_prm = echo_with(scene.resolved_prm, "fem", "elements per hertz half-width", N);
    return s;
  }

  Scene with_bem_load_ratio_step(const Scene &scene, double load_ratio_step)
  {
    Scene s           = scene;
    s.load_ratio_step = load_ratio_step;
    s.resolved_prm    = echo_with(scene.resolved_prm, "bem", "load ratio step", load_ratio_step);
    return s;
  }

  double automatic_load_ratio_spacings(const std::string &regime) { return regime == "fretting" ? 0.8 : 3.2; }

  const HalfPlaneErrorLaw half_plane_error_a{0.381, 1.98}, half_plane_error_pmax{0.61, 2.38};
  double fretting_slip_zone_width(double r) { return 1.0 - std::sqrt(1.0 - r); }
  double stick_zone_exponent_bound(const std::string &regime) { return regime == "frictional" ? 1.0 : 0.5; }
  bool   is_history_regime(const std::string &r)
  {
    return r == "adhesive" || r == "frictional" || r == "mindlin" || r == "fretting";
  }
  double HalfPlaneErrorLaw::at(double a_over_R) const { return C * std::pow(a_over_R, k); }

  std::string default_scene_text()
  {
    ParameterHandler prm;
    declare(prm);
    std::ostringstream out;
    out << "# stripcheck scene: every entry with its default, allowed values and meaning.\n";
    prm.print_parameters(out, ParameterHandler::OutputStyle(ParameterHandler::PRM |
                                                            ParameterHandler::KeepDeclarationOrder));
    return out.str();
  }
} // namespace stripcheck::app
