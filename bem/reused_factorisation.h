// Internal to bem (not part of its public interface): the dense solves of the history march.
//
// A history run solves a long sequence of collocation systems K_k x = r_k that differ little
// from one to the next: within a load step the trial stick zones differ in one or two rows
// (a node changes from stick to slip), and from one step to the next the kernel changes
// smoothly with b/a (1 % in a). Factorising each one is O(n^3) (n = 4S+1..4S+3 unknowns),
// which made the S = 160 Mindlin history 43x the S = 40 one (issue 15).
//
// Here the LU of an earlier matrix K_0 of the same size is kept and K x = r is solved by GMRES
// right-preconditioned with it: K K_0^{-1} y = r, x = K_0^{-1} y. Since
// K K_0^{-1} = I + (K - K_0) K_0^{-1}, a change of rank k converges in k + 1 iterations
// (exactly, in exact arithmetic), and a small smooth change by about its relative size per
// iteration. Each iteration is O(n^2) (a product with K and two triangular solves). The solve
// is accepted only when the true residual |K x - r| <= tolerance |r| (computed, not the
// GMRES estimate); otherwise, or when the iteration count passes a limit, K itself is
// factorised and solved directly, so no result is less accurate than the direct solve's
// tolerance. A matrix becomes the new reference when its iterations pass the average cost per
// solve since the last factorisation (see Options).
//
// When K differs from the reference K_0 in a few whole rows only (the Mindlin increments at a
// fixed kernel: each recession of the stick zone turns one stick row into a slip row), the
// solve is the Sherman–Morrison–Woodbury form instead: with E the k changed rows' unit
// vectors and D = E^T (K - K_0), K^{-1} r = K_0^{-1} r - Z (I + D Z)^{-1} D K_0^{-1} r,
// Z = K_0^{-1} E, each column of Z computed once per reference (one triangular solve) and kept.
// That is O(n^2 + k^2 n) a solve against GMRES's k + 1 iterations of O(n^2) each (at S = 160
// the increments took 124 solves of up to ~100 iterations and 8 LUs). The same true-residual
// check decides, and a failure falls back to GMRES, then to the direct solve.
//
// A caller may also name one free column: K may differ from K_0 in that column in any row
// (the moving Mindlin contact's stick rows carry a slope term in e that changes every
// increment, so every stick row differs there). Its difference W outside the changed rows is
// one more rank-one term, K = K_0 + E D + W e_c^T, with K_0^{-1} W one more triangular solve;
// the small system grows by one row and column. Without it each increment's first solve
// found every stick row changed and refactorised (33 LUs at S = 160 against the fixed
// contact's 10).
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <map>

namespace stripcheck::bem::internal
{
  class ReusedFactorisation
  {
  public:
    struct Options
    {
      /// |K x - r| <= relative_tolerance |r|: 1e-13 is a few hundred round-offs of the
      /// entries (O(1) kernel values), so the iterative result equals the direct one to
      /// the digits the outputs carry (checked on the regression golds).
      double       relative_tolerance = 1e-13;
      /// Iterations before falling back to a new factorisation: an LU of n unknowns costs
      /// about n/6 iterations ((2/3) n^3 against 4 n^2 flops: one product with K and two
      /// triangular solves), so the limit grows with n (chosen by timing the Mindlin history
      /// at S = 40, 80, 160, bench_bem BM_history; the results do not depend on it beyond
      /// the tolerance).
      double       max_iterations_per_unknown = 1.0 / 8.0;
      unsigned int min_max_iterations = 20;
      /// The reference is refreshed (K factorised after its solve) when this solve's
      /// iterations exceed the average cost per solve since the last factorisation, the
      /// factorisation counted as factorisation_cost_per_unknown * n iterations: the
      /// replacement rule that minimises the average cost per solve when the iterations
      /// grow as the reference ages (the matrices drift with b/a). 1/6: the flop ratio above.
      double       factorisation_cost_per_unknown = 1.0 / 6.0;
      /// Row updates (Woodbury) while at most this fraction of the rows differ from the
      /// reference: the k x k system and the k^2 n products stay below a factorisation's cost.
      double       max_changed_rows_per_unknown = 1.0 / 8.0;
    };

    ReusedFactorisation() = default;
    explicit ReusedFactorisation(const Options &options)
      : options_(options)
    {}

    /// x with K x = rhs, to the relative tolerance (the direct LU's accuracy at worst).
    /// residual_norm, if given, receives |K x - rhs| (computed once here, so that the caller's
    /// check of the solve costs no further product with K). free_column, if >= 0, is a column
    /// in which K may differ from the reference in every row without counting as changed rows
    /// (see above).
    Eigen::VectorXd solve(const Eigen::MatrixXd &K, const Eigen::VectorXd &rhs, double *residual_norm = nullptr,
                          Eigen::Index free_column = -1);

    /// As solve, for a K and rhs that differ from those of the last solve of their size in
    /// row `row` alone (the caller's promise: a Mindlin increment's recession turns one stick
    /// row into a slip row). When that last solve was a row update, this one extends it by
    /// the row: O(n k) for the update and one product with K for the residual check, against
    /// the O(n^2) scan of K and the O(n k^2) product of a row update from scratch (a free
    /// column's entry of the row moves into the row's update). Otherwise, or when the check
    /// fails, it is solve(), with free_column.
    Eigen::VectorXd solve_row_replaced(const Eigen::MatrixXd &K, const Eigen::VectorXd &rhs, Eigen::Index row,
                                       double *residual_norm = nullptr, Eigen::Index free_column = -1);

    unsigned int n_factorisations() const { return n_factorisations_; }
    unsigned int n_iterations() const { return n_iterations_; }
    unsigned int n_solves() const { return n_solves_; }
    unsigned int n_row_updates() const { return n_row_updates_; } // solves by row updates

  private:
    unsigned int max_iterations(Eigen::Index n) const
    {
      return std::max(options_.min_max_iterations, static_cast<unsigned int>(options_.max_iterations_per_unknown * n));
    }
    Eigen::VectorXd direct(const Eigen::MatrixXd &K, const Eigen::VectorXd &rhs);
    // GMRES without restart on K dx = rhs, to relative_tolerance * rhs_scale; false if the
    // result is not finite.
    bool gmres(const Eigen::PartialPivLU<Eigen::MatrixXd> &lu, const Eigen::MatrixXd &K,
               const Eigen::VectorXd &rhs, double rhs_scale, Eigen::VectorXd &x,
               unsigned int &n_iterations) const;

    // K x = rhs by row updates of the reference (see above); false when K differs in more
    // rows than the options allow (too_many: beyond a few whole rows, not a new kernel that
    // changes every entry), or the result fails the residual check.
    bool row_update(const Eigen::MatrixXd &K, const Eigen::VectorXd &rhs, Eigen::Index free_column,
                    Eigen::VectorXd &x, double &residual, bool &too_many);

    // Z's column K_0^{-1} e_row of the size's reference, solved once and kept in z_.
    const Eigen::VectorXd &z_column(Eigen::Index n, Eigen::Index row);

    Options options_;
    std::map<Eigen::Index, Eigen::MatrixXd> reference_matrix_;              // K_0 by system size
    std::map<Eigen::Index, std::map<Eigen::Index, Eigen::VectorXd>> z_;     // K_0^{-1} e_i by size, row
    // The last row update of a size, kept for solve_row_replaced: its changed rows
    // (ascending), D = E^T (K - K_0), D Z, y = K_0^{-1} rhs and rhs; and the free column's
    // term, if any: the column `column`, its difference w outside the changed rows and
    // K_0^{-1} w (column < 0: none). Dropped whenever a solve of the size is not a row update
    // (so it is there exactly when the last solve of the size was one).
    struct RowUpdate
    {
      std::vector<Eigen::Index> rows;
      Eigen::MatrixXd           D, DZ;
      Eigen::VectorXd           y, rhs;
      Eigen::Index              column = -1;
      Eigen::VectorXd           w, zw;
    };
    // x = K^{-1} rhs from y = K_0^{-1} rhs and the update u (Woodbury with U = [E, w],
    // V^T = [D; e_c^T]); Z the columns K_0^{-1} e_row of u.rows.
    static Eigen::VectorXd woodbury(const RowUpdate &u, const Eigen::MatrixXd &Z, const Eigen::VectorXd &y);
    std::map<Eigen::Index, RowUpdate> last_row_update_;
    unsigned int n_row_updates_ = 0;
    std::map<Eigen::Index, Eigen::PartialPivLU<Eigen::MatrixXd>> reference_; // by system size
    std::map<Eigen::Index, Eigen::VectorXd> last_solution_;                  // by system size
    struct Since // work since the reference of a size was factorised
    {
      unsigned int n_solves = 0, n_iterations = 0;
    };
    std::map<Eigen::Index, Since> since_;                                    // by system size
    unsigned int n_factorisations_ = 0, n_iterations_ = 0, n_solves_ = 0;
  };
} // namespace stripcheck::bem::internal
