// Friction and load history (fem/fem.h, "Friction and load history"): the elastic bodies are
// condensed onto the candidate contact pairs, and each load step solves a small dense contact
// problem (pair forces and the roller's rigid translations) by the Alart–Curnier semismooth
// Newton active-set iteration (as step-41/step-42 do on the full system).
#include "fem/model_impl.h"

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/numerics/data_out.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>

namespace stripcheck::fem
{
  using namespace internal;

  // One march of the load history over the condensed system (run_history): its states and
  // step records, and the counters the result takes from it.
  struct March
  {
    std::vector<HistoryState> states;
    std::vector<Step>         steps;
    std::vector<bool>         active; // per pair, in the last step
    unsigned int              n_cutbacks = 0, n_cycle_breaks = 0, total_iterations = 0;
    double                    max_coulomb_violation = 0, max_complementarity = 0, contact_moment = 0;
    double                    seconds = 0;
  };

  namespace
  {
    double seconds_since(std::chrono::steady_clock::time_point t0)
    {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }


    // What one rank marched, for one MPI broadcast to the others: every field as a double
    // (counts, flags and enums are small integers, exact in a double; the replicated
    // candidates give every rank the same sizes). Each struct is described once, by io(),
    // which writes into the buffer or reads from it.
    struct Channel
    {
      explicit Channel(bool writing_)
        : writing(writing_)
      {}
      bool                writing;
      std::vector<double> v;
      std::size_t         at = 0;

      void io(double &x)
      {
        if (writing)
          v.push_back(x);
        else
          x = v.at(at++);
      }
      template <typename T>
      void io_number(T &x) // unsigned, int, bool, NodeState
      {
        double d = static_cast<double>(static_cast<long long>(x));
        io(d);
        x = static_cast<T>(static_cast<long long>(d));
      }
      void io(unsigned int &x) { io_number(x); }
      void io(int &x) { io_number(x); }
      void io(NodeState &x) { io_number(x); }
      template <typename T>
      void io(std::vector<T> &xs)
      {
        double n = static_cast<double>(xs.size());
        io(n);
        xs.resize(static_cast<std::size_t>(n));
        for (auto &x : xs)
          io(x);
      }
      void io(std::vector<bool> &xs)
      {
        double n = static_cast<double>(xs.size());
        io(n);
        xs.resize(static_cast<std::size_t>(n));
        for (std::size_t i = 0; i < xs.size(); ++i)
          {
            bool b = xs[i];
            io_number(b);
            xs[i] = b;
          }
      }
      void io(std::string &text)
      {
        std::vector<int> c(text.begin(), text.end());
        io(c);
        text.assign(c.begin(), c.end());
      }
      void io(ContactNode &n)
      {
        for (double *x : {&n.x, &n.pressure, &n.gap, &n.shear, &n.slip, &n.normal_force, &n.tangential_force})
          io(*x);
        io_number(n.active);
        io(n.state);
      }
      void io(HistoryState &s)
      {
        for (double *x : {&s.P, &s.Q, &s.delta_n, &s.delta_t, &s.a_right, &s.a_left})
          io(*x);
        for (std::vector<double> *x : {&s.lambda_n, &s.lambda_t, &s.gap, &s.u_rel, &s.anchor})
          io(*x);
        io(s.state);
        io(s.direction);
      }
      void io(Step &s)
      {
        for (unsigned int *k : {&s.index, &s.n_iterations, &s.n_cutbacks, &s.n_cycle_breaks, &s.n_stick, &s.n_slip, &s.n_open})
          io(*k);
        for (double *x : {&s.normal_load, &s.tangential_load, &s.contact_half_width, &s.eccentricity, &s.tangential_shift,
                          &s.coulomb_violation, &s.complementarity, &s.tangential_equilibrium, &s.normal_equilibrium,
                          &s.seconds})
          io(*x);
        io(s.nodes);
      }
      void io(March &m)
      {
        io(m.states);
        io(m.steps);
        io(m.active);
        for (unsigned int *k : {&m.n_cutbacks, &m.n_cycle_breaks, &m.total_iterations})
          io(*k);
        for (double *x : {&m.max_coulomb_violation, &m.max_complementarity, &m.contact_moment, &m.seconds})
          io(*x);
      }
      void io(Result::HalvedIncrements &h)
      {
        io_number(h.computed);
        io_number(h.concurrent);
        for (double *x : {&h.contact_half_width, &h.eccentricity, &h.contact_half_width_left, &h.contact_half_width_right,
                          &h.seconds})
          io(*x);
        io(h.n_steps);
        io(h.failure);
        io(h.nodes);
      }
      // A NoConvergence as (failed, message, its counts); `failed` false: none.
      void io(std::optional<NoConvergence> &e)
      {
        bool failed = e.has_value();
        io_number(failed);
        if (!failed)
          return;
        std::string  what = writing ? std::string(e->what()) : std::string();
        unsigned int it = writing ? e->n_iterations : 0, na = writing ? e->n_active : 0, no = writing ? e->n_open : 0;
        double       res = writing ? e->residual : 0.0;
        io(what);
        io(it);
        io(res);
        io(na);
        io(no);
        if (!writing)
          e.emplace(what, it, res, na, no);
      }

      // Collective: `transfer(channel)` (a sequence of io calls) writes on the root, the
      // buffer is broadcast, and the same calls read it on every other rank.
      template <typename Transfer>
      static void share(MPI_Comm comm, unsigned int root, Transfer &&transfer)
      {
        const bool on_root = Utilities::MPI::this_mpi_process(comm) == root;
        Channel    c(on_root);
        if (on_root)
          transfer(c);
        unsigned long long n = c.v.size();
        MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, static_cast<int>(root), comm);
        c.v.resize(n);
        MPI_Bcast(c.v.data(), static_cast<int>(n), MPI_DOUBLE, static_cast<int>(root), comm);
        if (!on_root)
          transfer(c);
      }
    };
  } // namespace

  // The condensed contact problem of a history run. Unknowns z = [lambda_n (m), lambda_t (mt,
  // the candidates with free x dofs), delta_n, delta_t (full model)]; relative displacements
  // of candidate i (roller minus strip), for loads P and Q (far traction of the contact force
  // (-Q, P) on the roller):
  //   g_i     = g0_i + P sPy_i - Q sQy_i + sum_j Ry_ij z_j + delta_n
  //   u_rel_i =        P sPx_i - Q sQx_i + sum_j Rx_ij z_j + delta_t
  struct Condensed
  {
    unsigned int m = 0, mt = 0, n = 0; // candidates, tangential unknowns, all unknowns
    bool         full = false;
    std::vector<int>    t_index;       // candidate -> tangential unknown (-1: none)
    std::vector<double> x, g0, k_n, k_t; // position, initial gap, penalty springs
    FullMatrix<double>  Ry, Rx;        // m x (m + mt)
    std::vector<double> sPy, sPx, sQy, sQx;
    std::vector<double> c_n, c_t;      // augmentation constants (inverse pair compliances)
    unsigned int col_dn() const { return m + mt; }
    unsigned int col_dt() const { return m + mt + 1; }
  };

  namespace
  {
    struct Iterate
    {
      std::vector<NodeState> state;
      std::vector<int>       direction;
      bool operator==(const Iterate &o) const { return state == o.state && direction == o.direction; }
    };

    struct Attempt
    {
      unsigned int n_iterations = 0, n_cycle_breaks = 0;
      std::string  why; // of a failure
    };
  } // namespace

  namespace
  {
    // Everything of one history run that the step solver needs.
    class HistorySolver
    {
    public:
      HistorySolver(const Condensed &c, const Problem &p, double weight, std::size_t centre)
        : c_(c), prm_(p), w_(weight), centre_(centre)
      {}

      // Solve the step to loads (P, Q) from the converged state `prev`; false on failure.
      bool step(double P, double Q, const HistoryState &prev_in, const HistoryState *prev2,
                HistoryState &out, Attempt &info) const
      {
        // Closure interpolation: a pair open in the last two converged states that closes in
        // this step sticks with its open-path u_rel at the load where the edge reaches it
        // (a^2 ~ P within the step), extrapolated linearly in P from those two states, not
        // with the last step's u_rel (an O(step) error: adhesive b/a = 0.343, N = 16, q L2
        // against the BEM 0.0142 -> 0.0071 p_H at 40 steps with the free strip end).
        HistoryState prev = prev_in;
        if (prev2)
          for (unsigned int i = 0; i < c_.m; ++i)
            if (prev.state[i] == NodeState::open && prev2->state[i] == NodeState::open)
              {
                const double ae = c_.x[i] >= 0 ? prev.a_right : prev.a_left;
                const double dP = prev.P - prev2->P;
                if (!(ae > 0) || !(dP > 0) || !(P > prev.P))
                  continue;
                const double Pc = std::min(P, std::max(prev.P, prev.P * c_.x[i] * c_.x[i] / (ae * ae)));
                prev.anchor[i] += (Pc - prev.P) * (prev.anchor[i] - prev2->anchor[i]) / dP;
              }
        Iterate it{prev.state, prev.direction};
        it.state[centre_] = it.state[centre_] == NodeState::open ? initial_closed_state() : it.state[centre_];
        std::vector<Iterate> seen{it};
        Vector<double>       z;
        for (unsigned int k = 1; k <= prm_.max_iterations; ++k)
          {
            info.n_iterations = k;
            LAPACKFullMatrix<double> A;
            if (!solve(it, P, Q, prev, A, z))
              {
                info.why = "singular contact system";
                return false;
              }
            std::vector<double> g, u;
            relative(z, P, Q, g, u);
            std::vector<double> violation;
            Iterate             next = predict(z, g, u, prev, violation);
            if (next == it)
              {
                fill(out, it, z, g, u, P, Q);
                edges(A, it, z, g, out);
                return true;
              }
            if (std::find(seen.begin(), seen.end(), next) != seen.end())
              {
                // Ping-pong: take only the most violated change from the current set.
                ++info.n_cycle_breaks;
                std::size_t best = c_.m;
                double      vmax = -1;
                for (std::size_t i = 0; i < c_.m; ++i)
                  if ((next.state[i] != it.state[i] || next.direction[i] != it.direction[i]) && violation[i] > vmax)
                    {
                      vmax = violation[i];
                      best = i;
                    }
                Iterate one = it;
                one.state[best]     = next.state[best];
                one.direction[best] = next.direction[best];
                next                = one;
              }
            seen.push_back(next);
            it = next;
          }
        info.why = "active set did not settle in " + std::to_string(prm_.max_iterations) + " iterations";
        return false;
      }

    private:
      NodeState initial_closed_state() const
      {
        return prm_.regime == Regime::sliding || f() == 0.0 ? NodeState::slip : NodeState::stick;
      }
      bool penalty() const { return prm_.method == ContactMethod::penalty; }
      double f() const { return prm_.regime == Regime::frictionless ? 0.0 : prm_.friction_coefficient; }

      // The linear system of a fixed set, factorised into A; z its solution.
      bool solve(const Iterate &it, double P, double Q, const HistoryState &prev,
                 LAPACKFullMatrix<double> &A, Vector<double> &z) const
      {
        const unsigned int m = c_.m, n = c_.n;
        A.reinit(n, n);
        A = 0;
        z.reinit(n);
        const double Fx = -Q;
        bool         any_stick = false;
        for (unsigned int i = 0; i < m; ++i)
          {
            if (it.state[i] == NodeState::open)
              A(i, i) = 1;
            else
              {
                const double kn = penalty() ? c_.k_n[i] : 1.0;
                for (unsigned int j = 0; j < m + c_.mt; ++j)
                  A(i, j) = kn * c_.Ry(i, j);
                A(i, c_.col_dn()) = kn;
                if (penalty())
                  A(i, i) += 1;
                z(i) = -kn * (c_.g0[i] + P * c_.sPy[i] + Fx * c_.sQy[i]);
              }
            const int t = c_.t_index[i];
            if (t < 0)
              continue;
            const unsigned int r = m + t;
            if (it.state[i] == NodeState::stick)
              {
                any_stick = true;
                const double kt = penalty() ? c_.k_t[i] : 1.0;
                for (unsigned int j = 0; j < m + c_.mt; ++j)
                  A(r, j) = kt * c_.Rx(i, j);
                if (c_.full)
                  A(r, c_.col_dt()) = kt;
                if (penalty())
                  A(r, r) += 1;
                z(r) = kt * (prev.anchor[i] - (P * c_.sPx[i] + Fx * c_.sQx[i]));
              }
            else
              {
                A(r, r) = 1; // open: lambda_t = 0; slip: lambda_t + dir f lambda_n = 0
                if (it.state[i] == NodeState::slip)
                  A(r, i) = it.direction[i] * f();
              }
          }
        const unsigned int rn = c_.col_dn();
        for (unsigned int i = 0; i < m; ++i)
          A(rn, i) = 1;
        z(rn) = w_ * P;
        if (c_.full)
          {
            const unsigned int rt = c_.col_dt();
            if (any_stick)
              {
                for (unsigned int t = 0; t < c_.mt; ++t)
                  A(rt, m + t) = 1;
                z(rt) = -Q;
              }
            else
              {
                A(rt, rt) = 1; // gross slip: the roller's x position is free; keep the last one
                z(rt)     = prev.delta_t;
              }
          }
        try
          {
            A.compute_lu_factorization();
            A.solve(z);
          }
        catch (...)
          {
            return false;
          }
        for (unsigned int i = 0; i < n; ++i)
          if (!std::isfinite(z(i)))
            return false;
        return true;
      }

    public:
      void relative(const Vector<double> &z, double P, double Q, std::vector<double> &g, std::vector<double> &u) const
      {
        const double Fx = -Q;
        g.assign(c_.m, 0.0);
        u.assign(c_.m, 0.0);
        for (unsigned int i = 0; i < c_.m; ++i)
          {
            double gy = c_.g0[i] + P * c_.sPy[i] + Fx * c_.sQy[i] + z(c_.col_dn());
            double ux = P * c_.sPx[i] + Fx * c_.sQx[i] + (c_.full ? z(c_.col_dt()) : 0.0);
            for (unsigned int j = 0; j < c_.m + c_.mt; ++j)
              {
                gy += c_.Ry(i, j) * z(j);
                ux += c_.Rx(i, j) * z(j);
              }
            g[i] = gy;
            u[i] = c_.t_index[i] < 0 ? 0.0 : ux;
          }
      }

    private:
      double lambda_t(const Vector<double> &z, unsigned int i) const
      {
        return c_.t_index[i] < 0 ? 0.0 : z(c_.m + c_.t_index[i]);
      }

      // Alart–Curnier prediction: closed where lambda_n - c_n g > 0 (penalty: g < 0); stick
      // where the trial tangential force lambda_t - c_t du_rel lies inside the cone.
      Iterate predict(const Vector<double> &z, const std::vector<double> &g, const std::vector<double> &u,
                      const HistoryState &prev, std::vector<double> &violation) const
      {
        Iterate next{std::vector<NodeState>(c_.m, NodeState::open), std::vector<int>(c_.m, 0)};
        violation.assign(c_.m, 0.0);
        for (unsigned int i = 0; i < c_.m; ++i)
          {
            const double ln  = z(i);
            double       sig = penalty() ? -c_.k_n[i] * g[i] : ln - c_.c_n[i] * g[i];
            if (i == centre_)
              sig = std::max(sig, std::numeric_limits<double>::min()); // P > 0 closes the centre
            if (!(sig > 0))
              {
                violation[i] = std::abs(sig);
                continue;
              }
            violation[i] = sig;
            if (c_.t_index[i] < 0)
              {
                next.state[i] = initial_closed_state();
                continue;
              }
            if (prm_.regime == Regime::adhesive)
              next.state[i] = NodeState::stick;
            else if (prm_.regime == Regime::sliding)
              {
                next.state[i]     = NodeState::slip;
                next.direction[i] = 1;
              }
            else if (f() == 0.0)
              next.state[i] = NodeState::slip;
            else
              {
                const double du  = u[i] - prev.anchor[i];
                // The augmented trial force for both methods: the penalty method's own trial
                // -k_t du flips a whole slip zone between the two directions when k_t is stiff
                // (either direction's solution has du of the other sign); with lambda_t in it,
                // a sign-inconsistent slip is predicted to stick. At convergence the penalty
                // stick force lies inside the cone (|lambda_t| <= f lambda_n/(1 + c_t/k_t)).
                const double tau = lambda_t(z, i) - c_.c_t[i] * du;
                const double bound = f() * sig;
                if (std::abs(tau) <= bound)
                  next.state[i] = NodeState::stick;
                else
                  {
                    next.state[i]     = NodeState::slip;
                    next.direction[i] = tau > 0 ? -1 : 1;
                  }
                violation[i] = std::max(violation[i], std::abs(std::abs(tau) - bound));
              }
          }
        return next;
      }

      void fill(HistoryState &out, const Iterate &it, const Vector<double> &z,
                const std::vector<double> &g, const std::vector<double> &u, double P, double Q) const
      {
        out.P = P;
        out.Q = Q;
        out.state     = it.state;
        out.direction = it.direction;
        out.gap       = g;
        out.u_rel     = u;
        // The stick reference of the next step: u_rel itself (exact stick), or for the
        // penalty method the anchor of the tangential spring, u_rel + lambda_t/k_t, so that
        // a slipping pair keeps its force (without it the slip direction flip-flops).
        out.anchor = u;
        if (penalty())
          for (unsigned int i = 0; i < c_.m; ++i)
            if (c_.t_index[i] >= 0 && it.state[i] != NodeState::open)
              out.anchor[i] = u[i] + z(c_.m + c_.t_index[i]) / c_.k_t[i];
        out.lambda_n.assign(c_.m, 0.0);
        out.lambda_t.assign(c_.m, 0.0);
        for (unsigned int i = 0; i < c_.m; ++i)
          {
            out.lambda_n[i] = it.state[i] == NodeState::open ? 0.0 : z(i);
            out.lambda_t[i] = it.state[i] == NodeState::open ? 0.0 : lambda_t(z, i); // open: exactly 0
          }
        out.delta_n = z(c_.col_dn());
        out.delta_t = c_.full ? z(c_.col_dt()) : 0.0;
      }

      // Contact edges by the frozen-set bracket (see Result::contact_half_width): with the
      // sets fixed, the state is affine in P; the loads at which the last closed pair's force
      // vanishes and the first open pair closes bracket the edge; a^2 linear in P between.
      void edges(LAPACKFullMatrix<double> &A, const Iterate &it, const Vector<double> &z,
                 const std::vector<double> &g, HistoryState &out) const
      {
        const unsigned int m = c_.m;
        Vector<double>     d(c_.n);
        for (unsigned int i = 0; i < m; ++i)
          {
            if (it.state[i] != NodeState::open)
              d(i) = -(penalty() ? c_.k_n[i] : 1.0) * c_.sPy[i];
            const int t = c_.t_index[i];
            if (t >= 0 && it.state[i] == NodeState::stick)
              d(m + t) = -(penalty() ? c_.k_t[i] : 1.0) * c_.sPx[i];
          }
        d(c_.col_dn()) = w_;
        A.solve(d);
        auto dgap = [&](unsigned int i) {
          double s = c_.sPy[i] + d(c_.col_dn());
          for (unsigned int j = 0; j < m + c_.mt; ++j)
            s += c_.Ry(i, j) * d(j);
          return s;
        };
        auto bracket = [&](unsigned int k, unsigned int nb) {
          const double dl = d(k); // lambda_n is an unknown in both methods
          const double s_lo = -z(k) / dl, s_hi = -g[nb] / dgap(nb);
          double       t    = -s_lo / (s_hi - s_lo);
          if (!std::isfinite(t))
            t = 0;
          t = std::min(1.0, std::max(0.0, t));
          const double x0 = std::abs(c_.x[k]), x1 = std::abs(c_.x[nb]);
          return std::sqrt(x0 * x0 + t * (x1 * x1 - x0 * x0));
        };
        unsigned int kr = 0, kl = m;
        for (unsigned int i = 0; i < m; ++i)
          if (it.state[i] != NodeState::open)
            {
              kr = i;
              kl = std::min(kl, i);
            }
        if (kr + 1 >= m || (c_.full && kl == 0))
          throw CandidateZoneExhausted("the contact reached the end of the candidate zone (its last pair)", 0, 0,
                              static_cast<unsigned int>(m), 0);
        out.a_right = bracket(kr, kr + 1);
        out.a_left  = c_.full ? bracket(kl, kl - 1) : out.a_right;
      }

      const Condensed &c_;
      const Problem   &prm_;
      double           w_;      // share of P carried by the model (1/2 half model)
      std::size_t      centre_; // candidate at x = 0
    };
  } // namespace

  std::vector<double> StripRollerModel::Impl::edge_aware_pressure(const std::vector<double> &lambda, double ar,
                                                                 double al) const
  {
    // Measured (helper study, mindlin b/a = 1 against the BEM at S = 80): the pressure L2
    // falls from 0.0112 / 0.0293 to 0.0041 / 0.0036 p_H at N = 8 / 16; the lumped edge value
    // lambda/w (a tributary average, 0.06 p_H at x/a = -0.9999) and the overshooting projection
    // next to it were the whole difference.
    auto psi = [&](double x) { return std::sqrt(std::max(0.0, (ar - x) * (x + al))); };
    const unsigned int np = static_cast<unsigned int>(pairs.size());
    std::vector<char>  edge(np, 0);
    for (unsigned int i = 0; i < np; ++i)
      if (active[i] && (pairs[i].x > ar - h || pairs[i].x < -al + h))
        edge[i] = 1;
    std::map<types::global_dof_index, unsigned int> pair_of_dof;
    for (unsigned int i = 0; i < np; ++i)
      if (edge[i])
        pair_of_dof[pairs[i].strip_y] = i;
    std::vector<double> wpsi(np, 0.0);
    const QIterated<1>  fq(QGauss<1>(4), 32); // psi has a sqrt edge inside the face
    FEFaceValues<2>     fv(fe, fq, update_values | update_JxW_values | update_quadrature_points);
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == meshes::strip_top &&
            std::abs(cell->face(f)->center()[0]) > std::min(ar, al) - 2 * h)
          {
            fv.reinit(cell, f);
            cell->get_dof_indices(dofs);
            for (unsigned int k = 0; k < fe.n_dofs_per_cell(); ++k)
              {
                if (fe.system_to_component_index(k).first != 1)
                  continue;
                const auto it = pair_of_dof.find(dofs[k]);
                if (it == pair_of_dof.end())
                  continue;
                for (unsigned int q = 0; q < fq.size(); ++q)
                  wpsi[it->second] += fv.shape_value(k, q) * psi(fv.quadrature_point(q)[0]) * fv.JxW(q);
              }
          }
    const int bw = static_cast<int>(band), n = static_cast<int>(np);
    std::vector<std::vector<double>> m = surface_mass;
    std::vector<double>              x = lambda;
    for (int i = 0; i < n; ++i)
      if (!active[i] || edge[i])
        {
          std::fill(m[i].begin(), m[i].end(), 0.0);
          m[i][bw] = 1.0;
          x[i]     = !active[i] ? 0.0 : (std::abs(wpsi[i]) > 0 ? psi(pairs[i].x) * lambda[i] / wpsi[i] : 0.0);
        }
    // Held rows are identity rows: move their values to the right-hand side of the others.
    for (int i = 0; i < n; ++i)
      if (!active[i] || edge[i])
        for (int r = std::max(0, i - bw); r <= std::min(n - 1, i + bw); ++r)
          if (r != i && active[r] && !edge[r])
            {
              x[r] -= m[r][bw + i - r] * x[i];
              m[r][bw + i - r] = 0.0;
            }
    solve_banded(m, x, bw);
    return x;
  }

  Vector<double> StripRollerModel::Impl::field(const State &st)
  {
    Vector<double> f(dof_handler.n_dofs()), u(dof_handler.n_dofs());
    f.add(st.P / prm.normal_load, load);
    f.add(-st.Q, unit_tangential_load);
    double moment = 0;
    for (std::size_t c = 0; c < candidates.size(); ++c)
      moment += pairs[candidates[c]].x * st.lambda_n[c];
    f.add(moment, unit_moment_load);
    for (std::size_t c = 0; c < candidates.size(); ++c)
      {
        const Pair &p = pairs[candidates[c]];
        f(p.roller_y) += st.lambda_n[c];
        f(p.strip_y) -= st.lambda_n[c];
        f(p.roller_x) += st.lambda_t[c];
        f(p.strip_x) -= st.lambda_t[c];
      }
    for (unsigned int i = 0; i < f.size(); ++i)
      if (constraints.is_constrained(i))
        f(i) = 0;
    solve_again(f, u);
    for (unsigned int i = 0; i < u.size(); ++i)
      if (constraints.is_constrained(i))
        u(i) = 0;
    // Rigid parts: the translations, and the tilt of the tangential force Fx = -Q.
    const double omega = rotation_per_unit_tangential * (-st.Q);
    const double ytop  = prm.strip_semi_thickness + mesh_info.roller_size;
    for (auto d : roller_y_dofs)
      u(d) += st.delta_n + omega * support_points[d][0];
    for (auto d : roller_x_dofs)
      u(d) += -omega * (support_points[d][1] - ytop);
    for (auto d : roller_x_dofs)
      if (!fixed_constraints.is_constrained(d))
        u(d) += st.delta_t;
    return u;
  }

  namespace
  {
    // One march of the load history over the condensed system c from `start`: the targets'
    // (P, Q) in order, each step cut back as needed (the sub-steps are recorded as steps).
    // Reads the model's pairs and writes its `active` (edge_aware_pressure reads it). (A template so that the model's private type is deduced,
    // not named: Model is StripRollerModel::Impl.)
    template <typename Model>
    March march_history(Model &model, const Condensed &c, const HistoryState &start,
                        std::size_t centre, const std::vector<std::pair<double, double>> &targets)
    {
      const Problem &prm        = model.prm;
      const auto    &pairs      = model.pairs;
      const auto    &candidates = model.candidates;
      auto          &active     = model.active;
      const bool     full       = c.full;
      const double   aH = model.aH, w = full ? 1.0 : 0.5, fr = prm.friction_coefficient;
      const auto    tm = std::chrono::steady_clock::now();
      HistorySolver solver(c, prm, w, centre);
      HistoryState  prev = start;
      March         M;
      for (const auto &[Pb, Qb] : targets)
        {
          const double Pa = prev.P, Qa = prev.Q;
          double       th_done = 0, th_try = 1;
          unsigned int cuts = 0, cuts_in_a_row = 0;
          while (th_done < 1)
            {
              const auto   tstep = std::chrono::steady_clock::now();
              const double Pk = Pa + th_try * (Pb - Pa), Qk = Qa + th_try * (Qb - Qa);
              HistoryState        next;
              Attempt      info;
              const HistoryState *before_prev = M.states.size() > 1 ? &M.states[M.states.size() - 2] : nullptr;
              if (!solver.step(Pk, Qk, prev, before_prev, next, info))
                {
                  ++M.n_cutbacks;
                  ++cuts;
                  if (++cuts_in_a_row > prm.max_cutbacks)
                    {
                      unsigned int n_closed = 0;
                      for (auto s : prev.state)
                        n_closed += s != NodeState::open;
                      throw NoConvergence("load step to P = " + fmt(Pk) + ", Q = " + fmt(Qk) + " failed (" + info.why +
                                            ") after " + std::to_string(prm.max_cutbacks) +
                                            " cutbacks from the last converged state",
                                          info.n_iterations, th_try - th_done, n_closed, c.m - n_closed);
                    }
                  th_try = th_done + 0.5 * (th_try - th_done);
                  continue;
                }
              M.total_iterations += info.n_iterations;
              M.n_cycle_breaks += info.n_cycle_breaks;
              // After a success, grow the sub-step again (doubling, up to the rest of the
              // step); `max cutbacks` counts consecutive halvings, so a long run of small
              // sub-steps is not mistaken for a failure.
              const double done_now = th_try - th_done;
              th_done               = th_try;
              th_try                = std::min(1.0, th_done + 2 * done_now);
              cuts_in_a_row         = 0;
              prev    = next;
              M.states.push_back(next);

              // The step's record: nodes, edges, checks (`active`, the member, is what
              // edge_aware_pressure reads).
              Step s;
              s.index           = static_cast<unsigned int>(M.states.size());
              s.normal_load     = next.P;
              s.tangential_load = next.Q;
              s.n_iterations    = info.n_iterations;
              s.n_cutbacks      = cuts;
              s.n_cycle_breaks  = info.n_cycle_breaks;
              s.n_stick = s.n_slip = s.n_open = 0;
              active.assign(pairs.size(), false);
              std::vector<double> ln(pairs.size(), 0.0);
              double sum_n = 0, sum_t = 0, coulomb = 0, compl_ = 0, moment = 0;
              for (unsigned int i = 0; i < c.m; ++i)
                {
                  const std::size_t pi = candidates[i];
                  active[pi]        = next.state[i] != NodeState::open;
                  ln[pi]              = next.lambda_n[i];
                  sum_n += next.lambda_n[i];
                  sum_t += next.lambda_t[i];
                  moment += c.x[i] * next.lambda_n[i];
                  (next.state[i] == NodeState::stick ? s.n_stick : next.state[i] == NodeState::slip ? s.n_slip : s.n_open)++;
                  if (active[pi] && fr > 0 && prm.regime != Regime::adhesive && prm.regime != Regime::frictionless)
                    coulomb = std::max(coulomb, (std::abs(next.lambda_t[i]) - fr * next.lambda_n[i]) / (fr * w * next.P));
                  compl_ = std::max({compl_, std::min(std::abs(next.lambda_n[i]) / (w * next.P), std::abs(next.gap[i]) / aH),
                                     -next.lambda_n[i] / (w * next.P), -next.gap[i] / aH});
                }
              s.coulomb_violation      = std::max(0.0, coulomb);
              s.complementarity        = compl_;
              s.normal_equilibrium     = std::abs(sum_n - w * next.P) / (w * next.P);
              s.tangential_equilibrium = full ? std::abs(sum_t + next.Q) / next.P : 0.0;
              const double ar = next.a_right, al = next.a_left; // the FE's own edges
              const std::vector<double> pc = model.edge_aware_pressure(ln, ar, full ? al : ar);
              s.contact_half_width = 0.5 * (ar + al);
              s.eccentricity       = full ? -0.5 * (ar - al) : 0.0;
              s.tangential_shift   = next.delta_t;
              for (unsigned int i = 0; i < c.m; ++i)
                {
                  const std::size_t pi = candidates[i];
                  ContactNode       nd;
                  nd.x                = c.x[i];
                  nd.pressure         = active[pi] ? pc[pi] : 0.0;
                  nd.gap              = next.gap[i];
                  nd.active           = active[pi];
                  // q from the recovered pressure and the nodal force ratio: |q| <= f p holds
                  // exactly (the consistent projection of lambda_t overshoots at the stick/slip
                  // kink), and q = -+f p in the slip zones.
                  nd.shear = active[pi] && next.lambda_n[i] > 0 ? -next.lambda_t[i] / next.lambda_n[i] * nd.pressure : 0.0;
                  nd.state            = next.state[i];
                  nd.slip             = next.u_rel[i];
                  nd.normal_force     = next.lambda_n[i];
                  nd.tangential_force = next.lambda_t[i];
                  s.nodes.push_back(nd);
                }
              s.seconds = seconds_since(tstep);
              M.max_coulomb_violation = std::max(M.max_coulomb_violation, s.coulomb_violation);
              M.max_complementarity   = std::max(M.max_complementarity, s.complementarity);
              M.steps.push_back(s);
              M.contact_moment = full ? moment / (next.P * aH) : 0.0;
            }
        }
    M.active  = active;
    M.seconds = seconds_since(tm);
    return M;
    }
  } // namespace

  // Under mpirun, the cells each rank assembles and factorises (SplitCholesky): the roller
  // in horizontal slabs from the contact up, the lowest to the last rank, and the strip with
  // the roller's top to rank 0, each rank about an equal share of the weighted cells (a
  // slab's cut is a line of shared DoFs across the roller, so the summed Schur complement
  // stays small: N = 32, 494 shared DoFs beside the 644 contact DoFs).
  void StripRollerModel::Impl::partition_cells()
  {
    const auto   n_cells = tria->n_active_cells();
    cell_rank.assign(n_cells, 0);
    std::vector<std::pair<double, unsigned int>> roller; // (centre y, cell)
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->material_id() == meshes::roller_material)
        roller.emplace_back(cell->center()[1], cell->active_cell_index());
    std::sort(roller.begin(), roller.end());
    // A roller cell counts 1.5 strip cells: the roller's part near the contact (fine and
    // about square) factorises at a higher cost per DoF than the thin strip and the roller's
    // coarse top (Mindlin b/a = 1, N = 32, np = 2, on huge pages (launch.cc): at 2:1 the
    // ranks' local factorisations took 0.18 s (strip and top, 0.61 GFlop) and 0.15 s (lower
    // roller, 0.99 GFlop), at 1.5:1 0.17 and 0.16 s, at 1.2:1 0.16 and 0.17 s; on 4 KiB pages
    // 2:1 had balanced them, 0.44 and 0.41 s; measured 2026-12-17). Only the time depends on
    // it, not the result.
    const double roller_weight = 1.5;
    const double share = (static_cast<double>(n_cells - roller.size()) + roller_weight * roller.size()) / n_ranks;
    for (std::size_t k = 0; k < roller.size(); ++k)
      {
        const unsigned int slab = static_cast<unsigned int>(roller_weight * k / share); // 0: the lowest
        cell_rank[roller[k].second] = slab + 1 < n_ranks ? n_ranks - 1 - slab : 0;
      }
  }

  // A history run in the tutorial programs' order (step-8, step-41): the far loads, the
  // constraints, the stiffness and its factorisation, the condensation onto the candidate
  // pairs, the load history (with its step check), the result.
  void StripRollerModel::Impl::run_history()
  {
    const auto t0 = std::chrono::steady_clock::now();
    history_path  = true;
    const bool full = mesh_spec(prm).full_width;
    result.regime     = prm.regime;
    result.full_model = full;
    make_grid();
    setup_system();
    setup_history_loads();
    constrain_rigid_modes();
    assemble_and_factorise(t0);
    const auto      ts     = std::chrono::steady_clock::now();
    std::size_t     centre = 0;
    const Condensed c      = condense(centre);
    result.condensation_seconds = seconds_since(ts);
    take_final_state(march_with_step_check(c, centre), c);
    disc_measures();
    result.wall_seconds          = seconds_since(t0);
    result.assembly_seconds      = seconds_assembly;
    result.factorization_seconds = seconds_factorization;
    result.solve_seconds         = seconds_since(ts);
    done = true;
  }


  // The far loads of a unit tangential contact force and a unit couple (full model).
  void StripRollerModel::Impl::setup_history_loads()
  {
    const unsigned int n = dof_handler.n_dofs();
    const bool         full = result.full_model;
    unit_tangential_load.reinit(n);
    unit_moment_load.reinit(n);
    if (full)
      {
        // The far field of the contact forces' resultant: Flamant for (Fx, P) at the centre
        // plus, for an eccentric pressure, the couple M = sum x lambda_n (the force P at the
        // pressure centroid x_c = M/P; d/dx0 by a central difference, error (delta/L)^2).
        assemble_loads(0.0, unit_tangential_load, 1.0);
        const double   delta = 1e-3 * h;
        Vector<double> plus(n), minus(n);
        assemble_loads(1.0 / prm.normal_load, plus, 0.0, delta);
        assemble_loads(1.0 / prm.normal_load, minus, 0.0, -delta);
        unit_moment_load = plus;
        unit_moment_load -= minus;
        unit_moment_load /= 2 * delta;
      }
  }

  // The constraints: the fixed ones, the pins that hold the roller's rigid modes, and the
  // full model's tilt condition.
  void StripRollerModel::Impl::constrain_rigid_modes()
  {
    const unsigned int n    = dof_handler.n_dofs();
    const bool         full = result.full_model;
    // Pins on the roller's far top boundary remove its rigid modes (translations become the
    // unknowns delta_n, delta_t, closed by the force balance; the tilt stays held).
    support_points = all_support_points();
    const auto &support = support_points;
    const double ytop = prm.strip_semi_thickness + mesh_info.roller_size;
    // The DoFs of one component (0: x, 1: y) of one body, each once.
    auto body_dofs = [&](unsigned int material, unsigned int component) {
      std::vector<types::global_dof_index> out, dofs(fe.n_dofs_per_cell());
      std::vector<bool>                    seen(n, false);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->material_id() == material)
          {
            cell->get_dof_indices(dofs);
            for (unsigned int k = 0; k < dofs.size(); ++k)
              if (!seen[dofs[k]] && fe.system_to_component_index(k).first == component)
                {
                  seen[dofs[k]] = true;
                  out.push_back(dofs[k]);
                }
          }
      return out;
    };
    roller_x_dofs = body_dofs(meshes::roller_material, 0);
    roller_y_dofs = body_dofs(meshes::roller_material, 1);
    auto nearest = [&](const std::vector<types::global_dof_index> &set, Point<2> target) {
      types::global_dof_index best = set.front();
      for (auto d : set)
        if (support[d].distance(target) < support[best].distance(target))
          best = d;
      return best;
    };
    constraints.clear();
    constraints.merge(fixed_constraints);
    // Disc: the pins are the hub's master DoFs (the hub, tied to them, is then held: its
    // translations are delta_n, delta_t; it does not rotate, fem.h).
    std::vector<types::global_dof_index> pins{disc() ? hub_y : nearest(roller_y_dofs, Point<2>(0.0, ytop))};
    if (full)
      {
        pins.push_back(disc() ? hub_x : nearest(roller_x_dofs, Point<2>(0.0, ytop)));
        // The strip's rigid x mode (its ends are free): u_x = 0 at the centre of the base;
        // its reaction vanishes, the end tractions balancing the contact's tangential force.
        pins.push_back(nearest(body_dofs(meshes::strip_material, 0), Point<2>(0.0, 0.0)));
      }
    for (auto d : pins)
      if (!constraints.is_constrained(d))
        constraints.add_line(d);
    // Full model: the tilt. The half-plane's surface normal displacement under a tangential
    // point force T (on the roller at the centre, +x) is the exact step of size
    // (1 - 2 nu) T/(4 mu) (Johnson, Contact Mechanics, eq. 2.19), odd in x, and it is even
    // under the normal force. So the bottom corners x = +-L of the roller are held level,
    // u_y(L) = u_y(-L), and the step's difference u_y(L) - u_y(-L) = +(1 - 2 nu) T/(2 mu)
    // (y into the roller) is added afterwards as the rigid rotation it implies (omega per unit
    // T below): no spurious tilt of the symmetric part, the half-plane's tilt for the
    // tangential part. The sign is the one that makes the result independent of the
    // truncation: sliding, b/a = 0.5, f = 0.3 gives e/a = -0.06343 at L = 16 a_H and -0.06339
    // at 32 a_H with it (BEM -0.0635 at S = 80); the opposite sign gives -0.0592 and -0.0612,
    // and holding the corners level without the step -0.0613 and -0.0623 (measured with the
    // strip end held; with the free end: -0.06372 and -0.06368).
    rotation_per_unit_tangential = 0;
    if (full && !disc()) // the disc's hub holds the tilt
      {
        const double L  = mesh_info.roller_size;
        const auto   yl = nearest(roller_y_dofs, Point<2>(-L, prm.strip_semi_thickness));
        const auto   yr = nearest(roller_y_dofs, Point<2>(L, prm.strip_semi_thickness));
        constraints.add_line(yr);
        constraints.add_entry(yr, yl, 1.0);
        rotation_per_unit_tangential =
          (1 - 2 * prm.roller.poisson_ratio) / (2 * prm.roller.shear_modulus) / (2 * L);
      }
    constraints.close();
  }

  // The stiffness K under the constraints and its factorisation (or preconditioner) by the
  // history's linear solver; the candidate pairs (|x| <= candidate_half_width()). t0: the run's start,
  // for seconds_assembly.
  void StripRollerModel::Impl::assemble_and_factorise(std::chrono::steady_clock::time_point t0)
  {
    const unsigned int n = dof_handler.n_dofs();
    // The direct solver's K, until its factorisation holds it (declared out here: it outlives
    // the pattern's block).
    SparsityPattern      direct_pattern;
    SparseMatrix<double> direct_matrix;
    {
      // Every cell (the parallel mesh is shared): rows owned here get the couplings of cells
      // owned elsewhere too; except under mpirun with the direct solver, where each rank
      // assembles and factorises its own cells alone (partition_cells, SplitCholesky).
      if (prm.linear_solver == LinearSolver::direct && n_ranks > 1)
        partition_cells();
      DynamicSparsityPattern               sp(n, n);
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell_rank.empty() || cell_rank[cell->active_cell_index()] == rank)
          {
            cell->get_dof_indices(dofs);
            constraints.add_entries_local_to_global(dofs, sp, false);
          }
      Vector<double> dummy(n);
      // The direct solver reads K (this rank's cells under mpirun) into CHOLMOD: a plain
      // deal.II matrix serves, and its rows come out sorted for CHOLMOD's columns (SparseCholesky); AMG-CG
      // needs the Trilinos one. (N = 32 Mindlin: pattern, matrix and assembly 0.17 s, with
      // Epetra 0.21 s; measured 2026-12-16.)
      if (prm.linear_solver == LinearSolver::direct)
        {
          direct_pattern.copy_from(sp);
          direct_matrix.reinit(direct_pattern);
          assemble_system(constraints, 0.0, direct_matrix, dummy); // this rank's cells (cell_rank)
        }
      else
        {
          system_matrix.reinit(locally_owned, locally_owned, sp, MPI_COMM_SELF);
          assemble_system(constraints, 0.0, system_matrix, dummy);
        }
    }
    seconds_assembly = seconds_since(t0);
    candidates.clear();
    for (std::size_t i = 0; i < pairs.size(); ++i)
      if (std::abs(pairs[i].x) <= candidate_half_width() * (1 + 1e-9))
        candidates.push_back(i);
    // The direct solver: one sparse Cholesky of K (symmetric; positive definite once the pins
    // hold the rigid modes) with the candidates' free DoFs ordered last, for the
    // condensation's compliance and the few full solves; AMG-CG: its preconditioner.
    if (prm.linear_solver == LinearSolver::direct)
      {
        const auto                           tf = std::chrono::steady_clock::now();
        std::vector<types::global_dof_index> last;
        for (const auto i : candidates)
          for (const auto d : {pairs[i].strip_x, pairs[i].strip_y, pairs[i].roller_x, pairs[i].roller_y})
            if (!constraints.is_constrained(d))
              last.push_back(d);
        if (!cell_rank.empty())
          {
            // This rank's DoFs: the unconstrained DoFs of its cells, and those their
            // constrained DoFs' lines carry entries to (distribute_local_to_global puts the
            // couplings there); shared: those more than one rank holds.
            std::vector<int>                     in(n, 0), count(n, 0);
            std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
            for (const auto &cell : dof_handler.active_cell_iterators())
              if (cell_rank[cell->active_cell_index()] == rank)
                {
                  cell->get_dof_indices(dofs);
                  for (const auto d : dofs)
                    if (!constraints.is_constrained(d))
                      in[d] = 1;
                    else if (const auto *line = constraints.get_constraint_entries(d))
                      for (const auto &[target, weight] : *line)
                        in[target] = 1;
                }
            Utilities::MPI::sum(ArrayView<const int>(in), comm, ArrayView<int>(count));
            std::vector<types::global_dof_index> own, shared;
            for (unsigned int d = 0; d < n; ++d)
              {
                if (in[d])
                  own.push_back(d);
                if (count[d] > 1)
                  shared.push_back(d);
              }
            split = std::make_unique<SplitCholesky>(direct_matrix, own, shared, last, comm);
          }
        else
          cholesky = std::make_unique<SparseCholesky>(direct_matrix, last);
        direct_matrix.clear(); // its values live on in the factor
        seconds_factorization += seconds_since(tf);
      }
    else
      factorize();
  }

  // The bodies condensed onto the candidate pairs (Condensed): the candidates' responses to
  // the far loads (one solve each) and to unit pair forces (condensed_compliance), the couple
  // of each normal force and the augmentation constants. centre: the candidate nearest x = 0.
  Condensed StripRollerModel::Impl::condense(std::size_t &centre)
  {
    const unsigned int n    = dof_handler.n_dofs();
    const bool         full = result.full_model;
    const double       ytop = prm.strip_semi_thickness + mesh_info.roller_size;
    Condensed c;
    c.full = full;
    c.m    = static_cast<unsigned int>(candidates.size());
    c.t_index.assign(c.m, -1);
    centre = 0;
    for (unsigned int i = 0; i < c.m; ++i)
      {
        const Pair &p = pairs[candidates[i]];
        if (!constraints.is_constrained(p.strip_x) && !constraints.is_constrained(p.roller_x))
          c.t_index[i] = static_cast<int>(c.mt++);
        c.x.push_back(p.x);
        c.g0.push_back(initial_gap(p.x));
        c.k_n.push_back(p.spring);
        c.k_t.push_back(prm.tangential_penalty_factor * prm.strip.youngs_modulus() / h * p.weight);
        if (std::abs(p.x) < std::abs(pairs[candidates[centre]].x))
          centre = i;
      }
    c.n = c.m + c.mt + 1 + (full ? 1 : 0);
    c.Ry.reinit(c.m, c.m + c.mt);
    c.Rx.reinit(c.m, c.m + c.mt);
    Vector<double> f(n), u(n);
    // The candidates' relative displacements (roller minus strip) under the far load f.
    auto respond = [&](std::vector<double> &ry, std::vector<double> &rx) {
      for (unsigned int i = 0; i < n; ++i)
        if (constraints.is_constrained(i))
          f(i) = 0;
      solve_again(f, u);
      for (unsigned int i = 0; i < c.m; ++i)
        {
          const Pair &p = pairs[candidates[i]];
          ry.push_back(u(p.roller_y) - u(p.strip_y));
          rx.push_back(u(p.roller_x) - u(p.strip_x));
        }
    };
    f = load;
    f /= prm.normal_load;
    respond(c.sPy, c.sPx);
    f = unit_tangential_load;
    respond(c.sQy, c.sQx);
    for (unsigned int i = 0; i < c.m; ++i) // the rigid rotation omega about the pin (0, y_top)
      {
        c.sQy[i] += rotation_per_unit_tangential * c.x[i];
        c.sQx[i] += -rotation_per_unit_tangential * (prm.strip_semi_thickness - ytop);
      }
    std::vector<double> sMy, sMx;
    f = unit_moment_load;
    respond(sMy, sMx);
    condensed_compliance(c);
    for (unsigned int i = 0; i < c.m; ++i) // the couple x_j lambda_n,j of each normal force
      for (unsigned int j = 0; j < c.m; ++j)
        {
          c.Ry(i, j) += c.x[j] * sMy[i];
          c.Rx(i, j) += c.x[j] * sMx[i];
        }
    for (unsigned int i = 0; i < c.m; ++i)
      {
        c.c_n.push_back(1.0 / c.Ry(i, i));
        c.c_t.push_back(c.t_index[i] >= 0 ? 1.0 / c.Rx(i, c.m + c.t_index[i]) : 0.0);
      }
    result.n_candidate_pairs = c.m;
    return c;
  }

  // The compliance columns Ry, Rx of c (its sizes and t_index set).
  void StripRollerModel::Impl::condensed_compliance(Condensed &c)
  {
    const unsigned int n = dof_handler.n_dofs();
    // The columns of Ry and Rx: the relative displacements at every pair under each unit pair
    // force g_j = e_roller - e_strip (normal, and tangential where both x DoFs are free),
    // R_ij = g_i^T K^{-1} g_j, constrained entries of g zeroed as in every right-hand side (a
    // constrained DoF's row and column of K are its diagonal alone, so it reads 0).
    // With the direct solver, from the trailing block of the Cholesky factor (the pair DoFs
    // ordered last: the Schur complement's inverse (K^{-1})_cc, SparseCholesky::compliance)
    // instead of 2m back-substitutions; under mpirun from the split solver's summed Schur
    // complement (SplitCholesky::compliance), on every rank (np ranks give the serial
    // matrices to round-off).
    if (prm.linear_solver == LinearSolver::direct)
      {
        std::vector<SparseLoad> g(2 * c.m); // normal of pair i at i, tangential at m + i
        for (unsigned int i = 0; i < c.m; ++i)
          {
            const Pair &p = pairs[candidates[i]];
            for (const auto &[dof, value] : {std::pair{p.roller_y, 1.0}, {p.strip_y, -1.0}})
              if (!constraints.is_constrained(dof))
                g[i].emplace_back(dof, value);
            for (const auto &[dof, value] : {std::pair{p.roller_x, 1.0}, {p.strip_x, -1.0}})
              if (!constraints.is_constrained(dof))
                g[c.m + i].emplace_back(dof, value);
          }
        const FullMatrix<double> C = split ? split->compliance(g) : cholesky->compliance(g);
        for (unsigned int i = 0; i < c.m; ++i)
          for (unsigned int j = 0; j < c.m; ++j)
            {
              c.Ry(i, j) = C(i, j);
              c.Rx(i, j) = C(c.m + i, j);
              if (c.t_index[j] >= 0)
                {
                  c.Ry(i, c.m + c.t_index[j]) = C(i, c.m + j);
                  c.Rx(i, c.m + c.t_index[j]) = C(c.m + i, c.m + j);
                }
            }
      }
    else
      {
        // AMG-CG: one solve per unit pair force; under mpirun each rank takes every
        // n_ranks-th column and the columns are summed, so np ranks give the serial columns
        // exactly.
        std::vector<std::pair<unsigned int, bool>> columns; // (pair, tangential)
        for (unsigned int j = 0; j < c.m; ++j)
          {
            columns.emplace_back(j, false);
            if (c.t_index[j] >= 0)
              columns.emplace_back(j, true);
          }
        std::vector<std::size_t> mine;
        for (std::size_t k = rank; k < columns.size(); k += n_ranks)
          mine.push_back(k);
        const std::size_t block = 16;
        std::vector<Vector<double>> F, U;
        std::vector<unsigned int>   constrained; // zeroed in every right-hand side
        for (unsigned int i = 0; i < n; ++i)
          if (constraints.is_constrained(i))
            constrained.push_back(i);
        for (std::size_t start = 0; start < mine.size(); start += block)
          {
            const std::size_t nb = std::min(block, mine.size() - start);
            F.assign(nb, Vector<double>(n));
            for (std::size_t b = 0; b < nb; ++b)
              {
                const auto [j, tangential] = columns[mine[start + b]];
                const Pair &p = pairs[candidates[j]];
                F[b](tangential ? p.roller_x : p.roller_y) = 1;
                F[b](tangential ? p.strip_x : p.strip_y)   = -1;
                for (const auto i : constrained)
                  F[b](i) = 0;
              }
            solve_block(F, U);
            for (std::size_t b = 0; b < nb; ++b)
              {
                const auto [j, tangential] = columns[mine[start + b]];
                const unsigned int column = tangential ? c.m + c.t_index[j] : j;
                for (unsigned int i = 0; i < c.m; ++i)
                  {
                    const Pair &p = pairs[candidates[i]];
                    c.Ry(i, column) = U[b](p.roller_y) - U[b](p.strip_y);
                    c.Rx(i, column) = U[b](p.roller_x) - U[b](p.strip_x);
                  }
              }
          }
        if (n_ranks > 1)
          for (FullMatrix<double> *R : {&c.Ry, &c.Rx})
            Utilities::MPI::sum(ArrayView<const double>(&(*R)(0, 0), R->n_elements()), comm,
                                ArrayView<double>(&(*R)(0, 0), R->n_elements()));
      }
  }

  // (P, Q) of each step of the load history, with nP normal and nQ tangential increments.
  std::vector<std::pair<double, double>> StripRollerModel::Impl::history_targets(unsigned int nP,
                                                                               unsigned int nQ) const
  {
    const double P = prm.normal_load, fr = prm.friction_coefficient;
    const bool   one_step = prm.regime == Regime::sliding || prm.regime == Regime::frictionless;
      std::vector<std::pair<double, double>> targets;
      if (one_step)
        {
          targets.emplace_back(P, prm.regime == Regime::sliding ? fr * P : 0.0);
          return targets;
        }
      for (unsigned int k = 1; k <= nP; ++k)
        targets.emplace_back(P * (double(k) / nP) * (double(k) / nP), 0.0);
      if (prm.regime == Regime::mindlin || prm.regime == Regime::fretting)
        for (unsigned int k = 1; k <= nQ; ++k)
          targets.emplace_back(P, prm.tangential_load_ratio * fr * P * k / nQ);
      if (prm.regime == Regime::fretting)
        {
          // Each half cycle in 2 n equal steps (the quarter cycle's n twice); the stick
          // test of every step is against the last converged u_rel, so a reversal re-sticks
          // the contact and reverse slip grows from the edges by itself.
          const double       Qs = prm.tangential_load_ratio * fr * P;
          const unsigned int n2 = 2 * nQ;
          for (unsigned int c = 0; c < prm.n_cycles; ++c)
            for (int dir : {-1, 1})
              for (unsigned int k = 1; k <= n2; ++k)
                targets.emplace_back(P, -dir * Qs + dir * 2.0 * Qs * k / n2);
        }
      return targets;
  }

  // The load history over the condensed system from the unloaded state, and with
  // Problem::step_check the same with half the increments (result.halved_increments).
  March StripRollerModel::Impl::march_with_step_check(const Condensed &c, std::size_t centre)
  {
    const bool one_step = prm.regime == Regime::sliding || prm.regime == Regime::frictionless;
    State      start;
    start.lambda_n.assign(c.m, 0.0);
    start.lambda_t.assign(c.m, 0.0);
    start.state.assign(c.m, NodeState::open);
    start.direction.assign(c.m, 0);
    start.gap = c.g0;
    start.u_rel.assign(c.m, 0.0);
    start.anchor.assign(c.m, 0.0);
    if (one_step)
      // Gross slip (and frictionless contact) does not depend on the history: one step.
      for (unsigned int i = 0; i < c.m; ++i)
        if (std::abs(c.x[i]) <= 0.8 * aH)
          {
            start.state[i]     = NodeState::slip;
            start.direction[i] = prm.regime == Regime::sliding ? 1 : 0;
          }
    auto march = [&](const std::vector<std::pair<double, double>> &targets) {
      return march_history(*this, c, start, centre, targets);
    };

    // The run's march, and with Problem::step_check the same with half the increments (the
    // load stepping's error at this mesh; the condensed system is the run's). Under mpirun
    // (replicated model) rank 0 marches the run's and rank 1 the halved one side by side, and
    // each broadcasts what it got; a failure is thrown on every rank after both broadcasts.
    const bool check = prm.step_check && !one_step;
    const auto targets = history_targets(prm.load_increments, prm.tangential_increments);
    const auto halved_targets =
      check ? history_targets(std::max(1u, prm.load_increments / 2), std::max(1u, prm.tangential_increments / 2)) :
              std::vector<std::pair<double, double>>{};
    March                        M;
    std::optional<NoConvergence> failed; // side by side: rank 0's march, thrown on every rank
    Result::HalvedIncrements    &hv = result.halved_increments;
    hv = Result::HalvedIncrements{};
    auto summarise_halved = [&](const March &H) {
      hv.computed                 = true;
      hv.contact_half_width       = H.steps.back().contact_half_width;
      hv.eccentricity             = H.steps.back().eccentricity;
      hv.contact_half_width_right = H.states.back().a_right;
      hv.contact_half_width_left  = H.states.back().a_left;
      hv.nodes                    = H.steps.back().nodes;
      hv.n_steps                  = static_cast<unsigned int>(H.steps.size());
      hv.seconds                  = H.seconds;
    };
    const bool side_by_side = n_ranks > 1 && check;
    hv.concurrent           = side_by_side;
    if (!side_by_side || rank == 0)
      {
        if (!side_by_side)
          M = march(targets); // serial: a failure is thrown here, before the halved march
        else
          try
            {
              M = march(targets);
            }
          catch (const NoConvergence &e)
            {
              failed = e;
            }
      }
    if (check && (!side_by_side || rank == 1))
      try
        {
          summarise_halved(march(halved_targets));
        }
      catch (const NoConvergence &e)
        {
          hv.failure = e.what();
        }
    if (side_by_side)
      {
        // Rank 0's march (or its failure) to every rank, then rank 1's halved one.
        Channel::share(comm, 0, [&](Channel &c) {
          c.io(failed);
          if (!failed)
            c.io(M);
        });
        Channel::share(comm, 1, [&](Channel &c) { c.io(hv); });
        if (failed)
          throw *failed;
      }
    return M;
  }

  // The result from the march's last state (and its records); the pairs outside the
  // candidate zone must be open.
  void StripRollerModel::Impl::take_final_state(March &&M, const Condensed &c)
  {
    states                          = std::move(M.states);
    result.steps                    = std::move(M.steps);
    active                          = M.active;
    result.n_cutbacks               = M.n_cutbacks;
    result.n_cycle_breaks           = M.n_cycle_breaks;
    result.max_coulomb_violation    = M.max_coulomb_violation;
    result.max_complementarity      = M.max_complementarity;
    result.contact_moment           = M.contact_moment;
    result.contact_half_width_right = states.back().a_right;
    result.contact_half_width_left  = states.back().a_left;

    const double       w = result.full_model ? 1.0 : 0.5, P = prm.normal_load;
    const unsigned int total_iterations = M.total_iterations;
    // Final state: the result, and the pairs outside the candidate zone must be open.
    const State &last = states.back();
    const Step  &fin  = result.steps.back();
    solution          = field(last);
    double worst_outside = 0;
    for (std::size_t i = 0; i < pairs.size(); ++i)
      if (std::abs(pairs[i].x) > candidate_half_width() * (1 + 1e-9))
        worst_outside = std::min(worst_outside, initial_gap(pairs[i].x) + solution(pairs[i].roller_y) - solution(pairs[i].strip_y));
    if (worst_outside < -prm.tolerance * aH)
      throw NoConvergence("a pair outside the candidate zone |x| <= " + fmt(candidate_half_width() / aH) +
                            " a_H penetrates by " + fmt(-worst_outside / aH) +
                            " a_H",
                          total_iterations, -worst_outside / aH, 0, 0);
    result.normal_load         = P;
    result.hertz_half_width    = aH;
    result.hertz_peak_pressure = pH;
    result.contact_half_width  = fin.contact_half_width;
    result.eccentricity        = fin.eccentricity;
    result.tangential_load     = last.Q;
    result.tangential_shift    = last.delta_t;
    result.nodes               = fin.nodes;
    double force = 0, pmax = 0, pen = 0;
    for (unsigned int i = 0; i < c.m; ++i)
      {
        force += last.lambda_n[i];
        pen = std::max(pen, -last.gap[i]);
      }
    for (const auto &nd : fin.nodes)
      pmax = std::max(pmax, nd.pressure);
    result.contact_force        = force / w;
    result.pmax                 = pmax;
    result.max_penetration      = std::max(0.0, pen);
    result.contact_residual     = result.max_complementarity;
    result.nonlinear_iterations = total_iterations;
    result.active_set_sizes.clear();
    for (const auto &st : result.steps)
      result.active_set_sizes.push_back(st.n_stick + st.n_slip);
    result.h            = h;
    result.strip_length = mesh_info.strip_length;
    result.roller_size  = mesh_info.roller_size;
  }

  void StripRollerModel::Impl::output_history(const std::string &dir, const std::string &stem, bool steps) const
  {
    auto *self = const_cast<StripRollerModel::Impl *>(this); // field() reuses the factorisation
    const std::filesystem::path d(dir);
    if (steps && rank == 0)
      std::filesystem::create_directories(d / "steps");
    // The load parameter of a step: P/P_final while the normal load grows, then 1 + Q/(f P).
    const double P_final = result.steps.back().normal_load;
    auto         load_parameter = [&](const Step &rec) {
      const double fP = prm.friction_coefficient * rec.normal_load;
      return rec.tangential_load != 0.0 && fP > 0 ? 1.0 + std::abs(rec.tangential_load) / fP
                                                          : rec.normal_load / P_final;
    };
    std::vector<std::pair<double, std::string>> series;
    const std::size_t n = states.size();
    for (std::size_t k = steps ? 0 : n - 1; k < n; ++k)
      {
        const bool   final = k + 1 == n; // the last step is the final state: stem.vtu
        const auto  &st    = states[k];
        const auto  &rec   = result.steps[k];
        const Vector<double> u = final ? solution : self->field(st); // collective in parallel
        Vector<double> contact(dof_handler.n_dofs()), shear(dof_handler.n_dofs());
        for (std::size_t c = 0; c < candidates.size(); ++c)
          {
            const Pair &p = pairs[candidates[c]];
            const auto &nd = rec.nodes[c];
            contact(p.strip_x) = contact(p.roller_x) = static_cast<double>(static_cast<int>(nd.state));
            contact(p.strip_y) = contact(p.roller_y) = nd.pressure;
            shear(p.strip_x) = shear(p.roller_x) = nd.shear;
            shear(p.strip_y) = shear(p.roller_y) = nd.slip;
          }
        for (std::size_t i = 0; i < pairs.size(); ++i)
          if (std::abs(pairs[i].x) > candidate_half_width() * (1 + 1e-9))
            contact(pairs[i].strip_x) = contact(pairs[i].roller_x) = 1.0;
        std::ostringstream name;
        if (final)
          name << stem << ".vtu";
        else
          name << "steps/step-" << std::setw(3) << std::setfill('0') << (k + 1) << ".vtu";
        write_fields(u, contact, &shear, d / name.str()); // collective; rank 0 writes
        series.emplace_back(load_parameter(rec), name.str());
      }
    if (rank != 0)
      return;
    std::ofstream f(d / (stem + ".pvd"));
    DataOutBase::write_pvd_record(f, series);
  }
} // namespace stripcheck::fem
