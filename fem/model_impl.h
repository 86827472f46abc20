// Internal to stripcheck_fem: the model's implementation object, shared by setup.cc (mesh and
// DoFs), assembly.cc (stiffness, loads, contact terms), model.cc (validation, linear solves,
// frictionless active set), output.cc (fields and stresses) and history.cc (friction and load
// history).
#pragma once

#include "fem/fem.h"
#include "meshes/meshes.h"

#include <deal.II/base/index_set.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_postprocessor.h>

#include <Amesos_BaseSolver.h>
#include <Epetra_LinearProblem.h>
#include <mpi.h>

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace stripcheck::fem
{
  using namespace dealii;

  namespace internal
  {
    void        ensure_mpi();
    std::string fmt(double v);
    void        require(bool ok, const std::string &field, double value, const std::string &rule);
    /// Solve the banded SPD system m x = x in place (row i holds columns i-w..i+w as
    /// m[i][0..2w]); Gaussian elimination without pivoting (the surface mass matrices).
    void        solve_banded(std::vector<std::vector<double>> &m, std::vector<double> &x, int w);
    /// A load vector with few entries: (DoF, value) pairs.
    using SparseLoad = std::vector<std::pair<types::global_dof_index, double>>;
    /// The sparse Cholesky factorisation P K P^T = L L^T (CHOLMOD, supernodal; schur.cc) of a
    /// symmetric positive definite K held whole on this rank, with the DoFs `last` ordered
    /// last (CAMD). Throws NoConvergence if K is not positive definite.
    class SparseCholesky
    {
    public:
      /// With `subset` (sorted), the factorisation of K restricted to those DoFs (K's entries
      /// to DoFs outside it must vanish); `last` must lie in it. `last_shift` is added to the
      /// diagonal of the DoFs ordered last (SplitCholesky).
      SparseCholesky(const SparseMatrix<double> &K, const std::vector<types::global_dof_index> &last,
                     const std::vector<types::global_dof_index> *subset = nullptr, double last_shift = 0.0);
      ~SparseCholesky();
      /// The trailing block L_cc (column-major, nc x nc, lower) and the DoF at each of its
      /// positions.
      std::vector<double>                  trailing_block() const;
      std::vector<types::global_dof_index> trailing_dofs() const;
      /// y = L^{-1} P f (f read on the subset's DoFs), in the factor's order (its last nc
      /// entries are the trailing positions').
      std::vector<double> forward(const Vector<double> &f) const;
      /// x = P^T L^{-T} z, written into u at the subset's DoFs (u's other entries untouched).
      void backward(const std::vector<double> &z, Vector<double> &u) const;
      /// The compliance C_ab = g_a^T K^{-1} g_b of loads g on the DoFs ordered last, from the
      /// trailing block L_cc alone, (K^{-1})_cc = (L_cc L_cc^T)^{-1}: in place of one
      /// back-substitution per load.
      FullMatrix<double> compliance(const std::vector<SparseLoad> &g) const;
      /// u = K^{-1} f.
      void solve(const Vector<double> &f, Vector<double> &u) const;

    private:
      struct Data; // the CHOLMOD workspace and factor
      std::unique_ptr<Data> data;
    };

    /// The history path's direct solver under mpirun, split by cells between the ranks (a
    /// two-level Schur complement, schur.cc): each rank factorises K of its own cells on its
    /// DoFs with the boundary set B (the DoFs it shares with another rank, and the contact
    /// pairs' DoFs) ordered last; the ranks' Schur complements onto B are summed and the sum S
    /// factorised densely on every rank (B ordered: shared DoFs, then the contact DoFs, so
    /// that the compliance again comes from the trailing block). Exact: the serial
    /// SparseCholesky's results to round-off. Collective: every rank calls each member alike.
    class SplitCholesky
    {
    public:
      /// K_own: this rank's cells assembled alone (constrained DoFs excluded from `own`, the
      /// sorted unconstrained DoFs those cells couple); shared: the sorted DoFs in more than
      /// one rank's `own`; contact: the DoFs the compliance's loads act on.
      SplitCholesky(const SparseMatrix<double> &K_own, const std::vector<types::global_dof_index> &own,
                    const std::vector<types::global_dof_index> &shared,
                    const std::vector<types::global_dof_index> &contact, MPI_Comm comm);
      ~SplitCholesky();
      FullMatrix<double> compliance(const std::vector<SparseLoad> &g) const;
      /// u = K^{-1} f on every rank (f's entries at constrained DoFs ignored, u's there 0).
      void solve(const Vector<double> &f, Vector<double> &u) const;

    private:
      std::unique_ptr<SparseCholesky>        local;
      MPI_Comm                               comm;
      std::vector<types::global_dof_index>   boundary; // shared, then contact
      std::map<types::global_dof_index, int> boundary_index;
      std::vector<int>                       trailing_to_boundary; // local trailing position -> B
      std::vector<char>                      adds_load;            // per trailing position
      std::vector<double>                    L_local;              // local trailing block
      std::vector<double>                    L_S;                  // chol(S), nB x nB
      std::size_t                            n_shared = 0;
    };

    /// Plane-strain stresses {sigma_xx, sigma_yy, sigma_xy, sigma_zz, von Mises} of a
    /// displacement gradient in a material.
    inline std::array<double, 5> plane_strain_stress(const Tensor<2, 2> &g, const Material &m)
    {
      const double mu = m.shear_modulus, nu = m.poisson_ratio;
      const double lambda = 2 * mu * nu / (1 - 2 * nu);
      const double exx = g[0][0], eyy = g[1][1], exy = 0.5 * (g[0][1] + g[1][0]);
      const double tr  = exx + eyy;
      const double sxx = lambda * tr + 2 * mu * exx, syy = lambda * tr + 2 * mu * eyy;
      const double sxy = 2 * mu * exy, szz = lambda * tr;
      const double vm  = std::sqrt(0.5 * ((sxx - syy) * (sxx - syy) + (syy - szz) * (syy - szz) +
                                         (szz - sxx) * (szz - sxx)) +
                                  3 * sxy * sxy);
      return {{sxx, syy, sxy, szz, vm}};
    }

    // Stresses (plane strain, with sigma_zz), von Mises, from the displacement gradient.
    class StressPostprocessor : public DataPostprocessor<2>
    {
    public:
      StressPostprocessor(Material strip, Material roller) : strip_(strip), roller_(roller) {}
      void evaluate_vector_field(const DataPostprocessorInputs::Vector<2> &in,
                                 std::vector<Vector<double>> &out) const override
      {
        const auto      cell = in.template get_cell<2>();
        const Material &m    = cell->material_id() == meshes::roller_material ? roller_ : strip_;
        for (unsigned int q = 0; q < in.solution_gradients.size(); ++q)
          {
            const auto &g = in.solution_gradients[q];
            Tensor<2, 2> t;
            for (unsigned int i = 0; i < 2; ++i)
              for (unsigned int j = 0; j < 2; ++j)
                t[i][j] = g[i][j];
            const auto s = plane_strain_stress(t, m);
            for (unsigned int k = 0; k < 5; ++k)
              out[q](k) = s[k];
          }
      }
      std::vector<std::string> get_names() const override
      {
        return {"stress_xx", "stress_yy", "stress_xy", "stress_zz", "von_mises"};
      }
      std::vector<DataComponentInterpretation::DataComponentInterpretation>
      get_data_component_interpretation() const override
      {
        return std::vector<DataComponentInterpretation::DataComponentInterpretation>(
          5, DataComponentInterpretation::component_is_scalar);
      }
      UpdateFlags get_needed_update_flags() const override { return update_gradients; }

    private:
      Material strip_, roller_;
    };
    /// A converged state: loads, forces on the candidate pairs, roller rigid translations.
    struct HistoryState
    {
      double P = 0, Q = 0;
      std::vector<double> lambda_n, lambda_t; // per candidate (lambda_t 0 where no x dof)
      double delta_n = 0, delta_t = 0;
      std::vector<NodeState> state;          // per candidate
      std::vector<int>    direction;           // slip direction of the roller (+1, -1; 0 none)
      std::vector<double> gap, u_rel;          // per candidate
      std::vector<double> anchor;              // stick reference for the next step (see fill)
      double a_right = 0, a_left = 0;          // bracket edges (the FE's own)
    };
  } // namespace internal

  struct Condensed; // history.cc: the bodies condensed onto the candidate contact pairs
  struct March;     // history.cc: one march of the load history

  // ------------------------------------------------------------------ the model
  struct StripRollerModel::Impl
  {
    // One matched pair of contact-surface nodes.
    struct Pair
    {
      double                  x;
      types::global_dof_index strip_y, roller_y, strip_x, roller_x;
      double                  weight; // int phi ds over the strip top (tributary length)
      double                  spring; // penalty / active-set constant k = eps * weight
    };

    explicit Impl(const Problem &p);
    void make_grid();
    void setup_system();
    // setup_system's parts (setup.cc).
    void make_fixed_constraints(const std::vector<Point<2>> &support);
    void make_contact_pairs(const std::vector<Point<2>> &support);
    void pair_weights_and_surface_mass();
    void make_full_system();
    /// K and the far-boundary traction of the contact force (0, P load_scale) on the roller
    /// at the contact centre, plus (tangential, 0) when given (Flamant for an inclined force).
    /// (Matrix: TrilinosWrappers::SparseMatrix, or SparseMatrix<double> for the history
    /// path's direct solver.)
    template <typename Matrix>
    void assemble_system(const AffineConstraints<double> &c, double load_scale, Matrix &matrix,
                         Vector<double> &rhs, double tangential = 0.0, double load_position = 0.0) const;
    /// The same loads alone, unconstrained (what assemble_system with no constraints puts in
    /// rhs), without the stiffness.
    void assemble_loads(double load_scale, Vector<double> &rhs, double tangential = 0.0,
                        double load_position = 0.0) const;
    void cell_loads(const DoFHandler<2>::active_cell_iterator &cell, FEFaceValues<2> &ffv, double P,
                    double tangential, double load_position, Vector<double> &cell_rhs) const;
    void hub_loads(const AffineConstraints<double> &c, double P, double tangential, Vector<double> &rhs) const;
    void assemble_contact(double load_scale);
    void solve();
    void factorize(); // of system_matrix (direct) or its AMG preconditioner
    std::vector<Point<2>> all_support_points() const;
    void solve_again(const Vector<double> &rhs, Vector<double> &u); // same matrix, new rhs
    /// Several right-hand sides against the same factorisation at once: KLU's triangular
    /// solves take them in groups, reading the factors once per group (AMG-CG: one by one).
    void solve_block(const std::vector<Vector<double>> &rhs, std::vector<Vector<double>> &u);
    void contact_state(std::vector<double> &lambda, std::vector<double> &gap) const;
    double initial_gap(double x) const
    {
      if (prm.loading != Problem::Loading::flamant)
        return 0.0;
      const double R = prm.roller_radius;
      // disc: the circle, R - sqrt(R^2 - x^2) written without cancellation; half-plane: the
      // BEM's parabola.
      return disc() ? x * x / (R + std::sqrt(std::max(0.0, R * R - x * x))) : x * x / (2 * R);
    }
    bool disc() const { return prm.roller_model == meshes::Roller::disc; }
    /// Disc: the hub's master DoFs (every other hub DoF of that component follows it; in the
    /// half model the hub's x DoFs are held at 0 by symmetry and hub_x is invalid).
    types::global_dof_index hub_x = numbers::invalid_dof_index, hub_y = numbers::invalid_dof_index;
    /// Disc: fill Result::disc_diameter_change and hub_approach from `solution`.
    void disc_measures();
    void run();
    // run()'s full-system frictionless path (model.cc): step-41's loop, its result, the edge.
    unsigned int solve_active_set(std::vector<double> &lambda, std::vector<double> &gap, double &residual);
    void         take_frictionless_result(unsigned int n_iterations, const std::vector<double> &lambda,
                                          const std::vector<double> &gap, double residual);
    double       frozen_set_edge(std::size_t last, const std::vector<double> &lambda, const std::vector<double> &gap);
    void output_results(const std::string &dir, const std::string &stem, bool steps) const;
    void write_fields(const Vector<double> &u, const Vector<double> &contact, const Vector<double> *shear,
                      const std::filesystem::path &file) const;

    Problem            prm;
    Result             result;
    double             aH = 0, pH = 0, h = 0, eps = 0;
    double             uniform_zone_end = 0; // meshes::Info
    // The contact candidates' zone: the whole uniform zone at the contact, ceil(f N) cells
    // (meshes.h; f = Problem::contact_zone_factor, 1.25 unless the front end widened it), so
    // at least f a_H. At 1.25 a_H alone a coarse level whose uniform zone's
    // last node fell just beyond 1.25 a_H had its last candidate near a_H (N = 3.96: nodes at
    // 1.01 and 1.26 a_H), and an order-1 level, whose raw edge lies 6 % out at N = 4, reached
    // it: frictionless b/a = 10 at N = 8, order 1, lost its error bars (measured 2026-12-22).
    // Where 1.25 N is a whole number the zone is 1.25 a_H, as before, and the run is the same
    // to the bit. It is not widened by the contact zone's offset (full model), which moves
    // the last node out by up to h/2: that changed every centred run in its round-off, and
    // the fretting test's loop (b/a = 2, N = 8) then took one cut-back more at a reversal in
    // its third cycle, where several nodes change state at once, and repeated to 2e-7 of W
    // instead of 1e-12. So an offset mesh at N = 4, order 1 (Mindlin b/a_H = 5: the centring
    // solves) can still reach the zone's end: it throws CandidateZoneExhausted, and the front
    // end solves the run again with a wider zone (run_fem_once).
    double candidate_half_width() const { return uniform_zone_end; }
    // Under mpirun -np N > 1 every rank builds the same serial Triangulation and DoFs; with
    // the direct solver each rank assembles and factorises its own cells (cell_rank,
    // SplitCholesky), with AMG-CG every rank the whole system (matrices on MPI_COMM_SELF) and
    // the condensation's column solves are split between the ranks and summed (run_history);
    // every rank solves the condensed contact problem, so every rank holds the serial run's
    // numbers to round-off. Every run under mpirun takes the history path for that reason.
    // Problem::use_all_ranks = false puts the model on MPI_COMM_SELF instead: one rank, the
    // serial run exactly (the frictionless path included).
    std::unique_ptr<Triangulation<2>> tria;
    MPI_Comm     comm = MPI_COMM_WORLD;
    unsigned int n_ranks = 1, rank = 0;
    IndexSet locally_owned; // DoFs of this rank (all of them in a serial run)
    meshes::Info       mesh_info;
    FESystem<2>        fe;
    DoFHandler<2>      dof_handler;
    AffineConstraints<double> fixed_constraints, constraints;
    DynamicSparsityPattern    dsp;
    IndexSet                  all_dofs;
    TrilinosWrappers::SparseMatrix stiffness, system_matrix; // unconstrained K; the system
    Vector<double>                 load, system_rhs, solution;  // far-boundary load f; rhs; u
    std::vector<Pair>              pairs;
    std::vector<std::vector<double>> surface_mass; // band of int phi_i phi_j ds, pairs i, j
    unsigned int                     band = 0;
    std::vector<double> consistent_pressure(const std::vector<double> &lambda) const;
    /// The consistent pressure, except on the active pairs within one element of a smooth
    /// contact edge (at +a_right, -a_left): there p_i = psi(x_i) lambda_i / int phi_i psi ds,
    /// psi = sqrt((a_right - x)(x + a_left))^+ (the local shape of every smooth edge; exact for
    /// Hertz, zero beyond the edge); the consistent projection of the rest with those held.
    std::vector<double> edge_aware_pressure(const std::vector<double> &lambda, double a_right, double a_left) const;
    std::vector<bool>              active;
    unsigned int                   linear_iterations = 0;
    // The factorisation of the last system (Amesos KLU, used directly rather than through
    // TrilinosWrappers::SolverDirect for its multi-vector solves).
    std::unique_ptr<Epetra_LinearProblem> direct_problem;
    std::unique_ptr<Amesos_BaseSolver>    direct;
    std::unique_ptr<TrilinosWrappers::PreconditionAMG> amg;   // preconditioner of the last system
    // History path, direct solver: the sparse Cholesky of K in place of the KLU factorisation
    // (solve_again and solve_block use it when set; factorize() clears it).
    std::unique_ptr<internal::SparseCholesky> cholesky;
    std::unique_ptr<internal::SplitCholesky>  split; // under mpirun, in place of cholesky
    /// Under mpirun with the split solver: which rank assembles each active cell (empty: all).
    std::vector<unsigned int> cell_rank;
    bool                           done = false;
    double seconds_assembly = 0, seconds_factorization = 0, seconds_solve = 0;

    // ---------------- history path (history.cc): friction and load history
    void run_history();
    // run_history's stages, in order (history.cc).
    void      setup_history_loads();   // unit_tangential_load, unit_moment_load
    void      constrain_rigid_modes(); // constraints: fixed, the pins, the full model's tilt
    void      assemble_and_factorise(std::chrono::steady_clock::time_point t0); // K, candidates
    Condensed condense(std::size_t &centre);        // the bodies onto the candidate pairs
    void      condensed_compliance(Condensed &c);   // its unit-pair-force columns
    std::vector<std::pair<double, double>> history_targets(unsigned int nP, unsigned int nQ) const;
    March     march_with_step_check(const Condensed &c, std::size_t centre);
    void      take_final_state(March &&march, const Condensed &c); // result
    void partition_cells(); // cell_rank, under mpirun (history.cc)
    void output_history(const std::string &dir, const std::string &stem, bool steps) const;
    using State = internal::HistoryState;
    Vector<double> field(const State &s);    // the displacement field of a state
    std::vector<std::size_t> candidates;     // pair indices with |x| <= candidate_half_width()
    std::vector<types::global_dof_index> roller_y_dofs, roller_x_dofs;
    Vector<double>           unit_tangential_load;
    Vector<double>           unit_moment_load; // far traction of a unit couple (d/dx0 of the unit normal force at x0) // far traction of a unit +x contact force on the roller
    std::vector<State>       states;               // every converged step
    bool                     history_path = false;
    double                   rotation_per_unit_tangential = 0; // tilt of the roller per unit +x contact force
    std::vector<Point<2>>    support_points;
  };

} // namespace stripcheck::fem
