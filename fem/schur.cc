// The history path's sparse Cholesky of K (CHOLMOD) with the contact DoFs ordered last: the
// condensation's compliance from its trailing block (the Schur-complement form of the 2m
// back-substitutions), and the few full solves.
#include "fem/model_impl.h"

#include <suitesparse/cholmod.h>

#include <deal.II/base/mpi.h>

#include <omp.h>

#include <algorithm>
#include <limits>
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
    std::vector<types::global_dof_index>        dofs; // local index -> DoF (empty: the identity)
    types::global_dof_index dof(Long i) const { return dofs.empty() ? static_cast<types::global_dof_index>(i) : dofs[i]; }
    /// f on the factor's DoFs, in local order; and x in local order written back into u.
    std::vector<double> gather(const Vector<double> &f) const
    {
      std::vector<double> b(n);
      for (Long i = 0; i < n; ++i)
        b[i] = f(dof(i));
      return b;
    }
    void scatter(const std::vector<double> &x, Vector<double> &u) const
    {
      for (Long i = 0; i < n; ++i)
        u(dof(i)) = x[i];
    }
  };

  SparseCholesky::SparseCholesky(const SparseMatrix<double> &K, const std::vector<types::global_dof_index> &last,
                                 const std::vector<types::global_dof_index> *subset, double last_shift)
    : data(std::make_unique<Data>())
  {
    cholmod_common *c = &data->common.c;
    AssertThrow(K.n() == K.m(), ExcMessage("SparseCholesky needs a square matrix"));
    if (subset)
      data->dofs = *subset;
    const Long n = subset ? static_cast<Long>(subset->size()) : static_cast<Long>(K.m());
    // DoF -> local index (-1: outside the subset)
    std::vector<Long> local(K.m(), -1);
    for (Long i = 0; i < n; ++i)
      local[data->dof(i)] = i;
    data->n = n;
    for (const auto d : last)
      data->position.emplace(d, 0);
    const Long nc = static_cast<Long>(data->position.size());
    data->first   = n - nc;

    // K's lower triangle in compressed columns (stype -1): column j holds K_ij, i >= j,
    // which by symmetry is row j's entries right of the diagonal. deal.II stores a row's
    // diagonal first and the other columns ascending, so row j's columns >= j come out in
    // order.
    // (On a subset, local indices ascend with the DoFs, so the order carries over; entries
    // to DoFs outside it are skipped, and must be zero.)
    std::unique_ptr<cholmod_sparse, FreeSparse> A(nullptr, FreeSparse{c});
    {
      Long nnz = 0;
      for (Long j = 0; j < n; ++j)
        for (auto it = K.begin(data->dof(j)); it != K.end(data->dof(j)); ++it)
          nnz += local[it->column()] >= j;
      A.reset(cholmod_l_allocate_sparse(n, n, nnz, /*sorted*/ 1, /*packed*/ 1, /*stype*/ -1, CHOLMOD_REAL, c));
      if (!A)
        throw std::bad_alloc();
      Long   *Ap = static_cast<Long *>(A->p), *Ai = static_cast<Long *>(A->i);
      double *Ax = static_cast<double *>(A->x);
      Long    p  = 0;
      for (Long j = 0; j < n; ++j)
        {
          Ap[j] = p;
          for (auto it = K.begin(data->dof(j)); it != K.end(data->dof(j)); ++it)
            {
              const Long i = local[it->column()];
              if (i < 0)
                AssertThrow(it->value() == 0.0, ExcMessage("SparseCholesky: an entry outside the subset"));
              if (i >= j)
                {
                  AssertThrow(p == Ap[j] || i > Ai[p - 1], ExcMessage("SparseCholesky: a row's columns out of order"));
                  Ai[p]   = i;
                  Ax[p++] = it->value() + (i == j && data->position.count(data->dof(j)) ? last_shift : 0.0);
                }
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
      {
        AssertThrow(local[dof] >= 0, ExcMessage("SparseCholesky: a DoF ordered last outside the subset"));
        member[local[dof]] = 1;
      }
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
        const auto it = data->position.find(data->dof(Perm[k]));
        AssertThrow(it != data->position.end(), ExcMessage("CHOLMOD did not order the given DoFs last"));
        it->second = k - data->first;
      }
  }

  SparseCholesky::~SparseCholesky() = default;

  std::vector<double> SparseCholesky::trailing_block() const
  {
    const cholmod_factor *L  = data->L.get();
    const Long            nc = data->n - data->first, first = data->first;
    // Column k of supernode s holds the rows Ls[pi[s] + (k - super[s]) .. pi[s+1] - 1] (the
    // diagonal first), leading dimension pi[s+1] - pi[s]; the rows of a column k >= first
    // are all >= k.
    std::vector<double> Lcc(static_cast<std::size_t>(nc) * nc, 0.0);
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
    return Lcc;
  }

  std::vector<types::global_dof_index> SparseCholesky::trailing_dofs() const
  {
    const Long *Perm = static_cast<const Long *>(data->L->Perm);
    std::vector<types::global_dof_index> d;
    for (Long k = data->first; k < data->n; ++k)
      d.push_back(data->dof(Perm[k]));
    return d;
  }

  namespace
  {
    // C = G^T (L_cc L_cc^T)^{-1} G = W^T W with W = L_cc^{-1} G, G's rows at the trailing
    // positions `position` gives (L_cc column-major nc x nc, lower, its column j at
    // Lcc + j ld: a block of a larger factor is read in place).
    template <typename Position>
    FullMatrix<double> compliance_from_trailing(const double *Lcc, Long ld, Long nc, const Position &position,
                                                const std::vector<SparseLoad> &loads)
    {
      const std::size_t  nl = loads.size();
      FullMatrix<double> C(nl, nl);
      if (nc == 0 || nl == 0)
        return C;
      std::vector<double> W(nl * nc, 0.0);
      for (std::size_t a = 0; a < nl; ++a)
        {
          double *w     = &W[a * nc];
          Long    start = nc;
          for (const auto &[dof, value] : loads[a])
            {
              const Long k = position(dof);
              w[k] += value;
              start = std::min(start, k);
            }
          for (Long j = start; j < nc; ++j) // forward substitution, column-oriented
            {
              const double *l = Lcc + j * ld;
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
  } // namespace

  FullMatrix<double> SparseCholesky::compliance(const std::vector<SparseLoad> &loads) const
  {
    // (K^{-1})_cc = (L_cc L_cc^T)^{-1}: with L = [L_ii 0; L_ci L_cc], the trailing block of
    // L^{-T} L^{-1} is L_cc^{-T} L_cc^{-1} (L_cc L_cc^T is the Schur complement
    // K_cc - K_ci K_ii^{-1} K_ic).
    const Long                nc  = data->n - data->first;
    const std::vector<double> Lcc = trailing_block();
    return compliance_from_trailing(Lcc.data(), nc, nc,
                                    [&](types::global_dof_index dof) {
                                      const auto it = data->position.find(dof);
                                      AssertThrow(it != data->position.end(),
                                                  ExcMessage("a load on a DoF not ordered last"));
                                      return it->second;
                                    },
                                    loads);
  }

  namespace
  {
    // One CHOLMOD solve of `system` (CHOLMOD_P, _L, _Lt, _Pt, _A) on a dense column.
    std::vector<double> cholmod_system(int system, cholmod_factor *L, const std::vector<double> &b, cholmod_common *c)
    {
      const Long n = static_cast<Long>(b.size());
      std::unique_ptr<cholmod_dense, FreeDense> B(cholmod_l_allocate_dense(n, 1, n, CHOLMOD_REAL, c), FreeDense{c});
      if (!B)
        throw std::bad_alloc();
      std::copy(b.begin(), b.end(), static_cast<double *>(B->x));
      std::unique_ptr<cholmod_dense, FreeDense> X(cholmod_l_solve(system, L, B.get(), c), FreeDense{c});
      if (!X || c->status != CHOLMOD_OK)
        throw NoConvergence("the sparse triangular solves (CHOLMOD) failed (status " + std::to_string(c->status) + ")",
                            0, 0.0, 0, 0);
      const double *x = static_cast<const double *>(X->x);
      return std::vector<double>(x, x + n);
    }
  } // namespace

  std::vector<double> SparseCholesky::forward(const Vector<double> &f) const
  {
    cholmod_common *c = &data->common.c;
    return cholmod_system(CHOLMOD_L, data->L.get(), cholmod_system(CHOLMOD_P, data->L.get(), data->gather(f), c), c);
  }

  void SparseCholesky::backward(const std::vector<double> &z, Vector<double> &u) const
  {
    cholmod_common           *c = &data->common.c;
    data->scatter(cholmod_system(CHOLMOD_Pt, data->L.get(), cholmod_system(CHOLMOD_Lt, data->L.get(), z, c), c), u);
  }

  void SparseCholesky::solve(const Vector<double> &f, Vector<double> &u) const
  {
    cholmod_common *c = &data->common.c;
    AssertThrow(data->dofs.empty() ? static_cast<Long>(f.size()) == data->n : f.size() > data->dofs.back(),
                ExcMessage("SparseCholesky::solve: wrong vector size"));
    const std::vector<double> x = cholmod_system(CHOLMOD_A, data->L.get(), data->gather(f), c);
    u.reinit(f.size());
    data->scatter(x, u);
  }

  // ---------------------------------------------------------------- SplitCholesky
  extern "C"
  {
    void dsyrk_(const char *uplo, const char *trans, const int *n, const int *k, const double *alpha, const double *A,
                const int *lda, const double *beta, double *C, const int *ldc);
    void dpotrf_(const char *uplo, const int *n, double *A, const int *lda, int *info);
    void dpotrs_(const char *uplo, const int *n, const int *nrhs, const double *A, const int *lda, double *B,
                 const int *ldb, int *info);
  }

  SplitCholesky::SplitCholesky(const SparseMatrix<double> &K_own, const std::vector<types::global_dof_index> &own,
                               const std::vector<types::global_dof_index> &shared,
                               const std::vector<types::global_dof_index> &contact, MPI_Comm comm_)
    : comm(comm_)
  {
    const int rank = Utilities::MPI::this_mpi_process(comm);
    // B: the shared DoFs, then the contact DoFs not among them (each once).
    boundary = shared;
    n_shared = shared.size();
    for (std::size_t i = 0; i < boundary.size(); ++i)
      boundary_index.emplace(boundary[i], static_cast<int>(i));
    for (const auto d : contact)
      if (boundary_index.emplace(d, static_cast<int>(boundary.size())).second)
        boundary.push_back(d);
    const int nB = static_cast<int>(boundary.size());
    // This rank's part of B, ordered last in its factor.
    std::vector<types::global_dof_index> mine;
    for (const auto d : own)
      if (boundary_index.count(d))
        mine.push_back(d);
    // A rank's part alone may float (the roller's lower slab holds no pin), so its K is
    // singular and its Schur complement onto B only semi-definite: the factor is of K with
    // alpha added to B's diagonal (the interior with B held by springs is definite), and its
    // trailing block gives S_r + alpha I. alpha = the largest diagonal entry of K on B,
    // so the subtraction below costs round-off of the size K's entries carry anyway.
    double alpha = 0;
    for (const auto d : mine)
      alpha = std::max(alpha, K_own.diag_element(d));
    // Every rank learns whether any rank's factorisation failed before the next collective
    // (else the others would wait for it there).
    std::string failure;
    try
      {
        local = std::make_unique<SparseCholesky>(K_own, mine, &own, alpha);
      }
    catch (const std::exception &e)
      {
        failure = e.what();
      }
    const unsigned int failed = Utilities::MPI::max(failure.empty() ? 0u : 1u, comm);
    if (failed)
      throw NoConvergence(failure.empty() ? std::string("the split sparse Cholesky failed on another rank") :
                                            failure + " (this rank's part of the split factorisation)",
                          0, 0.0, 0, 0);
    L_local = local->trailing_block();
    const std::vector<types::global_dof_index> td = local->trailing_dofs();
    const int                                  nb = static_cast<int>(td.size());
    // A load at a DoF of B is added by the lowest rank that holds it (once in the sum).
    std::vector<int> lowest(nB, std::numeric_limits<int>::max());
    for (const auto d : mine)
      lowest[boundary_index.at(d)] = rank;
    Utilities::MPI::min(ArrayView<const int>(lowest), comm, ArrayView<int>(lowest));
    for (const auto d : td)
      {
        trailing_to_boundary.push_back(boundary_index.at(d));
        adds_load.push_back(lowest[trailing_to_boundary.back()] == rank);
      }
    // This rank's Schur complement onto its part of B, L_bb L_bb^T, summed into S over B.
    std::vector<double> S_local(static_cast<std::size_t>(nb) * nb, 0.0);
    if (nb > 0)
      {
        const double one = 1.0, zero = 0.0;
        dsyrk_("L", "N", &nb, &nb, &one, L_local.data(), &nb, &zero, S_local.data(), &nb);
        for (int i = 0; i < nb; ++i)
          S_local[static_cast<std::size_t>(i) * nb + i] -= alpha;
      }
    L_S.assign(static_cast<std::size_t>(nB) * nB, 0.0);
    for (int j = 0; j < nb; ++j)
      for (int i = j; i < nb; ++i)
        {
          int I = trailing_to_boundary[i], J = trailing_to_boundary[j];
          if (I < J)
            std::swap(I, J);
          L_S[static_cast<std::size_t>(J) * nB + I] += S_local[static_cast<std::size_t>(j) * nb + i];
        }
    Utilities::MPI::sum(ArrayView<const double>(L_S), comm, ArrayView<double>(L_S));
    int info = 0;
    if (nB > 0)
      dpotrf_("L", &nB, L_S.data(), &nB, &info);
    if (info != 0)
      throw NoConvergence("the Schur complement of the split stiffness matrix is not positive definite (LAPACK "
                          "dpotrf info " + std::to_string(info) + ")",
                          0, 0.0, 0, 0);
  }

  SplitCholesky::~SplitCholesky() = default;

  FullMatrix<double> SplitCholesky::compliance(const std::vector<SparseLoad> &loads) const
  {
    // (K^{-1})_BB = S^{-1}, and with the contact DoFs last in B its contact block is
    // (L_cc L_cc^T)^{-1} with L_cc the trailing block of chol(S), as in SparseCholesky.
    const Long nB = static_cast<Long>(boundary.size()), nc = nB - static_cast<Long>(n_shared);
    return compliance_from_trailing(L_S.data() + n_shared * nB + n_shared, nB, nc,
                                    [&](types::global_dof_index dof) {
                                      const auto it = boundary_index.find(dof);
                                      AssertThrow(it != boundary_index.end() &&
                                                    it->second >= static_cast<int>(n_shared),
                                                  ExcMessage("a load on a DoF not among the contact DoFs"));
                                      return static_cast<Long>(it->second) - static_cast<Long>(n_shared);
                                    },
                                    loads);
  }

  void SplitCholesky::solve(const Vector<double> &f_in, Vector<double> &u) const
  {
    // K = [K_ii K_iB; K_Bi K_BB] on each rank's DoFs, with P K P^T = L L^T: the forward
    // solve gives y = L^{-1} P f, and its trailing part is L_bb^{-1} (f_b - K_bi K_ii^{-1} f_i),
    // so g = L_bb y_b is this rank's reduced load; summed, S u_B = g; then the backward solve
    // with y's trailing part replaced by L_bb^T u_b gives the rank's interior DoFs.
    Vector<double> f = f_in;
    const int      nb = static_cast<int>(trailing_to_boundary.size()), nB = static_cast<int>(boundary.size());
    for (int k = 0; k < nb; ++k)
      if (!adds_load[k])
        f(boundary[trailing_to_boundary[k]]) = 0.0;
    std::vector<double> y     = local->forward(f);
    const std::size_t   first = y.size() - nb;
    std::vector<double> g(nB, 0.0);
    for (int j = 0; j < nb; ++j) // g_b = L_bb y_b, L_bb column-major lower
      for (int i = j; i < nb; ++i)
        g[trailing_to_boundary[i]] += L_local[static_cast<std::size_t>(j) * nb + i] * y[first + j];
    Utilities::MPI::sum(ArrayView<const double>(g), comm, ArrayView<double>(g));
    int info = 0, one = 1;
    if (nB > 0)
      dpotrs_("L", &nB, &one, L_S.data(), &nB, g.data(), &nB, &info);
    AssertThrow(info == 0, ExcMessage("LAPACK dpotrs failed on the split Schur complement"));
    for (int i = 0; i < nb; ++i) // z_b = L_bb^T u_b
      {
        double s = 0;
        for (int j = i; j < nb; ++j)
          s += L_local[static_cast<std::size_t>(i) * nb + j] * g[trailing_to_boundary[j]];
        y[first + i] = s;
      }
    Vector<double> mine(f.size());
    local->backward(y, mine);
    // Each DoF from one rank: the interior from its rank, B from the (replicated) u_B.
    for (const auto d : boundary)
      mine(d) = 0.0;
    u.reinit(f.size());
    Utilities::MPI::sum(ArrayView<const double>(mine.begin(), mine.size()), comm,
                        ArrayView<double>(u.begin(), u.size()));
    for (int i = 0; i < nB; ++i)
      u(boundary[i]) = g[i];
  }
} // namespace stripcheck::fem::internal
