#include "bem/reused_factorisation.h"

#include <algorithm>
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
    reference_matrix_[K.rows()] = K;
    z_[K.rows()].clear();
    last_row_update_.erase(K.rows());
    return it->second.solve(rhs);
  }

  const Eigen::VectorXd &ReusedFactorisation::z_column(Eigen::Index n, Eigen::Index row)
  {
    auto &cache = z_[n];
    auto  c     = cache.find(row);
    if (c == cache.end())
      c = cache.emplace(row, reference_.at(n).solve(Eigen::VectorXd::Unit(n, row))).first;
    return c->second;
  }

  Eigen::VectorXd ReusedFactorisation::woodbury(const RowUpdate &u, const Eigen::MatrixXd &Z,
                                                const Eigen::VectorXd &y)
  {
    // (I + V^T K_0^{-1} U) s = V^T y with K_0^{-1} U = [Z, zw], V^T = [D; e_c^T]:
    // [[I + D Z, D zw], [Z(c, :), 1 + zw(c)]], and x = y - [Z, zw] s.
    const Eigen::Index k     = Z.cols();
    const bool         has_w = u.column >= 0;
    const Eigen::Index m     = k + (has_w ? 1 : 0);
    if (m == 0)
      return y;
    Eigen::MatrixXd C = Eigen::MatrixXd::Identity(m, m);
    Eigen::VectorXd g(m);
    if (k > 0)
      {
        C.topLeftCorner(k, k) += u.DZ;
        g.head(k) = u.D * y;
      }
    if (has_w)
      {
        if (k > 0)
          {
            C.topRightCorner(k, 1)   = u.D * u.zw;
            C.bottomLeftCorner(1, k) = Z.row(u.column);
          }
        C(k, k) += u.zw(u.column);
        g(k) = y(u.column);
      }
    const Eigen::VectorXd s = C.partialPivLu().solve(g);
    Eigen::VectorXd       x = y;
    if (k > 0)
      x -= Z * s.head(k);
    if (has_w)
      x -= u.zw * s(k);
    return x;
  }

  bool ReusedFactorisation::row_update(const Eigen::MatrixXd &K, const Eigen::VectorXd &rhs,
                                       Eigen::Index free_column, Eigen::VectorXd &x, double &residual,
                                       bool &too_many)
  {
    too_many = false;
    const Eigen::Index n  = K.rows();
    const auto         lu = reference_.find(n);
    const auto         K0 = reference_matrix_.find(n);
    if (lu == reference_.end() || K0 == reference_matrix_.end())
      return false;
    const Eigen::Index        k_max = static_cast<Eigen::Index>(options_.max_changed_rows_per_unknown * n);
    // Changed rows, read column by column (the storage order: a row-wise scan strides),
    // stopping once more than k_max rows differ (a new kernel changes every row: the first
    // column tells).
    // The flags are or-ed without a branch (the loop vectorises) and counted every 16
    // columns: the same rows, and the same verdicts, as a count after every column.
    std::vector<unsigned char> changed(n, 0);
    const double              *a = K.data(), *b = K0->second.data();
    auto                       count = [&] {
      Eigen::Index c = 0;
      for (Eigen::Index i = 0; i < n; ++i)
        c += changed[i];
      return c;
    };
    const Eigen::Index first = free_column == 0 ? 1 : 0; // the first column scanned
    for (Eigen::Index j = 0; j < n; ++j, a += n, b += n)
      {
        if (j == free_column)
          continue; // its differences are the column term, below
        unsigned char *ch = changed.data();
        for (Eigen::Index i = 0; i < n; ++i)
          ch[i] |= static_cast<unsigned char>(a[i] != b[i]);
        // A new kernel (the next load step) changes every row: the first column tells, and
        // that is no run of row changes that outgrew the reference.
        if (j == first && 2 * count() > n)
          return false;
        if ((j % 16 == 15 || j + 1 == n) && count() > k_max)
          {
            too_many = true;
            return false;
          }
      }
    if (count() > k_max) // (the count above is skipped on the free column's turn)
      {
        too_many = true;
        return false;
      }
    std::vector<Eigen::Index> rows;
    for (Eigen::Index i = 0; i < n; ++i)
      if (changed[i])
        rows.push_back(i);
    const Eigen::VectorXd y = lu->second.solve(rhs);
    RowUpdate             kept;
    const Eigen::Index    k = static_cast<Eigen::Index>(rows.size());
    Eigen::MatrixXd       Z(n, k);
    kept.D.resize(k, n);
    for (Eigen::Index j = 0; j < k; ++j)
      Z.col(j) = z_column(n, rows[j]);
    // D gathered column by column (K's storage order; a row of K strides by n).
    for (Eigen::Index col = 0; col < n; ++col)
      {
        const double *kc = K.col(col).data(), *k0c = K0->second.col(col).data();
        for (Eigen::Index j = 0; j < k; ++j)
          kept.D(j, col) = kc[rows[j]] - k0c[rows[j]];
      }
    kept.DZ = kept.D * Z;
    if (free_column >= 0 && free_column < n)
      {
        // The free column's difference outside the changed rows (theirs is in D).
        Eigen::VectorXd w = K.col(free_column) - K0->second.col(free_column);
        for (Eigen::Index r : rows)
          w(r) = 0.0;
        if ((w.array() != 0.0).any())
          {
            kept.column = free_column;
            kept.zw     = lu->second.solve(w);
            kept.w      = std::move(w);
          }
      }
    x = woodbury(kept, Z, y);
    if (!x.allFinite())
      return false;
    residual = (K * x - rhs).norm();
    if (!(residual <= options_.relative_tolerance * rhs.norm()))
      return false;
    kept.rows = std::move(rows);
    kept.y    = y;
    kept.rhs  = rhs;
    last_row_update_[n] = std::move(kept);
    return true;
  }

  Eigen::VectorXd ReusedFactorisation::solve_row_replaced(const Eigen::MatrixXd &K, const Eigen::VectorXd &rhs,
                                                          Eigen::Index row, double *residual_norm,
                                                          Eigen::Index free_column)
  {
    const Eigen::Index n    = K.rows();
    const auto         last = last_row_update_.find(n);
    const auto         lu   = reference_.find(n);
    const auto         K0   = reference_matrix_.find(n);
    if (row < 0 || row >= n || last == last_row_update_.end() || lu == reference_.end() ||
        K0 == reference_matrix_.end())
      return solve(K, rhs, residual_norm, free_column);
    RowUpdate         &u  = last->second;
    const auto         at = std::lower_bound(u.rows.begin(), u.rows.end(), row);
    const bool         is_new = at == u.rows.end() || *at != row;
    const Eigen::Index p      = at - u.rows.begin();
    const Eigen::Index k      = static_cast<Eigen::Index>(u.rows.size()) + (is_new ? 1 : 0);
    if (k > static_cast<Eigen::Index>(options_.max_changed_rows_per_unknown * n))
      return solve(K, rhs, residual_norm, free_column); // outgrown: solve() refactorises
    ++n_solves_;
    Eigen::VectorXd d(n); // the new row of D
    for (Eigen::Index col = 0; col < n; ++col)
      d(col) = K(row, col) - K0->second(row, col);
    std::vector<Eigen::Index> rows = u.rows;
    if (is_new)
      rows.insert(rows.begin() + p, row);
    Eigen::MatrixXd D(k, n), DZ(k, k), Z(n, k);
    for (Eigen::Index j = 0, old = 0; j < k; ++j)
      {
        Z.col(j) = z_column(n, rows[j]);
        if (j == p)
          D.row(j) = d.transpose();
        else
          D.row(j) = u.D.row(old);
        if (j != p || !is_new)
          ++old;
      }
    // D Z: the old entries stay; row p (and, for a new row, column p) are new.
    for (Eigen::Index i = 0, oi = 0; i < k; ++i)
      {
        for (Eigen::Index j = 0, oj = 0; j < k; ++j)
          {
            if (i == p || j == p)
              DZ(i, j) = i == p ? d.dot(Z.col(j)) : D.row(i).dot(Z.col(j));
            else
              DZ(i, j) = u.DZ(oi, oj);
            if (j != p || !is_new)
              ++oj;
          }
        if (i != p || !is_new)
          ++oi;
      }
    Eigen::VectorXd y = u.y + z_column(n, row) * (rhs(row) - u.rhs(row));
    RowUpdate       next;
    next.rows   = std::move(rows);
    next.D      = std::move(D);
    next.DZ     = std::move(DZ);
    next.column = u.column;
    if (u.column >= 0)
      {
        // The replaced row's free-column difference moves from w into its row of D.
        next.w  = u.w;
        next.zw = u.zw;
        if (next.w(row) != 0.0)
          {
            next.zw -= next.w(row) * z_column(n, row);
            next.w(row) = 0.0;
          }
      }
    Eigen::VectorXd x        = woodbury(next, Z, y);
    const double    residual = (K * x - rhs).norm();
    if (!x.allFinite() || !(residual <= options_.relative_tolerance * rhs.norm()))
      {
        --n_solves_;
        last_row_update_.erase(n);
        return solve(K, rhs, residual_norm, free_column);
      }
    ++n_row_updates_;
    next.y           = std::move(y);
    next.rhs         = std::move(u.rhs);
    next.rhs(row)    = rhs(row);
    u                = std::move(next);
    if (residual_norm)
      *residual_norm = residual;
    return last_solution_[n] = x;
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
                                             double *residual_norm, Eigen::Index free_column)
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
    {
      Eigen::VectorXd x;
      double          residual = 0;
      bool            too_many = false;
      // Whether the last solve of the size was a row update (its state is kept then alone).
      const bool      by_rows  = last_row_update_.count(K.rows()) > 0;
      if (row_update(K, rhs, free_column, x, residual, too_many))
        {
          ++n_row_updates_;
          if (residual_norm)
            *residual_norm = residual;
          return last_solution_[K.rows()] = x;
        }
      last_row_update_.erase(K.rows());
      // A run of row updates that has outgrown its reference: GMRES would need about k
      // iterations a solve from here, so the matrix is factorised as the new reference.
      const bool outgrown = too_many && by_rows;
      if (outgrown)
        return direct_solve();
    }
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
        reference_matrix_[K.rows()] = K;
        z_[K.rows()].clear();
      }
    return last_solution_[K.rows()] = x;
  }
} // namespace stripcheck::bem::internal
