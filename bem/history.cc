// Load-history regimes (note sections 7-9): adhesive (full stick), frictional (stick/slip
// with Coulomb friction) and Mindlin (tangential force after frictional indentation).
//
// Fixed scales (note 7) so that the frozen relative displacements keep their meaning from
// step to step: lengths by b, tractions by p* = pi mu b/(2(1-nu)R), displacements by
// b^2/(2R). With h~ = h/b = 1/(S B) and x~_m = m h~:
//   normal     : h~ sum_n [P_n kp(m-n) + Q_n kq(m-n)] - D' - 2 x~_m e~ = -x~_m^2
//   tangential : u~_m = h~ sum_n [P_n kq(m-n) + Q_n ku(m-n)] - delta~  (= U(x_m) at stick)
//   slip       : Q_n = s_n f P_n
//   equilibrium: sum Q_n - r f sum P_n = 0,   r = Q/(fP)
// The load is an output: P/(p* b) = h~ sum P_n, so a_H/b = sqrt(2 h~ sum P_n).
#include "bem/bem.h"
#include "bem/reused_factorisation.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

namespace stripcheck::bem
{
  namespace
  {
    // ------------------------------------------------------------------ history of U(x)
    // U at stick points, one branch per side (x~ > 0 and x~ < 0, stored by |x~|). The first
    // record comes from the first step, whose U is linear in x (note 7), so U is linear on
    // [0, x_0]. Beyond, a C1 cubic Hermite interpolant whose derivative at each record is
    // frozen when the record is appended (three-point backward difference over the last
    // records, the origin included). This is the paper's "cubic spline" (note 7, correction
    // 2) made local: appending or truncating records never changes U at points already
    // stuck, which a global spline, or central differences, would (measured: 0.5 % of u at
    // the outer stick nodes in frictional runs).
    class Branch
    {
    public:
      double eval(double x) const
      {
        const std::size_t n = x_.size();
        if (n == 0)
          return 0.0;
        if (x <= x_[0])
          return U_[0] * x / x_[0];
        if (x >= x_.back())
          return U_.back(); // not used beyond the last record (callers stay inside)
        const std::size_t i = interval(x);
        const double h = x_[i + 1] - x_[i], t = (x - x_[i]) / h;
        const double t2 = t * t, t3 = t2 * t;
        return (2 * t3 - 3 * t2 + 1) * U_[i] + (t3 - 2 * t2 + t) * h * d_[i] + (-2 * t3 + 3 * t2) * U_[i + 1] +
               (t3 - t2) * h * d_[i + 1];
      }
      double slope(double x) const
      {
        if (x_.empty())
          return 0.0;
        if (x <= x_[0])
          return U_[0] / x_[0];
        if (x >= x_.back())
          return d_.back();
        const std::size_t i = interval(x);
        const double h = x_[i + 1] - x_[i], t = (x - x_[i]) / h;
        return ((6 * t * t - 6 * t) * U_[i] + (3 * t * t - 4 * t + 1) * h * d_[i] + (-6 * t * t + 6 * t) * U_[i + 1] +
                (3 * t * t - 2 * t) * h * d_[i + 1]) /
               h;
      }
      void append(double x, double U)
      {
        if (x <= 0.0)
          return; // U(0) = 0 is implicit
        if (!x_.empty() && x <= x_.back() * (1 + 1e-14))
          {
            U_.back() = U; // same point: the newer value wins
            return;
          }
        const auto [d0, d1] = new_slope(x);
        x_.push_back(x);
        U_.push_back(U);
        d_.push_back(d0 + d1 * U);
      }
      // U at x in (last record, c] once the record (c, U_c) is appended, as
      // constant + alpha U_c: the rows of points that stick during this step use exactly the
      // curve the history will hold afterwards.
      std::pair<double, double> extension(double x, double c) const
      {
        if (x_.empty())
          return {0.0, x / c};
        const double x1 = x_.back(), y1 = U_.back(), d1 = d_.back();
        const auto [e0, e1] = new_slope(c);
        const double h = c - x1, t = (x - x1) / h, t2 = t * t, t3 = t2 * t;
        const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
        return {h00 * y1 + h10 * h * d1 + h11 * h * e0, h01 + h11 * h * e1};
      }
      // The stick zone receded to c: forget records beyond it and end the curve at c with
      // the value and slope it had there, so that U on [0, c] is unchanged.
      void truncate(double c)
      {
        if (x_.empty() || c >= x_.back())
          return;
        if (c <= x_[0])
          {
            const double U0 = eval(c);
            x_.clear();
            U_.clear();
            d_.clear();
            if (c > 0.0)
              append(c, U0); // linear segment [0, c] as before
            return;
          }
        const double Uc = eval(c), dc = slope(c);
        while (!x_.empty() && x_.back() > c)
          {
            x_.pop_back();
            U_.pop_back();
            d_.pop_back();
          }
        if (x_.back() < c * (1 - 1e-14))
          {
            x_.push_back(c);
            U_.push_back(Uc);
            d_.push_back(dc);
          }
      }

    private:
      // Slope frozen at a new record x: backward three-point difference over
      // (x_{n-2}, x_{n-1}, x), the origin standing in for a missing record, two-point for
      // the first record; returned as d0 + d1 U(x).
      std::pair<double, double> new_slope(double x) const
      {
        const std::size_t n = x_.size();
        if (n == 0)
          return {0.0, 1.0 / x};
        const double x0 = n >= 2 ? x_[n - 2] : 0.0, y0 = n >= 2 ? U_[n - 2] : 0.0;
        const double x1 = x_[n - 1], y1 = U_[n - 1];
        return {y0 * (x - x1) / ((x0 - x1) * (x0 - x)) + y1 * (x - x0) / ((x1 - x0) * (x1 - x)),
                (2 * x - x0 - x1) / ((x - x0) * (x - x1))};
      }
      std::size_t interval(double x) const
      {
        return static_cast<std::size_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin()) - 1;
      }
      std::vector<double> x_, U_, d_;
    };

    struct History
    {
      Branch pos, neg; // neg holds U at x~ = -|x~|, indexed by |x~|
      double eval(double x) const { return x >= 0 ? pos.eval(x) : neg.eval(-x); }
    };

    // ------------------------------------------------------------------ one linear solve
    enum class Row
    {
      none,           // edge node with no tangential condition
      stick_known,    // u~_m = U
      stick_new,      // u~_m = constant + alpha U_side (U_side an unknown edge value)
      slip,           // Q_m = s f P_m
      stick_new_limit, // stick_new and slip at once: the advancing stick boundary
      stick_material   // u~_m + alpha e = U: stuck at a material point while the contact moves
    };

    struct NodeCondition
    {
      Row    row       = Row::none;
      double U         = 0.0; // stick_known: U; stick_new: the constant part
      double alpha     = 0.0;
      int    side      = 0;   // stick_new: +1 or -1
      double slip_sign = 0.0; // slip: q = slip_sign f p
    };

    struct Config
    {
      std::vector<NodeCondition> node; // m = -S..S at index m + S
      double load_ratio = 0.0;
    };

    struct State
    {
      double B = 0, h = 0;                 // b/a and h/b
      std::vector<double> P, Q, u;         // m = -S..S (P = Q = 0 at the edges)
      double Dp = 0, e = 0, delta = 0, U_pos = 0, U_neg = 0;
      bool   has_U_pos = false, has_U_neg = false;
      double load() const
      {
        double s = 0;
        for (double p : P)
          s += p;
        return h * s; // P/(p* b)
      }
    };

    // The solve's check (a singular or non-finite system is an error, not a state) and the
    // state it fills: b/a, h and zero tractions at the 2S + 1 nodes.
    State checked_empty_state(const InfluenceTable &t, const Eigen::VectorXd &x, double r_norm,
                              const Eigen::VectorXd &rhs, double h)
    {
      const double residual = r_norm / std::max(1.0, rhs.norm());
      if (!x.allFinite() || residual > 1e-8)
        throw NoConvergence("stick/slip collocation system is singular at b/a = " + std::to_string(t.b_over_a()),
                            1, residual);
      const int S = static_cast<int>(t.elements_per_half_width());
      State s;
      s.B = t.b_over_a();
      s.h = h;
      s.P.assign(2 * S + 1, 0.0);
      s.Q.assign(2 * S + 1, 0.0);
      return s;
    }

    // A configuration's collocation system and where its unknowns sit.
    struct ConfigSystem
    {
      Eigen::MatrixXd K;
      Eigen::VectorXd rhs;
      int             S = 0, iP = 0, iQ = 0, iD = 0, ie = 0, id = 0, iUp = 0, iUn = 0;
      bool            use_pos = false, use_neg = false;
      double          h = 0;
      // The row of node m's tangential condition in a configuration whose nodes -(S-1)..S-1
      // each have one (stick or slip: tangential_config's).
      int tangential_row(int m) const { return 2 * S + 1 + (m + S - 1); }
      // Row `row` the slip condition of node m: Q_m - slip_sign f P_m = 0 (its rhs is 0).
      void set_slip_row(int row, int m, double slip_sign, double f)
      {
        K(row, iQ + m + S - 1) = 1.0;
        K(row, iP + m + S - 1) = -slip_sign * f;
      }
      // Node m's stick row (tangential_row's layout) turned into its slip row in place, the
      // entries assemble_config gives that configuration bit for bit; returns the row.
      int replace_with_slip_row(int m, double slip_sign, double f)
      {
        const int row = tangential_row(m);
        K.row(row).setZero();
        set_slip_row(row, m, slip_sign, f);
        rhs(row) = 0.0;
        return row;
      }
    };

    ConfigSystem assemble_config(const InfluenceTable &t, const Config &c, double f)
    {
      ConfigSystem sys;
      const int S = static_cast<int>(t.elements_per_half_width());
      const int ni = 2 * S - 1;
      bool use_pos = false, use_neg = false;
      int n_rows_t = 0;
      for (const auto &nc : c.node)
        {
          if (nc.row == Row::stick_new || nc.row == Row::stick_new_limit)
            (nc.side > 0 ? use_pos : use_neg) = true;
          n_rows_t += (nc.row == Row::none) ? 0 : (nc.row == Row::stick_new_limit ? 2 : 1);
        }
      const int iP = 0, iQ = ni, iD = 2 * ni, ie = iD + 1, id = iD + 2;
      const int iUp = id + 1, iUn = iUp + (use_pos ? 1 : 0);
      const int n = iUn + (use_neg ? 1 : 0);
      const int n_rows = (2 * S + 1) + n_rows_t + 1;
      if (n_rows != n)
        throw NoConvergence("internal: stick/slip configuration gives " + std::to_string(n_rows) +
                              " equations for " + std::to_string(n) + " unknowns",
                            0, 0.0);
      const double h = 1.0 / (S * t.b_over_a());
      sys.K   = Eigen::MatrixXd::Zero(n, n);
      sys.rhs = Eigen::VectorXd::Zero(n);
      Eigen::MatrixXd &K = sys.K;
      Eigen::VectorXd &rhs = sys.rhs;
      sys.S = S, sys.iP = iP, sys.iQ = iQ, sys.iD = iD, sys.ie = ie, sys.id = id, sys.iUp = iUp, sys.iUn = iUn;
      sys.use_pos = use_pos, sys.use_neg = use_neg, sys.h = h;
      // The rows' single entries first, noting the rows that carry kernel sums (the normal
      // rows m = -S..S, one tangential row per stick node, the equilibrium row); then the
      // kernel sums column by column, so that the writes run along K's column-major storage
      // (row by row they strided by n: S = 160, n = 641, 0.8 M strided writes a solve). The
      // same entries as row by row, bit for bit.
      std::vector<std::pair<int, int>> u_rows; // (row, m): the tangential rows
      int row = 0;
      for (int m = -S; m <= S; ++m, ++row)
        {
          const double x = m * h;
          K(row, iD) = -1.0;
          K(row, ie) = -2.0 * x;
          rhs(row) = -x * x;
        }
      for (int m = -S; m <= S; ++m)
        {
          const NodeCondition &nc = c.node[m + S];
          if (nc.row == Row::stick_known || nc.row == Row::stick_material)
            {
              u_rows.emplace_back(row, m);
              K(row, id) = -1.0;
              if (nc.row == Row::stick_material)
                K(row, ie) = nc.alpha;
              rhs(row++) = nc.U;
            }
          if (nc.row == Row::stick_new || nc.row == Row::stick_new_limit)
            {
              u_rows.emplace_back(row, m);
              K(row, id) = -1.0;
              K(row, nc.side > 0 ? iUp : iUn) = -nc.alpha;
              rhs(row++) = nc.U;
            }
          if (nc.row == Row::slip || nc.row == Row::stick_new_limit)
            {
              if (std::abs(m) == S)
                throw NoConvergence("internal: slip condition at an edge node", 0, 0.0);
              sys.set_slip_row(row++, m, nc.slip_sign, f);
            }
        }
      const int equilibrium_row = row++;
      for (int k = -(S - 1); k <= S - 1; ++k)
        {
          double *cP = K.col(iP + k + S - 1).data(), *cQ = K.col(iQ + k + S - 1).data();
          for (int m = -S; m <= S; ++m)
            {
              cP[m + S] = h * t.kp(m - k);
              cQ[m + S] = h * t.kq(m - k);
            }
          for (const auto &[r, m] : u_rows)
            {
              cP[r] = h * t.kq(m - k);
              cQ[r] = h * t.ku(m - k);
            }
          cQ[equilibrium_row] = 1.0;
          cP[equilibrium_row] = -c.load_ratio * f;
        }
      return sys;
    }

    // A configuration's solution: assembled and solved in full when changed_row < 0, else the
    // last system `sys` with that one row replaced (replace_with_slip_row), the solver
    // extending its last row update by it (solve_row_replaced). K's e column is the solver's
    // free column: the moving contact's stick rows carry alpha e there (stick_material), and
    // alpha changes every increment.
    Eigen::VectorXd solve_or_extend(const InfluenceTable &t, const Config &cfg, double f, ConfigSystem &sys,
                                    int changed_row, internal::ReusedFactorisation &solver, double &r_norm)
    {
      if (changed_row < 0)
        {
          sys = assemble_config(t, cfg, f);
          return solver.solve(sys.K, sys.rhs, &r_norm, sys.ie);
        }
      return solver.solve_row_replaced(sys.K, sys.rhs, changed_row, &r_norm, sys.ie);
    }

    // u~ at every node from the state's tractions (the tangential rows' sums).
    void fill_u(const InfluenceTable &t, State &s)
    {
      const int S = (static_cast<int>(s.P.size()) - 1) / 2;
      s.u.assign(2 * S + 1, 0.0);
      for (int m = -S; m <= S; ++m)
        {
          double v = -s.delta;
          for (int k = -(S - 1); k <= S - 1; ++k)
            v += s.h * (s.P[k + S] * t.kq(m - k) + s.Q[k + S] * t.ku(m - k));
          s.u[m + S] = v;
        }
    }

    // The state of a solution x of the system (checked); u~ only when asked (with_u).
    State state_of(const InfluenceTable &t, const ConfigSystem &sys, const Eigen::VectorXd &x, double r_norm,
                   bool with_u)
    {
      const int S = sys.S;
      State s = checked_empty_state(t, x, r_norm, sys.rhs, sys.h);
      for (int k = -(S - 1); k <= S - 1; ++k)
        {
          s.P[k + S] = x(sys.iP + k + S - 1);
          s.Q[k + S] = x(sys.iQ + k + S - 1);
        }
      s.Dp = x(sys.iD);
      s.e = x(sys.ie);
      s.delta = x(sys.id);
      s.has_U_pos = sys.use_pos;
      s.has_U_neg = sys.use_neg;
      if (sys.use_pos)
        s.U_pos = x(sys.iUp);
      if (sys.use_neg)
        s.U_neg = x(sys.iUn);
      if (with_u)
        fill_u(t, s);
      return s;
    }

    // The normal loading's configurations are symmetric (note 8): node m and -m have the same
    // row type, stick values U(-x) = -U(x) (the branches are mirror images) and slip signs
    // -sgn(m), and the load ratio is 0. The kernels have kp, ku even and kq odd in m - k, so
    // P even, Q odd, e = delta = 0 and U_neg = -U_pos satisfy the rows at -m whenever they
    // satisfy those at m; the system being nonsingular, that is its solution. Solving only
    // the unknowns of x >= 0 (P_0..P_{S-1}, Q_1..Q_{S-1}, D', U_pos) on the rows m = 0..S
    // (normal) and 1..S (tangential) gives it from about half the unknowns: a quarter of the
    // work per iteration and an eighth per factorisation (issue 15). The node m = 0 sticks
    // with U(0) = 0 (every zone contains it), which Q odd and delta = 0 satisfy.
    State solve_symmetric_config(const InfluenceTable &t, const Config &c, double f,
                                 internal::ReusedFactorisation &solver)
    {
      const int S = static_cast<int>(t.elements_per_half_width());
      bool use_pos = false;
      int  n_rows_t = 0;
      for (int m = 1; m <= S; ++m)
        {
          const NodeCondition &nc = c.node[m + S];
          if (nc.row == Row::stick_new || nc.row == Row::stick_new_limit)
            use_pos = true;
          n_rows_t += (nc.row == Row::none) ? 0 : (nc.row == Row::stick_new_limit ? 2 : 1);
        }
      const int iP = 0, iQ = S - 1, iD = 2 * S - 1, iUp = 2 * S; // P_k at iP + k, Q_k at iQ + k
      const int n = iUp + (use_pos ? 1 : 0);
      const int n_rows = (S + 1) + n_rows_t;
      if (n_rows != n || c.node[S].row != Row::stick_known || c.load_ratio != 0.0)
        throw NoConvergence("internal: symmetric configuration gives " + std::to_string(n_rows) + " equations for " +
                              std::to_string(n) + " unknowns",
                            0, 0.0);
      const double h = 1.0 / (S * t.b_over_a());
      Eigen::MatrixXd K(n, n);
      K.setZero();
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
      // Row m of sum_k h [P_k a(m - k) + Q_k b(m - k)] over k = -(S-1)..S-1, folded:
      // P_{-k} = P_k, Q_{-k} = -Q_k.
      auto folded_row = [&](int row, int m, auto a, auto b) {
        K(row, iP) = h * a(m);
        for (int k = 1; k <= S - 1; ++k)
          {
            K(row, iP + k) = h * (a(m - k) + a(m + k));
            K(row, iQ + k) = h * (b(m - k) - b(m + k));
          }
      };
      const auto kp = [&](long j) { return t.kp(j); };
      const auto kq = [&](long j) { return t.kq(j); };
      const auto ku = [&](long j) { return t.ku(j); };
      int row = 0;
      for (int m = 0; m <= S; ++m, ++row)
        {
          folded_row(row, m, kp, kq);
          const double x = m * h;
          K(row, iD) = -1.0;
          rhs(row) = -x * x;
        }
      for (int m = 1; m <= S; ++m)
        {
          const NodeCondition &nc = c.node[m + S];
          if (nc.row == Row::stick_known)
            {
              folded_row(row, m, kq, ku);
              rhs(row++) = nc.U;
            }
          if (nc.row == Row::stick_new || nc.row == Row::stick_new_limit)
            {
              folded_row(row, m, kq, ku);
              K(row, iUp) = -nc.alpha;
              rhs(row++) = nc.U;
            }
          if (nc.row == Row::slip || nc.row == Row::stick_new_limit)
            {
              if (m == S)
                throw NoConvergence("internal: slip condition at an edge node", 0, 0.0);
              K(row, iQ + m) = 1.0;
              K(row, iP + m) = -nc.slip_sign * f;
              ++row;
            }
        }

      double r_norm = 0.0;
      const Eigen::VectorXd x = solver.solve(K, rhs, &r_norm);
      State s = checked_empty_state(t, x, r_norm, rhs, h);
      s.P[S] = x(iP);
      for (int k = 1; k <= S - 1; ++k)
        {
          s.P[S + k] = s.P[S - k] = x(iP + k);
          s.Q[S + k] = x(iQ + k);
          s.Q[S - k] = -x(iQ + k);
        }
      s.Dp = x(iD);
      s.has_U_pos = s.has_U_neg = use_pos;
      if (use_pos)
        {
          s.U_pos = x(iUp);
          s.U_neg = -x(iUp);
        }
      s.u.assign(2 * S + 1, 0.0);
      for (int m = 1; m <= S; ++m)
        {
          double v = h * s.P[S] * t.kq(m);
          for (int k = 1; k <= S - 1; ++k)
            v += h * (s.P[S + k] * (t.kq(m - k) + t.kq(m + k)) + s.Q[S + k] * (t.ku(m - k) - t.ku(m + k)));
          s.u[S + m] = v;
          s.u[S - m] = -v;
        }
      return s;
    }

    // ------------------------------------------------------------------ checks and records
    // Coulomb bound at the stick nodes: |Q| <= f P, with a round-off allowance.
    bool violates(const State &s, int m, double f)
    {
      const std::size_t i = static_cast<std::size_t>(m + (static_cast<int>(s.P.size()) - 1) / 2);
      return std::abs(s.Q[i]) > f * std::max(s.P[i], 0.0) * (1.0 + 1e-9) + 1e-12;
    }

    // The stick node of m1..m2 with the largest excess |Q| - f P over the Coulomb bound, and
    // that excess (0 when none violates it).
    std::pair<int, double> largest_violation(const State &s, int m1, int m2, double f)
    {
      const int S = (static_cast<int>(s.P.size()) - 1) / 2;
      int       worst = 0;
      double    excess = 0.0;
      for (int m = m1; m <= m2; ++m)
        if (violates(s, m, f))
          {
            const double e = std::abs(s.Q[m + S]) - f * s.P[m + S];
            if (e > excess)
              {
                excess = e;
                worst = m;
              }
          }
      return {worst, excess};
    }

    // The tangential configuration of note 9 and of the fretting legs: nodes m1..m2 stick at
    // u~ = U_m (+ the unknown shift delta), the others slip with q = slip_sign f p.
    Config tangential_config(int S, int m1, int m2, const std::vector<double> &U, const std::vector<double> &slip_sign,
                             double ratio)
    {
      Config cfg;
      cfg.load_ratio = ratio;
      cfg.node.resize(2 * S + 1);
      for (int m = -(S - 1); m <= S - 1; ++m)
        {
          NodeCondition &nc = cfg.node[m + S];
          if (m >= m1 && m <= m2)
            {
              nc.row = Row::stick_known;
              nc.U = U[m + S];
            }
          else
            {
              nc.row = Row::slip;
              nc.slip_sign = slip_sign[m + S];
            }
        }
      return cfg;
    }

    // One tangential increment to Q/(fP) = ratio: while a stick node exceeds f p, the end of
    // the stick zone nearer the largest violation recedes by one node, which slips with the
    // sign of its stick traction (note 9: the stick zone only recedes within a monotone leg).
    // Returns the accepted state; cfg is its configuration, n_solves the solves it took.
    State recede_to_coulomb(const InfluenceTable &t, double f, double ratio, const std::vector<double> &U, int &m1,
                            int &m2, std::vector<double> &slip_sign, Config &cfg, unsigned &n_solves,
                            internal::ReusedFactorisation &solver)
    {
      const int S = static_cast<int>(t.elements_per_half_width());
      n_solves = 0;
      // The system is assembled once; each recession turns the receded node's stick row into
      // its slip row in place (the entries assemble_config gives that configuration, bit for
      // bit), and the solver extends its last row update by that row (solve_row_replaced).
      ConfigSystem sys;
      int          receded_row = -1;
      for (;;)
        {
          cfg = tangential_config(S, m1, m2, U, slip_sign, ratio);
          double                r_norm = 0.0;
          const Eigen::VectorXd x      = solve_or_extend(t, cfg, f, sys, receded_row, solver, r_norm);
          State                 s      = state_of(t, sys, x, r_norm, false);
          ++n_solves;
          const auto [worst, excess] = largest_violation(s, m1, m2, f);
          if (excess == 0.0)
            {
              fill_u(t, s);
              return s;
            }
          if (m1 == m2)
            throw NoConvergence("Q/(fP) = " + std::to_string(ratio) + " leaves no stick node at S = " +
                                  std::to_string(S) + " (the stick zone is narrower than a node spacing: raise S)",
                                n_solves, excess, 1, 2 * S - 2);
          const int end = (worst - m1 <= m2 - worst) ? m1 : m2;
          slip_sign[end + S] = s.Q[end + S] >= 0 ? 1.0 : -1.0;
          (end == m1 ? m1 : m2) = (end == m1 ? m1 + 1 : m2 - 1);
          if (std::abs(end) == S)
            {
              // An edge node has no tangential row: the next configuration's system is this
              // one, solved again in full as before.
              receded_row = -1;
              continue;
            }
          receded_row = sys.replace_with_slip_row(end, slip_sign[end + S], f);
        }
    }

    // One tangential increment to Q/(fP) = ratio under the general Coulomb law, node by node
    // (the fretting legs): a stick node keeps its u~ of the previous step (u~_m = u_prev,m),
    // a slip node carries q = s f p and must slip with s (s du~ >= 0). Starting from the
    // given pattern, the stick node with the largest excess over f p slips (with the sign of
    // its stick traction); when none exceeds it, the slip node whose increment most opposes
    // its traction re-sticks; one change a solve, until neither exists. Unlike
    // recede_to_coulomb it lets any node slip, not only the ends of one stick zone: in a thin
    // strip the normal-tangential coupling moves p under Q, and at the turning points of a
    // cycle the Coulomb bound is first exceeded inside the stick zone (b/a = 0.5, r = 0.6:
    // receding the ends instead slipped 0.47 a of the contact in one increment). `stick`
    // and `slip_sign` (index m + S) are updated to the accepted pattern.
    // The slope du~/dx~ of a state at node m (central; one-sided at the edges).
    double u_slope(const State &s, int m)
    {
      const int S = (static_cast<int>(s.u.size()) - 1) / 2;
      const int lo = std::max(-S, m - 1), hi = std::min(S, m + 1);
      return (s.u[hi + S] - s.u[lo + S]) / ((hi - lo) * s.h);
    }

    // The previous state's u~ at the material point now under node m. The contact's centre
    // sits at x~ = -e from the roller's apex (w = D' + 2 x e - x^2 = D' + e^2 - (x - e)^2), and
    // the apex is fixed to the roller's axis, which moves only by the elastic shift delta
    // (orders of magnitude below e): so when e changes the contact, and its nodes, move by
    // -(e - e_prev) over both bodies' material, and a stuck point is one fixed in the material
    // (u~_prev at x_m - (e - e_prev), linearised). The fixed-contact reading (the paper's,
    // note 9, item 4) keeps the contact on the same material points and moves the apex by e
    // instead: a rigid translation of the roller's profile, 60x its elastic shift at b/a = 0.5.
    double u_at_material(const State &prev, int m, double e)
    {
      const int S = (static_cast<int>(prev.u.size()) - 1) / 2;
      return prev.u[m + S] - u_slope(prev, m) * (e - prev.e);
    }

    State coulomb_increment(const InfluenceTable &t, double f, double ratio, const State &prev,
                            std::vector<char> &stick, std::vector<double> &slip_sign, Config &cfg, unsigned &n_solves,
                            internal::ReusedFactorisation &solver)
    {
      const int S = static_cast<int>(t.elements_per_half_width());
      double uscale = 0;
      for (double v : prev.u)
        uscale = std::max(uscale, std::abs(v));
      const double du_tol = 1e-10 * std::max(uscale, 1e-300); // round-off of u~, as slip_against
      n_solves = 0;
      const unsigned max_solves = 8 * static_cast<unsigned>(S) + 16;
      // As in recede_to_coulomb, a stick node that slips turns its row into the slip row in
      // place and the solver extends its last row update by it (solve_row_replaced); a
      // re-stick assembles the system again. The first solve of an increment assembles in
      // full: the stick rows' slope terms (alpha e, from prev) change K's e column from
      // increment to increment, which the solver takes as its free column (one rank-one term
      // besides the changed rows; solve_or_extend). Moving Mindlin b/a = 1, S = 160: 0.44 s
      // with every solve a full one, 0.38 s with the row replacement, both 33 factorisations
      // against the fixed reading's 10 (2026-12-21); with the free column 10 factorisations
      // and 0.16-0.18 s, the fixed reading's 0.15-0.17 s (2026-12-22, error bars off).
      ConfigSystem sys;
      int          slipped_row = -1;
      for (;;)
        {
          cfg = Config{};
          cfg.load_ratio = ratio;
          cfg.node.resize(2 * S + 1);
          for (int m = -(S - 1); m <= S - 1; ++m)
            {
              NodeCondition &nc = cfg.node[m + S];
              if (stick[m + S])
                {
                  // u~_m = u_prev,m - slope (e - e_prev): u~_m + slope e = u_prev,m + slope e_prev.
                  nc.row = Row::stick_material;
                  nc.alpha = u_slope(prev, m);
                  nc.U = prev.u[m + S] + nc.alpha * prev.e;
                }
              else
                {
                  nc.row = Row::slip;
                  nc.slip_sign = slip_sign[m + S];
                }
            }
          double                r_norm = 0.0;
          const Eigen::VectorXd x      = solve_or_extend(t, cfg, f, sys, slipped_row, solver, r_norm);
          State                 s      = state_of(t, sys, x, r_norm, false); // u~ once no stick node slips
          slipped_row                  = -1;
          ++n_solves;
          int worst = 0, n_stick = 0;
          double excess = 0;
          for (int m = -(S - 1); m <= S - 1; ++m)
            if (stick[m + S])
              {
                ++n_stick;
                if (violates(s, m, f) && std::abs(s.Q[m + S]) - f * s.P[m + S] > excess)
                  {
                    excess = std::abs(s.Q[m + S]) - f * s.P[m + S];
                    worst = m;
                  }
              }
          if (excess > 0)
            {
              if (n_stick == 1)
                throw NoConvergence("Q/(fP) = " + std::to_string(ratio) + " leaves no stick node at S = " +
                                      std::to_string(S) + " (the stick zone is narrower than a node spacing: raise S)",
                                    n_solves, excess, 1, 2 * S - 2);
              stick[worst + S] = 0;
              slip_sign[worst + S] = s.Q[worst + S] >= 0 ? 1.0 : -1.0;
              slipped_row = sys.replace_with_slip_row(worst, slip_sign[worst + S], f);
            }
          else
            {
              fill_u(t, s); // the back-slip check's u~ (an O(S^2) sum, so not on the solves that slip a node)
              double against = 0;
              for (int m = -(S - 1); m <= S - 1; ++m)
                if (!stick[m + S])
                  {
                    const double back = -slip_sign[m + S] * (s.u[m + S] - u_at_material(prev, m, s.e));
                    if (back > du_tol && back > against)
                      {
                        against = back;
                        worst = m;
                      }
                  }
              if (!(against > 0))
                return s;
              stick[worst + S] = 1;
            }
          if (n_solves >= max_solves)
            throw NoConvergence("the stick/slip pattern at Q/(fP) = " + std::to_string(ratio) +
                                  " did not settle (a node switching back and forth)",
                                n_solves, excess, static_cast<unsigned>(n_stick),
                                static_cast<unsigned>(2 * S - 1 - n_stick));
        }
    }

    // Every stick run [m1, m2] of a pattern, left to right.
    std::vector<std::pair<int, int>> stick_runs(const std::vector<char> &stick, int S)
    {
      std::vector<std::pair<int, int>> runs;
      for (int m = -(S - 1); m <= S - 1; ++m)
        if (stick[m + S] && (m == -(S - 1) || !stick[m - 1 + S]))
          {
            int e = m;
            while (e + 1 <= S - 1 && stick[e + 1 + S])
              ++e;
            runs.emplace_back(m, e);
          }
      return runs;
    }

    // The longest stick run of a pattern (index m + S), as [m1, m2]; {1, 0} when none.
    std::pair<int, int> main_stick_run(const std::vector<char> &stick, int S)
    {
      std::pair<int, int> best{1, 0};
      for (const auto &r : stick_runs(stick, S))
        if (r.second - r.first > best.second - best.first)
          best = r;
      return best;
    }

    // The previous step's u~ at x~ (linear between its nodes); nullopt outside its contact.
    std::optional<double> previous_u(const State &prev, double x)
    {
      const int S = (static_cast<int>(prev.u.size()) - 1) / 2;
      const double r = x / prev.h;
      if (std::abs(r) > S)
        return std::nullopt;
      const int k = std::min(S - 1, static_cast<int>(std::floor(r)));
      const double t = r - k;
      return (1 - t) * prev.u[k + S] + t * prev.u[std::min(S, k + 1) + S];
    }

    // Slip nodes whose slip increment since the previous step opposes their traction
    // (q = s f p needs s du_rel >= 0). Tolerance: round-off of u~ (kernel-sized values).
    // moving: the fretting legs' moving contact (u_at_material); the march and Mindlin keep
    // the contact on its material points.
    std::vector<double> slip_against(const State &now, const State &prev, const Config &c, bool moving = false)
    {
      const int S = (static_cast<int>(now.u.size()) - 1) / 2;
      std::vector<double> x; // x/a of the offending nodes
      double scale = 0;
      for (double v : now.u)
        scale = std::max(scale, std::abs(v));
      for (int m = -(S - 1); m <= S - 1; ++m)
        {
          const NodeCondition &nc = c.node[m + S];
          if (nc.row != Row::slip)
            continue;
          const auto up = moving ? std::optional<double>(u_at_material(prev, m, now.e)) : previous_u(prev, m * now.h);
          if (!up)
            continue;
          const double du = now.u[m + S] - *up;
          if (nc.slip_sign * du < -1e-10 * scale)
            x.push_back(static_cast<double>(m) / S);
        }
      return x;
    }

    struct Normalised
    {
      double A, pH; // a/a_H and p_H/p*
      double aH_over_b;
    };
    Normalised normalise(const State &s)
    {
      const double load = s.load();
      if (!(load > 0.0))
        throw NoConvergence("non-positive load at b/a = " + std::to_string(s.B), 1, load);
      const double aHb = std::sqrt(2.0 * load);
      return {1.0 / (s.B * aHb), 2.0 * load / (M_PI * aHb), aHb};
    }

    StepRecord record(const State &s, double x1, double x2, double ratio, unsigned n_solves,
                      const std::vector<double> &against)
    {
      const int S = (static_cast<int>(s.P.size()) - 1) / 2;
      const Normalised nm = normalise(s);
      StepRecord r{};
      r.b_over_a = s.B;
      r.a_over_aH = nm.A;
      for (int m = -S; m <= S; ++m)
        {
          const double p = s.P[m + S] / nm.pH, q = s.Q[m + S] / nm.pH;
          r.pmax_over_pH = std::max(r.pmax_over_pH, p);
          r.qmax_over_pH = std::max(r.qmax_over_pH, std::abs(q));
          if (p > 0 && std::abs(q) / p > r.max_q_over_p)
            {
              r.max_q_over_p = std::abs(q) / p;
              r.x_of_max_q_over_p = static_cast<double>(m) / S;
            }
        }
      r.load_ratio = ratio;
      r.stick_start = x1;
      r.stick_end = x2;
      r.tangential_shift = s.delta / (nm.aH_over_b * nm.aH_over_b);
      r.n_solves = n_solves;
      r.n_slip_against_traction = static_cast<unsigned>(against.size());
      r.x_slip_against_traction = against;
      return r;
    }

    // ------------------------------------------------------------------ normal loading
    // One load step to b/a = B from the converged `prev`, with stick zone boundary c_prev
    // (x~) and history `hist`. Symmetric stick zone |m| <= M. Returns the accepted state,
    // the new boundary (x~) and its reporting position (x/a), and updates nothing.
    struct NormalStep
    {
      State  state;
      Config config;
      int    M = 0;
      bool   advancing = false;
      int    M0 = 0;        // nodes of this step's grid inside the previous boundary c_prev
      double c = 0;         // new stick boundary, x~ (history)
      double c_report = 0;  // stick zone half-width, x/a
      unsigned n_solves = 0;
    };

    // The largest k in [lo, hi) at which pred holds, for a pred that holds up to some k and
    // fails beyond it (pred(lo) is taken to hold and pred(hi) to fail; neither is evaluated):
    // from `start`, up in doubling strides to the first failure or down in doubling strides to
    // the first success, then bisection. Under that monotonicity any start finds the same k.
    template <class Pred>
    int last_holding(int lo, int hi, int start, Pred pred)
    {
      start = std::max(lo + 1, std::min(hi - 1, start));
      if (start > lo && start < hi)
        {
          if (pred(start))
            {
              lo = start;
              for (int stride = 1; lo < hi - 1; stride *= 2)
                {
                  const int M = std::min(hi - 1, lo + stride);
                  if (!pred(M))
                    {
                      hi = M;
                      break;
                    }
                  lo = M;
                }
            }
          else
            {
              hi = start;
              for (int stride = 1; hi > lo + 1; stride *= 2)
                {
                  const int M = std::max(lo + 1, hi - stride);
                  if (pred(M))
                    {
                      lo = M;
                      break;
                    }
                  hi = M;
                }
            }
        }
      while (hi - lo > 1)
        {
          const int M = lo + (hi - lo) / 2;
          (pred(M) ? lo : hi) = M;
        }
      return lo;
    }

    NormalStep normal_step(const InfluenceTable &t, const History &hist, double c_prev, double f, bool full_stick,
                           internal::ReusedFactorisation &solver, int advance_hint = 0,
                           const State *prev_state = nullptr)
    {
      const int S = static_cast<int>(t.elements_per_half_width());
      const double h = 1.0 / (S * t.b_over_a());
      auto make = [&](int M, bool advancing) {
        Config c;
        c.node.resize(2 * S + 1);
        const double xM = M * h;
        for (int m = -S; m <= S; ++m)
          {
            NodeCondition &nc = c.node[m + S];
            const int sgn = m > 0 ? 1 : -1;
            const double x = m * h, ax = std::abs(x);
            if (std::abs(m) <= M)
              {
                if (advancing && ax > c_prev * (1 + 1e-12))
                  {
                    // Newly stuck: U on (c_prev, x_M] is the history's extension to the
                    // unknown record U(x_M) (linear in it).
                    nc.row = (std::abs(m) == M && M < S) ? Row::stick_new_limit : Row::stick_new;
                    nc.side = sgn;
                    const auto [u0, alpha] = (sgn > 0 ? hist.pos : hist.neg).extension(ax, xM);
                    nc.alpha = alpha;
                    nc.U = u0;
                    nc.slip_sign = -sgn;
                  }
                else if (std::abs(m) < S)
                  {
                    nc.row = Row::stick_known;
                    nc.U = hist.eval(x);
                  }
              }
            else if (std::abs(m) < S)
              {
                nc.row = Row::slip;
                nc.slip_sign = -sgn; // Q = 0: the strip is pulled towards the centre (note 8)
              }
          }
        return c;
      };
      auto valid = [&](const State &s, int M) {
        for (int m = -M; m <= M; ++m)
          if (std::abs(m) < S && violates(s, m, f))
            return false;
        return true;
      };

      NormalStep best;
      int M0 = 0;
      while (M0 < S && (M0 + 1) * h <= c_prev * (1 + 1e-12))
        ++M0;
      if (full_stick)
        {
          best.config = make(S, true);
          best.state = solve_symmetric_config(t, best.config, f, solver);
          best.M = S;
          best.M0 = M0;
          best.advancing = true;
          best.n_solves = 1;
        }
      else
        {
          // Every step after the first: the advance a Coulomb increment asks for (below).
          // The first step (no previous state) takes the stable reading of note 8, the
          // largest stick zone with no stick node above f p. A stick zone that holds also
          // holds when smaller, so the largest valid advance is found by a search from a
          // predicted advance `advance_hint` (nodes of this step's grid beyond the frozen zone
          // M0; see solve_history for the prediction): that advance, then up or down in
          // doubling strides to the first change of validity, then bisection. Only when no
          // advance holds is the static zone solved, and receded from if it fails.
          unsigned n_solves = 0;
          std::map<int, std::pair<bool, NormalStep>> advanced; // trials by M
          auto advance_to = [&](int M) {
            auto it = advanced.find(M);
            if (it == advanced.end())
              {
                Config c = make(M, true);
                State s = solve_symmetric_config(t, c, f, solver);
                ++n_solves;
                const bool ok = valid(s, M);
                it = advanced.emplace(M, std::make_pair(ok, NormalStep{s, c, M, true, M0, 0, 0, 0})).first;
              }
            return it->second.first;
          };
          bool found = false;
          std::optional<std::pair<Config, State>> static_zone; // M0's zone, once solved
          auto solve_static_zone = [&]() -> const std::pair<Config, State> & {
            if (!static_zone)
              {
                Config c = make(M0, false);
                State  s = solve_symmetric_config(t, c, f, solver);
                ++n_solves;
                static_zone.emplace(std::move(c), std::move(s));
              }
            return *static_zone;
          };
          if (prev_state && M0 < S)
            {
              // The advance a Coulomb increment asks for (note 8, step 5), not the largest
              // zone the bound allows: a node that slipped in the last step sticks only when
              // its slip would now oppose its traction, and a node entering the contact next to
              // the zone sticks from its first contact. The largest valid zone re-stuck
              // slipping nodes at the limit behind a receding boundary (a band of nodes with
              // margins 1e-5 to 1e-3 f p_H), whose width and phase set the reported boundary:
              // frictional b/a_H = 0.92 gave c/a 0.5500, 0.5380, 0.5438, 0.5376, 0.5421 at
              // S = 40-640; with this rule 0.5306, 0.5380, 0.5375, 0.5376, 0.5375 (measured
              // 2026-12-22 at the automatic step, S = 640 at 0.01). Search: the static zone;
              // if it wants more, the smallest consistent advance (consistency grows with the
              // advance) from the predicted one (last_holding); then the largest valid zone up
              // to it; the static zone, receded from while it fails, when none.
              auto wants_more = [&](const State &s, const Config &c, int M) {
                if (M + 1 == S || !previous_u(*prev_state, (M + 1) * h))
                  return true; // node M + 1 enters the contact next to the zone (or is the edge)
                for (double x : slip_against(s, *prev_state, c))
                  if (std::abs(x) * S > M + 0.5)
                    return true;
                return false;
              };
              const auto &[c0, s0] = solve_static_zone();
              int target = M0;
              if (wants_more(s0, c0, M0))
                {
                  auto wants_at = [&](int M) {
                    advance_to(M);
                    const NormalStep &tr = advanced.at(M).second;
                    return wants_more(tr.state, tr.config, M);
                  };
                  // The last advance that still wants more (M0 does; S, with nothing left to
                  // slip, does not), plus one.
                  target = 1 + last_holding(M0, S, M0 + std::max(1, advance_hint), wants_at);
                }
              // The largest valid advance in (M0, target] (validity shrinks with the advance).
              if (target > M0)
                {
                  const int lo = last_holding(M0, target + 1, target, advance_to);
                  if (lo > M0)
                    {
                      best = advanced.at(lo).second;
                      found = true;
                    }
                }
            }
          else if (M0 < S)
            {
              // Largest valid advance in (M0, S], searched from the predicted one (M0 itself:
              // no advance holds).
              const int lo = last_holding(M0, S + 1, M0 + std::max(1, advance_hint), advance_to);
              if (lo > M0)
                {
                  best = advanced.at(lo).second;
                  found = true;
                }
            }
          if (!found)
            {
              // The static zone (solved already by the consistent search), receded from while
              // it fails.
              const auto &[c0, s0] = solve_static_zone();
              found = valid(s0, M0);
              best = {s0, c0, M0, false, M0, 0, 0, 0};
              for (int M = M0 - 1; M >= 0 && !found; --M)
                {
                  Config c = make(M, false);
                  State s = solve_symmetric_config(t, c, f, solver);
                  ++n_solves;
                  best = {s, c, M, false, M0, 0, 0, 0};
                  found = valid(s, M);
                }
            }
          if (!valid(best.state, best.M))
            throw NoConvergence("no stick zone satisfies the Coulomb bound at b/a = " + std::to_string(t.b_over_a()),
                                n_solves, 0.0, 1, 2 * S - 2);
          best.n_solves = n_solves;
        }
      if (best.advancing)
        {
          best.c = best.M * h;
          best.c_report = static_cast<double>(best.M) / S;
        }
      else
        {
          // Static or receding: the frozen zone ends at c_prev (static) or at the last stick
          // node (receding); the reported boundary is half-way to the first slip node.
          best.c = (best.M == M0) ? c_prev : best.M * h;
          best.c_report = std::min(1.0, (best.M + 0.5) / S);
        }
      return best;
    }

    void append_to_history(History &hist, const NormalStep &st)
    {
      if (st.advancing)
        {
          hist.pos.append(st.c, st.state.U_pos);
          hist.neg.append(st.c, st.state.U_neg);
        }
      else
        {
          hist.pos.truncate(st.c);
          hist.neg.truncate(st.c);
        }
    }

    std::vector<NodeState> node_states(const Config &c)
    {
      std::vector<NodeState> v;
      for (const auto &nc : c.node)
        v.push_back(nc.row == Row::slip || nc.row == Row::none ? NodeState::slip : NodeState::stick);
      return v;
    }

    void observe(const Problem &p, const State &s, const Config &c, double ratio)
    {
      if (!p.step_observer)
        return;
      const int S = (static_cast<int>(s.P.size()) - 1) / 2;
      StepView v;
      v.b_over_a = s.B;
      v.load_ratio = ratio;
      for (int m = -S; m <= S; ++m)
        v.x_over_b.push_back(m * s.h);
      v.p = s.P;
      v.q = s.Q;
      v.u_rel = s.u;
      v.state = node_states(c);
      const bool edge_stick = c.node.front().row == Row::stick_new;
      v.state.front() = v.state.back() = edge_stick ? NodeState::stick : NodeState::slip;
      p.step_observer(v);
    }

    Solution make_solution(const Problem &p, const State &s, const Config &c, unsigned n_unknowns)
    {
      const int S = (static_cast<int>(s.P.size()) - 1) / 2;
      const Normalised nm = normalise(s);
      Solution sol;
      sol.regime = p.regime;
      sol.elements_per_half_width = S;
      sol.b_over_a = s.B;
      sol.a_over_aH = nm.A;
      sol.e_over_a = s.e * s.B; // e~ = e/b
      sol.approach_constant = s.Dp / (nm.aH_over_b * nm.aH_over_b);
      std::vector<double> u;
      for (int m = -S; m <= S; ++m)
        {
          sol.x_over_a.push_back(static_cast<double>(m) / S);
          sol.p_over_pH.push_back(s.P[m + S] / nm.pH);
          sol.q_over_pH.push_back(s.Q[m + S] / nm.pH);
          u.push_back(s.u[m + S] / (nm.aH_over_b * nm.aH_over_b));
        }
      sol.state = node_states(c);
      // Edge nodes: stick in full stick, slip otherwise (p = q = 0 there).
      const bool edge_stick = c.node.front().row == Row::stick_new;
      sol.state.front() = sol.state.back() = edge_stick ? NodeState::stick : NodeState::slip;
      sol.n_unknowns = n_unknowns;
      sol.extra_columns.emplace_back("u_rel_2R_over_aH2", u);
      return sol;
    }

    unsigned count_unknowns(const Config &c, int S)
    {
      bool up = false, un = false;
      for (const auto &nc : c.node)
        if (nc.row == Row::stick_new || nc.row == Row::stick_new_limit)
          (nc.side > 0 ? up : un) = true;
      return 4 * S + 1 + up + un;
    }

    // The geometric march in a from b/a = B0 down to B1, through every waypoint in between:
    // each segment in steps of equal ratio, none larger than 1 + step.
    std::vector<double> march(double B0, double B1, double step, std::vector<double> waypoints)
    {
      waypoints.push_back(B1);
      std::sort(waypoints.rbegin(), waypoints.rend());
      std::vector<double> Bs = {B0};
      for (double W : waypoints)
        {
          if (!(W < Bs.back() && W >= B1))
            continue;
          const double from = Bs.back();
          const double n_real = std::ceil(std::log(from / W) / std::log1p(step) - 1e-9);
          if (!(n_real <= 1e6))
            throw InvalidArgument("b over a step = " + std::to_string(step) + ": the march from b/a = " +
                                  std::to_string(from) + " to " + std::to_string(W) + " would take " +
                                  std::to_string(n_real) + " steps (at most 1e6)");
          const int n = std::max(1, static_cast<int>(n_real));
          for (int k = 1; k <= n; ++k)
            Bs.push_back(from * std::pow(W / from, static_cast<double>(k) / n));
          Bs.back() = W;
        }
      return Bs;
    }
    // ------------------------------------------------------------------ fretting
    // Sub-node stick boundary on the side of the slip (or edge) node `out` of the stick run
    // [m1, m2]: the margin m = f p - |q| of a stick node vanishes like sqrt(distance) at a
    // smooth stick/slip transition (Cattaneo), so m^2 is linear there; its zero, from the last
    // two stick nodes with a positive margin, clamped between the last stick node and `out`.
    // The rule of compare::stick_zones_between_nodes (issue 11), applied at every step so that
    // a reverse-slip zone is located from zero width on (an edge node, p = q = 0, counts as
    // the slip side: the reverse-slip zone starts at the contact edge).
    double sub_node_boundary(const State &s, int m1, int m2, bool right, double f)
    {
      const int S = (static_cast<int>(s.P.size()) - 1) / 2;
      double pmax = 0;
      for (double v : s.P)
        pmax = std::max(pmax, v);
      const double tiny = 1e-9 * f * std::max(pmax, 1e-300);
      auto margin = [&](int m) { return std::max(0.0, f * s.P[m + S] - std::abs(s.Q[m + S])); };
      const int out = right ? m2 + 1 : m1 - 1;
      const double fallback = std::max(-1.0, std::min(1.0, (right ? m2 + 0.5 : m1 - 0.5) / S));
      // The end node and its inner neighbour only: an end node held exactly at the Coulomb
      // limit (a node that re-stuck at the limit, as at the turning points of a cycle in a
      // thin strip) is where the zone ends; scanning further in for positive margins would
      // report a boundary deep inside the stick zone (b/a = 1: 0.17 a for a zone to 0.60 a).
      const int k0 = right ? m2 : m1, k1 = right ? m2 - 1 : m1 + 1;
      if (!(margin(k0) > tiny))
        return static_cast<double>(k0) / S;
      if (m1 == m2 || !(margin(k1) > tiny))
        return fallback;
      const std::vector<int> pos = {k0, k1};
      const double g0 = margin(pos[0]) * margin(pos[0]), g1 = margin(pos[1]) * margin(pos[1]);
      const double d = g1 - g0;
      if (!(d > 0))
        return fallback;
      const double x0 = static_cast<double>(pos[0]) / S, x1 = static_cast<double>(pos[1]) / S;
      const double c = x0 + g0 * (x0 - x1) / d;
      const double xo = static_cast<double>(out) / S;
      return std::min(std::max(x0, xo), std::max(std::min(x0, xo), c));
    }

    // Stored elastic energy of a state, (h/2) sum (P w_el - Q u_el), in p* b^3/(2R): the
    // work-conjugate pairs of note 2.3 are (p, w_rel) and (q, -u_rel) (the roller carries -q),
    // and w_el = D' + 2 x e - x^2 is the normal row, u_el = u + delta the tangential one. The
    // kernels' absorbed constants shift it by terms the trapezoidal work shifts alike.
    double stored_energy(const State &s)
    {
      const int S = (static_cast<int>(s.P.size()) - 1) / 2;
      double E = 0;
      for (int m = -S; m <= S; ++m)
        {
          const double x = m * s.h;
          E += s.P[m + S] * (s.Dp + 2 * x * s.e - x * x) - s.Q[m + S] * (s.u[m + S] + s.delta);
        }
      return 0.5 * s.h * E;
    }

    // Fretting: the Mindlin loading of note 9 to Q* = r f P, then Q* -> -Q* -> Q* n times, a
    // fixed (as in note 9, item 4). The general Coulomb history: every stick node keeps the
    // slip u~ it had when it last stuck (the row u~_m = U_m with the shift delta an unknown,
    // note 1: u_rel = U + delta_t), a slip node carries q = s f p with s the direction of its
    // slip. At a reversal of dQ every node re-sticks at once with U_m = its u~ at the turning
    // point (a slipping node's q = s f p and its slip rate would have opposite signs at the
    // first reverse increment: the depleted-zone argument of note 9, item 2, for the whole
    // contact); on the new branch the stick zone recedes from its ends one node at a time, as
    // in mindlin, each departing node slipping with the sign of its stick traction (the sign
    // of dQ): the reverse-slip zones grow from the edges with q = s f p, s = sign dQ. The
    // stick zone only recedes within a branch (monotone Q), so this is the whole history.
    Solution solve_fretting(const Problem &p, const NormalStep &last, double B0, std::vector<StepRecord> steps,
                            double size_residual)
    {
      const unsigned S = p.elements_per_half_width;
      const int Si = static_cast<int>(S);
      const double f = p.friction_coefficient;
      const double r = p.tangential_load_ratio;
      const InfluenceTable t(S, last.state.B, p.quadrature);
      internal::ReusedFactorisation solver; // the same table throughout: systems differ in rows
      const State pre = last.state;
      const double L0 = pre.load();
      // W/(4 f^2 L^2) is W pi mu/(4 (1-nu) f^2 P^2) for W in p* b^3/(2R) and L = P/(p* b).
      // With L0 here; rescaled at the end to the load the cycles run at (below).
      const double wscale = 1.0 / (4.0 * f * f * L0 * L0);
      // The first leg starts as the Mindlin loading does (note 9): the stick zone and the
      // right-hand slip zone, whose inward slip Q > 0 opposes, stuck; the left one slipping.
      std::vector<char> stick(2 * S + 1, 0);
      for (int m = -last.M; m <= Si - 1; ++m)
        stick[m + S] = 1;
      std::vector<double> slip_sign(2 * S + 1, 1.0);
      struct Leg
      {
        double from, to;
        int    cycle;
      };
      const std::size_t n_indentation_steps = steps.size();
      std::vector<Leg> legs = {{0.0, r, 0}};
      for (unsigned k = 1; k <= p.n_cycles; ++k)
        {
          legs.push_back({r, -r, static_cast<int>(k)});
          legs.push_back({-r, r, static_cast<int>(k)});
        }
      std::vector<double> W_slip(p.n_cycles, 0.0), W_loop(p.n_cycles, 0.0), W_normal(p.n_cycles, 0.0);
      double max_residual = 0, max_coulomb_excess = -1e300, load_min = L0, load_max = L0;
      unsigned against_total = 0;
      State s = pre, s_prev = pre;
      Config cfg;
      // Every stick zone of the pattern, [start, end] pairs in x/a with sub-node boundaries:
      // at the turning points of a thin strip an interior slip zone leaves a stick island.
      std::vector<double> zones_plus, zones_minus;
      auto all_zones = [&](const State &st) {
        std::vector<double> z;
        for (const auto &[m1, m2] : stick_runs(stick, Si))
          {
            z.push_back(sub_node_boundary(st, m1, m2, false, f));
            z.push_back(sub_node_boundary(st, m1, m2, true, f));
          }
        return z;
      };
      std::vector<double> u_plus, u_minus, u_minus_prev_plus; // u~ at the last turning points
      std::pair<double, double> zone_plus{-1, 1}, zone_minus{-1, 1};
      State at_minus = pre;
      for (std::size_t l = 0; l < legs.size(); ++l)
        {
          const Leg &leg = legs[l];
          const int dir = leg.to > leg.from ? 1 : -1;
          if (l > 0)
            {
              // Reversal: the whole contact re-sticks at the turning point.
              for (int m = -(Si - 1); m <= Si - 1; ++m)
                stick[m + S] = 1;
            }
          const int n_inc =
            std::max(1, static_cast<int>(std::ceil(std::abs(leg.to - leg.from) / p.load_ratio_step - 1e-9)));
          for (int k = 1; k <= n_inc; ++k)
            {
              const double ratio = leg.from + (leg.to - leg.from) * k / n_inc;
              unsigned n_solves = 0;
              s = coulomb_increment(t, f, ratio, s_prev, stick, slip_sign, cfg, n_solves, solver);
              // Energy of the step (trapezoidal in the load parameter): dissipation D = h sum
              // q du~ (the work of the shear tractions on the slip increments; zero at stick
              // nodes, whose u~ is fixed), the normal work h sum p dw_el, the tangential work
              // of the load -Q d(delta) (the roller's rigid shift is -delta_t, note 1), and
              // their balance with the stored energy: exact for a reciprocal (symmetric)
              // flexibility, so its residual checks the signs and conjugate pairs used here.
              double D = 0, N = 0, Qt = 0, Qtp = 0;
              for (int m = -Si; m <= Si; ++m)
                {
                  const std::size_t i = static_cast<std::size_t>(m + Si);
                  if (std::abs(m) < Si)
                    D += 0.5 * (s.Q[i] + s_prev.Q[i]) * (s.u[i] - u_at_material(s_prev, m, s.e));
                  // The contact moves over the material (u_at_material): the roller's rigid
                  // approach at a material point is D' = D + e^2 (w = D' - (x - e)^2), and
                  // the apex does no work.
                  N += 0.5 * (s.P[i] + s_prev.P[i]) * ((s.Dp + s.e * s.e) - (s_prev.Dp + s_prev.e * s_prev.e));
                  Qt += s.Q[i];
                  Qtp += s_prev.Q[i];
                  if (s.P[i] > 0)
                    max_coulomb_excess = std::max(max_coulomb_excess, (std::abs(s.Q[i]) - f * s.P[i]));
                }
              D *= s.h;
              N *= s.h;
              const double T = -0.5 * s.h * (Qt + Qtp) * (s.delta - s_prev.delta);
              const double residual = std::abs(N + T - (stored_energy(s) - stored_energy(s_prev)) - D);
              const std::vector<double> against = slip_against(s, s_prev, cfg, true);
              against_total += static_cast<unsigned>(against.size());
              const auto [m1, m2] = main_stick_run(stick, Si);
              const double x1 = sub_node_boundary(s, m1, m2, false, f);
              const double x2 = sub_node_boundary(s, m1, m2, true, f);
              StepRecord rec = record(s, x1, x2, ratio, n_solves, against);
              rec.slip_direction = dir;
              rec.cycle = leg.cycle;
              rec.stick_zones = all_zones(s);
              rec.dissipation = D * wscale;
              rec.loop_work = T * wscale;
              rec.balance_residual = residual * wscale;
              steps.push_back(rec);
              if (leg.cycle > 0)
                {
                  W_slip[leg.cycle - 1] += D * wscale;
                  W_loop[leg.cycle - 1] += T * wscale;
                  W_normal[leg.cycle - 1] += N * wscale;
                  max_residual = std::max(max_residual, residual * wscale);
                }
              load_min = std::min(load_min, s.load());
              load_max = std::max(load_max, s.load());
              s_prev = s;
              observe(p, s, cfg, ratio);
            }
          if (dir > 0)
            {
              zone_plus = {steps.back().stick_start, steps.back().stick_end};
              zones_plus = all_zones(s);
              u_minus_prev_plus = u_plus;
              u_plus = s.u;
            }
          else
            {
              zone_minus = {steps.back().stick_start, steps.back().stick_end};
              zones_minus = all_zones(s);
              u_minus = s.u;
            }
        }
      // Normalise by the load the cycles run at. At fixed a, P changes while Q is first raised
      // (b/a = 0.5: -2.4 %; the strip's normal-tangential coupling) and then stays within
      // 2e-5 over the cycles, with Q* = r f P of that load; W* = W pi mu/(4 (1-nu) f^2 P^2)
      // is the energy of that cycle at that P. (By L0, the load at Q = 0, it read 5 % low at
      // b/a = 0.5; the FEM holds P, which the front end sets to this final load.)
      const double renorm = (L0 / s.load()) * (L0 / s.load());
      for (std::size_t i = n_indentation_steps; i < steps.size(); ++i)
        {
          steps[i].dissipation *= renorm;
          steps[i].loop_work *= renorm;
          steps[i].balance_residual *= renorm;
        }
      for (auto *v : {&W_slip, &W_loop, &W_normal})
        for (double &w : *v)
          w *= renorm;
      max_residual *= renorm;
      Solution out = make_solution(p, s, cfg, 4 * S + 1);
      out.steps = std::move(steps);
      out.size_residual = size_residual;
      out.stick_zones = {zone_plus};
      const Normalised nm = normalise(s);
      const double uscale = 1.0 / (nm.aH_over_b * nm.aH_over_b);
      std::vector<double> to_plus, to_minus;
      for (std::size_t i = 0; i < s.u.size(); ++i)
        {
          to_plus.push_back((u_plus[i] - u_minus[i]) * uscale);
          to_minus.push_back((u_minus[i] - u_minus_prev_plus[i]) * uscale);
        }
      // Slip over the last half cycles: from -Q* to +Q* and from the +Q* before it to -Q*.
      out.extra_columns.emplace_back("slip_to_plus_Q_2R_over_aH2", to_plus);
      out.extra_columns.emplace_back("slip_to_minus_Q_2R_over_aH2", to_minus);
      out.extra_lists.emplace_back("energy_per_cycle_by_cycle", W_slip);
      out.extra_lists.emplace_back("energy_per_cycle_loop_by_cycle", W_loop);
      out.extra_lists.emplace_back("normal_work_per_cycle_by_cycle", W_normal);
      out.extra_lists.emplace_back("stick_zones_at_plus_Q", zones_plus);
      out.extra_lists.emplace_back("stick_zones_at_minus_Q", zones_minus);
      double sumP = 0, sumQ = 0;
      for (double v : s.P)
        sumP += v;
      for (double v : s.Q)
        sumQ += v;
      out.extra_numbers = {
        {"n_load_steps", static_cast<double>(out.steps.size())},
        {"march_start_b_over_a", B0},
        {"tangential_load_ratio", r},
        {"n_cycles", static_cast<double>(p.n_cycles)},
        {"energy_per_cycle_normalised", W_slip.back()},
        {"energy_per_cycle_loop_normalised", W_loop.back()},
        {"energy_balance_residual_max_normalised", max_residual},
        {"coulomb_excess_max_over_pH", max_coulomb_excess / nm.pH},
        {"n_slip_against_traction_total", static_cast<double>(against_total)},
        {"stick_at_plus_Q_start", zone_plus.first},
        {"stick_at_plus_Q_end", zone_plus.second},
        {"stick_at_minus_Q_start", zone_minus.first},
        {"stick_at_minus_Q_end", zone_minus.second},
        {"n_stick_zones_at_plus_Q", static_cast<double>(zones_plus.size() / 2)},
        {"n_stick_zones_at_minus_Q", static_cast<double>(zones_minus.size() / 2)},
        {"tangential_equilibrium_residual", std::abs(sumQ - r * f * sumP) / std::max(1e-300, f * sumP)},
        {"load_change_during_Q", sumP * s.h / L0 - 1.0},
        {"load_range_during_Q", (load_max - load_min) / L0},
        {"tangential_shift_2R_over_aH2", s.delta * uscale},
        {"friction_coefficient", f}};
      return out;
    }
  } // namespace

  Solution solve_history(const Problem &p)
  {
    const unsigned S = p.elements_per_half_width;
    const bool full_stick = p.regime == Regime::adhesive;
    const double f = full_stick ? 0.0 : p.friction_coefficient;
    if (!full_stick && !(f > 0.0))
      throw InvalidArgument("friction coefficient = " + std::to_string(f) + ": must be > 0 for regime " +
                            to_string(p.regime));
    if (!(p.b_over_a_step > 0.0 && p.b_over_a_step <= 0.2))
      throw InvalidArgument("b over a step = " + std::to_string(p.b_over_a_step) + ": must satisfy 0 < step <= 0.2");
    if (p.regime == Regime::mindlin && !(p.tangential_load_ratio >= 0.0 && p.tangential_load_ratio < 1.0))
      throw InvalidArgument("tangential load ratio = " + std::to_string(p.tangential_load_ratio) +
                            ": Q/(fP) >= 1 is gross sliding; a Mindlin problem needs 0 <= Q/(fP) < 1");
    if (p.regime == Regime::fretting && !(p.tangential_load_ratio > 0.0 && p.tangential_load_ratio < 1.0))
      throw InvalidArgument("tangential load ratio = " + std::to_string(p.tangential_load_ratio) +
                            ": fretting needs 0 < Q*/(fP) < 1 (0: no cycle; 1 or more: gross sliding)");
    if (p.regime == Regime::fretting && !(p.n_cycles >= 1 && p.n_cycles <= 1000))
      throw InvalidArgument("cycles = " + std::to_string(p.n_cycles) + ": must satisfy 1 <= cycles <= 1000");
    if ((p.regime == Regime::mindlin || p.regime == Regime::fretting) &&
        !(p.load_ratio_step > 0.0 && p.load_ratio_step <= 0.5))
      throw InvalidArgument("load ratio step = " + std::to_string(p.load_ratio_step) +
                            ": must satisfy 0 < step <= 0.5");

    // Target: b/a directly, or the b/a at which the load reaches b/a_H (found by bisection
    // on the last step, each trial restarted from the previous converged step).
    const bool by_load = p.size.kind == ContactSize::Kind::b_over_hertz_half_width;
    const double load_target = by_load ? 1.0 / (2.0 * p.size.value * p.size.value) : 0.0;
    // For a prescribed load, b/a ends in [b/a_H, sqrt(2) b/a_H] (+ the O(1/S) bias): march to
    // 0.95 b/a_H and stop at the load.
    const double B_end = by_load ? 0.95 * p.size.value : p.size.value;
    // The march goes down in b/a from a start where the contact is Hertzian. A target at or
    // above the configured start (the thick limit, b/a = 20 .. 1e6) moves the start above
    // the target by itself: at 1.5 x the target the contact is as Hertzian as at the target.
    const double B0 = std::max(p.initial_b_over_a, 1.5 * B_end);

    History hist;
    internal::ReusedFactorisation solver; // one for the whole run: nearby systems (see its header)
    double c = 0.0; // stick boundary, x~
    std::optional<State> prev;
    NormalStep last;
    // Search hint (normal_step): the advance d = M - M0 (nodes of a step's own grid beyond
    // its frozen zone; <= 0 when the zone stayed or receded) two steps back. Not M - M_prev:
    // the grid widens by the step (h = 1/(S b/a)) while c_prev stays, so a boundary fixed in
    // x~ loses about M x step nodes of index per step (1.6 at M = 160), and counting from
    // M_prev started the search short and cost a second solve on every step. Two steps back,
    // not one: once the edges slip the boundary alternates between advancing (d = 1..3) and
    // receding (d = -1) from step to step (measured on the Mindlin and frictional scenes,
    // S = 20..160). The first step starts from full stick (d = S).
    int advance_two_back = static_cast<int>(S), advance_last = static_cast<int>(S);
    Solution sol;
    const std::vector<double> Bs = march(B0, B_end, p.b_over_a_step, p.waypoints);
    auto take_step = [&](double B) {
      const InfluenceTable t(S, B, p.quadrature);
      NormalStep st = normal_step(t, hist, c, f, full_stick, solver, advance_two_back, prev ? &*prev : nullptr);
      const std::vector<double> against = prev ? slip_against(st.state, *prev, st.config) : std::vector<double>();
      return std::make_pair(st, against);
    };
    auto accept = [&](const NormalStep &st, const std::vector<double> &against) {
      append_to_history(hist, st);
      c = st.c;
      prev = st.state;
      advance_two_back = advance_last;
      advance_last = st.M - st.M0;
      last = st;
      sol.steps.push_back(record(st.state, -st.c_report, st.c_report, 0.0, st.n_solves, against));
      observe(p, st.state, st.config, 0.0);
    };
    for (double B : Bs)
      {
        auto [st, against] = take_step(B);
        if (by_load && st.state.load() > load_target && prev)
          {
            // Bracket [B_prev, B]: the load is increasing as B falls. False position on
            // y = ln(load/target) against ln B, Illinois-modified (an end kept twice has its y
            // halved, so neither end stagnates), bisection where the step would leave the
            // bracket. The load is smooth in B between partition changes: 4 trials to 1e-12
            // where bisection took 34-35 (each trial a step's solve; measured 2026-12-17 on
            // Mindlin b/a = 1, S = 5-320).
            double lo = prev->B, hi = B; // load(lo) < target < load(hi)
            double y_lo = std::log(prev->load() / load_target), y_hi = std::log(st.state.load() / load_target);
            int    kept = 0; // +1: hi was replaced last, -1: lo was
            for (int it = 0; it < 60 && std::abs(st.state.load() / load_target - 1) > 1e-12; ++it)
              {
                const double x_lo = std::log(lo), x_hi = std::log(hi);
                double       x    = x_hi - y_hi * (x_hi - x_lo) / (y_hi - y_lo);
                if (!(x > std::min(x_lo, x_hi) && x < std::max(x_lo, x_hi))) // lo > hi: B falls as the load grows
                  x = 0.5 * (x_lo + x_hi);
                const double mid = std::exp(x);
                auto trial = take_step(mid);
                st = trial.first;
                against = trial.second;
                const double y = std::log(st.state.load() / load_target);
                if (y > 0)
                  {
                    hi   = mid;
                    y_hi = y;
                    if (kept == +1)
                      y_lo *= 0.5;
                    kept = +1;
                  }
                else
                  {
                    lo   = mid;
                    y_lo = y;
                    if (kept == -1)
                      y_hi *= 0.5;
                    kept = -1;
                  }
              }
            sol.size_residual = std::abs(st.state.load() / load_target - 1);
            accept(st, against);
            break;
          }
        accept(st, against);
      }
    if (by_load && !(std::abs(last.state.load() / load_target - 1) <= 1e-9))
      throw NoConvergence("the load history did not reach the prescribed normal load", sol.steps.size(),
                          std::abs(last.state.load() / load_target - 1));

    if (p.regime == Regime::fretting)
      return solve_fretting(p, last, B0, std::move(sol.steps), sol.size_residual);
    if (p.regime != Regime::mindlin)
      {
        Solution out = make_solution(p, last.state, last.config, count_unknowns(last.config, S));
        out.steps = std::move(sol.steps);
        out.size_residual = sol.size_residual;
        out.stick_zones = {{-last.c_report, last.c_report}};
        unsigned against = 0;
        for (const auto &r : out.steps)
          against += r.n_slip_against_traction;
        out.extra_numbers = {{"n_load_steps", static_cast<double>(out.steps.size())},
                             {"march_start_b_over_a", B0},
                             {"n_slip_against_traction_total", static_cast<double>(against)},
                             {"max_q_over_p_x_over_a", out.steps.back().x_of_max_q_over_p},
                             {"friction_coefficient", f},
                             {"n_linear_solves", static_cast<double>(solver.n_solves())},
                             {"n_factorisations", static_cast<double>(solver.n_factorisations())}};
        return out;
      }

    // ------------------------------------------------------------------ Mindlin (note 9)
    // Nodes fixed at the final a. Before Q: stick |m| <= M, q = +f p on the left slip zone,
    // -f p on the right. The first dQ > 0 re-sticks the right slip zone (depleted), so the
    // stick zone starts as [-M, S-1]; U_m0 = the pre-Q u~ at every node; stick: u~ = U_m0 +
    // delta (delta an unknown, with sum Q = r f sum P). Then Q/(fP) is raised in increments;
    // at each, stick nodes above f p make the end of the stick zone nearest to the largest
    // violation slip, one node at a time (the stick zone only recedes).
    const InfluenceTable t(S, last.state.B, p.quadrature);
    const int Si = static_cast<int>(S);
    const State pre = last.state;
    const int M = last.M;
    int m1 = -M, m2 = Si - 1;
    std::vector<double> slip_sign(2 * S + 1, 1.0);
    const double r_target = p.tangential_load_ratio;
    const int n_inc = std::max(1, static_cast<int>(std::ceil(r_target / p.load_ratio_step - 1e-9)));
    State s = pre;
    // MindlinContact::moving: the contact moves over the material as e changes (the fretting
    // legs' u_at_material, and the FEM's node pairs, fixed in the mesh): the general Coulomb
    // increment from the pre-Q state, stick [-M, S-1] as above, slip nodes that would slip
    // back re-stuck. fixed (the paper's reading): stick rows u~ = U_m0 + delta on the same
    // material points, the stick zone receding from its ends.
    const bool moving = p.mindlin_contact == MindlinContact::moving;
    std::vector<char> stick(2 * S + 1, 0);
    for (int m = -M; m <= Si - 1; ++m)
      stick[m + S] = 1;
    // (coulomb_increment builds its own; this one is the final state's at Q = 0.)
    Config cfg = tangential_config(Si, m1, m2, pre.u, slip_sign, 0.0);
    double sumP0 = 0;
    for (double v : pre.P)
      sumP0 += v;
    auto report_zone = [&](double &x1, double &x2) {
      if (moving)
        {
          // The main stick run, its ends located between nodes (as the fretting legs').
          const auto [k1, k2] = main_stick_run(stick, Si);
          x1 = sub_node_boundary(s, k1, k2, false, f);
          x2 = sub_node_boundary(s, k1, k2, true, f);
          return;
        }
      x1 = std::max(-1.0, (m1 - 0.5) / S);
      x2 = std::min(1.0, (m2 + 0.5) / S);
    };
    State s_prev = pre;
    for (int k = 1; k <= n_inc && r_target > 0.0; ++k)
      {
        const double ratio = r_target * k / n_inc;
        unsigned n_solves = 0;
        s = moving ? coulomb_increment(t, f, ratio, s_prev, stick, slip_sign, cfg, n_solves, solver)
                   : recede_to_coulomb(t, f, ratio, pre.u, m1, m2, slip_sign, cfg, n_solves, solver);
        double x1, x2;
        report_zone(x1, x2);
        sol.steps.push_back(record(s, x1, x2, ratio, n_solves, slip_against(s, s_prev, cfg, moving)));
        s_prev = s;
        observe(p, s, cfg, ratio);
      }
    Solution out = make_solution(p, s, cfg, 4 * S + 1);
    out.steps = std::move(sol.steps);
    double x1 = -last.c_report, x2 = last.c_report;
    if (r_target > 0.0)
      report_zone(x1, x2);
    out.stick_zones = {{x1, x2}};
    double sumP = 0, sumQ = 0;
    for (double v : s.P)
      sumP += v;
    for (double v : s.Q)
      sumQ += v;
    const Normalised nm = normalise(s);
    out.extra_numbers = {{"n_load_steps", static_cast<double>(out.steps.size())},
                         {"march_start_b_over_a", B0},
                         {"tangential_load_ratio", r_target},
                         {"tangential_equilibrium_residual", std::abs(sumQ - r_target * f * sumP) / std::max(1e-300, f * sumP)},
                         {"load_change_during_Q", sumP / sumP0 - 1.0},
                         {"tangential_shift_2R_over_aH2", s.delta / (nm.aH_over_b * nm.aH_over_b)},
                         {"friction_coefficient", f},
                         {"n_linear_solves", static_cast<double>(solver.n_solves())},
                         {"n_factorisations", static_cast<double>(solver.n_factorisations())}};
    return out;
  }
} // namespace stripcheck::bem
