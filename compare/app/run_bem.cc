#include "compare/app/run_bem.h"

#include <chrono>
#include <cmath>
#include <sstream>

namespace stripcheck::app
{
  bem::Regime parse_regime(const std::string &name)
  {
    for (auto r : {bem::Regime::frictionless, bem::Regime::sliding, bem::Regime::adhesive,
                   bem::Regime::frictional, bem::Regime::mindlin})
      if (bem::to_string(r) == name)
        return r;
    throw InputError("entry 'regime' = " + name +
                     ": must be one of frictionless|sliding|adhesive|frictional|mindlin");
  }

  std::string steps_csv(const std::vector<bem::StepRecord> &steps)
  {
    std::ostringstream c;
    c << "step,b_over_a,a_over_aH,pmax_over_pH,qmax_over_pH,max_q_over_p,x_of_max_q_over_p,load_ratio,"
         "stick_start,stick_end,tangential_shift_2R_over_aH2,n_solves,n_slip_against_traction,"
         "x_slip_against_traction\n";
    c.precision(10);
    for (std::size_t i = 0; i < steps.size(); ++i)
      {
        const auto &r = steps[i];
        c << i << "," << r.b_over_a << "," << r.a_over_aH << "," << r.pmax_over_pH << "," << r.qmax_over_pH << ","
          << r.max_q_over_p << "," << r.x_of_max_q_over_p << "," << r.load_ratio << "," << r.stick_start << ","
          << r.stick_end << "," << r.tangential_shift << "," << r.n_solves << "," << r.n_slip_against_traction << ",";
        for (std::size_t k = 0; k < r.x_slip_against_traction.size(); ++k)
          c << (k ? ";" : "") << r.x_slip_against_traction[k]; // x/a of each, ';'-separated
        c << "\n";
      }
    return c.str();
  }

  bem::Problem bem_problem(const Scene &scene)
  {
    bem::Problem p;
    p.regime                  = parse_regime(scene.regime);
    p.elements_per_half_width = scene.elements_per_half_width;
    p.friction_coefficient    = scene.friction_coefficient;
    p.tangential_load_ratio   = scene.tangential_load_ratio;
    p.initial_b_over_a        = scene.initial_b_over_a;
    p.b_over_a_step           = scene.b_over_a_step;
    if (scene.b_over_a > 0.0)
      p.size = {bem::ContactSize::Kind::b_over_a, scene.b_over_a};
    else
      {
        const double aH = bem::hertz_half_width(scene.normal_load, scene.roller_radius,
                                                scene.shear_modulus, scene.poisson_ratio);
        const double b_over_aH = scene.strip_semi_thickness / aH;
        // The contact half-width lies between a_H/sqrt(2) (thin strip) and a_H (half-plane),
        // so b/a lies in [b/a_H, sqrt(2) b/a_H]; keep it inside the verified kernel range.
        if (!(b_over_aH * std::sqrt(2.0) >= 0.01 && b_over_aH <= 1e6))
          {
            std::ostringstream m;
            m << "entry 'load/normal load' = " << scene.normal_load << ": gives b/a_H = " << b_over_aH
              << ", so b/a would leave [0.01, 1e6], the range over which the strip kernels are verified";
            throw InputError(m.str());
          }
        p.size = {bem::ContactSize::Kind::b_over_hertz_half_width, b_over_aH};
      }
    return p;
  }

  compare::TractionProfile bem_profile(const Scene &scene, const bem::Solution &s, double wall_seconds)
  {
    compare::TractionProfile t;
    t.solver    = "bem";
    t.regime    = bem::to_string(s.regime);
    t.x_over_a  = s.x_over_a;
    t.p_over_pH = s.p_over_pH;
    t.q_over_pH = s.q_over_pH;
    for (auto st : s.state)
      t.state.push_back(bem::to_string(st));
    t.stick_zones = s.stick_zones;
    t.b_over_a    = s.b_over_a;
    t.a_over_aH   = s.a_over_aH;
    t.e_over_a    = s.e_over_a;
    const double a  = scene.strip_semi_thickness / s.b_over_a;
    const double aH = a / s.a_over_aH;
    // P from a_H^2 = 4 (1-nu) P R / (pi mu) (note 4) when the scene prescribes b/a.
    t.normal_load = scene.normal_load > 0.0
                      ? scene.normal_load
                      : M_PI * scene.shear_modulus * aH * aH / (4.0 * (1.0 - scene.poisson_ratio) * scene.roller_radius);
    t.contact_half_width = a;
    t.n_unknowns         = s.n_unknowns;
    t.wall_seconds       = wall_seconds;
    t.extra_numbers      = {{"elements_per_half_width", s.elements_per_half_width},
                       {"hertz_half_width", aH},
                       {"hertz_peak_pressure", bem::hertz_peak_pressure(t.normal_load, aH)},
                       {"n_size_iterations", s.n_size_iterations},
                       {"size_residual", s.size_residual}};
    if (s.steps.empty()) // the load is an input: sum P_n = 2S is an equation (note 5.1)
      t.extra_numbers.emplace_back("equilibrium_residual", s.equilibrium_residual);
    for (const auto &[k, v] : s.extra_numbers)
      t.extra_numbers.emplace_back(k, v);
    for (const auto &c : s.extra_columns)
      t.extra_columns.push_back(c);
    if (!s.steps.empty())
      t.extra_files.emplace_back("steps.csv", steps_csv(s.steps));
    return t;
  }

  compare::TractionProfile run_bem(const Scene &scene)
  {
    const bem::Problem p  = bem_problem(scene);
    const auto         t0 = std::chrono::steady_clock::now();
    const bem::Solution s = bem::solve(p);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!(s.b_over_a >= 0.01 && s.b_over_a <= 1e6))
      {
        std::ostringstream m;
        m << "entry 'load/normal load' = " << scene.normal_load << ": gives b/a = " << s.b_over_a
          << ", outside [0.01, 1e6], the range over which the strip kernels are verified";
        throw InputError(m.str());
      }
    return bem_profile(scene, s, dt);
  }
} // namespace stripcheck::app
