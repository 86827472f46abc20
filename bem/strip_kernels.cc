// Influence coefficients of triangular traction elements (note sections 2.2, 3, 4).
#include "bem/bem.h"

#include <cmath>
#include <sstream>

namespace stripcheck::bem
{
  NoConvergence::NoConvergence(const std::string &what, unsigned int n_iterations_,
                               double residual_, unsigned int n_stick, unsigned int n_slip)
    : std::runtime_error(what)
    , n_iterations(n_iterations_)
    , residual(residual_)
    , n_stick_nodes(n_stick)
    , n_slip_nodes(n_slip)
  {}

  namespace
  {
    // Den = (1 - E^2) + 2 beta E with E = e^-beta: beta + sinh(beta) times 2E, never
    // overflowing (note 2.2, "overflow-free evaluation").
    // beta * (2E), not (2 beta) * E: for beta near DBL_MAX, 2 beta overflows while E = 0.
    double den(double beta, double E) { return -std::expm1(-2.0 * beta) + beta * (2.0 * E); }

    struct GaussLegendre
    {
      std::vector<double> x, w; // on [-1, 1]
      explicit GaussLegendre(unsigned int n)
        : x(n)
        , w(n)
      {
        // Newton on P_n from the Chebyshev guess; converges to round-off in a few steps.
        for (unsigned int i = 0; i < n; ++i)
          {
            double t = std::cos(M_PI * (i + 0.75) / (n + 0.5));
            double dp = 0.0;
            for (int it = 0; it < 100; ++it)
              {
                double p0 = 1.0, p1 = t;
                for (unsigned int k = 2; k <= n; ++k)
                  {
                    const double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
                    p0 = p1;
                    p1 = p2;
                  }
                dp = n * (t * p1 - p0) / (t * t - 1.0);
                const double dt = p1 / dp;
                t -= dt;
                if (std::abs(dt) < 1e-16)
                  break;
              }
            x[i] = t;
            w[i] = 2.0 / ((1.0 - t * t) * dp * dp);
          }
      }
    };
  } // namespace

  namespace
  {
    // The three strip factors with their common E = e^-beta and Den evaluated once (the
    // kernel table needs all three at every quadrature point).
    struct StripFactors
    {
      double cp, cq, sc;
    };
    StripFactors strip_factors(double beta)
    {
      const double E = std::exp(-beta), D = den(beta, E);
      return {2.0 * E * (beta - std::expm1(-beta)) / D, 2.0 * E * (1.0 - beta + E) / D, 2.0 * E * beta / D};
    }
  } // namespace

  double strip_cp(double beta) { return strip_factors(beta).cp; }
  double strip_cq(double beta) { return strip_factors(beta).cq; }
  double strip_sc(double beta) { return strip_factors(beta).sc; }

  double half_plane_ell(long j)
  {
    // Lam(j) = ((j+1)^2 ln|j+1| - 2 j^2 ln|j| + (j-1)^2 ln|j-1|)/2 is a second difference
    // of x^2 ln x: in long double its cancellation costs ~j^2 ln j * 1e-19, so it is used
    // only for |j| < 40 (error < 1e-15). Beyond, the Euler-Maclaurin series of the second
    // difference, ell = -ln j + 1/(12 j^2) + 1/(60 j^4) + 1/(168 j^6) + 1/(360 j^8), whose
    // first omitted term 1/(660 j^10) is below 2e-19 for j >= 40.
    const long double x = std::labs(j);
    if (x >= 40.0L)
      {
        const long double r = 1.0L / (x * x);
        return static_cast<double>(-std::log(x) + r * (1.0L / 12 + r * (1.0L / 60 + r * (1.0L / 168 + r / 360))));
      }
    auto g = [](long double t) { return t == 0.0L ? 0.0L : t * t * std::log(t); };
    const long double lam = (g(x + 1) - 2.0L * g(x) + g(std::fabs(x - 1))) / 2.0L;
    return static_cast<double>(1.5L - lam);
  }

  StripCorrections compute_strip_corrections(unsigned int S, double b_over_a,
                                             const QuadratureOptions &options)
  {
    if (S < 1)
      throw InvalidArgument("elements per half-width = " + std::to_string(S) + ": must be >= 1");
    if (!(b_over_a > 0.0) || !std::isfinite(b_over_a))
      {
        std::ostringstream s;
        s << "b over a = " << b_over_a << ": must be positive and finite";
        throw InvalidArgument(s.str());
      }
    const unsigned int n_j = 2 * S + 1;
    const double       z   = 1.0 / (4.0 * S * b_over_a);

    // Fastest phase rate in beta: sin^2(z j beta) with j = 2S oscillates at 2 z 2S, the
    // sinc^2(z beta) factor adds 2z.
    const double omega = 2.0 * z * (2.0 * S + 1.0);
    double width = options.max_panel_width;
    if (omega * width > options.max_phase_per_panel)
      width = options.max_phase_per_panel / omega;
    const unsigned int n_panels = static_cast<unsigned int>(std::ceil(options.beta_max / width));
    width = options.beta_max / n_panels;

    const GaussLegendre gl(options.points_per_panel);
    const unsigned int  n_points = n_panels * options.points_per_panel;

    // Per-point factors and a rotor exp(i z beta) advanced once per j (complex rotation:
    // relative error O(j eps), and no cancellation in sin(z j beta) at small arguments).
    std::vector<double> fp(n_points), fq(n_points), fc(n_points);
    std::vector<double> rot_c(n_points), rot_s(n_points), c(n_points, 1.0), s(n_points, 0.0);
    for (unsigned int p = 0; p < n_panels; ++p)
      for (unsigned int i = 0; i < options.points_per_panel; ++i)
        {
          const unsigned int k    = p * options.points_per_panel + i;
          const double       beta = width * (p + 0.5 * (gl.x[i] + 1.0));
          const double       wk   = 0.5 * width * gl.w[i];
          const double       t    = z * beta;
          const double       sin_t = std::sin(t), cos_t = std::cos(t);
          const double       sinc = sin_t / t;
          const double       base = wk * sinc * sinc / beta;
          const StripFactors g = strip_factors(beta);
          fp[k]                = 2.0 * base * g.cp;
          fq[k]                = -2.0 * base * g.cq;
          fc[k]                = 2.0 * base * g.sc; // sin 2t = 2 sin t cos t
          rot_c[k]       = cos_t;
          rot_s[k]       = sin_t;
        }

    StripCorrections r;
    r.delta_gp.assign(n_j, 0.0);
    r.gc.assign(n_j, 0.0);
    r.gq.assign(n_j, 0.0);
    r.n_quadrature_points = n_points;
    // The sums in `lanes` interleaved partial sums: a single running sum is a chain of
    // dependent additions the compiler may not reorder (no -ffast-math), so the loop ran at
    // one point per add latency; independent lanes let it vectorise (issue 15: the table
    // was half of the S = 80 history's solver time once its solves were halved). The order
    // of addition changes the sums by round-off only (a few ulp of sum |terms|).
    constexpr unsigned int lanes = 8; // divides n_points (a multiple of points_per_panel)
    const bool             by_lanes = n_points % lanes == 0;
    for (unsigned int j = 0; j < n_j; ++j)
      {
        double sp[lanes] = {}, sq[lanes] = {}, sc[lanes] = {};
        const unsigned int n_blocked = by_lanes ? n_points : 0;
        for (unsigned int k0 = 0; k0 < n_blocked; k0 += lanes)
          for (unsigned int l = 0; l < lanes; ++l)
            {
              const unsigned int k  = k0 + l;
              const double       s2 = s[k] * s[k];
              sp[l] += fp[k] * s2;
              sq[l] += fq[k] * s2;
              sc[l] += fc[k] * s[k] * c[k];
              const double cn = c[k] * rot_c[k] - s[k] * rot_s[k];
              s[k]            = s[k] * rot_c[k] + c[k] * rot_s[k];
              c[k]            = cn;
            }
        for (unsigned int k = n_blocked; k < n_points; ++k)
          {
            const double s2 = s[k] * s[k];
            sp[0] += fp[k] * s2;
            sq[0] += fq[k] * s2;
            sc[0] += fc[k] * s[k] * c[k];
            const double cn = c[k] * rot_c[k] - s[k] * rot_s[k];
            s[k]            = s[k] * rot_c[k] + c[k] * rot_s[k];
            c[k]            = cn;
          }
        double tp = 0.0, tq = 0.0, tc = 0.0;
        for (unsigned int l = 0; l < lanes; ++l)
          {
            tp += sp[l];
            tq += sq[l];
            tc += sc[l];
          }
        r.delta_gp[j] = tp;
        r.gq[j]       = tq;
        r.gc[j]       = tc;
      }
    return r;
  }

  InfluenceTable::InfluenceTable(unsigned int S, double b_over_a, const QuadratureOptions &options)
    : S_(S)
    , b_over_a_(b_over_a)
  {
    const StripCorrections g = compute_strip_corrections(S, b_over_a, options);
    n_quadrature_points_     = g.n_quadrature_points;
    const unsigned int n_j   = 2 * S + 1;
    kp_.resize(n_j);
    kq_.resize(n_j);
    ku_.resize(n_j);
    for (unsigned int j = 0; j < n_j; ++j)
      {
        const double ell = half_plane_ell(j);
        kp_[j]           = 2.0 * ell + g.delta_gp[j];
        kq_[j]           = -g.gc[j];
        ku_[j]           = -(2.0 * ell + g.gq[j]);
      }
  }

  double hertz_half_width(double P, double R, double mu, double nu)
  {
    return std::sqrt(4.0 * (1.0 - nu) * P * R / (M_PI * mu));
  }

  double hertz_peak_pressure(double P, double aH) { return 2.0 * P / (M_PI * aH); }
} // namespace stripcheck::bem
