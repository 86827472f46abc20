// The half-plane closed forms (compare::half_plane_*) against an independent evaluation:
// the Flamant solution for a line force (Johnson, Contact Mechanics, eqs. 2.15 and 2.19)
// integrated numerically over the traction, at points inside and outside the contact width.
#include "compare/compare.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
  // Flamant, depth z > 0 below the surface: a normal force P (compressive) and a tangential
  // force Q in +x at s, stresses at (x, z).
  stripcheck::compare::HalfPlaneStress flamant(double x, double z, double s, double P, double Q)
  {
    const double X = x - s, r4 = (X * X + z * z) * (X * X + z * z), k = -2.0 / M_PI / r4;
    return {k * (P * X * X * z + Q * X * X * X), k * (P * z * z * z + Q * X * z * z),
            k * (P * X * z * z + Q * X * X * z)};
  }

  // The traction integrated with s = w sin(theta) (the square-root ends become smooth), by
  // the midpoint rule on 40000 points; a point no closer than 0.1 a to the surface.
  stripcheck::compare::HalfPlaneStress integrated(double x, double z, double w, double p0, double q0)
  {
    stripcheck::compare::HalfPlaneStress out;
    const int n = 40000;
    for (int i = 0; i < n; ++i)
      {
        const double t = -M_PI / 2 + M_PI * (i + 0.5) / n, s = w * std::sin(t);
        const double weight = w * std::cos(t) * std::cos(t) * M_PI / n; // sqrt(1 - s^2/w^2) ds
        const auto   f      = flamant(x, z, s, p0 * weight, q0 * weight);
        out.sigma_x += f.sigma_x;
        out.sigma_z += f.sigma_z;
        out.tau_xz += f.tau_xz;
      }
    return out;
  }
} // namespace

TEST(HalfPlane, McEwenClosedFormsMatchIntegratedFlamant)
{
  const double a = 1.3, p0 = 2.0, q0 = 0.5;
  double worst = 0;
  for (double x : {0.0, 0.4, -0.9, 1.2, 2.5})
    for (double z : {0.13, 0.5, 0.78, 1.6, 4.0})
      {
        const auto cp = stripcheck::compare::half_plane_hertz_pressure(x, z, a, p0);
        const auto ip = integrated(x, z, a, p0, 0.0);
        const auto cq = stripcheck::compare::half_plane_hertz_shear(x, z, a, q0);
        const auto iq = integrated(x, z, a, 0.0, q0);
        const char *names[] = {"pressure sigma_x", "pressure sigma_z", "pressure tau_xz",
                               "shear sigma_x",    "shear sigma_z",    "shear tau_xz"};
        int         k       = 0;
        for (auto [c, i] : {std::pair{cp.sigma_x, ip.sigma_x}, std::pair{cp.sigma_z, ip.sigma_z},
                            std::pair{cp.tau_xz, ip.tau_xz}, std::pair{cq.sigma_x, iq.sigma_x},
                            std::pair{cq.sigma_z, iq.sigma_z}, std::pair{cq.tau_xz, iq.tau_xz}})
          {
            // The midpoint rule on the smooth integrand: far below 1e-6 p0 (measured ~1e-9).
            const char *name = names[k++];
            EXPECT_NEAR(c, i, 1e-6 * p0) << name << ", x = " << x << ", z = " << z;
            worst = std::max(worst, std::abs(c - i));
          }
      }
  RecordProperty("worst_difference", std::to_string(worst));
}

TEST(HalfPlane, SurfaceValuesAreTheTractions)
{
  // At z -> 0 inside the contact: sigma_z = -p, tau_xz = -q, and (Johnson 4.48) sigma_x = -p
  // under the pressure alone.
  const double a = 1.0, p0 = 1.0, f = 0.3, c = 0.6, z = 1e-9;
  for (double x : {0.0, 0.3, -0.5, 0.8})
    {
      const double p = p0 * std::sqrt(1 - x * x);
      const auto   s = stripcheck::compare::half_plane_hertz_pressure(x, z, a, p0);
      EXPECT_NEAR(s.sigma_z, -p, 1e-6);
      EXPECT_NEAR(s.sigma_x, -p, 1e-6);
      const double q = f * p0 * (std::sqrt(1 - x * x) - (std::abs(x) < c ? (c / a) * std::sqrt(1 - x * x / (c * c)) : 0));
      EXPECT_NEAR(stripcheck::compare::half_plane_cattaneo_mindlin(x, z, a, p0, f, c).tau_xz, -q, 1e-6) << x;
    }
}
