#include "compare/app/run_fem.h"

#include "compare/app/run_bem.h"
#include "meshes/meshes.h"

#include <cmath>
#include <iomanip>
#include <sstream>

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
    else
      throw InputError("entry 'regime' = " + scene.regime + ": unknown to the FEM");
    p.friction_coefficient          = scene.friction_coefficient;
    p.tangential_load_ratio         = scene.tangential_load_ratio;
    p.load_increments               = scene.fem_load_increments;
    p.tangential_increments         = scene.fem_tangential_increments;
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
    p.method                        = parse_method(scene.fem_contact_method);
    p.penalty_factor                = scene.fem_penalty_factor;
    p.tolerance                     = scene.fem_tolerance;
    p.max_iterations                = scene.fem_max_iterations;
    p.linear_solver                 = parse_solver(scene.fem_linear_solver);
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
    return p;
  }

  namespace
  {
    std::string state_word(fem::NodeState s)
    {
      return s == fem::NodeState::stick ? "stick" : s == fem::NodeState::slip ? "slip" : "open";
    }

    // Per-step log of a history run (one row per converged step).
    std::string fem_steps_csv(const fem::Result &r, double friction_coefficient)
    {
      std::ostringstream o;
      o.precision(10);
      o << "step,normal_load,tangential_load_over_fP,a_over_aH,e_over_a,tangential_shift,n_stick,n_slip,"
           "n_open,n_iterations,n_cutbacks,n_cycle_breaks,coulomb_violation,complementarity,"
           "normal_equilibrium,tangential_equilibrium,stick_start_over_a,stick_end_over_a,seconds\n";
      for (const auto &st : r.steps)
        {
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
          o << st.index << ',' << st.normal_load << ',' << (fP > 0 ? st.tangential_load / fP : 0.0) << ','
            << a / r.hertz_half_width * std::sqrt(r.normal_load / st.normal_load) << ',' << st.eccentricity / a << ','
            << st.tangential_shift << ',' << st.n_stick << ',' << st.n_slip << ',' << st.n_open << ','
            << st.n_iterations << ',' << st.n_cutbacks << ',' << st.n_cycle_breaks << ',' << st.coulomb_violation
            << ',' << st.complementarity << ',' << st.normal_equilibrium << ',' << st.tangential_equilibrium << ','
            << (any ? x1 : 0.0) << ',' << (any ? x2 : 0.0) << ',' << st.seconds << '\n';
        }
      return o.str();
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
    if (history)
      t.stick_zones = compare::stick_zones_from_states(t.x_over_a, t.state);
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
                       {"strip_length", r.strip_length},
                       {"roller_size", r.roller_size},
                       {"element_order", scene.fem_element_order},
                       {"assembly_seconds", r.assembly_seconds},
                       {"factorization_seconds", r.factorization_seconds},
                       {"solve_seconds", r.solve_seconds}};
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
        t.extra_columns = {{"u_rel", u_rel}};
        t.extra_files.emplace_back("steps.csv", fem_steps_csv(r, scene.friction_coefficient));
        for (const auto &st : r.steps)
          {
            std::ostringstream o, name;
            o.precision(10);
            o << "x,pressure,shear,state,u_rel,gap\n";
            for (const auto &n : st.nodes)
              o << n.x << ',' << n.pressure << ',' << n.shear << ',' << state_word(n.state) << ',' << n.slip << ','
                << n.gap << '\n';
            name << "step-" << std::setw(3) << std::setfill('0') << st.index << ".csv";
            t.extra_files.emplace_back(name.str(), o.str());
          }
      }
    return t;
  }

  FemRun run_fem(const Scene &scene) { return run_fem_at(scene, scene_normal_load(scene)); }

  FemRun run_fem_at(const Scene &scene, double P)
  {
    FemRun run;
    try
      {
        run.model = std::make_unique<fem::StripRollerModel>(fem_problem(scene, P));
      }
    catch (const fem::InvalidArgument &e)
      {
        throw InputError(e.what());
      }
    const fem::Result &r = run.model->run();
    run.profile          = fem_profile(scene, r);
    return run;
  }

  std::string write_fem_mesh(const Scene &scene, const std::string &file)
  {
    const fem::Problem p = fem_problem(scene, scene_normal_load(scene));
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
