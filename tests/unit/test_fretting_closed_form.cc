// The 2D Mindlin-Deresiewicz energy per cycle (compare::mindlin_deresiewicz_line_energy),
// derived in the README from the monotonic compliance by Masing's rule, checked here against
// the other route: the work of f p on the Cattaneo slip, integrated numerically.
#include "compare/compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace
{
  // W* = 4 W_mono pi mu/(4 (1-nu) f^2 P^2) = (16/pi) int_g^1 sqrt(1 - s^2) G(s) ds, g = c/a =
  // sqrt(1 - r), with the Cattaneo slip of a cylinder (2 (1-nu) f p0/(mu a)) a^2 G(s),
  // G(s) = (s sqrt(s^2 - g^2) - g^2 ln((s + sqrt(s^2 - g^2))/g))/2, and p = p0 sqrt(1 - s^2).
  // Composite Gauss-Legendre after s = g + (1 - g)(3t^2 - 2t^3), which smooths both ends'
  // square roots.
  double by_slip_integral(double r)
  {
    const double g = std::sqrt(1.0 - r);
    auto G = [&](double s) {
      const double d = std::sqrt(std::max(0.0, s * s - g * g));
      return g > 0 ? 0.5 * (s * d - g * g * std::log((s + d) / g)) : 0.5 * s * s;
    };
    const double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
    const double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                          0.2369268850561891};
    const int    n = 400;
    double       sum = 0;
    for (int k = 0; k < n; ++k)
      for (int i = 0; i < 5; ++i)
        {
          const double t = (k + 0.5 + 0.5 * xg[i]) / n, s = g + (1 - g) * (3 * t * t - 2 * t * t * t);
          const double ds = (1 - g) * (6 * t - 6 * t * t) / n;
          sum += 0.5 * wg[i] * std::sqrt(std::max(0.0, 1 - s * s)) * G(s) * ds;
        }
    return 16.0 / M_PI * sum;
  }
} // namespace

TEST(MindlinDeresiewiczLine, ClosedFormEqualsTheSlipWorkIntegral)
{
  // Tolerance: 1e-9 relative, the quadrature's own error (400 panels of 5 points; the
  // integrand is smooth after the substitution), far below any solver's discretisation error.
  for (double r : {0.05, 0.1, 0.3, 0.5, 0.6, 0.8, 0.95, 0.999})
    EXPECT_NEAR(stripcheck::compare::mindlin_deresiewicz_line_energy(r), by_slip_integral(r),
                1e-9 * by_slip_integral(r))
      << "r = " << r;
}

TEST(MindlinDeresiewiczLine, LimitsAndSmallAmplitudeLaw)
{
  using stripcheck::compare::mindlin_deresiewicz_line_energy;
  EXPECT_EQ(mindlin_deresiewicz_line_energy(0.0), 0.0);
  EXPECT_DOUBLE_EQ(mindlin_deresiewicz_line_energy(1.0), 0.5);
  // r^3/6 (1 + r/2 + ...): the relative deviation from r^3/6 is r/2 to first order.
  for (double r : {1e-4, 1e-3, 1e-2})
    EXPECT_NEAR(mindlin_deresiewicz_line_energy(r) / (r * r * r / 6.0) - 1.0, r / 2.0, r * r) << "r = " << r;
  // The series branch (r < 0.05) and the closed form meet continuously: 1e-10 relative covers
  // the slope r^2/2 over the 1e-12 step (6e-11 relative) and the closed form's cancellation
  // (about 1e-12 relative at r = 0.05).
  EXPECT_NEAR(mindlin_deresiewicz_line_energy(0.05 - 1e-12), mindlin_deresiewicz_line_energy(0.05),
              1e-10 * mindlin_deresiewicz_line_energy(0.05));
  EXPECT_THROW(mindlin_deresiewicz_line_energy(-0.1), std::invalid_argument);
  EXPECT_THROW(mindlin_deresiewicz_line_energy(1.1), std::invalid_argument);
}
