#include "compare/app/run_fem.h"

#include "compare/app/ranks.h"
#include "compare/app/run_bem.h"
#include "meshes/meshes.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <iomanip>
#include <sstream>
#include <tuple>

namespace stripcheck::app
{
  namespace
  {
    fem::ContactMethod parse_method(const std::string &s)
    {
      if (s == "penalty")
        return fem::ContactMethod::penalty;
      if (s == "augmented lagrangian")
        return fem::ContactMethod::augmented_lagrangian;
      throw InputError("entry 'fem/contact method' = " + s + ": must be penalty or augmented lagrangian");
    }
    fem::LinearSolver parse_solver(const std::string &s)
    {
      if (s == "direct")
        return fem::LinearSolver::direct;
      if (s == "amg cg")
        return fem::LinearSolver::amg_cg;
      throw InputError("entry 'fem/linear solver' = " + s + ": must be direct or amg cg");
    }
  } // namespace

  double scene_normal_load(const Scene &scene)
  {
    if (scene.normal_load > 0.0)
      return scene.normal_load;
    return run_bem(scene).normal_load;
  }

  fem::Problem fem_problem(const Scene &scene, double P)
  {
    fem::Problem p;
    if (scene.regime == "frictionless")
      p.regime = fem::Regime::frictionless;
    else if (scene.regime == "sliding")
      p.regime = fem::Regime::sliding;
    else if (scene.regime == "adhesive")
      p.regime = fem::Regime::adhesive;
    else if (scene.regime == "frictional")
      p.regime = fem::Regime::frictional;
    else if (scene.regime == "mindlin")
      p.regime = fem::Regime::mindlin;
    else if (scene.regime == "fretting")
      p.regime = fem::Regime::fretting;
    else
      throw InputError("entry 'regime' = " + scene.regime + ": unknown to the FEM");
    p.friction_coefficient          = scene.friction_coefficient;
    p.tangential_load_ratio         = scene.tangential_load_ratio;
    p.load_increments               = scene.fem_load_increments;
    p.tangential_increments         = scene.fem_tangential_increments;
    p.n_cycles                      = scene.n_cycles;
    p.max_cutbacks                  = scene.fem_max_cutbacks;
    p.tangential_penalty_factor     = scene.fem_tangential_penalty_factor;
    p.strip  = {scene.shear_modulus, scene.poisson_ratio};
    p.roller = p.strip;
    p.roller_radius                 = scene.roller_radius;
    p.strip_semi_thickness          = scene.strip_semi_thickness;
    p.normal_load                   = P;
    p.element_order                 = scene.fem_element_order;
    p.elements_per_hertz_half_width = scene.fem_elements_per_hertz_half_width;
    p.strip_length_factor           = scene.fem_strip_length_factor;
    p.roller_size_factor            = scene.fem_roller_size_factor;
    p.grading_ratio                 = scene.fem_grading_ratio;
    p.contact_zone_factor           = scene.fem_contact_zone_factor;
    p.roller_model = scene.fem_roller_model == "disc" ? meshes::Roller::disc : meshes::Roller::half_plane;
    p.hub_radius_factor = scene.fem_hub_radius_factor;
    p.method                        = parse_method(scene.fem_contact_method);
    p.penalty_factor                = scene.fem_penalty_factor;
    p.tolerance                     = scene.fem_tolerance;
    p.max_iterations                = scene.fem_max_iterations;
    p.linear_solver                 = parse_solver(scene.fem_linear_solver);
    if (scene.poisson_ratio > 0.49)
      throw InputError("entry 'material/poisson ratio' = " + compare::json_number(scene.poisson_ratio) +
                       ": the FEM needs nu <= 0.49 (its displacement elements lock as nu -> 0.5: at nu = 0.499 "
                       "p_max/p_H is 0.7 % low and at 0.4999 the pressure turns tensile); the BEM takes nu < 0.5 "
                       "(use solve --solver bem)");
    if (!(std::isnormal(P) && P < 1e300))
      throw InputError("the scene's normal load P = " + compare::json_number(P) +
                       " is not a normal double: rescale the units (material/shear modulus, geometry/roller "
                       "radius, geometry/strip semi-thickness)");
    const double aH = fem::hertz_half_width(P, p.roller_radius, p.strip.shear_modulus, p.strip.poisson_ratio);
    const double b_over_aH = p.strip_semi_thickness / aH;
    if (!(b_over_aH >= 0.01 && b_over_aH <= 1000))
      {
        std::ostringstream m;
        m << "entry 'load/" << (scene.normal_load > 0 ? "normal load' = " : "b over a' = ")
          << (scene.normal_load > 0 ? scene.normal_load : scene.b_over_a) << ": gives b/a_H = " << b_over_aH
          << "; the FEM needs 0.01 <= b/a_H <= 1000";
        throw InputError(m.str());
      }
    p.use_all_ranks = scene.fem_on_all_ranks;
    return p;
  }

  namespace
  {
    std::string state_word(fem::NodeState s)
    {
      return s == fem::NodeState::stick ? "stick" : s == fem::NodeState::slip ? "slip" : "open";
    }

    // Per-step log of a history run (one row per converged step).
    // The first columns are the BEM's steps.csv names and units (b_over_a, a_over_aH,
    // load_ratio = Q/fP, stick_start, stick_end in x/a, tangential_shift_2R_over_aH2 with
    // the step's own a_H); stick_start = stick_end = 0 when n_stick = 0.
    std::string fem_steps_csv(const fem::Result &r, double friction_coefficient, double b, double R)
    {
      std::ostringstream o;
      o.precision(10);
      o << "step,b_over_a,a_over_aH,load_ratio,stick_start,stick_end,tangential_shift_2R_over_aH2,normal_load,"
           "e_over_a,n_stick,n_slip,n_open,n_iterations,n_cutbacks,n_cycle_breaks,coulomb_violation,complementarity,"
           "normal_equilibrium,tangential_equilibrium,seconds,cycle\n";
      // cycle, as the BEM's: 0 through the normal loading and the first rise of Q (to Q* in
      // fretting), then k for the k-th Q* -> -Q* -> Q*: a new leg at each reversal of dQ.
      int    leg = 0, dir = 0;
      double prev_ratio = 0;
      for (const auto &st : r.steps)
        {
          const double ratio = friction_coefficient * st.normal_load > 0
                                 ? st.tangential_load / (friction_coefficient * st.normal_load)
                                 : 0.0;
          const int d = ratio > prev_ratio + 1e-12 ? 1 : ratio < prev_ratio - 1e-12 ? -1 : 0;
          if (d != 0 && dir != 0 && d != dir)
            ++leg;
          if (d != 0)
            dir = d;
          prev_ratio = ratio;
          const int cycle = (leg + 1) / 2;
          const double a = st.contact_half_width, c0 = -st.eccentricity;
          std::vector<double>      x;
          std::vector<std::string> w;
          if (!r.full_model)
            for (std::size_t k = st.nodes.size(); k-- > 1;)
              {
                x.push_back(-st.nodes[k].x / a);
                w.push_back(state_word(st.nodes[k].state));
              }
          for (const auto &n : st.nodes)
            if (r.full_model || n.x >= 0)
              {
                x.push_back((n.x - c0) / a);
                w.push_back(state_word(n.state));
              }
          const auto   zones = compare::stick_zones_from_states(x, w);
          const bool   any   = !zones.empty();
          const double x1 = any ? zones.front().first : 0.0, x2 = any ? zones.back().second : 0.0;
          const double fP = friction_coefficient * st.normal_load;
          const double aH_step = r.hertz_half_width * std::sqrt(st.normal_load / r.normal_load);
          o << st.index << ',' << b / a << ',' << a / aH_step << ',' << (fP > 0 ? st.tangential_load / fP : 0.0) << ','
            << (any ? x1 : 0.0) << ',' << (any ? x2 : 0.0) << ',' << st.tangential_shift * 2 * R / (aH_step * aH_step)
            << ',' << st.normal_load << ',' << st.eccentricity / a << ',' << st.n_stick << ',' << st.n_slip << ','
            << st.n_open << ',' << st.n_iterations << ',' << st.n_cutbacks << ',' << st.n_cycle_breaks << ','
            << st.coulomb_violation << ',' << st.complementarity << ',' << st.normal_equilibrium << ','
            << st.tangential_equilibrium << ',' << st.seconds << ',' << cycle << '\n';
        }
      return o.str();
    }
  } // namespace

  namespace
  {
    // Fretting: the energy per cycle two ways, as the BEM's (bem/history.cc): the work of the
    // pair shear forces on the slip increments, sum over steps and pairs of the trapezoidal
    // (-lambda_t) du_rel (-lambda_t: the nodal force on the strip in +x), and the loop area
    // of Q against the roller's translation delta_t, sum of Q d(delta_t) (trapezoidal). A
    // cycle runs between consecutive steps at Q = +Q* (the sub-steps of a cut-back step end
    // exactly on the step's target, so the turning points are steps). Normalised by
    // 4 (1-nu) f^2 P^2/(pi mu), the unit of energy_per_cycle_normalised.
    void add_fem_fretting_energy(const Scene &scene, const fem::Result &r, compare::TractionProfile &t)
    {
      const double f = scene.friction_coefficient, P = r.normal_load, Qs = scene.tangential_load_ratio * f * P;
      const double unit = 4.0 * (1.0 - scene.poisson_ratio) * f * f * P * P / (M_PI * scene.shear_modulus);
      std::vector<std::size_t> plus; // indices of the steps at +Q*
      std::vector<std::size_t> minus;
      for (std::size_t k = 0; k < r.steps.size(); ++k)
        {
          if (std::abs(r.steps[k].tangential_load - Qs) <= 1e-9 * Qs)
            plus.push_back(k);
          if (std::abs(r.steps[k].tangential_load + Qs) <= 1e-9 * Qs)
            minus.push_back(k);
        }
      std::vector<double> W_slip, W_loop;
      for (std::size_t c = 0; c + 1 < plus.size(); ++c)
        {
          double D = 0, L = 0;
          for (std::size_t k = plus[c] + 1; k <= plus[c + 1]; ++k)
            {
              const auto &a = r.steps[k - 1], &b = r.steps[k];
              for (std::size_t i = 0; i < b.nodes.size() && i < a.nodes.size(); ++i)
                D += -0.5 * (a.nodes[i].tangential_force + b.nodes[i].tangential_force) * (b.nodes[i].slip - a.nodes[i].slip);
              L += 0.5 * (a.tangential_load + b.tangential_load) * (b.tangential_shift - a.tangential_shift);
            }
          W_slip.push_back(D / unit);
          W_loop.push_back(L / unit);
        }
      if (W_slip.empty())
        return;
      t.extra_numbers.emplace_back("energy_per_cycle_normalised", W_slip.back());
      t.extra_numbers.emplace_back("energy_per_cycle_loop_normalised", W_loop.back());
      t.extra_numbers.emplace_back("energy_per_cycle", W_slip.back() * unit);
      t.extra_numbers.emplace_back("energy_per_cycle_loop", W_loop.back() * unit);
      t.extra_lists.emplace_back("energy_per_cycle_by_cycle", W_slip);
      t.extra_lists.emplace_back("energy_per_cycle_loop_by_cycle", W_loop);
    }
  } // namespace

  compare::TractionProfile fem_profile(const Scene &scene, const fem::Result &r)
  {
    compare::TractionProfile t;
    t.solver = "fem";
    t.regime = scene.regime;
    const double a = r.contact_half_width, pH = r.hertz_peak_pressure;
    const bool   history = r.regime != fem::Regime::frictionless;
    // x measured from the contact centre (the roller axis sits at x = 0 of the model, the
    // centre at -e), as the BEM's nodes.
    const double c0 = -r.eccentricity;
    std::vector<double> u_rel;
    auto add = [&](double x, double p, double q, const std::string &state, double slip) {
      t.x_over_a.push_back(x / a);
      t.p_over_pH.push_back(p / pH);
      t.q_over_pH.push_back(q / pH);
      t.state.push_back(state);
      u_rel.push_back(slip);
    };
    std::vector<const fem::ContactNode *> shown;
    for (const auto &n : r.nodes)
      if (std::abs(n.x - c0) <= 1.25 * a && (r.full_model || n.x >= 0))
        shown.push_back(&n);
    auto word = [&](const fem::ContactNode &n) {
      return history ? state_word(n.state) : (n.active ? std::string("slip") : std::string("open"));
    };
    if (!r.full_model)
      for (std::size_t k = shown.size(); k-- > 1;) // mirrored half, x < 0: p even, q and u_rel odd
        add(-shown[k]->x, shown[k]->pressure, -shown[k]->shear, word(*shown[k]), -shown[k]->slip);
    for (const auto *n : shown)
      add(n->x - c0, n->pressure, n->shear, word(*n), n->slip);
    t.b_over_a           = scene.strip_semi_thickness / a;
    t.a_over_aH          = a / r.hertz_half_width;
    t.e_over_a           = r.eccentricity / a;
    t.normal_load        = r.normal_load;
    t.contact_half_width = a;
    t.n_unknowns         = r.n_dofs;
    t.wall_seconds       = r.wall_seconds;
    unsigned int n_edge_stuck = 0; // below
    if (history)
      {
        // The outermost contact node alone sticking, between an open node outside and a
        // slipping one inside, is no stick zone: a node that closes in an increment has no
        // slip history yet, and its trial force, -c_t du over that one increment, lies inside a
        // cone f p that closed over the same increment, so it sticks whatever the increments
        // (frictional b/a_H = 0.92, N = 20: the zone [0.9864, 1] a with 4N, 6N and 8N
        // increments alike, the node's p 6e-5 p_H; the BEM and the finer meshes have one zone,
        // measured 2026-12-22). tractions.csv keeps the node's state; only the zones skip it.
        std::vector<std::string> zone_state = t.state;
        for (std::size_t i = 1; i + 1 < zone_state.size(); ++i)
          if (t.state[i] == "stick")
            for (const int outward : {-1, 1})
              if (t.x_over_a[i] * outward > 0 && t.state[i + outward] == "open" && t.state[i - outward] == "slip")
                {
                  zone_state[i] = "slip";
                  ++n_edge_stuck;
                }
        t.stick_zones = compare::stick_zones_between_nodes(
          t.x_over_a, t.p_over_pH, t.q_over_pH, zone_state,
          r.regime == fem::Regime::adhesive ? std::numeric_limits<double>::infinity() : scene.friction_coefficient,
          stick_zone_exponent_bound(scene.regime));
      }
    t.extra_numbers      = {{"n_dofs", r.n_dofs},
                       {"n_cells", r.n_cells},
                       {"nonlinear_iterations", r.nonlinear_iterations},
                       {"max_penetration_over_aH", r.max_penetration / r.hertz_half_width},
                       {"active_set_size", r.active_set_sizes.empty() ? 0 : r.active_set_sizes.back()},
                       {"contact_residual", r.contact_residual},
                       {"equilibrium_residual", std::abs(r.contact_force - r.normal_load) / r.normal_load},
                       {"hertz_half_width", r.hertz_half_width},
                       {"hertz_peak_pressure", r.hertz_peak_pressure},
                       {"element_size_over_aH", r.h / r.hertz_half_width},
                       {"elements_per_hertz_half_width", scene.fem_elements_per_hertz_half_width},
                       {"strip_length", r.strip_length},
                       {"roller_size", r.roller_size},
                       {"element_order", scene.fem_element_order},
                       {"assembly_seconds", r.assembly_seconds},
                       {"factorization_seconds", r.factorization_seconds},
                       {"solve_seconds", r.solve_seconds},
                       {"condensation_seconds", r.condensation_seconds}};
    if (scene.fem_roller_model == "disc")
      {
        // The disc's measures (fem.h): the diameter change against Johnson's eq. 5.36 for
        // this P, a and material (the centre approach under a diametral load, equal to the
        // diameter change under the hub load by Betti's theorem).
        const double nu = scene.poisson_ratio, mu = scene.shear_modulus, R = scene.roller_radius;
        const double johnson = -r.normal_load * (1 - nu) / (2 * M_PI * mu) * (2 * std::log(4 * R / a) - 1);
        const std::vector<std::pair<std::string, double>> more = {
          {"disc_diameter_change", r.disc_diameter_change},
          {"disc_diameter_change_johnson", johnson},
          {"disc_hub_approach", r.hub_approach},
          {"disc_hub_radius", r.hub_radius}};
        t.extra_numbers.insert(t.extra_numbers.end(), more.begin(), more.end());
      }
    if (history)
      {
        const double fP = scene.friction_coefficient * r.normal_load;
        const std::vector<std::pair<std::string, double>> more = {
          {"n_steps", static_cast<double>(r.steps.size())},
          {"n_cutbacks", r.n_cutbacks},
          {"n_cycle_breaks", r.n_cycle_breaks},
          {"n_candidate_pairs", r.n_candidate_pairs},
          {"max_coulomb_violation", r.max_coulomb_violation},
          {"max_complementarity", r.max_complementarity},
          {"tangential_load_over_fP", fP > 0 ? r.tangential_load / fP : 0.0},
          {"tangential_equilibrium", r.steps.empty() ? 0.0 : r.steps.back().tangential_equilibrium},
          {"tangential_shift", r.tangential_shift},
          {"tangential_shift_over_aH", r.tangential_shift / r.hertz_half_width},
          {"contact_moment_over_P_aH", r.contact_moment},
          {"full_model", r.full_model ? 1.0 : 0.0}};
        t.extra_numbers.insert(t.extra_numbers.end(), more.begin(), more.end());
        if (n_edge_stuck > 0)
          t.extra_numbers.emplace_back("edge_nodes_stuck_on_closing", n_edge_stuck);
        // u_rel in a_H^2/(2R), the BEM's unit and name (the slip of Hertzian stick is of that
        // order: x^2/(2R) at x = a_H).
        const double to_bem_unit = 2.0 * scene.roller_radius / (r.hertz_half_width * r.hertz_half_width);
        for (double &u : u_rel)
          u *= to_bem_unit;
        t.extra_columns = {{"u_rel_2R_over_aH2", u_rel}};
        t.extra_files.emplace_back("steps.csv", fem_steps_csv(r, scene.friction_coefficient, scene.strip_semi_thickness, scene.roller_radius));
        for (const auto &st : r.steps)
          {
            std::ostringstream o, name;
            o.precision(10);
            o << "x,pressure,shear,state,u_rel,gap\n";
            for (const auto &n : st.nodes)
              o << n.x << ',' << n.pressure << ',' << n.shear << ',' << state_word(n.state) << ',' << n.slip << ','
                << n.gap << '\n';
            name << "steps/step-" << std::setw(3) << std::setfill('0') << st.index << ".csv";
            t.extra_files.emplace_back(name.str(), o.str());
          }
        if (r.regime == fem::Regime::fretting)
          add_fem_fretting_energy(scene, r, t);
      }
    return t;
  }

  FemRun run_fem(const Scene &scene) { return run_fem_at(scene, scene_normal_load(scene)); }

  namespace
  {
    double right_edge_over_aH(const fem::Result &r)
    {
      return (r.full_model ? r.contact_half_width_right : r.contact_half_width) / r.hertz_half_width;
    }
    double left_edge_over_aH(const fem::Result &r)
    {
      return (r.full_model ? r.contact_half_width_left : r.contact_half_width) / r.hertz_half_width;
    }

    // One coarser level of the estimate: what estimate_errors reads of it.
    struct Level
    {
      double right = 0, left = 0; // edges over a_H
      double run_seconds = 0; // fem::Result::wall_seconds: the model's run, start-up excluded
      double pmax        = 0; // the profile's largest nodal p/p_H
      compare::TractionProfile profile; // wall_seconds: construction and run; no files
      // d = (a_right - a_left)/2 over a_H: the contact's centre, -e a (fem.h)
      double centre() const { return 0.5 * (right - left); }
    };

    // The contact zone's offset as the mesh takes it (meshes::Spec, |offset| <= h/2): the
    // nodes near the contact, o + j h, are the same set for o and o - h round(o/h).
    double mesh_offset_over_aH(double offset_over_aH, double N)
    {
      return offset_over_aH - std::round(offset_over_aH * N) / N;
    }

    Level coarse_level(const Scene &scene, double P, double N, double offset_over_aH)
    {
      Scene sl                             = scene;
      sl.fem_elements_per_hertz_half_width = N;
      // Under mpirun the levels are spread over the ranks (matched_levels): each on its rank
      // alone. Serial this changes nothing.
      if (ranks::n_ranks() > 1)
        sl.fem_on_all_ranks = false;
      const auto   tl = std::chrono::steady_clock::now();
      fem::Problem p  = fem_problem(sl, P);
      p.contact_zone_offset = mesh_offset_over_aH(offset_over_aH, N) * fem::mesh_spec(p).hertz_half_width;
      fem::StripRollerModel model(p);
      const fem::Result    &r = model.run();
      Level                 l;
      l.right        = right_edge_over_aH(r);
      l.left         = left_edge_over_aH(r);
      l.run_seconds  = r.wall_seconds;
      l.profile      = fem_profile(sl, r);
      l.profile.extra_files.clear();
      l.pmax         = l.profile.pmax_over_pH();
      l.profile.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - tl).count();
      return l;
    }

    // Two coarser meshes on which the contact edges sit at the same fractions of an element
    // as on the run's own mesh (see estimate_errors).
    struct MatchedLevels
    {
      double            N[2]      = {0, 0};
      double            offset[2] = {0, 0}; // the contact zone's offset over a_H (full model)
      Level             run[2];   // as used: solved, or interpolated between its last two solves
      unsigned int      n_solves = 0;
      compare::Estimate right, left; // the edges over a_H, extrapolated (half model: left = right)
      double            mismatch = 0; // the largest |edge - target| on a level's last solve, in elements
      bool              interpolated = false; // the last pass interpolated, not solved
      // The next level's (run[0]'s) p_max from the other of its last two solves (NaN: solved
      // once), which sat within a few hundredths of an element of the same placement
      // (estimate_pmax).
      double            next_level_other_pmax = std::nan("");
      // Its centre (a_right - a_left)/2 over a_H from the other of its last two solves, chosen
      // like next_level_other_pmax (NaN: solved once; e_estimate).
      double            next_level_other_centre = std::nan("");
    };

    // The matched levels, placed pass by pass (estimate_errors). Level i has N_i = N0 - k_i/A
    // elements per a_H, A = (A_R + A_L)/2 the mean of the edges over a_H, and (full model)
    // its contact zone's nodes offset by o_i a_H, o_i = (A_R - A_L)/2 (1 - N0/N_i), so that
    // both edges lie k_i whole elements nearer the contact's nodes than on the run's mesh:
    // (A_R - o_i) N_i = A_R N0 - k_i and (A_L + o_i) N_i = A_L N0 - k_i. One pair of meshes
    // serves both edges (4 solves a pass with a pair per edge, 2 with the offset). Each
    // pass's new solves are independent of one another, so under mpirun they are spread over
    // the ranks (ranks.h): the same levels, N for N, as serial, where they run in order.
    //
    // The passes are a fixed point that contracts by 0.15-0.2 a pass (Mindlin N = 32: 0.043,
    // 0.0086, 0.0017 elements left after passes 1-3; default scene 0.050, 0.0071, 0.0010;
    // measured 2026-12-16). From the third pass on, a level that has been solved twice is
    // not solved again: its edges are interpolated linearly between its last two solves, each
    // edge in its own mismatch u (elements, signed), to u = 0, and p_max with the mean of the
    // two edges' interpolation parameters; the extrapolation and the placement are iterated
    // to their common fixed point. (The raw edge is smooth in the fraction of an element at
    // which the true edge falls, away from a node entering the contact; the interpolation's
    // own error is second order in the two solves' mismatches.) A pass is solved when the
    // interpolation would reach further than one solve spacing beyond its solves.
    //
    // o0 is the run's own offset over a_H (run_fem_once: the mesh centred on the contact):
    // its edges lie at (A_R - o0) N0 and (A_L + o0) N0 elements from its nodes, and the
    // levels' offsets carry it, o_i = (A_R - A_L)/2 (1 - N0/N_i) + o0 N0/N_i.
    MatchedLevels matched_levels(const Scene &scene, double P, const fem::Result &r0, double o0, double k1, double k2)
    {
      const double  N0   = scene.fem_elements_per_hertz_half_width;
      const bool    full = r0.full_model;
      MatchedLevels m;
      const double  own_right = right_edge_over_aH(r0), own_left = left_edge_over_aH(r0); // at N0
      double        A_R = own_right, A_L = full ? own_left : own_right;
      auto          k   = [&](int i) { return i == 0 ? k1 : k2; };
      auto target_N = [&](int i) { return N0 - k(i) / (0.5 * (A_R + A_L)); };
      auto target_offset = [&](double N) { return full ? 0.5 * (A_R - A_L) * (1.0 - N0 / N) + o0 * N0 / N : 0.0; };
      struct Solve
      {
        double N = 0, offset = 0;
        Level  level;
      };
      std::vector<Solve> solves[2]; // each level's solves, in order
      // How far a solve of level i has its edges from where the current A_R, A_L want them,
      // in elements (signed: right, left).
      auto signed_mismatch = [&](int i, const Solve &s) {
        return std::pair{(A_R - s.offset) * s.N - ((A_R - o0) * N0 - k(i)),
                         full ? (A_L + s.offset) * s.N - ((A_L + o0) * N0 - k(i)) : 0.0};
      };
      auto mismatch = [&](int i) {
        const auto [right, left] = signed_mismatch(i, solves[i].back());
        return std::max(std::abs(right), std::abs(left));
      };
      auto extrapolate = [&]() {
        auto one = [&](double Level::*edge, double own) {
          return compare::richardson_first_order(
            {{1.0 / m.N[1], m.run[1].*edge}, {1.0 / m.N[0], m.run[0].*edge}, {1.0 / N0, own}});
        };
        m.right = one(&Level::right, own_right);
        m.left  = full ? one(&Level::left, own_left) : m.right;
        A_R     = m.right.value;
        A_L     = m.left.value;
      };
      // The interpolation's fixed point for the levels in want (the others keep their last
      // solve); false (and nothing changed) where it would reach too far.
      auto interpolate = [&](const std::vector<int> &want) {
        const MatchedLevels m_before = m;
        const double        A_R_before = A_R, A_L_before = A_L;
        bool                ok = true;
        for (int it = 0; it < 100 && ok; ++it)
          {
            const double last_R = A_R, last_L = A_L;
            for (const int i : want)
              {
                const Solve &a = solves[i][solves[i].size() - 2], &b = solves[i].back();
                const auto [ua_R, ua_L] = signed_mismatch(i, a);
                const auto [ub_R, ub_L] = signed_mismatch(i, b);
                // The parameter t (0 at a, 1 at b) at which u = 0: within [-1, 2], at most
                // one spacing beyond either solve.
                auto parameter = [&](double ua, double ub) {
                  const double t = ua / (ua - ub);
                  if (!(std::isfinite(t) && t >= -1.0 && t <= 2.0))
                    ok = false;
                  return t;
                };
                const double t_R = parameter(ua_R, ub_R), t_L = full ? parameter(ua_L, ub_L) : t_R;
                if (!ok)
                  break;
                auto   lerp = [](double x, double y, double t) { return x + t * (y - x); };
                Level &l    = m.run[i];
                l           = b.level; // its profile and time: the last solve's
                l.right     = lerp(a.level.right, b.level.right, t_R);
                l.left      = full ? lerp(a.level.left, b.level.left, t_L) : l.right;
                l.pmax      = lerp(a.level.pmax, b.level.pmax, 0.5 * (t_R + t_L));
                m.N[i]      = target_N(i);
                m.offset[i] = target_offset(m.N[i]);
              }
            if (!ok)
              break;
            extrapolate();
            if (std::abs(A_R - last_R) + std::abs(A_L - last_L) < 1e-14)
              return true;
          }
        m   = m_before;
        A_R = A_R_before;
        A_L = A_L_before;
        return false;
      };
      for (int pass = 0; pass < 6; ++pass)
        {
          std::vector<int> want;
          for (int i = 0; i < 2; ++i)
            // Matched to 0.002 of an element: the raw edge moves fast with the fraction
            // (default scene, N = 32: 6.8e-5 in a/a_H for 0.0077 in N near N = 15.75), so
            // at 0.005 the levels' mismatch left 1.8e-4 between the two finest's and the
            // two coarsest's extrapolations and the bar was 5.2e-4 at N = 32 against
            // 2.5e-4 at N = 16; at 0.002 it is 1.8e-4 (0.001 gives the same, with one
            // solve more), at one or two solves more (measured 2026-12-16).
            if (solves[i].empty() || mismatch(i) >= 0.002)
              want.push_back(i);
          if (want.empty())
            break;
          const bool twice = std::all_of(want.begin(), want.end(), [&](int i) { return solves[i].size() >= 2; });
          if (pass >= 2 && twice && interpolate(want))
            {
              m.interpolated = true;
              break;
            }
          std::vector<double> cost, N, offset;
          for (const int i : want)
            {
              N.push_back(target_N(i));
              offset.push_back(target_offset(N.back()));
              cost.push_back(N.back() * N.back());
            }
          std::vector<Level> got = ranks::spread<Level>(
            cost,
            [&](std::size_t j) {
              return coarse_level(scene, P, N[j], offset[j]);
            },
            [](ranks::Packer &p, const Level &l) {
              for (double v : {l.right, l.left, l.run_seconds, l.pmax})
                p.put(v);
              ranks::pack(p, l.profile);
            },
            [](ranks::Unpacker &u) {
              Level l;
              for (double *v : {&l.right, &l.left, &l.run_seconds, &l.pmax})
                *v = u.real();
              l.profile = ranks::unpack_profile(u);
              return l;
            });
          for (std::size_t j = 0; j < want.size(); ++j)
            {
              const int i = want[j];
              solves[i].push_back({N[j], offset[j], got[j]});
              m.run[i]    = got[j];
              m.N[i]      = N[j];
              m.offset[i] = offset[j];
              ++m.n_solves;
            }
          extrapolate();
        }
      // What the passes left (at most 6; they usually stop after 2-3): reported, since a
      // level placed at another fraction of an element carries another beta.
      m.mismatch = std::max(mismatch(0), mismatch(1));
      if (solves[0].size() >= 2)
        {
          // The solve not used as the level's value: the last but one where the last was used
          // as solved, the farther of the two where the pass interpolated.
          const Solve &a = solves[0][solves[0].size() - 2], &b = solves[0].back();
          auto farther = [](double from_a, double from_b, double used) {
            return std::abs(from_a - used) > std::abs(from_b - used) ? from_a : from_b;
          };
          m.next_level_other_pmax   = farther(a.level.pmax, b.level.pmax, m.run[0].pmax);
          m.next_level_other_centre = farther(a.level.centre(), b.level.centre(), m.run[0].centre());
        }
      return m;
    }

    // Beyond the 3-level remainder: the levels' meshes differ away from the contact in
    // whole cells (the uniform zone has ceil(1.25 N) of them, then the grading), so beta is
    // matched only approximately and the extrapolation leaves a few per cent of the
    // correction it made (measured up to 3 % for a/a_H on the default scene, N = 8 .. 32).
    // The error bar is never below 5 % of that correction.
    compare::Estimate with_floor(compare::Estimate e)
    {
      e.error = std::max(e.error, 0.05 * std::abs(e.value - e.raw));
      return e;
    }

    // What the parts of estimate_errors share: the run, its matched levels, its own edges
    // over a_H, the extrapolated edges (with their floor) and whether the levels are
    // pre-asymptotic (below).
    struct EstimateBasis
    {
      const Scene         &scene;
      const fem::Result   &r0;
      const MatchedLevels &levels;
      double               N0, own_right, own_left;
      compare::Estimate    er, el;
      bool                 pre_asymptotic;
      bool                 centred; // the run's mesh centred on the contact (run_fem_once)
    };

    // a/a_H: the mean of the two extrapolated edges.
    compare::Estimate a_estimate(const EstimateBasis &in)
    {
      compare::Estimate a;
      a.raw   = in.r0.contact_half_width / in.r0.hertz_half_width;
      a.value = 0.5 * (in.er.value + in.el.value);
      a.error = in.r0.full_model ? 0.5 * (in.er.error + in.el.error) : in.er.error;
      if (in.pre_asymptotic)
        a.error = std::max(a.error, std::abs(a.value - a.raw));
      return a;
    }

    // What estimate_pmax added to p_max's bar beyond the extrapolation's remainder (the
    // method's text names each that is not zero).
    struct PmaxTerms
    {
      double sampling   = 0; // the run's nodal-peak sampling error
      double stick_term = 0; // a stick boundary at the peak: the raw value's remainder at order 1/2
      double placement  = 0; // the levels' placement: the value's move with the next level's other solve

      // For the method text: " (p_max's plus ...)" naming each part that is not zero.
      std::string text() const
      {
        std::vector<std::string> parts;
        if (sampling > 0)
          parts.emplace_back("the nodal peaks' sampling errors, the run's and its next level's through the "
                             "extrapolation's weights");
        if (placement > 0)
          parts.emplace_back("the levels' placement, how far the value moves with the next level's p_max from its "
                             "other solve");
        if (stick_term > 0)
          parts.emplace_back("a stick boundary lying within two elements of the peak, the raw value's remainder at "
                             "order 1/2, |p_run - p_next|/(r^(1/2) - 1)");
        std::string t;
        for (const auto &part : parts)
          t += (t.empty() ? " (p_max's plus " : "; ") + part;
        return t.empty() ? t : t + ")";
      }
    };

    // Element orders 3-4: p_max's second-order extrapolation is not known to be asymptotic,
    // so its bar is at least the whole correction. The order 2 was measured for order-2
    // elements (and the BEM); at orders 3-4 the peak's raw error falls erratically, at
    // orders 3-9 (frictionless b/a = 10, nu = 0.49, order 3: +4.3e-5, +8.9e-5, +3.2e-5,
    // +1.2e-5, +3.6e-6, +3.1e-7, -1.9e-6 at N = 4, 5, 6, 8, 10, 12, 16 against the BEM at
    // S = 640), and the three levels can still line up as a clean second-order sequence:
    // at N = 8 the extrapolation moved the value by -4.4e-5, to 3.2e-5 from the truth,
    // with a bar of 1.9e-5 (the one bar short of 48 at the defaults, b/a 0.05-10, nu 0 and
    // 0.49, orders 2-4; measured 2026-12-22). With the correction in it the bar is 4.9e-5
    // (the correction and the levels' placement term).
    bool higher_order_pmax(const Scene &scene) { return scene.fem_element_order >= 3; }

    // p_max/p_H into t (its raw value is the run's profile's).
    PmaxTerms estimate_pmax(const EstimateBasis &in, compare::TractionProfile &t)
    {
      // p_max at a fixed load converges at second order (as in the BEM): with first order the
      // extrapolation overshot by about the raw error (b/a 3 and 20, measured 2026-12).
      // (The profiles' largest nodal p/p_H: r.pmax / r.hertz_peak_pressure.)
      t.pmax_over_pH_estimate = with_floor(compare::richardson({{1.0 / in.levels.N[1], in.levels.run[1].pmax},
                                                                 {1.0 / in.levels.N[0], in.levels.run[0].pmax},
                                                                 {1.0 / in.N0, t.pmax_over_pH()}},
                                                                2.0));
      compare::Estimate &p = t.pmax_over_pH_estimate;
      if (in.pre_asymptotic || higher_order_pmax(in.scene)) // see estimate_errors and higher_order_pmax
        p.error = std::max(p.error, std::abs(p.value - p.raw));
      // The nodal peak's sampling error: an off-centre peak (sliding, mindlin, fretting) falls
      // between nodes, and the largest nodal value lies below it by up to |p''| h^2/8, in a
      // sawtooth with N that Richardson cannot remove (Mindlin b/a = 1, N = 8: the bar was 9e-5
      // against a true error of 1.6e-4 from the BEM's peak located between nodes at S = 160).
      // The parabola through the peak node and its neighbours measures it; it is added to the
      // bar, not to the value, because the FE nodal pressures vary by about 2e-4 p_H from mesh
      // to mesh and the parabola's vertex amplifies that (sliding b/a = 0.5, N = 8: the vertex-
      // based value was 2x further from the BEM's, 1.4e-3 against 6.8e-4). Zero where the peak
      // sits on a node by symmetry.
      // The extrapolation combines the run's nodal peak and its next level's with the weights
      // r^2/(r^2 - 1) and -1/(r^2 - 1), r = N0/N_1, and each carries its own sampling error,
      // so the bar gets both through those weights (at r = 1.41 about 2x the run's plus the
      // level's). With the run's alone the sliding b/a = 0.5 bar at N = 8 was 1.16e-3 on a
      // true error of 1.20e-3 (the levels' sampling offsets differ; measured 2026-12-16).
      auto         sampling_of = [](const compare::TractionProfile &p) {
        return std::abs(compare::peak_between_nodes(p.x_over_a, p.p_over_pH) - p.pmax_over_pH());
      };
      const double sampling = sampling_of(t), sampling_level = sampling_of(in.levels.run[0].profile);
      const double r2       = (in.N0 / in.levels.N[0]) * (in.N0 / in.levels.N[0]);
      p.error += (r2 * sampling + sampling_level) / (r2 - 1.0);
      t.extra_numbers.emplace_back("pmax_over_pH_node_sampling", sampling);
      // The levels' placement: p_max depends on where the edge falls in its element more
      // steeply than the edge itself, and not smoothly at the scale the placement is matched
      // to (frictionless b/a = 0.05, N = 55: the next level's two solves at N = 37.343 and
      // 37.290, 0.04 elements apart, gave p_max 2.5e-5 apart, and a third solve at the placed
      // N = 37.2815 gave 7.9e-6 below the interpolation between them; the estimate was
      // 5.4e-6 off the BEM's S = 640 value with a bar of 2.1e-6, measured 2026-12-22). So the
      // bar adds how far the value moves when the next level's p_max is taken from its other
      // solve (MatchedLevels::next_level_other_pmax). The coarsest level enters the value only through
      // the remainder, which is in the bar already.
      double placement = 0.0;
      if (std::isfinite(in.levels.next_level_other_pmax))
        placement = std::abs(compare::richardson({{1.0 / in.levels.N[1], in.levels.run[1].pmax},
                                                  {1.0 / in.levels.N[0], in.levels.next_level_other_pmax},
                                                  {1.0 / in.N0, t.pmax_over_pH()}},
                                                 2.0)
                               .value -
                             p.value);
      p.error += placement;
      t.extra_numbers.emplace_back("pmax_over_pH_placement_term", placement);
      // A stick boundary at the peak. q has a square-root cusp there (Cattaneo-Mindlin: q - q(c)
      // ~ (c - x)^(1/2) inside the stick zone), and in a strip q reaches p (the strip's
      // normal-tangential coupling), so near the boundary p is not smooth and the FE's nodal
      // stick/slip states jump with the mesh: p_max is not second order there. Thin strips,
      // where the stick zone starts at the peak (Mindlin b/a_H = 0.43, the BEM's stick zone
      // [-0.0065, 0.79] a): the raw p_max is off by -2.2e-3, -1.1e-3, -1.0e-4 at N = 8, 16, 32 against the
      // BEM's S = 640 value, and solves 0.1 element apart differ by up to 1e-3 (N = 5.11, 5.20).
      // Where a boundary lies within two elements of the nodal peak the bar adds the raw
      // value's remainder at order 1/2, q's own cusp, the slowest its nodal values converge:
      // |p0 - p1|/(r^(1/2) - 1), r = N0/N_1. Measured 2026-12-22 on 144 Mindlin runs (b/a_H
      // 0.16-10, N = 8-28; f = 0.2, Q/fP = 0.5 and f = 0.6, Q/fP = 0.8; the BEM at S = 320):
      // without it the bar fell short in 15, down to 0.19x; at order 1 in 5 (0.75x at
      // b/a_H = 0.43, N = 13, the automatic N); at order 1/2 in 3, thick strips at b/a 5-10,
      // N = 18, by 1e-5, the 16 a_H roller's truncation (8e-6 in p_max), and in none on the
      // 32 a_H roller with the placement term above. The value stays the second-order
      // extrapolation: the raw value was further off.
      const double h_over_a = in.r0.hertz_half_width / (in.N0 * in.r0.contact_half_width);
      double       x_peak   = 0.0;
      if (!t.p_over_pH.empty())
        x_peak = t.x_over_a[static_cast<std::size_t>(std::max_element(t.p_over_pH.begin(), t.p_over_pH.end()) -
                                                     t.p_over_pH.begin())];
      bool boundary_at_peak = false;
      for (const auto &[x1, x2] : t.stick_zones)
        boundary_at_peak = boundary_at_peak || std::min(std::abs(x1 - x_peak), std::abs(x2 - x_peak)) < 2.0 * h_over_a;
      const double stick_term =
        boundary_at_peak ? std::abs(t.pmax_over_pH() - in.levels.run[0].pmax) / (std::sqrt(in.N0 / in.levels.N[0]) - 1.0)
                         : 0.0;
      p.error += stick_term;
      t.extra_numbers.emplace_back("pmax_over_pH_stick_boundary_term", stick_term);
      return {sampling, stick_term, placement};
    }

    // The error of d = (a_right - a_left)/2 over a_H extrapolated at second order on the mesh
    // centred on the contact (e_estimate), from d's own levels (coarsest first, the run last).
    // The centring cancels d's first-order terms only as far as the centre is right (the
    // secant centre is within about 1 % of the extrapolated one, run_fem_once) and the two
    // edges' beta are mirror images, so d may keep part of a first-order term. If it kept all
    // of it (d = d* + A h), the second-order extrapolation would be off by exactly its
    // distance from the first-order one, |v2 - v1|; with none of it, by the second-order
    // remainder. The bar is the sum of the two, plus how far the value moves when the next
    // level's d is taken from its other solve (as for p_max: the stick/slip partition moves
    // a node between solves a few hundredths of an element apart). Until 2026-12-22 e's bar
    // was the edges' bars summed, whose errors are alike and cancel in d: on the Mindlin
    // battery below it was 3.6-1600x the true error, median 70x (b/a = 10, N = 8: e/a
    // -0.00191 +- 0.00103 on a true error of 4e-7). On 86 Mindlin runs (f = 0.2, Q/fP = 0.5:
    // b/a_H 0.16-0.92 at nu 0.3, 5 at nu 0, 10 at nu 0.3, N = 8-28; f = 0.6, Q/fP = 0.8:
    // b/a_H 0.2, 0.43, 1, 2 at nu 0, 5 at nu 0.49, 10, N = 8-24; against the BEM at S = 320,
    // the same final load, the true error taken as at least the BEM's own bar) this bar
    // covers all 86 at 1.11x or more, median 5.7x; the second-order remainder alone fell
    // short in 10 (0.36-0.98x), the first-order one in 8 (measured 2026-12-22).
    double centred_d_error(const EstimateBasis &in, const std::vector<std::pair<double, double>> &d_levels,
                           const compare::Estimate &d_second_order)
    {
      const compare::Estimate second = with_floor(d_second_order);
      const compare::Estimate first  = compare::richardson_first_order(d_levels);
      double                  placement = 0.0;
      if (std::isfinite(in.levels.next_level_other_centre))
        {
          std::vector<std::pair<double, double>> other = d_levels;
          other[1].second                             = in.levels.next_level_other_centre;
          placement = std::abs(compare::richardson(other, 2.0).value - second.value);
        }
      return second.error + std::abs(second.value - first.value) + placement;
    }

    // e/a from the two extrapolated edges (a: the a/a_H estimate); e_own_sequence: its bar
    // from e's own sequence over the levels (below).
    compare::Estimate e_estimate(const EstimateBasis &in, const compare::Estimate &a, bool e_own_sequence)
    {
      compare::Estimate e;
      e.raw = in.r0.eccentricity / in.r0.contact_half_width;
      if (in.r0.full_model)
        {
          // d = (A_R - A_L)/2 on each level, the run's last: e = -d/a (fem.h).
          const std::vector<std::pair<double, double>> d_levels = {
            {1.0 / in.levels.N[1], in.levels.run[1].centre()},
            {1.0 / in.levels.N[0], in.levels.run[0].centre()},
            {1.0 / in.N0, 0.5 * (in.own_right - in.own_left)}};
          // On the mesh centred on the contact (run_fem_once) the edges sit at mirror
          // fractions and the first-order terms of d = (A_R - A_L)/2 cancel: d converges at
          // second order, and its first-order extrapolation (the edges' difference, above)
          // overshoots. Sliding b/a_H = 2, nu = 0, f = 0.3 (centred for the measurement),
          // d's error in a_H: raw +4.7e-5, +3.4e-5, +2.4e-5, +1.6e-5 at N = 8, 10, 12, 16;
          // first-order -6.0e-5, -5.3e-5, -3.2e-5, -1.4e-5; second-order +6e-6, -2e-6,
          // +1.6e-6, +4e-6. So e comes from d's own second-order extrapolation. On the
          // Mindlin battery (50 runs) e/a is then within 0.17 % (0.53 % first order; 0.31 %
          // on 56 runs on the 32 a_H roller), with its bar from centred_d_error (d's
          // second-order remainder alone fell short in 6 of the 50, 0.4-0.82x, as in sliding
          // in 5 of 55; measured 2026-12-22).
          // Elsewhere d's first-order extrapolation is the extrapolated edges' difference.
          const compare::Estimate d_second_order = compare::richardson(d_levels, 2.0);
          e.value = in.centred ? -d_second_order.value / a.value : -0.5 * (in.er.value - in.el.value) / a.value;
          // Where every contact node slips (sliding), e's own sequence is first order like the
          // edges': d = (A_R - A_L)/2 on each level, whose Richardson is the edges'
          // difference (linear), with the remainder and floor of d itself. The two edges'
          // errors are alike and cancel in d, so the edges' bars summed overstated e's 5-17x
          // on the sliding battery (b/a 0.2-10, N = 8), d's own bar 2.9-3.6x (measured
          // 2026-12-17, against the BEM at S = 640). With a stick zone (mindlin, fretting)
          // on the roller-axis mesh the edges' bars summed are kept: there the stick/slip partition
          // moved node by node with N and e followed it in a sawtooth (b/a = 1: 1.07, 1.35,
          // 0.22 % off at N = 8, 10, 12) that d's three levels did not see (0.6x the true
          // error at b/a = 1, N = 8; 0.5x at b/a = 10, N = 20). On the mesh centred on the
          // contact (run_fem_once) d's first-order bar still fell short twice in 68 runs
          // (0.62x at b/a_H = 0.92, N = 24, f = 0.2; 0.79x at b/a_H = 2, nu = 0, N = 12,
          // f = 0.6, Q/fP = 0.8), where the edges' bars
          // summed cover all 68, at 4.7x the true error or more (measured 2026-12-22 against
          // the moving-contact BEM at S = 320; README, "Error bars"); on the centred mesh the
          // bar is centred_d_error.
          if (e_own_sequence)
            e.error = with_floor(compare::richardson_first_order(d_levels)).error / a.value;
          else if (in.centred)
            e.error = centred_d_error(in, d_levels, d_second_order) / a.value;
          else
            e.error = 0.5 * (in.er.error + in.el.error) / a.value;
          e.error += std::abs(e.value) * a.error / a.value;
          if (in.pre_asymptotic)
            e.error = std::max(e.error, std::abs(e.value - e.raw));
        }
      else
        e.error = 1e-12; // the half model is symmetric: e = 0 to round-off
      return e;
    }

    constexpr double step_margin = 3.0; // the load stepping's bar: 3 |v(2 dt) - v(dt)| (below)

    // The load stepping's error (history regimes): every level shares the run's
    // increments, so the levels cannot see it. The model marches its own condensed system
    // once more with half the increments (fem::Problem::step_check: the run's mesh and
    // factorisation, so it costs one march, and under mpirun it runs on another rank beside
    // the run's), and the bars get the change. (Until 2026-12-17 the first pass's finer
    // level was solved again instead: one more solve of about 0.66 N, at a mesh whose
    // stepping error is not the run's.) First order in the step
    // would make the error at the run's step |v(2 dt) - v(dt)|, but the stepping is not yet
    // asymptotic at the default increments (adhesive, b/a = 0.343, N = 10: p_max/p_H moved
    // by 7.4e-5 and 6.7e-5 from 40 to 80 to 160 increments, while its error against the BEM
    // was 2.6e-4 at 40 and the levels' bar 9.4e-6; at N = 16, 24 with 256, 400 increments
    // the FEM reaches the BEM's 1.33341 within 4e-5; measured 2026-12-17), so each bar gets
    // 3 |v(2 dt) - v(dt)|, the margin the levels' remainder carries too.
    // Returns the final state's profile with half the increments (empty when not computed).
    compare::TractionProfile add_step_errors(const EstimateBasis &in, compare::TractionProfile &t)
    {
      const fem::Result::HalvedIncrements &hv = in.r0.halved_increments;
      const bool                           stepped = hv.computed;
      double                               step_a = 0, step_p = 0, step_e = 0;
      compare::TractionProfile             halved; // the final state with half the increments
      if (stepped)
        {
          fem::Result rh = in.r0; // fem_profile reads the final state and the run's constants
          rh.steps.clear();
          rh.nodes                    = hv.nodes;
          rh.contact_half_width       = hv.contact_half_width;
          rh.eccentricity             = hv.eccentricity;
          rh.contact_half_width_right = hv.contact_half_width_right;
          rh.contact_half_width_left  = hv.contact_half_width_left;
          halved                      = fem_profile(in.scene, rh);
          const double hr = right_edge_over_aH(rh), hl = left_edge_over_aH(rh);
          step_a = step_margin * std::abs(0.5 * (hr + hl) - 0.5 * (in.own_right + in.own_left));
          step_p = step_margin * std::abs(halved.pmax_over_pH() - t.pmax_over_pH());
          step_e = in.r0.full_model ? step_margin * std::abs(0.5 * ((hr - hl) - (in.own_right - in.own_left))) /
                                        t.a_over_aH_estimate.value :
                                      0.0;
          t.a_over_aH_estimate.error += step_a;
          t.pmax_over_pH_estimate.error += step_p;
          t.e_over_a_estimate.error += step_e;
          t.extra_numbers.emplace_back("step_error_a_over_aH", step_a);
          t.extra_numbers.emplace_back("step_error_pmax_over_pH", step_p);
          t.extra_numbers.emplace_back("step_error_e_over_a", step_e);
        }
      return halved;
    }

    // The stick boundaries' bars (and fretting's energy per cycle's) from the next level and
    // the halved increments; the next level's profile becomes t's coarser one.
    void estimate_stick_zones_and_energy(const EstimateBasis &in, const compare::TractionProfile &halved,
                                         compare::TractionProfile &t)
    {
      compare::TractionProfile c = in.levels.run[0].profile;
      if (!t.stick_zones.empty())
        {
          // Boundaries are in x/a; the floor is one node spacing h/(k a). The sub-node location
          // lies between the last stick and the first slip node, but that pair is the discrete
          // Coulomb states', which sit up to a node from the exact ones: on 380 boundaries
          // (Mindlin, frictional, adhesive; b/a_H 0.2-10, nu 0-0.49, N = 8-28; against the BEM
          // at S = 320) the FEM's were up to 0.91 node spacings off (10 % beyond 0.46), and with
          // a floor of half a spacing 21 bars fell short (0.6-0.99x; frictional b/a_H = 0.43,
          // N = 10: 0.034 a off, bar 0.030 a), none with one spacing (measured 2026-12-22).
          const double node = 1.0 / (in.N0 * in.scene.fem_element_order * t.a_over_aH_estimate.value);
          t.stick_zones_error =
            compare::stick_zone_errors(t.stick_zones, c.stick_zones, 1.0 / in.N0, 1.0 / in.levels.N[0], node);
          // Plus the load stepping's move of each boundary (as for the numbers above).
          const auto &zh = halved.stick_zones, &zf = t.stick_zones;
          if (in.r0.halved_increments.computed && zh.size() == zf.size() && t.stick_zones_error.size() == zh.size())
            for (std::size_t i = 0; i < zh.size(); ++i)
              {
                t.stick_zones_error[i].first += step_margin * std::abs(zh[i].first - zf[i].first);
                t.stick_zones_error[i].second += step_margin * std::abs(zh[i].second - zf[i].second);
              }
        }
      if (in.scene.regime == "fretting")
        {
          // The energy per cycle's error bar: first order from the coarser level (the rule of
          // compare's W* check), |W - W_c|/(h_c/h - 1), normalised like W*.
          const double W = t.extra("energy_per_cycle_normalised"), Wc = c.extra("energy_per_cycle_normalised");
          t.extra_numbers.emplace_back("energy_per_cycle_normalised_error",
                                       std::abs(W - Wc) / (in.N0 / in.levels.N[0] - 1.0));
        }
      t.coarser.push_back(std::move(c));
      t.coarser_h_ratio = in.N0 / in.levels.N[0];
    }

    // The error_estimate_method text: what was solved and how each bar is formed.
    std::string estimate_method(const EstimateBasis &in, const PmaxTerms &pmax_terms, bool e_own_sequence)
    {
      const fem::Result::HalvedIncrements &hv = in.r0.halved_increments;
      std::ostringstream                   m;
      m << "FEM at N = " << in.levels.N[1] << ", " << in.levels.N[0] << " and " << in.N0 << " elements per a_H (";
      if (in.r0.full_model)
        m << "their contact zones' nodes offset by " << mesh_offset_over_aH(in.levels.offset[1], in.levels.N[1])
          << " and " << mesh_offset_over_aH(in.levels.offset[0], in.levels.N[0])
          << " a_H: both edges at the fractions of an element they have on the run's mesh; ";
      else
        m << "the edge at the same fraction of an element on every level; ";
      m << in.levels.n_solves << " coarse solves"
        << (in.levels.interpolated ? ", the last placement interpolated linearly between each level's last two solves" : "")
        << (in.centred ? "); Richardson in h of the two finest (first order for the edges and a, second for "
                         "e, from (a_right - a_left)/2 on each level, whose first-order terms the centred mesh "
                         "cancels, and for p_max; e's bar that extrapolation's remainder plus its distance from "
                         "the first-order one plus its change with the next level's other solve)"
                       : "); Richardson in h of the two finest (first order for the edges, a and e, second for p_max)")
        << ", error 3x the asymptotic remainder implied by the coarsest and at least 5 % of the correction"
        << pmax_terms.text()
        << (in.pre_asymptotic ? " and, the coarsest level's element size exceeding b (not yet asymptotic), at least "
                                "the whole correction"
                              : "")
        << (!in.pre_asymptotic && higher_order_pmax(in.scene)
              ? "; p_max's at least its whole correction (at element orders above 2 its second-order "
                "extrapolation is not known to be asymptotic)"
              : "")
        << (e_own_sequence ? "; e's bar from e's own sequence, (a_right - a_left)/2 on each level" : "")
        << "; stick boundaries" << (in.scene.regime == "frictional" ? " (located with the margin's exponent fitted)" : "")
        << ": max(a node spacing, first-order change from the next level)"
        << (hv.computed ? "; plus the load stepping's error, 3x the change of the run's own mesh with half the "
                          "increments (one march more)"
                        : "")
        << (hv.failure.empty() ? ""
                               : "; the load stepping's error not estimated: half the increments did not converge (" +
                                   hv.failure + ")");
      return m.str();
    }

    // The FEM's error bars from two coarser meshes (fem.h, Result::contact_half_width): the
    // raw edge is off by beta(xi) h, beta depending on the fraction xi of an element at which
    // the true edge falls. On meshes with N_i = N - k_i/A (A = a/a_H, k_i whole numbers of
    // elements) the true edge sits at the same xi, so the error is first order with one
    // constant and Richardson in h = a_H/N removes it. A is not known in advance: the levels
    // are placed with the raw A, then again with the extrapolated A until the mismatch is
    // below 0.002 of an element (two or three passes). The full model's two edges fall at
    // different fractions: its levels also move the contact zone's nodes sideways
    // (matched_levels) so that one pair of meshes matches both, and a and e are formed from
    // the two extrapolated edges.
    //
    // run_offset: the run's mesh offset over a_H, as the mesh took it (|offset| <= h/2).
    void estimate_errors(const Scene &scene, double P, const fem::Result &r0, double run_offset, bool centred,
                         compare::TractionProfile &t)
    {
      const double N0 = scene.fem_elements_per_hertz_half_width;
      const double own_right = right_edge_over_aH(r0), own_left = left_edge_over_aH(r0); // the run's edges
      const double x0        = std::min(own_right, own_left) * N0;                        // elements
      const double k1 = std::round(x0 / 3.0), k2 = std::round(x0 / 2.0);
      if (!(k1 >= 1 && k2 > k1 && x0 - k2 >= 2.0))
        {
          t.error_estimate_method = "not estimated: the contact spans " + compare::json_number(x0) +
                                    " elements (at least 4 are needed for two coarser levels)";
          return;
        }
      const MatchedLevels levels = matched_levels(scene, P, r0, run_offset, k1, k2);
      // As in the BEM: levels whose element size at the contact, a_H/N, exceeds the strip's
      // semi-thickness b do not resolve the strip's own length scale, so they are not in the
      // asymptotic range and the extrapolation is not trusted beyond its correction: the error
      // bar is at least the whole correction (b/a = 0.05, N = 8: the 3-level bar was 4 % below
      // the true error at element order 2 and 2x below at orders 3-4; measured 2026-12-16).
      const EstimateBasis in{scene,
                             r0,
                             levels,
                             N0,
                             own_right,
                             own_left,
                             with_floor(levels.right),
                             with_floor(levels.left),
                             r0.hertz_half_width / levels.N[1] > scene.strip_semi_thickness,
                             centred};
      t.a_over_aH_estimate  = a_estimate(in);
      const PmaxTerms pmax_terms = estimate_pmax(in, t);
      // e's bar from e's own sequence in sliding (e_estimate).
      const bool e_own_sequence = r0.full_model && scene.regime == "sliding";
      t.e_over_a_estimate       = e_estimate(in, t.a_over_aH_estimate, e_own_sequence);
      const compare::TractionProfile halved = add_step_errors(in, t);
      estimate_stick_zones_and_energy(in, halved, t);
      t.error_estimate_method = estimate_method(in, pmax_terms, e_own_sequence);
      t.extra_numbers.emplace_back("error_estimate_solves", levels.n_solves);
      t.extra_numbers.emplace_back("error_estimate_level_mismatch", levels.mismatch);
      // The levels the estimate extrapolates over, coarsest first and the run last: their N
      // and raw values, so that a reader can redo the extrapolation.
      t.extra_lists.emplace_back("error_estimate_level_N", std::vector<double>{levels.N[1], levels.N[0], N0});
      t.extra_lists.emplace_back("error_estimate_level_pmax_over_pH",
                                 std::vector<double>{levels.run[1].pmax, levels.run[0].pmax, t.pmax_over_pH()});
      t.extra_lists.emplace_back("error_estimate_level_right_edge_over_aH",
                                 std::vector<double>{levels.run[1].right, levels.run[0].right, own_right});
      t.extra_lists.emplace_back("error_estimate_level_left_edge_over_aH",
                                 std::vector<double>{levels.run[1].left, levels.run[0].left, own_left});
      // Cost growth t ~ h^-q between the coarsest level and the run, both their model's run
      // alone: the widest span the run has. (The next level, about 0.7 N, against the whole
      // run with its start-up and output gave q = 4 and predicted 6x the measured time of
      // N = 32 from N = 8; this gives q = 2.2 and 13 s against 9.2 s measured, Mindlin b/a = 1.)
      // The growth steepens with N (measured there: q = 1.4 over N = 4..8, 2.1 over 8..16, 2.5
      // over 16..32; the direct solver's asymptotic rate is 3), and timings on a loaded
      // machine are noisy: the prediction is an estimate to within a few times.
      const double own = t.extra("own_solve_seconds");
      if (own > 0 && levels.run[1].run_seconds > 0 && N0 > levels.N[1])
        t.extra_numbers.emplace_back("cost_growth_order",
                                     std::log(own / levels.run[1].run_seconds) / std::log(N0 / levels.N[1]));
    }
  } // namespace

  namespace
  {
    // Stresses along the line of symmetry x = 0 (strip and roller) and the strip-base
    // interface y = 0, in p_H, beside the half-plane (McEwen) field of the same load: Hertz
    // pressure (a_H, p_H) with, for sliding, q = f p and, for mindlin, the Cattaneo-Mindlin
    // shear (c/a = sqrt(1 - Q/(f P))); none in the frictionless, adhesive and frictional
    // regimes, whose half-plane limit (similar materials) carries no shear. Johnson's (x, z)
    // has z = b - y into the strip, so sigma_yy = sigma_z and sigma_xy = -tau_xz; the roller's
    // half-plane field at height z' above the contact is the strip's at depth z' (the pair is
    // symmetric under a half turn about the contact centre, and x = 0 maps to itself).
    void add_subsurface_files(const Scene &scene, const fem::Result &r, const fem::StripRollerModel &model,
                              compare::TractionProfile &t)
    {
      const double aH = r.hertz_half_width, pH = r.hertz_peak_pressure, b = scene.strip_semi_thickness;
      const double nu = scene.poisson_ratio;
      const double f  = scene.regime == "sliding" || scene.regime == "mindlin" ? scene.friction_coefficient : 0.0;
      const double c  = scene.regime == "mindlin" ? aH * std::sqrt(std::max(0.0, 1.0 - scene.tangential_load_ratio))
                      : scene.regime == "sliding" ? 0.0
                                                   : aH;
      auto derived = [&](double sxx, double syy, double sxy, double szz, double &vm, double &tmax) {
        vm   = compare::von_mises(sxx, syy, sxy, szz);
        tmax = std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
      };
      // How the strip changes them (summary.json): the largest von Mises on the strip's axis
      // and its depth, FEM and half-plane, over the same points.
      double vm_max = 0, vm_depth = 0, hvm_max = 0, hvm_depth = 0;
      auto rows = [&](const std::vector<fem::StripRollerModel::StressSample> &v, bool axis) {
        std::ostringstream o;
        o << std::setprecision(8)
          << (axis ? "y_over_aH,depth_over_aH,body," : "x_over_aH,depth_over_aH,body,")
          << "sigma_xx,sigma_yy,sigma_xy,von_mises,tau_max,half_plane_sigma_xx,half_plane_sigma_yy,"
             "half_plane_sigma_xy,half_plane_von_mises,half_plane_tau_max\n";
        for (const auto &sm : v)
          {
            const double depth = std::abs(sm.y - b); // from the contact surface into the body
            const auto   h     = compare::half_plane_cattaneo_mindlin(sm.x, depth, aH, pH, f, c);
            const double hxx = h.sigma_x, hyy = h.sigma_z, hxy = -h.tau_xz, hzz = nu * (hxx + hyy);
            double       vm, tm, hvm, htm;
            derived(sm.stress_xx, sm.stress_yy, sm.stress_xy, sm.stress_zz, vm, tm);
            derived(hxx, hyy, hxy, hzz, hvm, htm);
            if (axis && sm.body == 0)
              {
                if (vm > vm_max)
                  std::tie(vm_max, vm_depth) = std::pair{vm, depth};
                if (hvm > hvm_max)
                  std::tie(hvm_max, hvm_depth) = std::pair{hvm, depth};
              }
            o << (axis ? sm.y : sm.x) / aH << ',' << depth / aH << ',' << (sm.body ? "roller" : "strip") << ','
              << sm.stress_xx / pH << ',' << sm.stress_yy / pH << ',' << sm.stress_xy / pH << ',' << vm / pH << ','
              << tm / pH << ',' << hxx / pH << ',' << hyy / pH << ',' << hxy / pH << ',' << hvm / pH << ','
              << htm / pH << '\n';
          }
        return o.str();
      };
      t.extra_files.emplace_back("subsurface_axis.csv", rows(model.stresses_on_symmetry_line(std::max(b, 4.0 * aH)), true));
      t.extra_files.emplace_back("subsurface_base.csv", rows(model.stresses_on_base(6.0 * aH), false));
      t.extra_numbers.insert(t.extra_numbers.end(), {{"axis_max_von_mises_over_pH", vm_max / pH},
                                                     {"axis_max_von_mises_depth_over_aH", vm_depth / aH},
                                                     {"half_plane_axis_max_von_mises_over_pH", hvm_max / pH},
                                                     {"half_plane_axis_max_von_mises_depth_over_aH", hvm_depth / aH}});
    }
  } // namespace

  std::string subsurface_plot_script(const std::string &prefix, const std::string &title, double b_over_aH)
  {
    std::ostringstream g;
    const char *col[4] = {"#1f77b4", "#d62728", "#2ca02c", "#000000"};
    const char *name[4] = {"{/Symbol s}_{xx}", "{/Symbol s}_{yy}", "{/Symbol s}_{xy}", "von Mises"};
    g << "set terminal pngcairo size 1200,600 font 'Sans,11'\nset output '" << prefix << "subsurface.png'\n"
      << "set datafile separator ','\nset grid\nset multiplot layout 1,2 title '" << title
      << ": FEM stresses (solid) and the half-plane field of the same load (dashed)'\n"
      << "set title 'along the line of symmetry x = 0 (strip below, roller above the contact)'\n"
      << "set xlabel 'stress / p_H'\nset ylabel '(y - b)/a_H   (y = b: the contact surface)'\nset key bottom left\n"
      << "set yrange [" << -std::min(b_over_aH, 5.0) << ":5]\nplot ";
    for (int k = 0; k < 4; ++k)
      g << (k ? ", " : "") << "'" << prefix << "subsurface_axis.csv' skip 1 using " << 4 + (k == 3 ? 3 : k)
        << ":(strcol(3) eq 'strip' ? -$2 : $2) with lines lw 2 lc rgb '" << col[k] << "' title '" << name[k]
        << "', '' skip 1 using " << 9 + (k == 3 ? 3 : k)
        << ":(strcol(3) eq 'strip' ? -$2 : $2) with lines dt 2 lc rgb '" << col[k] << "' notitle";
    g << ", 0 with lines lc rgb 'gray' notitle\n"
      << "set title 'along the strip-base interface y = 0'\nset xlabel 'x/a_H'\nset ylabel 'stress / p_H'\n"
      << "set key bottom right\nset autoscale y\nplot ";
    for (int k = 0; k < 4; ++k)
      g << (k ? ", " : "") << "'" << prefix << "subsurface_base.csv' skip 1 using 1:" << 4 + (k == 3 ? 3 : k)
        << " with lines lw 2 lc rgb '" << col[k] << "' title '" << name[k] << "', '' skip 1 using 1:"
        << 9 + (k == 3 ? 3 : k) << " with lines dt 2 lc rgb '" << col[k] << "' notitle";
    g << "\nunset multiplot\n";
    return g.str();
  }

  namespace
  {
  // Where the run's contact-zone nodes are centred (Scene::fem_centre_mesh).
  struct MeshCentre
  {
    double      centre_over_aH = 0; // the contact centre (a_r - a_l)/2 the nodes are symmetric about
    double      solve_N        = 0; // the centring solve's N (0: none, the hint or not centred)
    double      seconds        = 0; // its solves' model runs (fem::Result::wall_seconds: start-up excluded)
    bool        centred        = false;
    std::string note; // centred: for the method text; else why not ("" where not asked)
  };

  // The full model's mesh centred on the contact. The raw edge is off by beta(xi) h, xi the
  // fraction of an element at which the true edge falls (estimate_errors). With the nodes
  // symmetric about the roller axis the two edges of an eccentric contact fall at fractions
  // that differ by 2 e/h, so e = -(a_r - a_l)/2 carries (beta(xi_r) - beta(xi_l)) h/2, about
  // beta' e, whatever h is: Mindlin b/a = 10 (f = 0.2, Q/fP = 0.5) had raw e/a -0.002281 at
  // N = 8 and -0.002283 at N = 16 against the BEM's -0.001911 (+19 %), and the levels, which
  // extrapolate each edge at its own fraction, left e/a -1.40 % off at N = 8 and -0.66 % at
  // N = 24. With the nodes symmetric about the contact centre the edges sit at mirror
  // fractions and their first-order errors cancel in e. The centre is needed only roughly: a
  // solve at N/2 has it within about 20 % of e (the same +-beta' e), and a centre 20 % off
  // moved the extrapolated e/a there by 0.25 % at N = 8 (measured 2026-12-22). With the hint
  // (automatic N: the previous run's extrapolated centre) no solve is made.
  MeshCentre mesh_centre(const Scene &scene, double P, double hint_over_aH)
  {
    MeshCentre c;
    // Mindlin and fretting only: in sliding, centred, e/a was within 0.27 % on 60 battery
    // runs (b/a_H 0.16-10, nu 0-0.49, f 0.2-0.6, N = 8-16; up to 1.93 % on the roller-axis
    // mesh) but its bar, d's own sequence, fell short in 5 of them (0.63-0.93x, at f = 0.3
    // and 0.6), against 1 of the 40 roller-axis runs (0.33x), so sliding keeps the mesh its
    // bar was measured on (measured 2026-12-22, README).
    if (!scene.fem_centre_mesh || (scene.regime != "mindlin" && scene.regime != "fretting"))
      return c;
    std::ostringstream note;
    note << std::setprecision(3);
    if (std::isfinite(hint_over_aH))
      {
        c.centre_over_aH = hint_over_aH;
        note << "the run's contact-zone nodes symmetric about x = " << c.centre_over_aH
             << " a_H, the previous run's extrapolated contact centre";
      }
    else
      {
        const double N0 = scene.fem_elements_per_hertz_half_width;
        c.solve_N       = std::max(0.5 * N0, std::min(N0, 4.0));
        unsigned int n_solves = 1;
        try
          {
            // The raw centre on a mesh centred at o is c + g (o - c) to first order in
            // o - c (g about +-0.2, the edges' beta' above). Two solves, at o = 0 and at the
            // first's raw centre c0, give g and c by the secant through them, trusted where
            // |g| <= 1/3 (|c - c1| <= |c1 - c0|/2), else the second's raw centre c1.
            const auto   centre_at = [&](double o) {
              const Level l = coarse_level(scene, P, c.solve_N, o);
              c.seconds += l.run_seconds;
              return l.centre();
            };
            const double c0  = centre_at(0.0);
            c.centre_over_aH = c0;
            if (std::abs(c0) * c.solve_N > 1e-6) // beyond 1e-6 of an element: move the mesh
              {
                const double c1 = centre_at(c0);
                n_solves        = 2;
                const double f0 = c0, f1 = c1 - c0; // raw(o) - o at o = 0, c0
                const double o  = c0 - f1 * c0 / (f1 - f0);
                c.centre_over_aH = std::isfinite(o) && std::abs(o - c1) <= 0.5 * std::abs(f1) ? o : c1;
              }
          }
        catch (const fem::NoConvergence &e)
          {
            c.note = std::string("the run's mesh not centred on the contact: its centring solves at N = ") +
                     compare::json_number(c.solve_N) + " did not converge (" + e.what() + ")";
            return c;
          }
        note << "the run's contact-zone nodes symmetric about x = " << c.centre_over_aH
             << " a_H, the contact centre from " << n_solves << (n_solves == 1 ? " solve" : " solves")
             << " at N = " << c.solve_N << (n_solves == 2 ? " (the second centred on the first's, secant)" : "");
      }
    c.centred = true;
    c.note    = note.str();
    return c;
  }

  // One run and its error bars at the scene's zone. zone_exhausted: set where a coarser level's
  // contact reached the last candidate (the bars are then not estimated); far_edge_over_aH:
  // the run's farther edge from the roller axis.
  FemRun run_fem_once_in_zone(const Scene &scene, double P, double centre_hint_over_aH, bool &zone_exhausted,
                              double &far_edge_over_aH)
  {
    zone_exhausted = false;
    FemRun run;
    const auto t0 = std::chrono::steady_clock::now();
    fem::Problem problem = fem_problem(scene, P);
    const MeshCentre centre = mesh_centre(scene, P, centre_hint_over_aH);
    const double     run_offset =
      mesh_offset_over_aH(centre.centre_over_aH, scene.fem_elements_per_hertz_half_width); // over a_H
    problem.contact_zone_offset = run_offset * fem::mesh_spec(problem).hertz_half_width;
    // The load stepping's error for the bars (estimate_errors): the model marches its
    // condensed system once more with half the increments.
    problem.step_check = scene.fem_error_estimate && is_history_regime(scene.regime) && scene.fem_load_increments >= 2;
    try
      {
        run.model = std::make_unique<fem::StripRollerModel>(problem);
      }
    catch (const fem::InvalidArgument &e)
      {
        throw InputError(e.what());
      }
    const fem::Result &r = run.model->run();
    run.profile          = fem_profile(scene, r);
    if (scene.fem_contact_zone_factor > 1.25)
      run.profile.extra_numbers.emplace_back("contact_zone_factor", scene.fem_contact_zone_factor);
    far_edge_over_aH     = (r.full_model ? std::max(r.contact_half_width_left, r.contact_half_width_right)
                                         : r.contact_half_width) /
                       r.hertz_half_width;
    // The model's run (start-up excluded), timed as each coarser level's: the cost growth
    // between them predicts what a finer N would take (compare's "unresolved" notes). The
    // step check's march is the estimate's, not the run's (serial: it ran after the run's).
    const fem::Result::HalvedIncrements &hv = r.halved_increments;
    run.profile.extra_numbers.emplace_back("own_solve_seconds",
                                           r.wall_seconds - (hv.concurrent ? 0.0 : hv.seconds));
    if (centre.centred)
      {
        run.profile.extra_numbers.emplace_back("mesh_centre_over_aH", centre.centre_over_aH);
        run.profile.extra_numbers.emplace_back("mesh_centre_solve_N", centre.solve_N);
        run.profile.extra_numbers.emplace_back("mesh_centre_seconds", centre.seconds);
        run.profile.wall_seconds += centre.seconds;
      }
    else if (!centre.note.empty())
      run.profile.warnings.push_back("FEM: " + centre.note);
    check_contact_conditions(scene, run.profile);
    add_subsurface_files(scene, r, *run.model, run.profile);
    if (scene.fem_error_estimate)
      {
        const auto t1 = std::chrono::steady_clock::now();
        try
          {
            estimate_errors(scene, P, r, run_offset, centre.centred, run.profile);
          }
        catch (const fem::NoConvergence &e)
          {
            zone_exhausted = dynamic_cast<const fem::CandidateZoneExhausted *>(&e) != nullptr;
            run.profile.error_estimate_method = std::string("not estimated: a coarser level did not converge (") +
                                                e.what() + ")";
          }
        if (centre.centred)
          run.profile.error_estimate_method = centre.note + "; " + run.profile.error_estimate_method;
        if (scene.fem_contact_zone_factor > 1.25)
          run.profile.error_estimate_method = "the uniform cells widened to |x| >= " +
                                              compare::json_number(scene.fem_contact_zone_factor) +
                                              " a_H (a coarser level's contact reached the last candidate at 1.25 "
                                              "a_H); " +
                                              run.profile.error_estimate_method;
        run.profile.extra_numbers.emplace_back(
          "error_estimate_seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
        run.profile.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      }
    return run;
  }

  // The run at the scene's zone (1.25 a_H about the roller axis), widened once where a coarser
  // level's contact reached the zone's last candidate: an eccentric contact's far edge lies at
  // (1 + |e|/a) a, and a level at about N/2 places it up to a fraction of its element h_c
  // further out. Sliding f = 2, b/a = 1 (e/a = -0.29, far edge 1.21 a_H) had no error bars
  // for that; f = 1.5 (1.15 a_H) had them (measured 2026-12-22). The widened zone reaches the
  // run's far edge plus two elements of a level at N/2 (4 a_H/N), and the run is solved again
  // on it so that it and its levels share their meshes (the half-plane roller only: the
  // disc's paired rim is 1.25 a_H).
  FemRun run_fem_once(const Scene &scene, double P, double centre_hint_over_aH = std::nan(""))
  {
    bool   exhausted = false;
    double far_edge  = 0;
    FemRun run       = run_fem_once_in_zone(scene, P, centre_hint_over_aH, exhausted, far_edge);
    if (!exhausted || scene.fem_roller_model != "half-plane" || !(far_edge > 0))
      return run;
    Scene wide                   = scene;
    wide.fem_contact_zone_factor = std::min(
      4.0, std::max(scene.fem_contact_zone_factor + 0.25, far_edge + 4.0 / scene.fem_elements_per_hertz_half_width));
    bool still = false; // a second exhaustion leaves the run without bars, said in its method text
    return run_fem_once_in_zone(wide, P, centre_hint_over_aH, still, far_edge);
  }

  // The larger of the a/a_H and p_max/p_H error bars (< 0: not estimated).
  double largest_bar(const compare::TractionProfile &t)
  {
    const compare::Estimate &a = t.a_over_aH_estimate, &p = t.pmax_over_pH_estimate;
    if (!a.estimated() || !p.estimated())
      return -1.0;
    return std::max(a.error, p.error);
  }

  // Sliding's e/a bar over the eccentricity target's share of |e/a| (0 where not refined on):
  // with every node slipping the bar is e's own first-order remainder, 2.9-3.6x the true
  // error (estimate_errors), so refining on it buys e/a within the target. Mindlin is not
  // refined on e: on the centred mesh e/a is within 0.31 % from N = 8 on the battery, and
  // its bar (centred_d_error) a median 0.16 % of |e/a| (until 2026-12-22 the bar was the
  // edges' summed, 5-1750x the true error, and refining on it would have taken many runs
  // to the cap).
  double eccentricity_excess(const Scene &scene, const compare::TractionProfile &t)
  {
    const compare::Estimate &e = t.e_over_a_estimate;
    if (scene.regime != "sliding" || scene.fem_eccentricity_target <= 0 || !e.estimated() || e.value == 0.0)
      return 0.0;
    return e.error / (scene.fem_eccentricity_target * std::abs(e.value));
  }
  } // namespace

  double automatic_start_elements(const Scene &scene, double P)
  {
    const double aH = fem::mesh_spec(fem_problem(scene, P)).hertz_half_width;
    return std::min(fem_max_elements_per_hertz_half_width(scene),
                    std::max(8.0, std::ceil(2.0 * aH / scene.strip_semi_thickness - 1e-9)));
  }

  FemRun run_fem_at(const Scene &scene, double P)
  {
    if (!scene.fem_automatic_resolution)
      return run_fem_once(scene, P);
    // Automatic N (scene.h): start where the error estimate's coarsest level (about N/2,
    // estimate_errors) has h <= b. Below that the thin strip's raw edge is not asymptotic and
    // the bar is the whole correction (b/a = 0.05, b/a_H = 0.0365: a/a_H bars 7.1e-3, 4.8e-3,
    // 2.3e-3 at N = 8, 16, 48 with h_coarse > b; 8.9e-5 at N = 64, measured 2026-12-17). Then
    // refine while a bar exceeds the target: each bar is a Richardson remainder, second
    // order or higher in h (a/a_H: the first-order extrapolation's h^2 term; p_max/p_H: the
    // second-order one's), so N (bar/target)^(1/2) with 10 % margin, at least 1.25 N; from
    // the second run on with the order the bars showed, within [1/2, 3].
    const auto   t0     = std::chrono::steady_clock::now();
    const double cap    = fem_max_elements_per_hertz_half_width(scene);
    const double target = scene.fem_target_error;
    double       N      = automatic_start_elements(scene, P);
    std::ostringstream log;
    log << std::setprecision(2) << "automatic N (target error " << target;
    if (scene.regime == "sliding" && scene.fem_eccentricity_target > 0)
      log << ", e/a " << scene.fem_eccentricity_target << " of |e/a|";
    log << "): ";
    FemRun       run;
    double       last_N = 0, last_excess = 0;
    unsigned int n_runs = 0;
    bool         met    = false;
    bool  failed = false, unestimated = false;
    Scene used; // the scene of the run kept
    // The contact centre over a_H for the next run's mesh (run_fem_once: mesh_centre): the
    // last run's extrapolated one, (a_r - a_l)/2 = -e a.
    double centre_hint = std::nan("");
    // A zone widened by a run (run_fem_once) is kept for the finer ones.
    double zone = scene.fem_contact_zone_factor;
    for (;;)
      {
        Scene sN                   = with_fem_resolution(scene, N);
        sN.fem_contact_zone_factor = zone;
        log << (n_runs > 0 ? ", " : "") << "N = " << N;
        if (n_runs == 0)
          run = run_fem_once(sN, P);
        else
          try
            {
              run = run_fem_once(sN, P, centre_hint);
            }
          catch (const fem::NoConvergence &e)
            {
              // A refinement that fails leaves the last run standing, said so (the first
              // run's failure is the run's own: exit 3).
              log << " (no convergence: " << e.what() << "; the run at the previous N is kept)";
              failed = true;
              break;
            }
        ++n_runs;
        used             = sN;
        zone             = std::max(zone, run.profile.extra("contact_zone_factor", zone));
        if (run.profile.e_over_a_estimate.estimated() && run.profile.a_over_aH_estimate.estimated())
          centre_hint = -run.profile.e_over_a_estimate.value * run.profile.a_over_aH_estimate.value;
        const double bar = largest_bar(run.profile);
        if (bar < 0)
          {
            log << " (no error bars: not refined)";
            unestimated = true;
            break;
          }
        // The bar in units of its target: a/a_H and p_max/p_H against the target error,
        // sliding's e/a against its share of |e/a|.
        const double e_excess = eccentricity_excess(scene, run.profile);
        const double excess   = std::max(bar / target, e_excess);
        log << " (bar " << bar;
        if (e_excess > 0)
          log << ", e/a bar " << e_excess * scene.fem_eccentricity_target << " of |e/a|";
        log << ")";
        met = excess <= 1.0;
        if (met || N >= cap || n_runs >= 4)
          break;
        // e/a's bar is first order (its floor, 5 % of the correction, is): q = 1 when it
        // leads, until the runs show its order.
        double q = e_excess > bar / target ? 1.0 : 2.0;
        if (last_N > 0 && excess > 0 && last_excess > excess)
          // Down to 1/2: the p_max bar's stick-boundary term is a remainder at order 1/2
          // (estimate_pmax; Mindlin b/a_H = 0.43: bars 3.3e-3, 2.4e-3 at N = 15, 27, order
          // 0.54, where a floor of 1 took the fourth run only to N = 35, bar 2.07e-3).
          q = std::min(3.0, std::max(0.5, std::log(last_excess / excess) / std::log(N / last_N)));
        else if (last_N > 0)
          q = 1.0; // the bar did not shrink: not yet asymptotic
        last_N      = N;
        last_excess = excess;
        N           = std::min(cap, std::ceil(std::max(1.25 * N, 1.1 * N * std::pow(excess, 1.0 / q))));
      }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    log << (met ? ": within the target" : ": the target is not met");
    if (!met && !failed && !unestimated && N >= cap)
      log << " at the cap N = " << cap << " (N k <= " << cap * scene.fem_element_order << " in regime " << scene.regime
          << ")";
    else if (!met && !failed && !unestimated)
      log << " after " << n_runs << " runs";
    compare::TractionProfile &t = run.profile;
    t.extra_numbers.emplace_back("resolution_attempts", n_runs);
    t.extra_numbers.emplace_back("target_error", target);
    t.extra_numbers.emplace_back("target_met", met ? 1.0 : 0.0);
    t.extra_numbers.emplace_back("automatic_resolution_seconds", seconds);
    t.error_estimate_method = log.str() + "; " + t.error_estimate_method;
    if (!met)
      t.warnings.push_back("FEM: " + log.str());
    // Increments the scene gave explicitly, checked at the N used (scene.cc checks an
    // explicit N).
    if (!coarse_increments_warning(used).empty())
      t.warnings.push_back(coarse_increments_warning(used));
    // The time of every run it took (wall_seconds: the solve and its error-bar levels).
    t.wall_seconds = seconds;
    return run;
  }

  std::string write_fem_mesh(const Scene &scene_in, const std::string &file)
  {
    const double P     = scene_normal_load(scene_in);
    const Scene  scene = scene_in.fem_automatic_resolution
                           ? with_fem_resolution(scene_in, automatic_start_elements(scene_in, P))
                           : scene_in;
    const fem::Problem p = fem_problem(scene, P);
    const meshes::Spec s = fem::mesh_spec(p);
    meshes::Info info;
    try
      {
        info = meshes::write_vtu(s, file);
      }
    catch (const std::invalid_argument &e)
      {
        throw InputError(std::string("fem mesh: ") + e.what());
      }
    std::ostringstream m;
    m << info.n_cells << " cells (strip " << info.n_strip_cells << ", roller " << info.n_roller_cells
      << "), h = " << info.element_size << " = a_H/" << p.elements_per_hertz_half_width << ", strip length "
      << info.strip_length << ", roller size " << info.roller_size << " (a_H = " << s.hertz_half_width << ")";
    return m.str();
  }
} // namespace stripcheck::app
