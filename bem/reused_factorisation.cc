#include "bem/reused_factorisation.h"

#include <cmath>
#include <vector>

namespace stripcheck::bem::internal
{
  Eigen::VectorXd ReusedFactorisation::direct(const Eigen::MatrixXd &K, const Eigen::VectorXd &rhs)
  {
    auto [it, inserted] = reference_.insert_or_assign(K.rows(), Eigen::PartialPivLU<Eigen::MatrixXd>(K));
    (void)inserted;
    ++n_factorisations_;
    since_[K.rows()] = Since{};
    return it->second.solve(rhs);
  }

  bool ReusedFactorisation::gmres(const Eigen::PartialPivLU<Eigen::MatrixXd> &lu, const Eigen::MatrixXd &K,
                                  const Eigen::VectorXd &rhs, double rhs_scale, Eigen::VectorXd &x,
                                  unsigned int &n_it) const
  {
    // Right preconditioning: minimise |r - K M^{-1} y| over the Krylov space of K M^{-1}
    // (M = K_0), Arnoldi with modified Gram-Schmidt, Givens rotations for the small
    // least-squares problem (Saad, Iterative Methods for Sparse Linear Systems, 6.5).
    const unsigned int m = max_iterations(K.rows());
    const double       beta = rhs.norm();
    n_it = 0;
    if (beta == 0.0)
      {
        x = Eigen::VectorXd::Zero(rhs.size());
        return true;
      }
    const double tol = options_.relative_tolerance * rhs_scale;
    std::vector<Eigen::VectorXd> V;
    V.reserve(m + 1);
    V.push_back(rhs / beta);
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(m + 1, m);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(m + 1), cs = Eigen::VectorXd::Zero(m), sn = Eigen::VectorXd::Zero(m);
    g(0) = beta;
    unsigned int k = 0;
    bool         small = false;
    for (; k < m && !small; ++k)
      {
        Eigen::VectorXd w = K * lu.solve(V[k]);
        for (unsigned int i = 0; i <= k; ++i)
          {
            H(i, k) = V[i].dot(w);
            w -= H(i, k) * V[i];
          }
        H(k + 1, k) = w.norm();
        for (unsigned int i = 0; i < k; ++i)
          {
            const double t = cs(i) * H(i, k) + sn(i) * H(i + 1, k);
            H(i + 1, k)    = -sn(i) * H(i, k) + cs(i) * H(i + 1, k);
            H(i, k)        = t;
          }
        const double r = std::hypot(H(k, k), H(k + 1, k));
        cs(k) = H(k, k) / r;
        sn(k) = H(k + 1, k) / r;
        H(k, k) = r;
        H(k + 1, k) = 0.0;
        g(k + 1) = -sn(k) * g(k);
        g(k) = cs(k) * g(k);
        small = std::abs(g(k + 1)) <= 0.1 * tol; // the estimate; the true residual decides below
        if (!small)
          V.push_back(w / (w.norm() > 0 ? w.norm() : 1.0));
      }
    n_it = k;
    const Eigen::VectorXd y =
      H.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
    Eigen::VectorXd z = Eigen::VectorXd::Zero(rhs.size());
    for (unsigned int i = 0; i < k; ++i)
      z += y(i) * V[i];
    x = lu.solve(z);
    return x.allFinite();
  }

  Eigen::VectorXd ReusedFactorisation::solve(const Eigen::MatrixXd &K, const Eigen::VectorXd &rhs,
                                             double *residual_norm)
  {
    ++n_solves_;
    auto direct_solve = [&] {
      Eigen::VectorXd x = direct(K, rhs);
      if (residual_norm)
        *residual_norm = (K * x - rhs).norm();
      return last_solution_[K.rows()] = x;
    };
    const auto it = reference_.find(K.rows());
    if (it == reference_.end())
      return direct_solve();
    // Start from the last solution of the same size (the previous trial zone or step): the
    // residual starts about as small as the change between them.
    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(rhs.size());
    const auto last = last_solution_.find(K.rows());
    if (last != last_solution_.end())
      x0 = last->second;
    Eigen::VectorXd r0 = rhs - K * x0;
    if (r0.norm() > rhs.norm())
      {
        x0.setZero();
        r0 = rhs;
      }
    Eigen::VectorXd dx;
    unsigned int    n_it = 0;
    const bool      ok = gmres(it->second, K, r0, rhs.norm(), dx, n_it);
    Eigen::VectorXd x = x0 + dx;
    n_iterations_ += n_it;
    const double true_residual = ok ? (K * x - rhs).norm() : 0.0;
    if (!ok || !(true_residual <= options_.relative_tolerance * rhs.norm()))
      return direct_solve();
    if (residual_norm)
      *residual_norm = true_residual;
    Since &w = since_[K.rows()];
    ++w.n_solves;
    w.n_iterations += n_it;
    const double lu_cost = options_.factorisation_cost_per_unknown * static_cast<double>(K.rows());
    if (n_it * static_cast<double>(w.n_solves) > lu_cost + w.n_iterations)
      {
        it->second.compute(K);
        ++n_factorisations_;
        w = Since{};
      }
    return last_solution_[K.rows()] = x;
  }
} // namespace stripcheck::bem::internal
