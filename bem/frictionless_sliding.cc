// Frictionless indentation and steady sliding (note sections 5 and 6): one linear
// (2S+2)-system in (P_n, X_D, A^2, E A^2) for a prescribed b/a, and a secant iteration on
// ln(b/a) when the load (b/a_H) is prescribed instead.
#include "bem/bem.h"

#include <Eigen/Dense>

#include <cmath>
#include <sstream>

namespace stripcheck::bem
{
  Solution solve_history(const Problem &problem); // history.cc

  Solution solve_frictionless_or_sliding(const InfluenceTable &table, double f)
  {
    const int S = static_cast<int>(table.elements_per_half_width());
    const int n_p = 2 * S - 1;      // P_n, n = -(S-1)..(S-1)
    const int n   = n_p + 3;        // + X_D, A^2, E A^2
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    const double inv4S = 1.0 / (4.0 * S);
    // Normal matching at m = -S..S (eq. (4) = eq. (6) of the paper, note 5.1); in sliding
    // Q_n = f P_n adds f kq to the pressure kernel (note 6).
    for (int m = -S; m <= S; ++m)
      {
        const int row = m + S;
        for (int k = -(S - 1); k <= S - 1; ++k)
          K(row, k + S - 1) = inv4S * (table.kp(m - k) + f * table.kq(m - k));
        const double xm = static_cast<double>(m) / S;
        K(row, n_p)     = -1.0;
        K(row, n_p + 1) = xm * xm;
        K(row, n_p + 2) = -2.0 * xm;
      }
    // Vertical equilibrium, sum P_n = 2S (paper eq. (8) with pbar = P/(2a), note 4).
    for (int k = 0; k < n_p; ++k)
      K(2 * S + 1, k) = 1.0;
    rhs(2 * S + 1) = 2.0 * S;

    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(K);
    const Eigen::VectorXd x = lu.solve(rhs);
    const double residual = (K * x - rhs).norm() / rhs.norm();
    if (!x.allFinite() || residual > 1e-8)
      throw NoConvergence("frictionless/sliding collocation system is singular at b/a = " +
                            std::to_string(table.b_over_a()),
                          1, residual);
    const double A2 = x(n_p + 1);
    if (!(A2 > 0.0))
      throw NoConvergence("collocation gives a non-positive (a/a_H)^2 = " + std::to_string(A2) +
                            " at b/a = " + std::to_string(table.b_over_a()),
                          1, residual);

    Solution s;
    s.regime                  = f == 0.0 ? Regime::frictionless : Regime::sliding;
    s.elements_per_half_width = S;
    s.b_over_a                = table.b_over_a();
    s.a_over_aH               = std::sqrt(A2);
    s.e_over_a                = x(n_p + 2) / A2;
    s.approach_constant       = x(n_p);
    s.n_unknowns              = n;
    const double to_pH        = M_PI / (4.0 * s.a_over_aH); // p_n/p_H = P_n pi/(4A)
    double sum_p = 0.0;
    for (int m = -S; m <= S; ++m)
      {
        const double P = (std::abs(m) < S) ? x(m + S - 1) : 0.0;
        sum_p += P;
        s.x_over_a.push_back(static_cast<double>(m) / S);
        s.p_over_pH.push_back(P * to_pH);
        s.q_over_pH.push_back(f * P * to_pH);
        s.state.push_back(NodeState::slip);
      }
    s.equilibrium_residual = std::abs(sum_p - 2.0 * S) / (2.0 * S);
    return s;
  }

  namespace
  {
    // Find B = b/a such that B A(B) = b/a_H. phi(t) = t + ln A(e^t) - ln(b/a_H), t = ln B,
    // has phi' = 1 + dlnA/dlnB in (1, 1.3) for every strip (A rises from 1/sqrt(2) to 1 over
    // decades of B), so the secant iteration started from the Hertz guess B = b/a_H converges
    // superlinearly; each iterate is one kernel table and one linear solve.
    template <typename SolveAt>
    Solution solve_for_load(double b_over_aH, SolveAt &&solve_at)
    {
      const double target = std::log(b_over_aH);
      double t0 = target;
      Solution s0 = solve_at(std::exp(t0));
      double phi0 = t0 + std::log(s0.a_over_aH) - target;
      double t1 = t0 - phi0; // fixed-point step
      Solution s1 = solve_at(std::exp(t1));
      double phi1 = t1 + std::log(s1.a_over_aH) - target;
      unsigned int it = 2;
      const unsigned int max_it = 60;
      // The best iterate so far, and how many iterations since it improved: at fine S the
      // solve's round-off in ln A (about 1e-12 at S = 640) can exceed the 1e-13 aimed at, and
      // the secant then wanders at that level (sliding, b/a_H = 0.51474 at S = 640: 60
      // iterations at a residual of 9.5e-13). An iteration that has stopped improving keeps
      // its best iterate when that is at most 1e-10 in ln(b/a_H), under a millionth of the
      // discretisation error of a/a_H at any S the scenes allow (about 0.115/S >= 1.8e-4);
      // its residual is reported (size_residual).
      const bool   first_best = std::abs(phi0) < std::abs(phi1);
      Solution     best       = first_best ? s0 : s1;
      double       best_phi   = first_best ? phi0 : phi1;
      unsigned int n_stalled  = 0;
      while (std::abs(phi1) > 1e-13 && it < max_it && n_stalled < 6)
        {
          double t2 = (phi1 != phi0) ? t1 - phi1 * (t1 - t0) / (phi1 - phi0) : t1 - phi1;
          // Safeguard: the slope is known to lie in (0.5, 2); outside, take a fixed-point step.
          const double slope = (phi1 - phi0) / (t1 - t0);
          if (!(slope > 0.5 && slope < 2.0) || !std::isfinite(t2))
            t2 = t1 - phi1;
          t0 = t1;
          phi0 = phi1;
          t1 = t2;
          s1 = solve_at(std::exp(t1));
          phi1 = t1 + std::log(s1.a_over_aH) - target;
          ++it;
          if (std::abs(phi1) < std::abs(best_phi))
            {
              best     = s1;
              best_phi = phi1;
              n_stalled = 0;
            }
          else
            ++n_stalled;
        }
      // Converged: the last iterate (the best one only where the iteration stalled).
      const bool converged = std::abs(phi1) <= 1e-13;
      if (!converged && !(n_stalled > 0 && std::abs(best_phi) <= 1e-10))
        throw NoConvergence("iteration on b/a for the prescribed normal load did not settle", it,
                            std::abs(best_phi));
      Solution &out         = converged ? s1 : best;
      out.n_size_iterations = it;
      out.size_residual     = std::abs(std::expm1(converged ? phi1 : best_phi));
      return out;
    }
  } // namespace

  Solution solve(const Problem &problem)
  {
    const unsigned int S = problem.elements_per_half_width;
    if (S < 2)
      throw InvalidArgument("elements per half-width = " + std::to_string(S) + ": must be >= 2");
    if (!(problem.size.value > 0.0) || !std::isfinite(problem.size.value))
      {
        std::ostringstream m;
        m << (problem.size.kind == ContactSize::Kind::b_over_a ? "b over a" : "b over a_H")
          << " = " << problem.size.value << ": must be positive and finite";
        throw InvalidArgument(m.str());
      }
    switch (problem.regime)
      {
        case Regime::frictionless:
        case Regime::sliding:
          {
            const double f = problem.regime == Regime::sliding ? problem.friction_coefficient : 0.0;
            auto at = [&](double B) {
              Solution s = solve_frictionless_or_sliding(InfluenceTable(S, B, problem.quadrature), f);
              s.regime = problem.regime;
              return s;
            };
            if (problem.size.kind == ContactSize::Kind::b_over_a)
              return at(problem.size.value);
            return solve_for_load(problem.size.value, at);
          }
        default:
          return solve_history(problem);
      }
  }
} // namespace stripcheck::bem
