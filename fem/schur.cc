// The history path's sparse Cholesky of K (CHOLMOD) with the contact DoFs ordered last: the
// condensation's compliance from its trailing block (the Schur-complement form of the 2m
// back-substitutions), and the few full solves.
#include "fem/model_impl.h"

#include <suitesparse/cholmod.h>

#include <omp.h>

#include <algorithm>
#include <map>
#include <memory>
#include <new>
#include <string>

namespace stripcheck::fem::internal
{
  namespace
  {
    using Long = SuiteSparse_long;

    // RAII for CHOLMOD's workspace and the objects it allocates (each is freed through the
    // Common that made it, before the Common itself).
    struct CholmodCommon
    {
      cholmod_common c;
      CholmodCommon()
      {
        cholmod_l_start(&c);
        c.print         = 0; // library code never prints: failures are read from status
        c.error_handler = nullptr;
      }
      ~CholmodCommon() { cholmod_l_finish(&c); }
      CholmodCommon(const CholmodCommon &)            = delete;
      CholmodCommon &operator=(const CholmodCommon &) = delete;
    };
    struct FreeSparse
    {
      cholmod_common *c;
      void operator()(cholmod_sparse *A) const { cholmod_l_free_sparse(&A, c); }
    };
    struct FreeFactor
    {
      cholmod_common *c;
      void operator()(cholmod_factor *L) const { cholmod_l_free_factor(&L, c); }
    };
    struct FreeDense
    {
      cholmod_common *c;
      void operator()(cholmod_dense *X) const { cholmod_l_free_dense(&X, c); }
    };
  } // namespace

  struct SparseCholesky::Data
  {
    CholmodCommon                               common; // first in, last out
    std::unique_ptr<cholmod_factor, FreeFactor> L{nullptr, FreeFactor{&common.c}};
    Long                                        n = 0, first = 0; // trailing block: first .. n-1
    std::map<types::global_dof_index, Long>     position;         // DoF ordered last -> k - first
  };

  SparseCholesky::SparseCholesky(const SparseMatrix<double> &K, const std::vector<types::global_dof_index> &last)
    : data(std::make_unique<Data>())
  {
    cholmod_common *c = &data->common.c;
    const Long      n = K.m();
    AssertThrow(K.n() == K.m(), ExcMessage("SparseCholesky needs a square matrix"));
    data->n = n;
    for (const auto d : last)
      data->position.emplace(d, 0);
    const Long nc = static_cast<Long>(data->position.size());
    data->first   = n - nc;

    // K's lower triangle in compressed columns (stype -1): column j holds K_ij, i >= j,
    // which by symmetry is row j's entries right of the diagonal. deal.II stores a row's
    // diagonal first and the other columns ascending, so row j's columns >= j come out in
    // order.
    std::unique_ptr<cholmod_sparse, FreeSparse> A(nullptr, FreeSparse{c});
    {
      Long nnz = 0;
      for (Long j = 0; j < n; ++j)
        for (auto it = K.begin(j); it != K.end(j); ++it)
          nnz += static_cast<Long>(it->column()) >= j;
      A.reset(cholmod_l_allocate_sparse(n, n, nnz, /*sorted*/ 1, /*packed*/ 1, /*stype*/ -1, CHOLMOD_REAL, c));
      if (!A)
        throw std::bad_alloc();
      Long   *Ap = static_cast<Long *>(A->p), *Ai = static_cast<Long *>(A->i);
      double *Ax = static_cast<double *>(A->x);
      Long    p  = 0;
      for (Long j = 0; j < n; ++j)
        {
          Ap[j] = p;
          for (auto it = K.begin(j); it != K.end(j); ++it)
            if (static_cast<Long>(it->column()) >= j)
              {
                AssertThrow(p == Ap[j] || static_cast<Long>(it->column()) > Ai[p - 1],
                            ExcMessage("SparseCholesky: a row's columns out of order"));
                Ai[p]   = static_cast<Long>(it->column());
                Ax[p++] = it->value();
              }
        }
      Ap[n] = p;
    }

    // The ordering: CAMD (approximate minimum degree) with `last` as the last constraint set,
    // so that P K P^T = L L^T has it last. No postordering of the elimination tree, which
    // could move a body's whole subtree (the strip and the roller are not coupled in K)
    // behind it.
    std::vector<Long> member(n, 0), perm(n);
    for (const auto &[dof, k] : data->position)
      member[dof] = 1;
    if (!cholmod_l_camd(A.get(), nullptr, 0, member.data(), perm.data(), c))
      throw NoConvergence("the CAMD ordering of the stiffness matrix failed (CHOLMOD status " +
                            std::to_string(c->status) + ")",
                          0, 0.0, 0, 0);
    c->nmethods           = 1;
    c->method[0].ordering = CHOLMOD_GIVEN;
    c->postorder          = 0;
    c->supernodal         = CHOLMOD_SUPERNODAL;
    data->L.reset(cholmod_l_analyze_p(A.get(), perm.data(), nullptr, 0, c));
    cholmod_factor *L = data->L.get();
    // CHOLMOD's supernodal numeric opens an OpenMP parallel region for each supernode above
    // a size (its clause names the thread count, so OMP_NUM_THREADS does not reach it): at
    // N = 32 (Mindlin, 8460 supernodes) that is about 10^5 thread wake-ups per run, and on
    // a 2-core machine, where the ranks already hold the cores, they cost more than the
    // threads give (measured 2026-12-16: 138k context switches and 2.4 s of system time in
    // a 9.6 s run, against 4k and 1.6 s in 7.0 s with one thread). No active parallel level
    // makes every region run on this thread; the caller's setting is restored.
    const int  levels     = omp_get_max_active_levels();
    omp_set_max_active_levels(0);
    const bool factorized = L && cholmod_l_factorize(A.get(), L, c);
    omp_set_max_active_levels(levels);
    if (!L || !factorized || c->status != CHOLMOD_OK)
      throw NoConvergence(c->status == CHOLMOD_NOT_POSDEF ?
                            "the sparse Cholesky (CHOLMOD) of the stiffness matrix failed: not positive "
                            "definite at column " + std::to_string(L ? L->minor : 0) :
                            "the sparse Cholesky (CHOLMOD) of the stiffness matrix failed (status " +
                              std::to_string(c->status) + ")",
                          0, 0.0, 0, 0);
    AssertThrow(L->is_super && L->is_ll, ExcMessage("CHOLMOD did not return a supernodal LL^T factor"));
    const Long *Perm = static_cast<const Long *>(L->Perm);
    for (Long k = data->first; k < n; ++k)
      {
        const auto it = data->position.find(static_cast<types::global_dof_index>(Perm[k]));
        AssertThrow(it != data->position.end(), ExcMessage("CHOLMOD did not order the given DoFs last"));
        it->second = k - data->first;
      }
  }

  SparseCholesky::~SparseCholesky() = default;

  FullMatrix<double> SparseCholesky::compliance(const std::vector<SparseLoad> &loads) const
  {
    const cholmod_factor *L  = data->L.get();
    const Long            nc = data->n - data->first, first = data->first;
    const std::size_t     nl = loads.size();
    FullMatrix<double>    C(nl, nl);
    if (nc == 0 || nl == 0)
      return C;
    // The trailing block L_cc, column-major nc x nc. Column k of supernode s holds the rows
    // Ls[pi[s] + (k - super[s]) .. pi[s+1] - 1] (the diagonal first), leading dimension
    // pi[s+1] - pi[s]; the rows of a column k >= first are all >= k.
    std::vector<double> Lcc(static_cast<std::size_t>(nc) * nc, 0.0);
    {
      const Long   *super = static_cast<const Long *>(L->super), *pi = static_cast<const Long *>(L->pi),
                   *px = static_cast<const Long *>(L->px), *Ls = static_cast<const Long *>(L->s);
      const double *Lx = static_cast<const double *>(L->x);
      for (std::size_t s = 0; s < L->nsuper; ++s)
        {
          if (super[s + 1] <= first)
            continue;
          const Long nsrow = pi[s + 1] - pi[s];
          for (Long k = std::max(super[s], first); k < super[s + 1]; ++k)
            for (Long jj = k - super[s], ii = jj; ii < nsrow; ++ii)
              Lcc[(k - first) * nc + (Ls[pi[s] + ii] - first)] = Lx[px[s] + ii + jj * nsrow];
        }
    }

    // (K^{-1})_cc = (L_cc L_cc^T)^{-1}: with L = [L_ii 0; L_ci L_cc], the trailing block of
    // L^{-T} L^{-1} is L_cc^{-T} L_cc^{-1} (L_cc L_cc^T is the Schur complement
    // K_cc - K_ci K_ii^{-1} K_ic). So C = G^T (K^{-1})_cc G = W^T W with W = L_cc^{-1} G.
    std::vector<double> W(nl * nc, 0.0);
    for (std::size_t a = 0; a < nl; ++a)
      {
        double *w     = &W[a * nc];
        Long    start = nc;
        for (const auto &[dof, value] : loads[a])
          {
            const auto it = data->position.find(dof);
            AssertThrow(it != data->position.end(), ExcMessage("a load on a DoF not ordered last"));
            w[it->second] += value;
            start = std::min(start, it->second);
          }
        for (Long j = start; j < nc; ++j) // forward substitution, column-oriented
          {
            const double *l = &Lcc[j * nc];
            w[j] /= l[j];
            const double wj = w[j];
            if (wj != 0.0)
              for (Long i = j + 1; i < nc; ++i)
                w[i] -= l[i] * wj;
          }
      }
    for (std::size_t a = 0; a < nl; ++a)
      for (std::size_t b = a; b < nl; ++b)
        {
          double s = 0;
          for (Long k = 0; k < nc; ++k)
            s += W[a * nc + k] * W[b * nc + k];
          C(a, b) = C(b, a) = s;
        }
    return C;
  }

  void SparseCholesky::solve(const Vector<double> &f, Vector<double> &u) const
  {
    cholmod_common *c = &data->common.c;
    const Long      n = data->n;
    AssertThrow(static_cast<Long>(f.size()) == n, ExcMessage("SparseCholesky::solve: wrong vector size"));
    std::unique_ptr<cholmod_dense, FreeDense> B(cholmod_l_allocate_dense(n, 1, n, CHOLMOD_REAL, c), FreeDense{c});
    if (!B)
      throw std::bad_alloc();
    std::copy(f.begin(), f.end(), static_cast<double *>(B->x));
    std::unique_ptr<cholmod_dense, FreeDense> X(cholmod_l_solve(CHOLMOD_A, data->L.get(), B.get(), c), FreeDense{c});
    if (!X || c->status != CHOLMOD_OK)
      throw NoConvergence("the sparse triangular solves (CHOLMOD) failed (status " + std::to_string(c->status) + ")",
                          0, 0.0, 0, 0);
    u.reinit(n);
    const double *x = static_cast<const double *>(X->x);
    std::copy(x, x + n, u.begin());
  }
} // namespace stripcheck::fem::internal
