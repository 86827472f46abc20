#include "compare/app/run_bem.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace stripcheck::app
{
  bem::Regime parse_regime(const std::string &name)
  {
    for (auto r : {bem::Regime::frictionless, bem::Regime::sliding, bem::Regime::adhesive,
                   bem::Regime::frictional, bem::Regime::mindlin, bem::Regime::fretting})
      if (bem::to_string(r) == name)
        return r;
    throw InputError("entry 'regime' = " + name +
                     ": must be one of frictionless|sliding|adhesive|frictional|mindlin|fretting");
  }

  std::string steps_csv(const std::vector<bem::StepRecord> &steps)
  {
    std::ostringstream c;
    c << "step,b_over_a,a_over_aH,pmax_over_pH,qmax_over_pH,max_q_over_p,x_of_max_q_over_p,load_ratio,"
         "stick_start,stick_end,tangential_shift_2R_over_aH2,n_solves,n_slip_against_traction,"
         "x_slip_against_traction";
    // fretting: the leg (cycle 0: loading to Q*; k: the k-th cycle), the sign of the slip the
    // leg grows (q = sign f p in its slip zones, the reverse-slip zones after a reversal:
    // [-1, stick_start] and [stick_end, 1]), and the step's energies normalised as
    // energy_per_cycle_normalised.
    bool fretting = false;
    for (const auto &r : steps)
      fretting = fretting || r.slip_direction != 0;
    if (fretting)
      c << ",cycle,slip_direction,reverse_slip_left,reverse_slip_right,dissipation_normalised,loop_work_normalised,"
           "balance_residual_normalised,stick_zones,slip_zones";
    c << "\n";
    c.precision(10);
    for (std::size_t i = 0; i < steps.size(); ++i)
      {
        const auto &r = steps[i];
        c << i << "," << r.b_over_a << "," << r.a_over_aH << "," << r.pmax_over_pH << "," << r.qmax_over_pH << ","
          << r.max_q_over_p << "," << r.x_of_max_q_over_p << "," << r.load_ratio << "," << r.stick_start << ","
          << r.stick_end << "," << r.tangential_shift << "," << r.n_solves << "," << r.n_slip_against_traction << ",";
        for (std::size_t k = 0; k < r.x_slip_against_traction.size(); ++k)
          c << (k ? ";" : "") << r.x_slip_against_traction[k]; // x/a of each, ';'-separated
        if (fretting)
          c << "," << r.cycle << "," << r.slip_direction << ",[-1;" << r.stick_start << "],[" << r.stick_end << ";1],"
            << r.dissipation << "," << r.loop_work << "," << r.balance_residual << ",";
        if (fretting)
          {
            // Every stick zone, then every slip zone (the rest of [-1, 1]), as
            // space-separated [start;end] pairs in x/a.
            const auto &z = r.stick_zones;
            for (std::size_t k = 0; k + 1 < z.size(); k += 2)
              c << (k ? " " : "") << "[" << z[k] << ";" << z[k + 1] << "]";
            c << ",";
            std::vector<std::pair<double, double>> slip;
            double from = -1.0;
            for (std::size_t k = 0; k + 1 < z.size(); k += 2)
              {
                if (z[k] > from)
                  slip.emplace_back(from, z[k]);
                from = z[k + 1];
              }
            if (from < 1.0)
              slip.emplace_back(from, 1.0);
            for (std::size_t k = 0; k < slip.size(); ++k)
              c << (k ? " " : "") << "[" << slip[k].first << ";" << slip[k].second << "]";
          }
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
    p.n_cycles                = scene.n_cycles;
    p.mindlin_contact         = scene.bem_mindlin_fixed_contact ? bem::MindlinContact::fixed : bem::MindlinContact::moving;
    p.load_ratio_step         = scene.load_ratio_step;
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
    // Stick zones between nodes (compare.h), the FEM's rule with the margin's exponent at
    // 1/2 in every regime (stick_zone_exponent_bound says why); full stick (adhesive) has no
    // slip side.
    const double f = s.regime == bem::Regime::adhesive ? std::numeric_limits<double>::infinity()
                                                       : scene.friction_coefficient;
    t.stick_zones = s.stick_zones.empty()
                      ? s.stick_zones
                      : compare::stick_zones_between_nodes(t.x_over_a, t.p_over_pH, t.q_over_pH, t.state, f);
    t.b_over_a    = s.b_over_a;
    t.a_over_aH   = s.a_over_aH;
    t.e_over_a    = s.e_over_a;
    t.locate_peak_between_nodes = true;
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
    for (const auto &l : s.extra_lists)
      t.extra_lists.push_back(l);
    if (s.regime == bem::Regime::fretting)
      {
        // W = W* 4 (1-nu) f^2 P^2/(pi mu), per unit length of roller (force x length / length).
        const double f = scene.friction_coefficient;
        const double unit = 4.0 * (1.0 - scene.poisson_ratio) * f * f * t.normal_load * t.normal_load /
                            (M_PI * scene.shear_modulus);
        t.extra_numbers.emplace_back("energy_per_cycle", unit * t.extra("energy_per_cycle_normalised"));
        t.extra_numbers.emplace_back("energy_per_cycle_loop", unit * t.extra("energy_per_cycle_loop_normalised"));
      }
    if (!s.steps.empty())
      t.extra_files.emplace_back("steps.csv", steps_csv(s.steps));
    return t;
  }

  void check_contact_conditions(const Scene &scene, const compare::TractionProfile &t)
  {
    // Tolerances: 1e-6 p_H is far above the solvers' round-off (1e-12) and far below any
    // physical traction; a violation means the formulation does not represent the scene.
    const double f    = scene.regime == "adhesive" || scene.regime == "frictionless" ? -1 : scene.friction_coefficient;
    const double slack = 1e-6;
    for (std::size_t i = 0; i < t.p_over_pH.size(); ++i)
      {
        std::string what;
        if (t.p_over_pH[i] < -slack)
          what = "tensile contact pressure p/p_H = " + compare::json_number(t.p_over_pH[i]);
        else if (f >= 0 && std::abs(t.q_over_pH[i]) > f * std::max(0.0, t.p_over_pH[i]) + slack)
          what = "|q| > f p (q/p_H = " + compare::json_number(t.q_over_pH[i]) + ", p/p_H = " +
                 compare::json_number(t.p_over_pH[i]) + ")";
        if (!what.empty())
          throw compare::InvalidSolution("the " + t.solver + " solution of this scene violates the contact conditions: " +
                                         what + " at x/a = " + compare::json_number(t.x_over_a[i]) +
                                         " (regime " + scene.regime + ", f = " +
                                         compare::json_number(scene.friction_coefficient) +
                                         "): the formulation does not represent it (for the BEM's sliding and "
                                         "mindlin regimes this happens at f of about 50 and above, where the strip's "
                                         "normal-tangential coupling would open the contact)");
      }
  }

  // The load every error-estimate level is solved at, as b/a_H: the one the run reached
  // before Q. In mindlin and fretting the nodes stay fixed while Q is applied, so the load
  // drifts (load_change_during_Q, -0.45 % on the Mindlin example scene) and a/a_H is
  // normalised by the load after it. A level given the load after Q would bisect its normal
  // loading to that and drift once more: its physical load would differ from the run's by the
  // whole drift at every S, and that difference (2e-4 in a/a_H at b/a = 1) is what the
  // extrapolation and its remainder would measure, not the discretisation. Each level's own
  // drift differs from the run's by O(1/S), which is part of the discretisation error.
  double load_before_Q(const bem::Solution &s)
  {
    const double change = s.extra("load_change_during_Q");
    // b/a_H = 1/sqrt(2 L) (normalised load L): b/a_H before = b/a_H after x sqrt(L_after/L_before).
    return s.b_over_a * s.a_over_aH * std::sqrt(1.0 + change);
  }

  namespace
  {
    // A prescribed load is the load of the final state, the one the FEM holds throughout. In
    // mindlin and fretting the BEM's nodes stay fixed while Q is applied, so its load drifts
    // from the normal loading's (load_change_during_Q: -0.45 % at b/a = 1, Q/fP = 0.5; -3.2 %
    // at b/a_H = 0.03, Q/fP = 0.9) and its final state, by which a/a_H is normalised, would
    // be at another load than the scene's. So the normal loading is aimed: in y = ln(final
    // b/a_H over the scene's) against x = ln(the normal loading's b/a_H), first on a coarse
    // copy at S/4 (at least 5; S itself below 20), from the scene's load with slope 1, then
    // by secant, to |y| <= 1e-9; then at S from the coarse aim, corrected with the coarse
    // slope until |y| <= 1e-3/S^2. The drift depends little on S (-0.004408 at S = 20,
    // -0.004415 at 320, b/a = 1), so the first solve at S misses by about 1e-6 and one
    // correction usually ends it: two solves at S, where aiming at S alone took three. The
    // tolerance: p_max/p_H moves by up to 0.15 y (its slope in ln b/a_H near b/a_H = 0.7) and
    // its error is second order in 1/S (about 0.016/S^2: 4e-5 at S = 20, 1.6e-7 at 320), so
    // the aim's share stays below 1 % of it. Until 2026-12-17 the final state was left at the
    // drifted load: on the Estimates battery's Mindlin b/a = 1, whose FEM runs at the scene's
    // load, the BEM's reference then differed from the FEM by about 2e-4 in a/a_H and 2.5e-4
    // in p_max/p_H at every N from 16 to 32, and e/a by 0.21 % at N = 8 (0.08 % at one load).
    // (b/a scenes hold b/a before and after Q; their load is the final one.)
    // load_miss: y where the aim fell short (4 corrections at S), else 0.
    bem::Solution solve_at_final_load(bem::Problem &p, double &load_miss)
    {
      load_miss = 0;
      if (!(p.size.kind == bem::ContactSize::Kind::b_over_hertz_half_width &&
            (p.regime == bem::Regime::mindlin || p.regime == bem::Regime::fretting)))
        return bem::solve(p);
      const double   target = p.size.value; // b/a_H of the scene's load
      auto           miss   = [&](const bem::Solution &x) { return std::log(x.b_over_a * x.a_over_aH / target); };
      const unsigned S      = p.elements_per_half_width;
      bem::Problem   pc     = p;
      pc.elements_per_half_width = S >= 20 ? std::max(5u, S / 4) : S;
      bem::Solution sc      = bem::solve(pc);
      double        slope   = 1.0, x_prev = 0, y_prev = 0;
      for (int aim = 0; aim < 6; ++aim)
        {
          const double x = std::log(pc.size.value), y = miss(sc);
          if (std::abs(y) <= 1e-9)
            break;
          if (aim > 0)
            slope = (y - y_prev) / (x - x_prev);
          x_prev          = x;
          y_prev          = y;
          pc.size.value   = std::exp(x - y / slope);
          sc              = bem::solve(pc);
        }
      if (pc.elements_per_half_width == S)
        {
          p.size.value = pc.size.value;
          if (!(std::abs(miss(sc)) <= 1e-9))
            load_miss = miss(sc);
          return sc;
        }
      p.size.value            = pc.size.value;
      bem::Solution  s        = bem::solve(p);
      const double   tolerance = 1e-3 / (double(S) * S);
      for (int aim = 0;; ++aim)
        {
          const double y = miss(s);
          if (std::abs(y) <= tolerance)
            break;
          if (aim == 4)
            {
              load_miss = y;
              break;
            }
          p.size.value = std::exp(std::log(p.size.value) - y / slope);
          s            = bem::solve(p);
        }
      return s;
    }
  } // namespace

  compare::TractionProfile run_bem(const Scene &scene)
  {
    const bem::Problem p_scene = bem_problem(scene);
    bem::Problem       p       = p_scene;
    const auto    t0 = std::chrono::steady_clock::now();
    double        load_miss = 0;
    bem::Solution s  = solve_at_final_load(p, load_miss);
    auto elapsed = [&]() { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    if (!(s.b_over_a >= 0.01 && s.b_over_a <= 1e6))
      {
        std::ostringstream m;
        m << "entry 'load/normal load' = " << scene.normal_load << ": gives b/a = " << s.b_over_a
          << ", outside [0.01, 1e6], the range over which the strip kernels are verified";
        throw InputError(m.str());
      }
    compare::TractionProfile t = bem_profile(scene, s, elapsed());
    // An automatic Q/(fP) step is halved while the run breaks its stick zone (Scene::
    // bem_automatic_load_ratio_step): several zones where the regime has one mean the step
    // was too coarse for the mesh (Mindlin f = 2, b/a = 1 at S = 320: 113 zones at 0.01, one
    // at 0.005 and 0.0025, e/a -0.1454971 and -0.1454969; measured 2026-12-22). A fixed step
    // is the scene's, and run_warnings says when it breaks the zone. A halving that leaves as
    // many zones is undone and ends the search: the zone is then broken by the resolution, not
    // the step (fretting b/a = 2 at S = 20: an isolated stick node at 0.02 and at 0.0025 alike).
    // The error bars' levels take the step found.
    const bool q_regime = p.regime == bem::Regime::mindlin || p.regime == bem::Regime::fretting;
    unsigned int n_halvings = 0;
    while (scene.bem_automatic_load_ratio_step && q_regime && t.stick_zones.size() > 1 && n_halvings < 3)
      {
        bem::Problem ph    = p_scene;
        ph.load_ratio_step = 0.5 * p.load_ratio_step;
        double                         miss_h = 0;
        bem::Solution                  sh     = solve_at_final_load(ph, miss_h);
        const compare::TractionProfile th     = bem_profile(scene, sh, elapsed());
        if (th.stick_zones.size() >= t.stick_zones.size())
          break;
        p         = ph;
        s         = std::move(sh);
        t         = th;
        load_miss = miss_h;
        ++n_halvings;
      }
    const double dt = elapsed(); // the run's own solves (and any halvings)
    if (scene.bem_automatic_load_ratio_step && q_regime)
      {
        t.extra_numbers.emplace_back("load_ratio_step", p.load_ratio_step);
        t.extra_numbers.emplace_back("load_ratio_step_halvings", n_halvings);
      }
    if (load_miss != 0)
      t.warnings.push_back("BEM: the final load misses the scene's by " + compare::json_number(-2.0 * load_miss) +
                           " (relative) after aiming the normal loading (mindlin/fretting: the load drifts "
                           "while Q is applied at fixed nodes)");
    if (!(std::isnormal(t.normal_load) && t.normal_load < 1e300))
      throw InputError("the scene's normal load P = " + compare::json_number(t.normal_load) +
                       " is not a normal double: rescale the units (material/shear modulus, geometry/roller "
                       "radius, geometry/strip semi-thickness)");
    check_contact_conditions(scene, t);
    if (!scene.bem_error_estimate)
      return t;

    // Error bars: the same physical load (b/a_H of this run) at S/2 and S/4, first order in
    // 1/S (the triangle scheme's bias, note 5.2). Levels below S = 4 are not asymptotic and
    // are not used.
    const unsigned S = p.elements_per_half_width;
    const bem::ContactSize level_load = {bem::ContactSize::Kind::b_over_hertz_half_width, load_before_Q(s)};
    std::vector<unsigned> levels;
    for (unsigned d : {4u, 2u})
      if (S / d >= 4)
        levels.push_back(S / d);
    if (levels.empty())
      return t;
    std::vector<std::pair<double, double>> A, Pm, E;
    // p_max located between nodes, as the run's own (bem_profile).
    auto peak = [](const bem::Solution &x) { return compare::peak_between_nodes(x.x_over_a, x.p_over_pH); };
    std::vector<bem::Solution>             coarse;
    double                                 last_seconds = 0;
    for (unsigned Sl : levels)
      {
        bem::Problem pl            = p;
        pl.elements_per_half_width = Sl;
        pl.size = level_load;
        const auto tl = std::chrono::steady_clock::now();
        coarse.push_back(bem::solve(pl));
        last_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - tl).count();
      }
    {
      Scene sl                    = scene;
      sl.elements_per_half_width  = levels.back();
      t.coarser.push_back(bem_profile(sl, coarse.back(), last_seconds));
      t.coarser.back().extra_files.clear();
      t.coarser_h_ratio = static_cast<double>(S) / levels.back();
    }
    coarse.push_back(s);
    levels.push_back(S);
    for (std::size_t i = 0; i < coarse.size(); ++i)
      {
        const double h = 1.0 / levels[i];
        A.emplace_back(h, coarse[i].a_over_aH);
        Pm.emplace_back(h, peak(coarse[i]));
        E.emplace_back(h, coarse[i].e_over_a);
      }
    // Orders: a/a_H and e/a first (the triangle scheme's O(1/S) bias, note 5.2); p_max at a
    // fixed load second (measured ratios 4.03-4.18 per halving of 1/S, b/a 0.05-1).
    t.a_over_aH_estimate    = compare::richardson(A, 1.0);
    t.pmax_over_pH_estimate = compare::richardson(Pm, 2.0);
    t.e_over_a_estimate     = compare::richardson(E, 1.0);
    // Levels whose node spacing a/S_c exceeds the strip's semi-thickness b do not resolve
    // the strip's own length scale: they are not in the asymptotic range (at b/a = 0.05, S =
    // 20 the 3-level remainder was 5x below the true error). There the extrapolation is not
    // trusted beyond its correction: the error bar is the raw value's error.
    const bool pre_asymptotic = levels.front() * std::min(s.b_over_a, coarse.front().b_over_a) < 1.0;
    // The 3-level remainder can cross zero between the coarse levels (adhesive, b/a = 0.343,
    // S = 20: the extrapolations from S = 5, 10 and 10, 20 agree to 3e-6, the true error is
    // 2.3e-5, 0.5 % of the correction): the error bar is at least 1 % of the correction.
    for (compare::Estimate *e : {&t.a_over_aH_estimate, &t.pmax_over_pH_estimate, &t.e_over_a_estimate})
      e->error = std::max(e->error, 0.01 * std::abs(e->value - e->raw));
    // In the history regimes the stick/slip partition moves node by node, so the first-order
    // coefficient (v(S) - v_inf) S of e/a is not one constant: in Mindlin b/a = 1 it is 1.66,
    // 1.64, 1.70, 1.69 e-3 at S = 16, 20, 24, 28 (a kink of 2.5 % at S = 20), and the levels
    // 10, 20, 40 then agreed by chance: the bar was 7e-7 against a true error of 3.9e-6, 8.6 %
    // of the correction; p_max there: 2.2e-6 against 2.3e-6, 3 % (measured 2026-12-16 against
    // S = 320). A two-level extrapolation carries about twice such a kink as a share of its
    // correction: in the history regimes their bars are at least 10 % of the correction, above
    // the 8.6 % measured (it covers that case with 1 % to spare, not more: a larger kink on
    // another scene would not be covered).
    // a/a_H's coefficient is smooth (0.1070 at S = 16 to 0.1060 at 320, monotone): it keeps 1 %.
    if (is_history_regime(scene.regime))
      for (compare::Estimate *e : {&t.pmax_over_pH_estimate, &t.e_over_a_estimate})
        e->error = std::max(e->error, 0.10 * std::abs(e->value - e->raw));
    if (pre_asymptotic)
      for (compare::Estimate *e : {&t.a_over_aH_estimate, &t.pmax_over_pH_estimate, &t.e_over_a_estimate})
        e->error = std::max(e->error, std::abs(e->value - e->raw));
    if (s.regime == bem::Regime::fretting)
      {
        // W*: second order in 1/S (README, Fretting: errors 1.6e-3, 4.3e-4 at S = 40, 80 with a
        // fine load-ratio step), Richardson of order 2 over the three levels, plus the load-ratio
        // step's own error, second order in the step: |W(S/2, 2 step) - W(S/2, step)|/3 from
        // one more solve at S/2.
        auto W = [](const bem::Solution &x) { return x.extra("energy_per_cycle_normalised"); };
        std::vector<std::pair<double, double>> Wl;
        for (std::size_t i = 0; i < coarse.size(); ++i)
          Wl.emplace_back(1.0 / levels[i], W(coarse[i]));
        const compare::Estimate e = compare::richardson(Wl, 2.0);
        bem::Problem pl            = p;
        pl.elements_per_half_width = levels[levels.size() - 2];
        pl.size                    = level_load;
        pl.load_ratio_step         = std::min(0.5, 2.0 * p.load_ratio_step);
        const double step_error    = std::abs(W(bem::solve(pl)) - W(coarse[coarse.size() - 2])) / 3.0;
        // With fewer than 4 nodes across the reverse-slip zones (about a (1 - sqrt(1 - r))
        // wide) the levels are not asymptotic and no bar is honest: none is given, so compare
        // calls W* unresolved (the scene's warning says what S would resolve it).
        const double nodes = S * fretting_slip_zone_width(scene.tangential_load_ratio);
        if (nodes >= fretting_min_slip_zone_nodes)
          {
            t.extra_numbers.emplace_back("energy_per_cycle_normalised_extrapolated", e.value);
            t.extra_numbers.emplace_back("energy_per_cycle_normalised_error",
                                         std::abs(e.value - e.raw) + std::max(0.0, e.error) + step_error);
          }
        t.extra_numbers.emplace_back("energy_per_cycle_normalised_step_error", step_error);
      }
    // The stick boundaries' floor: half a node spacing (the sub-node location lies between the
    // last stick and first slip node), one and a half in frictional, whose normal loading
    // moves the boundary node by node and sticks a slipping node only once its slip would
    // oppose its traction, so that an advancing boundary lags by about a node: frictional
    // b/a_H = 0.2 (f = 0.2) at S = 20, 40, 80 lies 0.99, 0.97, 0.98 spacings inside the S = 640
    // value, which is itself uncertain by about its own spacing (0.6000, 0.6031, 0.6016 at
    // S = 160, 320, 640); with one spacing those bars covered at 1.03-1.20x, b/a_H 0.43 and
    // 0.92 at 1.15x or more (measured 2026-12-22). Mindlin's boundaries, moved by Q, covered
    // with half (1.09x or more; b/a_H 0.16-10, S = 20-160). Adhesive's are the contact's
    // edges, x/a = -1 and 1 on every level.
    const bool   node_by_node = s.regime == bem::Regime::frictional;
    const double stick_floor  = (node_by_node ? 1.5 : 0.5) / S;
    if (!t.stick_zones.empty())
      t.stick_zones_error = compare::stick_zone_errors(t.stick_zones, t.coarser.front().stick_zones, 1.0 / S,
                                                       1.0 / levels[levels.size() - 2], stick_floor);
    // The march's own error: its b/a step does not shrink with S, so the S levels above do
    // not see it. One more solve at S/2 with twice the step measures it; as first order in
    // the step, the change is the error at the step, and it is added to every bar.
    const bool history = is_history_regime(scene.regime);
    if (history)
      {
        bem::Problem pl            = p;
        pl.elements_per_half_width = levels[levels.size() - 2];
        pl.size                    = level_load;
        pl.b_over_a_step           = std::min(0.2, 2.0 * p.b_over_a_step);
        const bem::Solution &one = coarse[coarse.size() - 2];
        const bem::Solution  two = bem::solve(pl);
        const double         da = std::abs(two.a_over_aH - one.a_over_aH);
        const double         dp = std::abs(peak(two) - peak(one));
        const double         de = std::abs(two.e_over_a - one.e_over_a);
        t.a_over_aH_estimate.error += da;
        t.pmax_over_pH_estimate.error += dp;
        t.e_over_a_estimate.error += de;
        double dc = 0; // largest change of a stick boundary (zones matched by count)
        Scene sl                   = scene;
        sl.elements_per_half_width = pl.elements_per_half_width;
        sl.b_over_a_step           = pl.b_over_a_step;
        const auto &z1 = t.coarser.front().stick_zones; // located between nodes (bem_profile)
        const auto  z2 = bem_profile(sl, two, 0.0).stick_zones;
        if (z1.size() == z2.size() && z1.size() == t.stick_zones_error.size())
          for (std::size_t i = 0; i < z1.size(); ++i)
            {
              const double d1 = std::abs(z2[i].first - z1[i].first), d2 = std::abs(z2[i].second - z1[i].second);
              t.stick_zones_error[i].first += d1;
              t.stick_zones_error[i].second += d2;
              dc = std::max({dc, d1, d2});
            }
        t.extra_numbers.emplace_back("march_step_error_a_over_aH", da);
        t.extra_numbers.emplace_back("march_step_error_pmax_over_pH", dp);
        t.extra_numbers.emplace_back("march_step_error_e_over_a", de);
        t.extra_numbers.emplace_back("march_step_error_stick", dc);
      }
    std::ostringstream m;
    m << "BEM at S =";
    for (unsigned Sl : levels)
      m << " " << Sl;
    const bool drifts = s.regime == bem::Regime::mindlin || s.regime == bem::Regime::fretting;
    m << (drifts ? " at the same load before Q (b/a_H = " : " at the same load (b/a_H = ") << level_load.value
      << "); Richardson in 1/S of the two finest (first order for a/a_H and e/a, second for p_max/p_H), error 3x "
         "the asymptotic remainder implied by the coarsest and at least 1 % of the correction"
      << (is_history_regime(scene.regime) ? " (10 % for p_max/p_H and e/a, whose coefficients kink as the stick/slip "
                                            "partition moves node by node)"
                                          : "")
      << (pre_asymptotic ? " and, the coarsest level's node spacing exceeding b (not yet asymptotic), at least the "
                           "whole correction"
                         : "")
      << "; stick boundaries: max(" << (node_by_node ? "1.5 node spacings" : "half a node spacing")
      << ", first-order change from S/2)"
      << (history ? "; plus the march's step error (S/2 at twice the b/a step against S/2)" : "");
    if (n_halvings > 0)
      m << "; the automatic Q/(fP) step halved " << (n_halvings == 1 ? std::string("once") : std::to_string(n_halvings) + " times") << ", to "
        << p.load_ratio_step << ", where the stick zone broke";
    t.error_estimate_method = m.str();
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t.extra_numbers.emplace_back("error_estimate_seconds", total - dt);
    t.wall_seconds = total;
    return t;
  }
} // namespace stripcheck::app
