// The deal.II model behind fem/fem.h, in the structure of the tutorial programs step-8
// (elasticity), step-41 (active-set contact with constraints) and step-42 (contact by a
// semismooth Newton method with Trilinos linear algebra).
#include "fem/fem.h"

#include "fem/model_impl.h"
#include "meshes/meshes.h"

#include <deal.II/base/index_set.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/base/mpi.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>
#include <deal.II/lac/vector_memory.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>
#include <deal.II/numerics/vector_tools.h>

#include <Amesos.h>
#include <Epetra_MultiVector.h>
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

namespace stripcheck::fem
{
  using namespace dealii;
  using namespace internal;

  NoConvergence::NoConvergence(const std::string &what, unsigned int n_it, double res,
                               unsigned int n_act, unsigned int n_op)
    : std::runtime_error(what), n_iterations(n_it), residual(res), n_active(n_act), n_open(n_op)
  {}

  meshes::Spec mesh_spec(const Problem &p)
  {
    meshes::Spec s;
    s.strip_semi_thickness          = p.strip_semi_thickness;
    s.hertz_half_width              = hertz_half_width(p.normal_load, p.roller_radius, p.strip.shear_modulus,
                                          p.strip.poisson_ratio);
    s.elements_per_hertz_half_width = p.elements_per_hertz_half_width;
    s.strip_length_factor           = p.strip_length_factor;
    s.roller_size_factor            = p.roller_size_factor;
    s.grading_ratio                 = p.grading_ratio;
    s.contact_zone_offset           = p.contact_zone_offset;
    s.uniform_zone_factor           = p.contact_zone_factor;
    s.full_width = p.regime == Regime::sliding || p.regime == Regime::mindlin || p.regime == Regime::fretting;
    s.roller             = p.roller_model;
    s.roller_radius      = p.roller_radius;
    s.hub_radius_factor  = p.hub_radius_factor;
    s.max_element_factor = p.max_element_factor;
    return s;
  }

  double hertz_half_width(double P, double R, double mu, double nu)
  {
    return std::sqrt(4.0 * (1.0 - nu) * P * R / (M_PI * mu));
  }

  namespace
  {
    // Trilinos needs MPI. A program that did not initialise it (the serial front end, the
    // tests) gets it here, finalised at exit (deal.II's vector pools, created later, are
    // destroyed before).
    struct MpiSession
    {
      bool mine = false;
      MpiSession()
      {
        int up = 0;
        MPI_Initialized(&up);
        if (!up)
          {
            int    argc = 0;
            char **argv = nullptr;
            MPI_Init(&argc, &argv);
            mine = true;
          }
      }
      ~MpiSession()
      {
        int done = 0;
        MPI_Finalized(&done);
        if (mine && !done)
          {
            MPI_Finalize();
          }
      }
    };
  } // namespace
  void internal::ensure_mpi()
  {
    static MpiSession session;
  }
  std::string internal::fmt(double v)
  {
    std::ostringstream s;
    s << v;
    return s.str();
  }
  void internal::require(bool ok, const std::string &field, double value, const std::string &rule)
  {
    if (!ok)
      throw InvalidArgument("fem '" + field + "' = " + fmt(value) + ": " + rule);
  }
  namespace
  {

    void check_material(const Material &m, const std::string &body)
    {
      require(std::isfinite(m.shear_modulus) && m.shear_modulus > 0, body + " shear modulus", m.shear_modulus,
              "must be > 0");
      require(std::isfinite(m.poisson_ratio) && m.poisson_ratio >= 0 && m.poisson_ratio < 0.5,
              body + " poisson ratio", m.poisson_ratio, "must satisfy 0 <= nu < 0.5");
    }

  } // namespace

  StripRollerModel::Impl::Impl(const Problem &p)
    : prm(p), fe(FE_Q<2>(std::max(1u, std::min(p.element_order, 4u))), 2)
  {
    comm    = p.use_all_ranks ? MPI_COMM_WORLD : MPI_COMM_SELF; // see Problem::use_all_ranks
    n_ranks = Utilities::MPI::n_mpi_processes(comm);
    rank    = Utilities::MPI::this_mpi_process(comm);
    check_material(p.strip, "strip");
    check_material(p.roller, "roller");
    require(std::isfinite(p.roller_radius) && p.roller_radius > 0, "roller radius", p.roller_radius, "must be > 0");
    require(std::isfinite(p.strip_semi_thickness) && p.strip_semi_thickness > 0, "strip semi-thickness",
            p.strip_semi_thickness, "must be > 0");
    require(std::isfinite(p.normal_load) && p.normal_load > 0, "normal load", p.normal_load, "must be > 0");
    require(p.element_order >= 1 && p.element_order <= 4, "element order", p.element_order,
            "must be 1, 2, 3 or 4");
    require(std::isfinite(p.penalty_factor) && p.penalty_factor > 0, "penalty factor", p.penalty_factor,
            "must be > 0");
    require(std::isfinite(p.tolerance) && p.tolerance > 0 && p.tolerance < 1, "tolerance", p.tolerance,
            "must satisfy 0 < tolerance < 1");
    require(p.max_iterations >= 1 && p.max_iterations <= 10000, "max iterations", p.max_iterations,
            "must satisfy 1 <= n <= 10000");
    require(std::isfinite(p.friction_coefficient) && p.friction_coefficient >= 0, "friction coefficient",
            p.friction_coefficient, "must be >= 0");
    if (p.regime == Regime::fretting)
      {
        require(std::isfinite(p.tangential_load_ratio) && p.tangential_load_ratio > 0 &&
                  p.tangential_load_ratio < 1,
                "tangential load ratio", p.tangential_load_ratio,
                "must satisfy 0 < Q*/(fP) < 1 for fretting");
        require(p.friction_coefficient > 0, "friction coefficient", p.friction_coefficient,
                "must be > 0 for fretting");
        require(p.n_cycles >= 1 && p.n_cycles <= 1000, "cycles", p.n_cycles, "must satisfy 1 <= cycles <= 1000");
      }
    if (p.regime == Regime::mindlin)
      {
        require(std::isfinite(p.tangential_load_ratio) && p.tangential_load_ratio >= 0 &&
                  p.tangential_load_ratio < 1,
                "tangential load ratio", p.tangential_load_ratio,
                "must satisfy 0 <= Q/(fP) < 1 (Q = fP is gross sliding: regime sliding)");
        require(p.friction_coefficient > 0, "friction coefficient", p.friction_coefficient,
                "must be > 0 for mindlin (Q = ratio f P)");
      }
    require(p.load_increments >= 1 && p.load_increments <= 100000, "load increments", p.load_increments,
            "must satisfy 1 <= n <= 100000");
    require(p.tangential_increments >= 1 && p.tangential_increments <= 100000, "tangential increments",
            p.tangential_increments, "must satisfy 1 <= n <= 100000");
    require(p.max_cutbacks <= 30, "max cutbacks", p.max_cutbacks, "must be <= 30");
    require(std::isfinite(p.tangential_penalty_factor) && p.tangential_penalty_factor > 0,
            "tangential penalty factor", p.tangential_penalty_factor, "must be > 0");
    require(p.regime == Regime::frictionless || p.loading == Problem::Loading::flamant, "loading",
            static_cast<double>(p.loading), "friction regimes run the Flamant scene only");
    require(p.roller_model == meshes::Roller::half_plane || p.loading == Problem::Loading::flamant, "loading",
            static_cast<double>(p.loading), "the disc roller runs the scene's loading only (no patch test)");
    aH = hertz_half_width(p.normal_load, p.roller_radius, p.strip.shear_modulus, p.strip.poisson_ratio);
    pH = 2 * p.normal_load / (M_PI * aH);
    try
      {
        meshes::check(mesh_spec(p));
      }
    catch (const std::invalid_argument &e)
      {
        throw InvalidArgument(std::string("fem ") + e.what());
      }
  }

  void StripRollerModel::Impl::solve()
  {
    factorize();
    const auto t0 = std::chrono::steady_clock::now();
    solve_again(system_rhs, solution);
    constraints.distribute(solution);
    seconds_solve += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  void StripRollerModel::Impl::factorize()
  {
    const auto t0 = std::chrono::steady_clock::now();
    cholesky.reset();
    split.reset();
    if (prm.linear_solver == LinearSolver::direct)
      {
        direct.reset();
        direct_problem = std::make_unique<Epetra_LinearProblem>();
        direct_problem->SetOperator(const_cast<Epetra_CrsMatrix *>(&system_matrix.trilinos_matrix()));
        Amesos factory;
        direct.reset(factory.Create("Amesos_Klu", *direct_problem));
        AssertThrow(direct, ExcMessage("Trilinos was built without Amesos_Klu"));
        const int e1 = direct->SymbolicFactorization(), e2 = e1 == 0 ? direct->NumericFactorization() : e1;
        if (e2 != 0)
          throw NoConvergence("the sparse LU (Amesos_Klu) of the stiffness matrix failed (error " +
                                std::to_string(e2) + ")",
                              0, 0.0, 0, 0);
      }
    else
      {
        amg = std::make_unique<TrilinosWrappers::PreconditionAMG>();
        TrilinosWrappers::PreconditionAMG::AdditionalData data;
        DoFTools::extract_constant_modes(dof_handler, ComponentMask(), data.constant_modes);
        data.elliptic              = true;
        data.higher_order_elements = fe.degree > 1;
        data.smoother_sweeps       = 2;
        data.aggregation_threshold = 0.02;
        amg->initialize(system_matrix, data);
      }
    seconds_factorization += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  void StripRollerModel::Impl::solve_again(const Vector<double> &rhs, Vector<double> &u)
  {
    if (split)
      {
        split->solve(rhs, u); // collective
        return;
      }
    if (cholesky)
      {
        cholesky->solve(rhs, u);
        return;
      }
    if (prm.linear_solver == LinearSolver::direct)
      {
        std::vector<Vector<double>> u1;
        solve_block({rhs}, u1);
        u = u1.front();
        return;
      }
    TrilinosWrappers::MPI::Vector x(locally_owned, MPI_COMM_SELF), f(locally_owned, MPI_COMM_SELF);
    for (const auto i : locally_owned)
      f[i] = rhs[i];
    f.compress(VectorOperation::insert);
    SolverControl                           sc(20000, 1e-13 * f.l2_norm());
    SolverCG<TrilinosWrappers::MPI::Vector> cg(sc);
    try
      {
        cg.solve(system_matrix, x, f, *amg);
      }
    catch (const SolverControl::NoConvergence &e)
      {
        throw NoConvergence("AMG-preconditioned CG did not converge", e.last_step, e.last_residual,
                            static_cast<unsigned int>(std::count(active.begin(), active.end(), true)),
                            static_cast<unsigned int>(std::count(active.begin(), active.end(), false)));
      }
    linear_iterations += sc.last_step();
    u = 0;
    for (const auto i : locally_owned)
      u[i] = x[i];
  }

  void StripRollerModel::Impl::solve_block(const std::vector<Vector<double>> &rhs, std::vector<Vector<double>> &u)
  {
    if (prm.linear_solver != LinearSolver::direct || cholesky || split) // AMG-CG, CHOLMOD: one at a time
      {
        u.assign(rhs.size(), Vector<double>(rhs.front().size()));
        for (std::size_t j = 0; j < rhs.size(); ++j)
          solve_again(rhs[j], u[j]);
        return;
      }
    const int          k   = static_cast<int>(rhs.size());
    const Epetra_Map  &map = system_matrix.trilinos_matrix().DomainMap();
    Epetra_MultiVector X(map, k), B(map, k);
    for (int j = 0; j < k; ++j)
      for (int l = 0; l < map.NumMyElements(); ++l)
        B[j][l] = rhs[j][map.GID(l)];
    direct_problem->SetLHS(&X);
    direct_problem->SetRHS(&B);
    const int err = direct->Solve();
    direct_problem->SetLHS(nullptr);
    direct_problem->SetRHS(nullptr);
    if (err != 0)
      throw NoConvergence("the sparse triangular solves (Amesos_Klu) failed (error " + std::to_string(err) + ")", 0,
                          0.0, 0, 0);
    u.assign(k, Vector<double>(rhs.front().size()));
    for (int j = 0; j < k; ++j)
      for (int l = 0; l < map.NumMyElements(); ++l)
        u[j][map.GID(l)] = X[j][l];
  }

  // p = M_AA^{-1} lambda_A: the trace-space pressure, supported on the active pairs, whose
  // consistent nodal forces are the multipliers (exact for a uniform pressure, and for a
  // quadratic one with k >= 2).
  // Banded Cholesky-free Gaussian elimination (M is SPD, no pivoting needed).
  std::vector<double> StripRollerModel::Impl::consistent_pressure(const std::vector<double> &lambda) const
  {
    const int n = static_cast<int>(pairs.size()), w = static_cast<int>(band);
    std::vector<std::vector<double>> m = surface_mass;
    std::vector<double>              x = lambda;
    for (int i = 0; i < n; ++i) // restricted to the active set: p = 0 on open pairs
      if (!active[i])
        {
          std::fill(m[i].begin(), m[i].end(), 0.0);
          m[i][w] = 1.0;
          x[i]    = 0.0;
        }
    solve_banded(m, x, w);
    return x;
  }

  void internal::solve_banded(std::vector<std::vector<double>> &m, std::vector<double> &x, int w)
  {
    const int n = static_cast<int>(x.size());
    for (int i = 0; i < n; ++i)
      for (int r = i + 1; r <= std::min(n - 1, i + w); ++r)
        {
          const double f = m[r][w + i - r] / m[i][w];
          for (int c = i; c <= std::min(n - 1, i + w); ++c)
            m[r][w + c - r] -= f * m[i][w + c - i];
          x[r] -= f * x[i];
        }
    for (int i = n - 1; i >= 0; --i)
      {
        for (int c = i + 1; c <= std::min(n - 1, i + w); ++c)
          x[i] -= m[i][w + c - i] * x[c];
        x[i] /= m[i][w];
      }
  }

  // Contact force lambda_i (on the roller, +y; the reaction K u - f of the unconstrained
  // system) and gap g_i of every pair.
  void StripRollerModel::Impl::contact_state(std::vector<double> &lambda, std::vector<double> &gap) const
  {
    Vector<double> r(solution.size());
    stiffness.vmult(r, solution);
    r -= load;
    lambda.resize(pairs.size());
    gap.resize(pairs.size());
    for (std::size_t i = 0; i < pairs.size(); ++i)
      {
        const auto &p = pairs[i];
        gap[i] = initial_gap(p.x) + solution(p.roller_y) - solution(p.strip_y);
        lambda[i] = 0.5 * (r(p.roller_y) - r(p.strip_y));
      }
  }

  void StripRollerModel::Impl::run()
  {
    const auto t0 = std::chrono::steady_clock::now();
    ensure_mpi();
    // Every regime takes the condensed path (frictionless as one step in which every closed
    // pair slips without friction: the same discrete problem; np = 2, which always took it,
    // equals the full-system run within 1e-8, FemMpi), except serial frictionless runs on
    // the uniform-pressure block (the patch test) or with AMG-CG, which keep the step-41
    // active-set loop on the full system (the condensation with AMG-CG costs a CG solve per
    // pair force). The direct one is the faster by far: default scene, N = 32, the solve
    // itself 11.2 s full-system (KLU each active-set iteration) against 0.89 s condensed
    // (measured 2026-12-17 beside a build).
    const bool full_system = prm.regime == Regime::frictionless && n_ranks == 1 &&
                             (prm.loading == Problem::Loading::uniform_pressure ||
                              prm.linear_solver == LinearSolver::amg_cg);
    if (!full_system)
      {
        run_history();
        return;
      }
    make_grid();
    setup_system();
    seconds_assembly += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    std::vector<double> lambda, gap;
    double              residual = 0;
    const unsigned int  it = solve_active_set(lambda, gap, residual);
    take_frictionless_result(it, lambda, gap, residual);
    disc_measures();
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.assembly_seconds      = seconds_assembly;
    result.factorization_seconds = seconds_factorization;
    result.solve_seconds         = result.wall_seconds - seconds_assembly - seconds_factorization;
    done = true;
  }

  // step-41's active-set loop on the full system (semismooth Newton, Alart–Curnier): the
  // converged pair forces lambda and gaps, the iterations it took and the complementarity
  // residual; NoConvergence when the set cycles or does not settle, or (augmented
  // Lagrangian) when a pair penetrates beyond the tolerance.
  unsigned int StripRollerModel::Impl::solve_active_set(std::vector<double> &lambda, std::vector<double> &gap,
                                                        double &residual)
  {
    // Initial active set: the pairs inside 0.8 a_H (a lies between a_H/sqrt(2) and a_H).
    active.assign(pairs.size(), false);
    for (std::size_t i = 0; i < pairs.size(); ++i)
      active[i] = pairs[i].x <= 0.8 * aH;
    active[0] = true;

    std::vector<std::vector<bool>> history{active};
    bool                           converged = false;
    unsigned int                   it        = 0;
    auto n_active = [&] { return static_cast<unsigned int>(std::count(active.begin(), active.end(), true)); };
    for (it = 1; it <= prm.max_iterations; ++it)
      {
        const auto ta = std::chrono::steady_clock::now();
        assemble_contact(1.0);
        seconds_assembly += std::chrono::duration<double>(std::chrono::steady_clock::now() - ta).count();
        solve();
        contact_state(lambda, gap);
        if (prm.method == ContactMethod::penalty)
          for (std::size_t i = 0; i < pairs.size(); ++i)
            lambda[i] = active[i] ? -pairs[i].spring * gap[i] : 0.0;
        result.active_set_sizes.push_back(n_active());
        // Semismooth Newton (Alart–Curnier) active-set prediction: lambda - k g > 0.
        std::vector<bool> next(pairs.size());
        for (std::size_t i = 0; i < pairs.size(); ++i)
          next[i] = prm.method == ContactMethod::penalty ? gap[i] < 0 : lambda[i] - pairs[i].spring * gap[i] > 0;
        next[0] = true; // P > 0 keeps the centre closed; it also keeps the roller fixed in y
        residual = 0;
        for (std::size_t i = 0; i < pairs.size(); ++i)
          residual = std::max(residual, std::abs(std::min(lambda[i] / pairs[i].spring, gap[i])) / aH);
        if (next == active)
          {
            converged = true;
            break;
          }
        if (std::find(history.begin(), history.end(), next) != history.end())
          throw NoConvergence("contact active set cycles (iterate " + std::to_string(it) +
                                " returns to an earlier active set)",
                              it, residual, n_active(), static_cast<unsigned int>(pairs.size()) - n_active());
        history.push_back(next);
        active = next;
      }
    if (!converged)
      throw NoConvergence("contact active set did not settle in " + std::to_string(prm.max_iterations) +
                            " iterations",
                          prm.max_iterations, residual, n_active(), static_cast<unsigned int>(pairs.size()) - n_active());
    double max_pen = 0;
    for (std::size_t i = 0; i < pairs.size(); ++i)
      max_pen = std::max(max_pen, -gap[i]);
    if (prm.method == ContactMethod::augmented_lagrangian && max_pen > prm.tolerance * aH)
      throw NoConvergence("penetration " + fmt(max_pen / aH) + " a_H above the tolerance " + fmt(prm.tolerance),
                          it, max_pen / aH, n_active(), static_cast<unsigned int>(pairs.size()) - n_active());
    return it;
  }

  // The result of the converged frictionless full-system run: nodes, forces, the edge.
  void StripRollerModel::Impl::take_frictionless_result(unsigned int it, const std::vector<double> &lambda,
                                                        const std::vector<double> &gap, double residual)
  {
    const double P = prm.normal_load;
    double       max_pen = 0;
    for (std::size_t i = 0; i < pairs.size(); ++i)
      max_pen = std::max(max_pen, -gap[i]);
    result.normal_load         = P;
    result.hertz_half_width    = aH;
    result.hertz_peak_pressure = pH;
    result.max_penetration     = std::max(0.0, max_pen);
    result.contact_residual    = residual;
    result.nonlinear_iterations = it;
    result.h            = h;
    result.strip_length = mesh_info.strip_length;
    result.roller_size  = mesh_info.roller_size;
    result.nodes.clear();
    double force = 0, pmax = 0;
    std::size_t last = 0;
    std::vector<double> lambda_active(pairs.size(), 0.0);
    for (std::size_t i = 0; i < pairs.size(); ++i)
      lambda_active[i] = active[i] ? lambda[i] : 0.0;
    std::vector<double> pc = consistent_pressure(lambda_active);
    // The element of the last active pair contains the edge, where p ~ sqrt(a - x) is not in
    // the trace space and the projection undershoots: that pair gets lambda / w (>= 0).
    for (std::size_t i = 0; i < pairs.size(); ++i)
      if (active[i] && (i + 1 == pairs.size() || !active[i + 1]))
        pc[i] = lambda_active[i] / pairs[i].weight;
    for (std::size_t i = 0; i < pairs.size(); ++i)
      {
        const double p = prm.lumped_pressure ? lambda_active[i] / pairs[i].weight : pc[i];
        result.nodes.push_back({pairs[i].x, p, gap[i], static_cast<bool>(active[i])});
        force += active[i] ? lambda[i] : 0.0;
        pmax = std::max(pmax, p);
        if (active[i])
          last = i;
      }
    result.contact_force = 2 * force;
    result.pmax          = pmax;

    // The finite-element edge as it falls out of the discrete solution (no correction: its
    // O(h) offset is removed by refinement, see compare/app/run_fem.cc).
    result.contact_half_width = frozen_set_edge(last, lambda, gap);
    // Near a smooth edge the pressure is recovered with the edge's sqrt shape (see
    // edge_aware_pressure); not for the patch test (no edge) and not with lumped_pressure.
    if (!prm.lumped_pressure && prm.loading == Problem::Loading::flamant && last + 1 < pairs.size())
      {
        const std::vector<double> pe = edge_aware_pressure(lambda_active, result.contact_half_width,
                                                           result.contact_half_width);
        result.pmax = 0;
        for (std::size_t i = 0; i < pairs.size(); ++i)
          {
            result.nodes[i].pressure = active[i] ? pe[i] : 0.0;
            result.pmax              = std::max(result.pmax, result.nodes[i].pressure);
          }
      }
  }

  // The contact edge of the frozen active set (last: its last active pair): the solution is
  // affine in the load, so its response u_P to the load alone (same matrix, homogeneous
  // constraints) gives the loads P(1 + s) at which the last active force vanishes and the
  // first open pair closes; the edge is interpolated between the two pairs in x^2.
  double StripRollerModel::Impl::frozen_set_edge(std::size_t last, const std::vector<double> &lambda,
                                                 const std::vector<double> &gap)
  {
    double a = pairs[last].x;
    if (last + 1 < pairs.size())
      {
        Vector<double> f = load, uP(solution.size());
        if (prm.method == ContactMethod::augmented_lagrangian)
          for (std::size_t i = 0; i < pairs.size(); ++i)
            if (active[i])
              {
                f(pairs[i].strip_y) += f(pairs[i].roller_y);
                f(pairs[i].roller_y) = 0;
              }
        for (unsigned int i = 0; i < f.size(); ++i)
          if (fixed_constraints.is_constrained(i))
            f(i) = 0;
        solve_again(f, uP);
        for (unsigned int i = 0; i < uP.size(); ++i)
          if (fixed_constraints.is_constrained(i))
            uP(i) = 0;
        if (prm.method == ContactMethod::augmented_lagrangian)
          for (std::size_t i = 0; i < pairs.size(); ++i)
            if (active[i])
              uP(pairs[i].roller_y) = uP(pairs[i].strip_y);
        Vector<double> r(uP.size());
        stiffness.vmult(r, uP);
        r -= load;
        const auto  &pk = pairs[last], &pn = pairs[last + 1];
        const double gPk = uP(pk.roller_y) - uP(pk.strip_y), gPn = uP(pn.roller_y) - uP(pn.strip_y);
        const double lPk = prm.method == ContactMethod::penalty ? -pk.spring * gPk
                                                                : 0.5 * (r(pk.roller_y) - r(pk.strip_y));
        const double s_lo = -lambda[last] / lPk, s_hi = -gap[last + 1] / gPn;
        double       t    = -s_lo / (s_hi - s_lo);
        if (!std::isfinite(t))
          t = 0;
        t = std::min(1.0, std::max(0.0, t));
        const double x0 = pk.x, x1 = pn.x;
        a = std::sqrt(x0 * x0 + t * (x1 * x1 - x0 * x0));
      }
    return a;
  }

  void StripRollerModel::Impl::disc_measures()
  {
    result.hub_radius = disc() ? mesh_info.hub_radius : 0.0;
    if (!disc())
      return;
    std::size_t centre = 0;
    for (std::size_t i = 0; i < pairs.size(); ++i)
      if (std::abs(pairs[i].x) < std::abs(pairs[centre].x))
        centre = i;
    const std::vector<Point<2>> support = all_support_points();
    const Point<2>              top(0.0, prm.strip_semi_thickness + 2 * prm.roller_radius);
    types::global_dof_index     t = pairs[centre].roller_y;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->material_id() == meshes::roller_material)
        {
          std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
          cell->get_dof_indices(dofs);
          for (unsigned int k = 0; k < dofs.size(); ++k)
            if (fe.system_to_component_index(k).first == 1 && support[dofs[k]].distance(top) < support[t].distance(top))
              t = dofs[k];
        }
    const double u0             = solution(pairs[centre].roller_y);
    result.disc_diameter_change = solution(t) - u0;
    result.hub_approach         = solution(hub_y) - u0;
  }

  // ------------------------------------------------------------------ public wrapper
  StripRollerModel::StripRollerModel(const Problem &p) : impl_((ensure_mpi(), new Impl(p))) {}
  StripRollerModel::~StripRollerModel() { delete impl_; }
  const Result &StripRollerModel::run()
  {
    impl_->run();
    return impl_->result;
  }
  unsigned int mpi_rank()
  {
    ensure_mpi();
    return Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  }
  unsigned int mpi_size()
  {
    ensure_mpi();
    return Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  }

  Result solve(const Problem &p)
  {
    StripRollerModel m(p);
    return m.run();
  }
} // namespace stripcheck::fem
