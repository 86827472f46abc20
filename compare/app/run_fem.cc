#include "compare/app/run_fem.h"

#include "compare/app/run_bem.h"
#include "meshes/meshes.h"

#include <cmath>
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
    if (scene.regime != "frictionless")
      throw InputError("entry 'regime' = " + scene.regime +
                       ": the FEM of this build solves frictionless contact only (use --solver bem)");
    fem::Problem p;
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

  compare::TractionProfile fem_profile(const Scene &scene, const fem::Result &r)
  {
    compare::TractionProfile t;
    t.solver = "fem";
    t.regime = scene.regime;
    const double a = r.contact_half_width, pH = r.hertz_peak_pressure;
    std::vector<const fem::ContactNode *> shown;
    for (const auto &n : r.nodes)
      if (n.x <= 1.25 * a)
        shown.push_back(&n);
    for (std::size_t k = shown.size(); k-- > 1;) // mirrored half, x < 0
      {
        t.x_over_a.push_back(-shown[k]->x / a);
        t.p_over_pH.push_back(shown[k]->pressure / pH);
        t.q_over_pH.push_back(0.0);
        t.state.push_back(shown[k]->active ? "slip" : "open");
      }
    for (const auto *n : shown)
      {
        t.x_over_a.push_back(n->x / a);
        t.p_over_pH.push_back(n->pressure / pH);
        t.q_over_pH.push_back(0.0);
        t.state.push_back(n->active ? "slip" : "open");
      }
    t.b_over_a           = scene.strip_semi_thickness / a;
    t.a_over_aH          = a / r.hertz_half_width;
    t.e_over_a           = 0.0;
    t.normal_load        = r.normal_load;
    t.contact_half_width = a;
    t.n_unknowns         = r.n_dofs;
    t.wall_seconds       = r.wall_seconds;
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
                       {"element_order", scene.fem_element_order}};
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
