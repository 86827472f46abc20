// Independent checks of the strip influence-function kernels (bem/strip_kernels.cc)
// against evaluations written here from the formulas of the note
// (shared/docs/strip-formulation.md, sections 2.2, 3.1, 3.2, 3.4 and 10.7).
//
// Nothing below calls the library to build a reference value:
//   * Cp, Cq, Sc are recomputed in long double from the hyperbolic forms
//     (cosh/sinh, not the library's expm1 forms);
//   * ell(j) is recomputed from a cancellation-free rearrangement of Lam(j) and from its
//     large-|j| series;
//   * the strip corrections are recomputed by an adaptive Gauss-Kronrod (7-15) quadrature
//     in long double, with sin^2 evaluated directly (the library uses composite
//     Gauss-Legendre and a rotation recurrence for sin(z j beta));
//   * the thin-strip (Winkler) limit is derived from the transform of note 2.2 (see the
//     comment before the last tests).
#include "bem/bem.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace
{
  namespace bem = stripcheck::bem;
  using LD      = long double;
  // The references need more precision than double (x86-64: 64-bit mantissa).
  static_assert(LDBL_MANT_DIG >= 64, "long double must be wider than double for these references");

  const LD pi_l = 3.141592653589793238462643383279502884L;

  // ------------------------------------------------------------------ reference Cp, Cq, Sc
  // Textbook (note 2.2) hyperbolic forms, evaluated in long double:
  //   Cp = 1 - (cosh b - 1)/(b + sinh b),  Cq = (1 + cosh b)/(b + sinh b) - 1,
  //   Sc = b/(b + sinh b).
  // Cp and Cq are written over the common denominator (cosh b - sinh b = e^-b exactly), so
  // that they keep full relative accuracy where they are exponentially small:
  //   Cp = (b + 1 - e^-b)/(b + sinh b),  Cq = (1 - b + e^-b)/(b + sinh b).
  // sinhl overflows only beyond b ~ 11356; there b/(inf) etc. give a clean 0.
  LD ref_cp(LD b) { return (b + 1.0L - std::exp(-b)) / (b + std::sinh(b)); }
  LD ref_cq(LD b) { return (1.0L - b + std::exp(-b)) / (b + std::sinh(b)); }
  LD ref_sc(LD b) { return b / (b + std::sinh(b)); }
  // Size of the terms that cancel in the numerator of Cq (1 - b + e^-b): the condition
  // scale of Cq near its zero at b ~ 1.2785.
  LD ref_cq_scale(LD b) { return (1.0L + b + std::exp(-b)) / (b + std::sinh(b)); }

  // The literal textbook forms (no rearrangement), used only to confirm the rearranged
  // references above where the literal forms themselves are accurate (b <= 5).
  LD literal_cp(LD b) { return 1.0L - (std::cosh(b) - 1.0L) / (b + std::sinh(b)); }
  LD literal_cq(LD b) { return (1.0L + std::cosh(b)) / (b + std::sinh(b)) - 1.0L; }

  std::vector<double> log_spaced(double lo, double hi, int n)
  {
    std::vector<double> v(n);
    for (int i = 0; i < n; ++i)
      v[i] = lo * std::pow(hi / lo, static_cast<double>(i) / (n - 1));
    return v;
  }

  // ------------------------------------------------------------------ reference ell
  // Lam(j) = ((j+1)^2 ln(j+1) - 2 j^2 ln j + (j-1)^2 ln(j-1))/2, regrouped for j >= 2 as
  //   Lam = (j^2/2) ln(1 - 1/j^2) + j ln((j+1)/(j-1)) + ln(j^2 - 1)/2,
  // a sum of terms with no catastrophic cancellation (log1p for the small arguments).
  LD ref_ell(long j)
  {
    const LD x = std::fabs(static_cast<LD>(j));
    if (x == 0.0L)
      return 1.5L;
    if (x == 1.0L)
      return 1.5L - 2.0L * std::log(2.0L);
    const LD l1  = std::log1p(-1.0L / (x * x)); // ln(1 - 1/j^2)
    const LD lam = 0.5L * x * x * l1 + x * std::log1p(2.0L / (x - 1.0L)) + std::log(x) + 0.5L * l1;
    return 1.5L - lam;
  }

  // ell(j) = 3/2 - Lam(j) = -ln j + sum_k g^(2k)(j)/(2k)!-type Euler series of the second
  // difference of x^2 ln x:  -ln j + 1/(12 j^2) + 1/(60 j^4) + 1/(168 j^6) + 1/(360 j^8) ...
  LD ell_series(long j)
  {
    const LD x  = std::fabs(static_cast<LD>(j));
    const LD x2 = 1.0L / (x * x);
    return -std::log(x) + x2 / 12.0L + x2 * x2 / 60.0L + x2 * x2 * x2 / 168.0L;
  }

  // ------------------------------------------------------------------ adaptive Gauss-Kronrod
  // QUADPACK qk15 abscissae/weights (the 7-point Gauss rule is embedded at the odd nodes).
  // Their correctness to long-double precision is itself tested below (polynomial
  // exactness up to degree 22 for K15 and 13 for G7).
  const LD xgk[8] = {0.991455371120812639206854697526329L, 0.949107912342758524526189684047851L,
                     0.864864423359769072789712788640926L, 0.741531185599394439863864773280788L,
                     0.586087235467691130294144845693013L, 0.405845151377397166906606412076961L,
                     0.207784955007898467600689403773245L, 0.0L};
  const LD wgk[8] = {0.022935322010529224963732008058970L, 0.063092092629978553290700663189204L,
                     0.104790010322250183839876322541518L, 0.140653259715525918745189590510238L,
                     0.169004726639267902826583426598550L, 0.190350578064785409913256402421014L,
                     0.204432940075298892414161999234649L, 0.209482141084727828012999174891714L};
  const LD wg[4]  = {0.129484966168869693270611432679082L, 0.279705391489276667901467771423780L,
                     0.381830050505118944950369775488975L, 0.417959183673469387755102040816327L};

  template <std::size_t N> using Vec = std::array<LD, N>;

  template <std::size_t N> struct GKPanel
  {
    Vec<N> kronrod{}, gauss{}, abs_kronrod{};
  };

  template <std::size_t N, class F> GKPanel<N> gk15(const F &f, LD a, LD b)
  {
    GKPanel<N> r;
    const LD   c  = 0.5L * (a + b);
    const LD   h  = 0.5L * (b - a);
    const Vec<N> fc = f(c);
    for (std::size_t i = 0; i < N; ++i)
      {
        r.kronrod[i]     = wgk[7] * fc[i];
        r.gauss[i]       = wg[3] * fc[i];
        r.abs_kronrod[i] = wgk[7] * std::fabs(fc[i]);
      }
    for (int m = 0; m < 7; ++m)
      {
        const Vec<N> f1 = f(c - h * xgk[m]);
        const Vec<N> f2 = f(c + h * xgk[m]);
        for (std::size_t i = 0; i < N; ++i)
          {
            r.kronrod[i] += wgk[m] * (f1[i] + f2[i]);
            r.abs_kronrod[i] += wgk[m] * (std::fabs(f1[i]) + std::fabs(f2[i]));
            if (m % 2 == 1)
              r.gauss[i] += wg[m / 2] * (f1[i] + f2[i]);
          }
      }
    for (std::size_t i = 0; i < N; ++i)
      {
        r.kronrod[i] *= h;
        r.gauss[i] *= h;
        r.abs_kronrod[i] *= h;
      }
    return r;
  }

  template <std::size_t N> struct AdaptiveResult
  {
    Vec<N>      value{};
    Vec<N>      error_estimate{}; // sum of |K15 - G7| over accepted panels (pessimistic)
    bool        converged   = true;
    std::size_t n_panels    = 0;
  };

  // Adaptive bisection on [a, b] for an N-component integrand. [a, b] is first cut into
  // panels no wider than `initial_width` (so that oscillations are resolved before any
  // error estimate is trusted); each panel is then bisected until |K15 - G7| <= its share
  // (by length) of max(rel_tol |I|, abs_tol), for every component. |K15 - G7| is the error
  // of the 7-point rule; the accepted 15-point values are far more accurate than that.
  template <std::size_t N> class Adaptive
  {
  public:
    template <class F>
    static AdaptiveResult<N> integrate(const F &f, LD a, LD b, LD initial_width, LD rel_tol,
                                       LD abs_tol)
    {
      const std::size_t n0 = static_cast<std::size_t>(std::ceil((b - a) / initial_width));
      std::vector<GKPanel<N>> first(n0);
      Vec<N> estimate{};
      for (std::size_t p = 0; p < n0; ++p)
        {
          first[p] = gk15<N>(f, a + (b - a) * p / n0, a + (b - a) * (p + 1) / n0);
          for (std::size_t i = 0; i < N; ++i)
            estimate[i] += first[p].kronrod[i];
        }
      Adaptive ad;
      ad.length = b - a;
      for (std::size_t i = 0; i < N; ++i)
        ad.tol[i] = std::max(rel_tol * std::fabs(estimate[i]), abs_tol);
      AdaptiveResult<N> r;
      for (std::size_t p = 0; p < n0; ++p)
        ad.refine(f, a + (b - a) * p / n0, a + (b - a) * (p + 1) / n0, first[p], 0, r);
      return r;
    }

  private:
    Vec<N> tol{};
    LD     length = 1.0L;

    template <class F>
    void refine(const F &f, LD a, LD b, const GKPanel<N> &panel, int depth,
                AdaptiveResult<N> &r) const
    {
      bool ok = true;
      for (std::size_t i = 0; i < N; ++i)
        {
          const LD err = std::fabs(panel.kronrod[i] - panel.gauss[i]);
          // Accept when within the length share of the tolerance, or when the difference
          // is at the long-double rounding level of this panel (nothing more to gain).
          if (err > tol[i] * (b - a) / length && err > 64.0L * LDBL_EPSILON * panel.abs_kronrod[i])
            ok = false;
        }
      if (ok || depth >= 40 || r.n_panels > 2000000)
        {
          if (!ok)
            r.converged = false;
          for (std::size_t i = 0; i < N; ++i)
            {
              r.value[i] += panel.kronrod[i];
              r.error_estimate[i] += std::fabs(panel.kronrod[i] - panel.gauss[i]);
            }
          ++r.n_panels;
          return;
        }
      const LD m = 0.5L * (a + b);
      refine(f, a, m, gk15<N>(f, a, m), depth + 1, r);
      refine(f, m, b, gk15<N>(f, m, b), depth + 1, r);
    }
  };

  // Reference strip corrections at one (S, B, j) (note 3.2), z = 1/(4 S B):
  //   [0] delta_gp = int Cp sinc^2(z beta) 2 sin^2(z j beta) dbeta/beta
  //   [1] gc       = int Sc sinc^2(z beta) sin(2 z j beta)   dbeta/beta
  //   [2] gq       = -int Cq sinc^2(z beta) 2 sin^2(z j beta) dbeta/beta
  // Upper limit 60: the integrands are bounded by ~4 (1 + beta) e^-beta / beta, so the
  // neglected tail is < 1e-24 (and 0 is used beyond beta = 700, where sinh would overflow
  // in double; unreachable here, kept so that the integrand is defined everywhere).
  struct StripReference
  {
    Vec<3>      value;
    Vec<3>      error_estimate;
    bool        converged;
    std::size_t n_panels;
  };

  StripReference reference_corrections(unsigned S, double B, long j, LD width_factor = 1.0L,
                                       LD rel_tol = 1e-14L)
  {
    const LD z  = 1.0L / (4.0L * static_cast<LD>(S) * static_cast<LD>(B));
    const LD zj = z * static_cast<LD>(j);
    auto f      = [z, zj](LD beta) -> Vec<3> {
      if (beta >= 700.0L)
        return {{0.0L, 0.0L, 0.0L}};
      const LD t    = z * beta;
      const LD sinc = std::sin(t) / t;
      const LD w    = sinc * sinc / beta;
      const LD s    = std::sin(zj * beta);
      const LD s2   = 2.0L * s * s;                 // 2 sin^2(z j beta), written directly
      const LD sn2  = std::sin(2.0L * zj * beta);  // sin(2 z j beta)
      return {{ref_cp(beta) * w * s2, ref_sc(beta) * w * sn2, -ref_cq(beta) * w * s2}};
    };
    // Fastest angular frequency of the oscillating factors: sin^2(z j beta) and
    // sin(2 z j beta) contribute 2 z j, sinc^2(z beta) another 2 z.
    const LD omega = 2.0L * z * (static_cast<LD>(j) + 1.0L);
    const LD width = width_factor * std::min(0.5L, 2.0L / omega);
    const auto r   = Adaptive<3>::integrate(f, 0.0L, 60.0L, width, rel_tol, 1e-25L);
    return {r.value, r.error_estimate, r.converged, r.n_panels};
  }

  double rel_or_abs(double got, LD ref, LD abs_floor)
  {
    return static_cast<double>(std::fabs(static_cast<LD>(got) - ref) /
                               std::max(std::fabs(ref), abs_floor));
  }

  struct Case
  {
    unsigned S;
    double   B;
  };
  const Case cases[] = {{10, 0.01}, {20, 0.05}, {20, 1.0}, {40, 3.0}, {10, 1000.0}};
} // namespace

// =================================================================== 1. Cp, Cq, Sc
TEST(KernelsIndependent, ReferenceFormsAgreeWithLiteralTextbookForms)
{
  // Where the literal forms lose nothing to cancellation (moderate b), the rearranged
  // long-double references must agree with them to long-double round-off.
  for (double b : log_spaced(1e-2, 5.0, 200))
    {
      EXPECT_NEAR(static_cast<double>(ref_cp(b) - literal_cp(b)), 0.0, 1e-17) << "b = " << b;
      EXPECT_NEAR(static_cast<double>((ref_cq(b) - literal_cq(b)) / ref_cq_scale(b)), 0.0, 1e-17)
        << "b = " << b;
    }
}

TEST(KernelsIndependent, CorrectionFactorsMatchHyperbolicForms)
{
  // Tolerance 1e-14 relative: the library's closed forms are a handful of correctly
  // rounded double operations (exp, expm1, +, *, /), i.e. a few ulp (~1e-15); 1e-14
  // leaves a margin of ~10 over that while catching any formula slip (those are O(1) or
  // at least O(beta^k) wrong). For Cq the error is measured relative to the size of the
  // cancelling terms (1 + b + e^-b)/(b + sinh b), because Cq itself passes through zero
  // at b = 1.2785 (an absolute error of a few ulp of those terms is all a double
  // evaluation of 1 - b + e^-b can deliver).
  std::vector<double> betas = log_spaced(1e-3, 300.0, 3000);
  for (double b : {1.27, 1.278, 1.2784, 1.27846, 1.278464542761074, 1.2785, 1.28, 1.3})
    betas.push_back(b);
  double max_cp = 0, max_cq = 0, max_sc = 0;
  for (double b : betas)
    {
      const double ecp = rel_or_abs(bem::strip_cp(b), ref_cp(b), 0.0L);
      const double ecq = static_cast<double>(
        std::fabs(static_cast<LD>(bem::strip_cq(b)) - ref_cq(b)) / ref_cq_scale(b));
      const double esc = rel_or_abs(bem::strip_sc(b), ref_sc(b), 0.0L);
      EXPECT_LE(ecp, 1e-14) << "Cp at beta = " << b << ": got " << bem::strip_cp(b)
                            << ", expected " << static_cast<double>(ref_cp(b));
      EXPECT_LE(ecq, 1e-14) << "Cq at beta = " << b << ": got " << bem::strip_cq(b)
                            << ", expected " << static_cast<double>(ref_cq(b));
      EXPECT_LE(esc, 1e-14) << "Sc at beta = " << b << ": got " << bem::strip_sc(b)
                            << ", expected " << static_cast<double>(ref_sc(b));
      max_cp = std::max(max_cp, ecp);
      max_cq = std::max(max_cq, ecq);
      max_sc = std::max(max_sc, esc);
    }
  std::printf("[ measured ] beta in [1e-3, 300]: max rel err Cp %.2e, Cq (scaled) %.2e, Sc %.2e\n",
              max_cp, max_cq, max_sc);
}

TEST(KernelsIndependent, CorrectionFactorsSmallBetaSeries)
{
  // Series of note 2.2 with their next terms (derived from the hyperbolic forms):
  //   Cp = 1 - b/4 + b^5/2880 + ..., Cq = 1/b - 1 + b/6 + b^3/360 + ...,
  //   Sc = 1/2 - b^2/24 + b^4/720 + ...
  // The difference to the truncated series must be within 1.25 x the next term (the
  // following terms are smaller by O(b^2) <= 4e-4 here) plus a few ulp of rounding.
  const double eps = std::numeric_limits<double>::epsilon();
  for (double b : log_spaced(1e-8, 2e-2, 400))
    {
      const double cp = bem::strip_cp(b), cq = bem::strip_cq(b), sc = bem::strip_sc(b);
      const LD     bl = b;
      EXPECT_LE(std::fabs(cp - (1.0L - bl / 4)), 1.25L * std::pow(bl, 5) / 2880 + 4 * eps)
        << "Cp series at beta = " << b << ": got " << cp;
      EXPECT_LE(std::fabs(cq - (1.0L / bl - 1 + bl / 6)),
                1.25L * std::pow(bl, 3) / 360 + 4 * eps * std::fabs(cq))
        << "Cq series at beta = " << b << ": got " << cq;
      EXPECT_LE(std::fabs(sc - (0.5L - bl * bl / 24)), 1.25L * std::pow(bl, 4) / 720 + 4 * eps)
        << "Sc series at beta = " << b << ": got " << sc;
    }
}

TEST(KernelsIndependent, CorrectionFactorsLargeBetaNoOverflow)
{
  // Beyond b ~ 710 cosh/sinh overflow in double; the library must still return finite,
  // correctly signed values that underflow cleanly to ~0. Compared with the long-double
  // reference (which has range to ~1e4932) to 1e-13 relative or 1e-300 absolute (the
  // latter covers the gradual-underflow range b ~ 705..745 where a double cannot hold
  // the value to full relative precision).
  std::vector<double> betas = log_spaced(300.0, 1e4, 800);
  for (double b : {700.0, 705.0, 709.0, 709.78, 710.0, 711.0, 720.0, 740.0, 745.0, 746.0, 750.0,
                   800.0, 1e3, 1e4, 1e6, 1e100, 1e300, 8.98e307})
    betas.push_back(b);
  for (double b : betas)
    {
      const double cp = bem::strip_cp(b), cq = bem::strip_cq(b), sc = bem::strip_sc(b);
      ASSERT_TRUE(std::isfinite(cp) && std::isfinite(cq) && std::isfinite(sc))
        << "beta = " << b << ": Cp " << cp << ", Cq " << cq << ", Sc " << sc;
      EXPECT_GE(cp, 0.0) << "beta = " << b;
      EXPECT_GE(sc, 0.0) << "beta = " << b;
      EXPECT_LE(cq, 0.0) << "beta = " << b; // Cq < 0 beyond its zero at 1.2785
      if (b <= 1e4)
        {
          EXPECT_LE(std::fabs(cp - ref_cp(b)), 1e-13L * ref_cp(b) + 1e-300L) << "Cp, beta = " << b;
          EXPECT_LE(std::fabs(cq - ref_cq(b)), 1e-13L * std::fabs(ref_cq(b)) + 1e-300L)
            << "Cq, beta = " << b;
          EXPECT_LE(std::fabs(sc - ref_sc(b)), 1e-13L * ref_sc(b) + 1e-300L) << "Sc, beta = " << b;
        }
      if (b >= 800.0)
        {
          EXPECT_LE(cp, 1e-300) << "beta = " << b;
          EXPECT_GE(cq, -1e-300) << "beta = " << b;
          EXPECT_LE(sc, 1e-300) << "beta = " << b;
        }
    }
  // beta = 0 exactly is a limit point of all three forms (removable in Cp, Sc).
  EXPECT_NEAR(bem::strip_sc(1e-300), 0.5, 1e-15);
  EXPECT_NEAR(bem::strip_cp(1e-300), 1.0, 1e-15);
}

// bem.h promises "Overflow-free for every beta >= 0": up to DBL_MAX (an earlier den()
// evaluated (2 beta) E = inf * 0 = NaN for beta > DBL_MAX/2).
TEST(KernelsIndependent, CorrectionFactorsFiniteUpToDblMax)
{
  for (double b : {8.99e307, 9e307, 1e308, std::numeric_limits<double>::max()})
    {
      EXPECT_TRUE(std::isfinite(bem::strip_cp(b))) << "Cp, beta = " << b;
      EXPECT_TRUE(std::isfinite(bem::strip_cq(b))) << "Cq, beta = " << b;
      EXPECT_TRUE(std::isfinite(bem::strip_sc(b))) << "Sc, beta = " << b;
    }
}

// =================================================================== 2. ell(j)
TEST(KernelsIndependent, HalfPlaneEllExactValuesAndEvenness)
{
  EXPECT_NEAR(bem::half_plane_ell(0), 1.5, 1e-15);
  EXPECT_NEAR(bem::half_plane_ell(1), static_cast<double>(1.5L - 2.0L * std::log(2.0L)), 1e-15);
  for (long j = 0; j <= 5000; ++j)
    EXPECT_EQ(bem::half_plane_ell(-j), bem::half_plane_ell(j)) << "j = " << j;
}

TEST(KernelsIndependent, HalfPlaneEllAgainstSeriesAndClosedForm)
{
  // Two independent references: the large-|j| series (truncation 1/(360 j^8) <= 7e-17 for
  // j >= 50) and the cancellation-free regrouping of Lam(j) (valid for every j >= 2).
  // The two references must agree with each other to long-double round-off, which
  // validates both.
  for (long j = 50; j <= 3000; ++j)
    ASSERT_NEAR(static_cast<double>(ell_series(j) - ref_ell(j)), 0.0, 2e-16) << "j = " << j;

  // Library tolerance: 1e-10 relative (|ell| >= 0.11 for every j, so relative is
  // well defined). This is the accuracy required of the strip corrections in the test
  // below; ell enters the same kernels (kp = 2 ell + delta_gp, ku = -(2 ell + gq)), so
  // 1e-10 makes the kernels 1e-10-accurate as a whole. The library's own, stricter claim
  // is tested separately in HalfPlaneEllDocumentedAccuracy.
  double max_abs_series = 0, max_abs_closed = 0, max_rel = 0;
  long   j_worst        = 0;
  for (long j = 2; j <= 3000; ++j)
    {
      const double got = bem::half_plane_ell(j);
      const LD     ref = ref_ell(j);
      const double e   = static_cast<double>(std::fabs(got - ref));
      EXPECT_LE(e, 1e-10 * std::fabs(static_cast<double>(ref)))
        << "ell(" << j << "): got " << got << ", expected " << static_cast<double>(ref);
      if (e > max_abs_closed)
        {
          max_abs_closed = e;
          j_worst        = j;
        }
      max_rel = std::max(max_rel, e / std::fabs(static_cast<double>(ref)));
      if (j >= 50)
        {
          const LD     ser = ell_series(j);
          const double es  = static_cast<double>(std::fabs(got - ser));
          EXPECT_LE(es, 1e-10 * std::fabs(static_cast<double>(ser)))
            << "ell(" << j << ") vs series: got " << got << ", series " << static_cast<double>(ser);
          max_abs_series = std::max(max_abs_series, es);
        }
    }
  std::printf("[ measured ] ell(j): max abs err vs series (j=50..3000) %.2e, vs closed form "
              "(j=2..3000) %.2e (worst j = %ld), max rel err %.2e\n",
              max_abs_series, max_abs_closed, j_worst, max_rel);
}

// The accuracy half_plane_ell documents: closed form in long double below j = 40, the
// Euler-Maclaurin series beyond, error < 1e-15 + double rounding. (An earlier version used
// the closed form for every j, whose rounding error grows like j^2 ln j * LDBL_EPSILON and
// passed 1e-12 at j = 1249.) Tolerance: 4 ulp of |ell| <= 8.1 for j <= 3000.
TEST(KernelsIndependent, HalfPlaneEllDocumentedAccuracy)
{
  for (long j = 2; j <= 3000; ++j)
    EXPECT_LE(static_cast<double>(std::fabs(bem::half_plane_ell(j) - ref_ell(j))), 4e-15)
      << "ell(" << j << "): got " << bem::half_plane_ell(j) << ", expected "
      << static_cast<double>(ref_ell(j));
}

// =================================================================== 3. strip corrections
TEST(KernelsIndependent, GaussKronrodRuleIsExact)
{
  // Validates the hand-entered qk15 constants: K15 integrates x^k exactly for k <= 22,
  // G7 for k <= 13, on [0, 1].
  for (int k = 0; k <= 22; ++k)
    {
      auto f = [k](LD x) -> Vec<1> { return {{std::pow(x, k)}}; };
      const GKPanel<1> p = gk15<1>(f, 0.0L, 1.0L);
      EXPECT_NEAR(static_cast<double>(p.kronrod[0] - 1.0L / (k + 1)), 0.0, 1e-18) << "k = " << k;
      if (k <= 13)
        {
          EXPECT_NEAR(static_cast<double>(p.gauss[0] - 1.0L / (k + 1)), 0.0, 1e-18) << "k = " << k;
        }
    }
  // And the adaptive driver on a known oscillatory integral:
  //   int_0^60 sin^2(7 x) e^-x dx = (1 - e^-60)(1/2 - 1/(2 (1 + 196))).
  auto g = [](LD x) -> Vec<1> { const LD s = std::sin(7.0L * x); return {{s * s * std::exp(-x)}}; };
  const auto r = Adaptive<1>::integrate(g, 0.0L, 60.0L, 2.0L / 14.0L, 1e-14L, 1e-25L);
  const LD exact = (1.0L - std::exp(-60.0L)) * (0.5L - 0.5L / 197.0L);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(static_cast<double>((r.value[0] - exact) / exact), 0.0, 1e-16);
}

TEST(KernelsIndependent, StripCorrectionsAgainstAdaptiveQuadrature)
{
  // Requirement: relative error < 1e-10, with an absolute floor of 1e-14.
  //  * 1e-10 relative is the accuracy the note (3.2) promises for the least accurate
  //    correction (Gq) with 16-point panels; the kernels enter a collocation system whose
  //    own discretisation error is O(1/S) ~ 1e-2, so 1e-10 is far below anything visible
  //    in results, yet ~1e6 times tighter than any formula or indexing mistake would be.
  //  * The absolute floor 1e-14: the corrections are added to the half-plane part 2 ell(j),
  //    which is O(1) (|ell| >= 0.11 for every j), and are computed in double by summing
  //    ~1e3-1e5 terms; for B large they are themselves tiny (~2 z^2 j^2 kap, ~5e-9 for
  //    B = 1000, j = 1), so an absolute 1e-14 (a few ulp of the O(1) kernel) is the
  //    meaningful scale there.
  // The reference aims at 1e-14 relative (abs 1e-25) with pessimistic |K15 - G7| error
  // estimates, i.e. ~1e4 below the tolerance; it is checked against a second run with
  // half-width initial panels and a 10x tighter tolerance.
  const char *names[3]   = {"delta_gp", "gc", "gq"};
  double      max_err[3] = {0, 0, 0};
  double      max_self   = 0;
  for (const Case &c : cases)
    {
      const bem::StripCorrections lib = bem::compute_strip_corrections(c.S, c.B);
      ASSERT_EQ(lib.delta_gp.size(), 2 * c.S + 1);
      ASSERT_EQ(lib.gc.size(), 2 * c.S + 1);
      ASSERT_EQ(lib.gq.size(), 2 * c.S + 1);
      for (long j : {1L, 2L, static_cast<long>(c.S), 2L * c.S})
        {
          const StripReference ref  = reference_corrections(c.S, c.B, j);
          const StripReference ref2 = reference_corrections(c.S, c.B, j, 0.5L, 1e-15L);
          ASSERT_TRUE(ref.converged && ref2.converged) << "S " << c.S << " B " << c.B << " j " << j;
          const double got[3] = {lib.delta_gp[j], lib.gc[j], lib.gq[j]};
          for (int k = 0; k < 3; ++k)
            {
              const LD r = ref.value[k];
              // reference self-consistency and its own error estimate
              const LD self = std::fabs(ref.value[k] - ref2.value[k]);
              EXPECT_LE(self, 1e-13L * std::fabs(r) + 1e-24L)
                << names[k] << " reference not converged: S " << c.S << " B " << c.B << " j " << j;
              EXPECT_LE(ref.error_estimate[k], 1e-13L * std::fabs(r) + 1e-23L)
                << names[k] << " reference error estimate: S " << c.S << " B " << c.B << " j " << j;
              max_self = std::max(max_self, static_cast<double>(self / std::max(std::fabs(r), 1e-300L)));

              const LD tol = 1e-14L + 1e-10L * std::fabs(r);
              const LD err = std::fabs(static_cast<LD>(got[k]) - r);
              EXPECT_LE(err, tol) << names[k] << "[" << j << "] S = " << c.S << ", B = " << c.B
                                  << ": got " << got[k] << ", reference "
                                  << static_cast<double>(r) << " (rel err "
                                  << static_cast<double>(err / std::fabs(r)) << ")";
              max_err[k] = std::max(max_err[k], static_cast<double>(err / std::fabs(r)));
              std::printf("[ detail   ] S=%2u B=%-6g j=%2ld %-8s lib % .16e ref % .16Le rel %.2e\n",
                          c.S, c.B, j, names[k], got[k], r, static_cast<double>(err / std::fabs(r)));
            }
        }
    }
  std::printf("[ measured ] strip corrections vs adaptive GK: max rel err delta_gp %.2e, gc %.2e, "
              "gq %.2e; reference self-consistency %.2e\n",
              max_err[0], max_err[1], max_err[2], max_self);
}

// =================================================================== 4. stability
TEST(KernelsIndependent, StripCorrectionsStableUnderQuadratureRefinement)
{
  // beta_max 45 -> 60 (the neglected tail is ~ (1 + beta) e^-beta ~ 1e-18), and panels
  // halved (phase per panel 2 -> 1 rad, width 0.5 -> 0.25): results must not move by more
  // than 1e-12 relative (abs floor 1e-15), i.e. the default rule is converged to that level.
  bem::QuadratureOptions longer;
  longer.beta_max = 60.0;
  bem::QuadratureOptions finer;
  finer.max_phase_per_panel = 1.0;
  finer.max_panel_width     = 0.25;
  double max_rel[2]         = {0, 0};
  for (const Case &c : cases)
    {
      const bem::StripCorrections base = bem::compute_strip_corrections(c.S, c.B);
      const bem::StripCorrections alt[2] = {bem::compute_strip_corrections(c.S, c.B, longer),
                                            bem::compute_strip_corrections(c.S, c.B, finer)};
      EXPECT_GT(alt[1].n_quadrature_points, base.n_quadrature_points);
      for (int a = 0; a < 2; ++a)
        for (unsigned j = 0; j <= 2 * c.S; ++j)
          {
            const double b3[3] = {base.delta_gp[j], base.gc[j], base.gq[j]};
            const double a3[3] = {alt[a].delta_gp[j], alt[a].gc[j], alt[a].gq[j]};
            for (int k = 0; k < 3; ++k)
              {
                const double d = std::fabs(a3[k] - b3[k]);
                EXPECT_LE(d, 1e-15 + 1e-12 * std::fabs(b3[k]))
                  << (a == 0 ? "beta_max 60" : "finer panels") << ", component " << k
                  << ", S = " << c.S << ", B = " << c.B << ", j = " << j << ": " << b3[k]
                  << " -> " << a3[k];
                if (b3[k] != 0.0)
                  max_rel[a] = std::max(max_rel[a], d / std::fabs(b3[k]));
              }
          }
    }
  std::printf("[ measured ] max rel change: beta_max 45->60 %.2e, finer panels %.2e\n", max_rel[0],
              max_rel[1]);
}

// =================================================================== 5. thin-strip limit
// Derivation (note 2.2, 3.1, 3.2, 10.7). The strip's normal displacement from a pressure is
//   w_S = (1-nu)/mu * K * p,   K^(xi) = (1 - Cp(2|xi|b))/|xi| = (cosh beta - 1)/(|xi|(beta + sinh beta)).
// K^ is even and analytic in xi (the ratio is odd in beta), with K^(0) = b/2 (Winkler) and no
// xi^2 term (1 - Cp = beta/4 + O(beta^5)); its singularities nearest the real axis are the
// zeros of beta + sinh beta, beta_1 = 2.2507 + 4.2124 i, so K(s) decays like
// exp(-2.106 |s|/b). For the unit triangle T(t) = max(0, 1 - |t|/h):
//   * at x = j h with |j| >= 2, T = 0 within a distance h of x: w_S(j) = O(exp(-2.1 h/b));
//   * at x = 0: w_S(0) = (1-nu)/mu [ b/2 - M1/h + O(exp(-2.1 h/b)) ],  M1 = int K(s)|s| ds;
//   * at x = h (the kink at the foot): w_S(1) = (1-nu)/mu [ M1/(2h) + O(exp) ].
// With |s| = (2/pi) int_0^inf (1 - cos xi s) dxi/xi^2 and beta = 2 xi b,
//   M1 = (2/pi) int_0^inf (K^(0) - K^(xi)) dxi/xi^2 = (4 b^2/pi) kappa1,
//   kappa1 = int_0^inf [1/2 - 2(1 - Cp)/beta] dbeta/beta^2 = 0.0753837366556614...
// By note 3.2, w_S(j) - w_S(0) = (1-nu) h/(pi mu) [ell(j) - ell(0) + delta_gp(j)], so with
// Q(j) = ell(j) - ell(0) + delta_gp[j] and b/h = S B:
//   Q(j) = -(pi/2) S B + 4 kappa1 (S B)^2 + O(exp(-2.1/(S B)))      for |j| >= 2,
//   Q(1) = -(pi/2) S B + 6 kappa1 (S B)^2 + O(exp(-2.1/(S B))).
// The leading term is the Winkler value asked for in 10.7 (w_S(j) - w_S(0) -> -(1-nu) b/(2mu));
// its relative error is (8 kappa1/pi) S B = 0.192 S B for |j| >= 2, i.e. first order in B.
namespace
{
  LD kappa1_reference()
  {
    // Integrand [1/2 - 2(1 - Cp)/b]/b^2 = N(b) / (2 b^3 (b + sinh b)),
    // N = b (b + sinh b) - 4 (cosh b - 1) = sum_{m>=3} (2m - 4) b^(2m)/(2m)!  (all terms
    // positive: the series is used for b < 4, where the direct form cancels).
    auto f = [](LD b) -> Vec<1> {
      LD n;
      if (b < 4.0L)
        {
          n       = 0.0L;
          LD term = b * b * b * b / 24.0L; // b^4/4!
          for (int m = 3; m < 60; ++m)
            {
              term *= b * b / ((2.0L * m - 1.0L) * (2.0L * m)); // b^(2m)/(2m)!
              n += (2.0L * m - 4.0L) * term;
              if (term < 1e-25L * n)
                break;
            }
        }
      else
        n = b * (b + std::sinh(b)) - 4.0L * (std::cosh(b) - 1.0L);
      return {{n / (2.0L * b * b * b * (b + std::sinh(b)))}};
    };
    const auto r = Adaptive<1>::integrate(f, 0.0L, 60.0L, 0.5L, 1e-16L, 1e-25L);
    // Beyond 60, Cp < 1e-24 and the integrand is 1/(2 b^2) - 2/b^3: int = 1/120 - 1/3600.
    return r.value[0] + 1.0L / 120.0L - 1.0L / 3600.0L;
  }
} // namespace

TEST(KernelsIndependent, ThinStripWinklerLimit)
{
  const LD kappa1 = kappa1_reference();
  // Cross-check of kappa1 with an independent high-precision evaluation (mpmath, 40 digits).
  EXPECT_NEAR(static_cast<double>(kappa1), 0.0753837366556614231, 1e-17);

  // (a) Leading order (Winkler): Q(j)/(-(pi/2) S B) - 1 must be O(S B) and halve when B
  //     halves. Tolerance: |rel err| <= 0.25 S B, from the derived first-order coefficient
  //     8 kappa1/pi = 0.192 (j >= 2) plus margin; for j = 1 the coefficient is 12 kappa1/pi
  //     = 0.288, so 0.35 S B.
  // (b) Second order: Q(j) must match the two-term expansion to 2e-10 absolute. Budget:
  //     delta_gp is required (test above) to 1e-10 relative and is ~2.2 here (it nearly
  //     cancels ell(j) - ell(0)), ell to 1e-15, and the exponential remainder is < 1e-200
  //     for S B <= 0.02.
  const unsigned S_values[] = {2, 4};
  const double   B_values[] = {0.01, 0.002, 0.001};
  for (unsigned S : S_values)
    {
      double prev_rel[3] = {0, 0, 0};
      for (double B : B_values)
        {
          const bem::StripCorrections g = bem::compute_strip_corrections(S, B);
          const LD                    sb = static_cast<LD>(S) * B;
          const LD                    lead = -pi_l / 2.0L * sb;
          for (long j = 1; j <= static_cast<long>(2 * S); ++j)
            {
              const LD q = static_cast<LD>(bem::half_plane_ell(j)) - bem::half_plane_ell(0) +
                           g.delta_gp[j];
              const LD second = lead + (j == 1 ? 6.0L : 4.0L) * kappa1 * sb * sb;
              const double rel = static_cast<double>(q / lead - 1.0L);
              const double coef = j == 1 ? 0.35 : 0.25;
              EXPECT_LE(std::fabs(rel), coef * static_cast<double>(sb))
                << "Winkler limit, S = " << S << ", B = " << B << ", j = " << j;
              EXPECT_NEAR(static_cast<double>(q - second), 0.0, 2e-10)
                << "second-order thin-strip limit, S = " << S << ", B = " << B << ", j = " << j
                << ": Q = " << static_cast<double>(q) << ", predicted "
                << static_cast<double>(second);
              std::printf("[ detail   ] S=%u B=%-6g j=%ld Q=% .12Le Winkler=% .12Le rel %.3e "
                          "2nd-order diff %.2e\n",
                          S, B, j, q, lead, rel, static_cast<double>(q - second));
              if (j == 2)
                {
                  if (prev_rel[0] != 0.0)
                    {
                      // error ratio when B shrinks: first order, ratio = B_prev/B
                      const double ratio = prev_rel[0] / rel;
                      const double expected_ratio = prev_rel[1] / B;
                      EXPECT_NEAR(ratio / expected_ratio, 1.0, 0.02)
                        << "Winkler error does not shrink like B: S = " << S << ", B = " << B;
                    }
                  prev_rel[0] = rel;
                  prev_rel[1] = B;
                }
            }
        }
    }
}
