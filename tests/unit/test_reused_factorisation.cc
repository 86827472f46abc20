// The BEM history's dense solves (bem/reused_factorisation.h): every path — row updates
// (Woodbury), GMRES preconditioned by an older LU, a refreshed LU — gives the direct LU's
// solution; a receding stick zone (whole rows replaced one by one) needs no new factorisation
// until more than n/8 rows differ from the reference.
#include "bem/reused_factorisation.h"

#include <gtest/gtest.h>

#include <random>

using stripcheck::bem::internal::ReusedFactorisation;

namespace
{
  // A diagonally dominant dense row (well conditioned, like the collocation systems' scale).
  Eigen::RowVectorXd random_row(int n, int i, std::mt19937 &g)
  {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::RowVectorXd                     r(n);
    for (int j = 0; j < n; ++j)
      r(j) = u(g);
    r(i) += n;
    return r;
  }

  // An n x n matrix of such rows.
  Eigen::MatrixXd random_matrix(int n, std::mt19937 &g)
  {
    Eigen::MatrixXd K(n, n);
    for (int i = 0; i < n; ++i)
      K.row(i) = random_row(n, i, g);
    return K;
  }

  // |x - K^{-1} r| against the direct LU: 1e-12 relative, the solver's own tolerance
  // (residual <= 1e-13 |r|) times the condition number of these matrices (about 3).
  void expect_direct(const Eigen::MatrixXd &K, const Eigen::VectorXd &r, const Eigen::VectorXd &x)
  {
    const Eigen::VectorXd xd = K.partialPivLu().solve(r);
    EXPECT_LE((x - xd).norm(), 1e-12 * xd.norm());
  }
} // namespace

TEST(ReusedFactorisation, RowUpdatesGiveTheDirectSolutionWithoutRefactorising)
{
  const int       n = 64; // k_max = n/8 = 8 changed rows
  std::mt19937    g(7);
  Eigen::MatrixXd K = random_matrix(n, g);
  Eigen::VectorXd r = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);

  ReusedFactorisation s;
  expect_direct(K, r, s.solve(K, r));
  EXPECT_EQ(s.n_factorisations(), 1u);

  // Rows replaced one after another, as a stick zone recedes one node per solve.
  for (int k = 1; k <= 8; ++k)
    {
      K.row(3 * k) = random_row(n, 3 * k, g);
      r(k) += 0.1; // the load changes too
      expect_direct(K, r, s.solve(K, r));
    }
  EXPECT_EQ(s.n_factorisations(), 1u);
  EXPECT_EQ(s.n_row_updates(), 8u);

  // A ninth changed row outgrows the reference: K is factorised as the new one, and row
  // updates go on from it.
  K.row(40) = random_row(n, 40, g);
  expect_direct(K, r, s.solve(K, r));
  EXPECT_EQ(s.n_factorisations(), 2u);
  K.row(41) = random_row(n, 41, g);
  expect_direct(K, r, s.solve(K, r));
  EXPECT_EQ(s.n_factorisations(), 2u);
  EXPECT_EQ(s.n_row_updates(), 9u);

  // Every entry changed a little (the next load step's kernel): no row update, the GMRES
  // path (or a new LU) gives the same solution.
  K *= 1.01;
  K.diagonal().array() += 0.5;
  expect_direct(K, r, s.solve(K, r));
  EXPECT_EQ(s.n_row_updates(), 9u);
}

// solve_row_replaced: the caller says which one row changed since the last solve (and its
// rhs entry with it); the update extends the last row update by that row. Every solution is
// the direct LU's, a row replaced twice keeps its one slot, and the same n/8 limit refactorises.
TEST(ReusedFactorisation, RowReplacedExtendsTheLastRowUpdate)
{
  const int       n = 64;
  std::mt19937    g(11);
  Eigen::MatrixXd K = random_matrix(n, g);
  Eigen::VectorXd r = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);

  ReusedFactorisation s;
  expect_direct(K, r, s.solve(K, r)); // the reference
  K.row(5) = random_row(n, 5, g);
  expect_direct(K, r, s.solve(K, r)); // a row update from scratch: rows {5}
  const unsigned updates = s.n_row_updates();
  for (int row : {9, 2, 9, 30, 5, 61, 17}) // new rows, before and after the kept ones, and repeats
    {
      K.row(row) = random_row(n, row, g);
      r(row) += 0.25;
      expect_direct(K, r, s.solve_row_replaced(K, r, row));
    }
  EXPECT_EQ(s.n_factorisations(), 1u);
  EXPECT_EQ(s.n_row_updates(), updates + 7); // rows {2, 5, 9, 17, 30, 61}: 6 of at most 8
  for (int row : {40, 50}) // the 7th and 8th rows
    {
      K.row(row) = random_row(n, row, g);
      expect_direct(K, r, s.solve_row_replaced(K, r, row));
    }
  EXPECT_EQ(s.n_factorisations(), 1u);
  K.row(45) = random_row(n, 45, g); // a 9th: outgrown, refactorised
  expect_direct(K, r, s.solve_row_replaced(K, r, 45));
  EXPECT_EQ(s.n_factorisations(), 2u);
  // With no row update to extend (the last solve factorised), it is a plain solve.
  K.row(7) = random_row(n, 7, g);
  expect_direct(K, r, s.solve_row_replaced(K, r, 7));
  EXPECT_EQ(s.n_factorisations(), 2u);
}

// A free column: K may differ from the reference in that column in every row (the moving
// Mindlin contact's e column) and still be a row update, the column one more rank-one term.
// Every solution is the direct LU's; a row replaced after its column entry changed carries
// that entry in its row of D. Without the free column the same changes are too many rows
// (every row differs) and K is factorised.
TEST(ReusedFactorisation, AFreeColumnIsOneMoreTermNotEveryRowChanged)
{
  const int       n = 128, c = 37; // k_max = 16 rows: the 12 changed below fit
  std::mt19937    g(13);
  Eigen::MatrixXd K = random_matrix(n, g);
  Eigen::VectorXd r = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);

  ReusedFactorisation s;
  expect_direct(K, r, s.solve(K, r, nullptr, c)); // the reference
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int step = 0; step < 4; ++step) // four increments: the column moves, a row changes
    {
      for (int i = 0; i < n; ++i)
        K(i, c) += 0.3 * u(g);
      K.row(5 + 11 * step) = random_row(n, 5 + 11 * step, g);
      r(step) -= 0.2;
      expect_direct(K, r, s.solve(K, r, nullptr, c));
      // Within the increment, rows replaced one by one, one of them the row just changed
      // (already in D) and one whose free-column entry differs (it moves from w into D).
      for (int row : {9 + step, 5 + 11 * step, 60 - step})
        {
          K.row(row) = random_row(n, row, g);
          r(row) += 0.25;
          expect_direct(K, r, s.solve_row_replaced(K, r, row, nullptr, c));
        }
    }
  EXPECT_EQ(s.n_factorisations(), 1u);
  EXPECT_EQ(s.n_row_updates(), 16u); // every solve after the reference

  // The same kind of change without naming the column: every row differs, a new LU.
  for (int i = 0; i < n; ++i)
    K(i, c) += 0.3 * u(g);
  expect_direct(K, r, s.solve(K, r));
  EXPECT_EQ(s.n_row_updates(), 16u);
  EXPECT_EQ(s.n_factorisations(), 2u);
}
