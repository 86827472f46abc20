#include "compare/compare.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stripcheck::compare
{
  namespace
  {
    // The maximal runs [i, j] of "stick" nodes, in order.
    std::vector<std::pair<std::size_t, std::size_t>> stick_runs(const std::vector<std::string> &state)
    {
      std::vector<std::pair<std::size_t, std::size_t>> runs;
      for (std::size_t i = 0; i < state.size();)
        {
          if (state[i] != "stick")
            {
              ++i;
              continue;
            }
          std::size_t j = i;
          while (j + 1 < state.size() && state[j + 1] == "stick")
            ++j;
          runs.emplace_back(i, j);
          i = j + 1;
        }
      return runs;
    }
  } // namespace

  std::vector<std::pair<double, double>> stick_zones_from_states(const std::vector<double> &x,
                                                                 const std::vector<std::string> &state)
  {
    std::vector<std::pair<double, double>> zones;
    const std::size_t n = x.size();
    for (const auto &[i, j] : stick_runs(state))
      {
        // A neighbour that is open and outside the contact (|x/a| >= 1): the stick zone ends
        // at the contact edge itself (full stick reaches the edge; no node sits there).
        auto boundary = [&](std::size_t in, std::size_t out) {
          if (state[out] == "open" && std::abs(x[out]) >= 1.0)
            return x[out] > 0 ? 1.0 : -1.0;
          return 0.5 * (x[in] + x[out]);
        };
        const double x1 = i == 0 ? x[0] : boundary(i, i - 1);
        const double x2 = j + 1 == n ? x[n - 1] : boundary(j, j + 1);
        zones.emplace_back(x1, x2);
      }
    return zones;
  }

  double peak_between_nodes(const std::vector<double> &x, const std::vector<double> &y)
  {
    if (y.empty())
      return 0.0;
    const auto        top = std::max_element(y.begin(), y.end());
    const std::size_t i   = static_cast<std::size_t>(top - y.begin());
    if (i == 0 || i + 1 >= y.size() || x.size() != y.size())
      return *top;
    // y - y_i = A t^2 + B t (t = x - x_i) through the two neighbours (t0, d0), (t2, d2).
    const double t0 = x[i - 1] - x[i], t2 = x[i + 1] - x[i];
    const double d0 = y[i - 1] - *top, d2 = y[i + 1] - *top;
    const double den = t0 * t2 * (t0 - t2);
    const double A   = (d0 * t2 - d2 * t0) / den;
    const double B   = (d2 * t0 * t0 - d0 * t2 * t2) / den;
    if (!(A < 0.0 && std::isfinite(B)))
      return *top;
    // y_i is the largest of the three, so the vertex -B/(2A) lies between the neighbours.
    return *top - B * B / (4.0 * A);
  }

  std::vector<std::pair<double, double>> stick_zones_between_nodes(const std::vector<double> &x,
                                                                   const std::vector<double> &p,
                                                                   const std::vector<double> &q,
                                                                   const std::vector<std::string> &state,
                                                                   double f, double max_exponent)
  {
    std::vector<std::pair<double, double>> zones = stick_zones_from_states(x, state);
    if (!(f > 0) || !std::isfinite(f))
      return zones;
    const std::size_t n = x.size();
    // The margin m = f p - |q| >= 0 of a stick node; it vanishes on the slip side.
    auto m2 = [&](std::size_t i) {
      const double m = std::max(0.0, f * p[i] - std::abs(q[i]));
      return m * m;
    };
    // Boundary on the side of slip node `out` of the zone [i, j]: m ~ sqrt(distance) at a
    // smooth stick/slip transition (Cattaneo: q = f p - f p*, p* ~ sqrt(c^2 - x^2)), so m^2
    // is linear there and its zero is the boundary. Stick nodes already at the Coulomb limit
    // (m ~ 0: a solver's "stick at the limit") carry no slope and are stepped over; the last
    // two nodes with a positive margin give the line.
    double pmax = 0;
    for (double v : p)
      pmax = std::max(pmax, v);
    const double tiny = 1e-9 * f * std::max(pmax, 1e-300);
    auto sub_node = [&](std::size_t i, std::size_t j, std::size_t out, bool right, double fallback) {
      if (state[out] != "slip")
        return fallback;
      // Innermost-first walk from the boundary into the zone.
      std::vector<std::size_t> pos;
      for (std::size_t k = right ? j : i;; k = right ? k - 1 : k + 1)
        {
          if (std::sqrt(m2(k)) > tiny)
            pos.push_back(k);
          if (pos.size() == 3 || k == (right ? i : j))
            break;
        }
      if (pos.size() < 2)
        return fallback;
      const std::size_t in = pos[0], in2 = pos[1];
      const double      d  = m2(in2) - m2(in);
      if (!(d > 0))
        return fallback;
      const double lo = std::min(x[in], x[out]), hi = std::max(x[in], x[out]);
      const double side = x[out] > x[in] ? 1.0 : -1.0;
      // m = A |c - x|^alpha through a pair (near, far) with m_far / m_near = r > 1:
      // |c - x_near| = |x_near - x_far| / (r^(1/alpha) - 1); alpha = 1/2 is the m^2 line.
      auto zero_from = [&](std::size_t near, std::size_t far, double alpha) {
        const double r = std::sqrt(m2(far) / m2(near));
        return x[near] + side * std::abs(x[near] - x[far]) / (std::pow(r, 1.0 / alpha) - 1.0);
      };
      double alpha = 0.5;
      if (max_exponent > 0.5 && pos.size() == 3 && m2(pos[2]) > m2(in2))
        {
          // The exponent at which the inner pair (in2, pos[2]) puts the zero where the outer
          // pair does: g(alpha) = c_outer(alpha) - c_inner(alpha), bisected in
          // [1/2, max_exponent]; without a sign change, the bound with the smaller |g|.
          auto g = [&](double a) { return zero_from(in, in2, a) - zero_from(in2, pos[2], a); };
          double a0 = 0.5, a1 = max_exponent, g0 = g(a0), g1 = g(a1);
          if (std::isfinite(g0) && std::isfinite(g1))
            {
              if (g0 * g1 > 0)
                alpha = std::abs(g0) <= std::abs(g1) ? a0 : a1;
              else
                {
                  for (int it = 0; it < 60; ++it)
                    {
                      const double am = 0.5 * (a0 + a1), gm = g(am);
                      if (gm * g0 > 0)
                        {
                          a0 = am;
                          g0 = gm;
                        }
                      else
                        a1 = am;
                    }
                  alpha = 0.5 * (a0 + a1);
                }
            }
        }
      const double c = zero_from(in, in2, alpha);
      return std::isfinite(c) ? std::min(hi, std::max(lo, c)) : fallback;
    };
    const auto runs = stick_runs(state);
    for (std::size_t z = 0; z < runs.size() && z < zones.size(); ++z)
      {
        const auto [i, j] = runs[z];
        if (j > i) // at least two stick nodes: the margin's slope can be known
          {
            if (i > 0)
              zones[z].first = sub_node(i, j, i - 1, false, zones[z].first);
            if (j + 1 < n)
              zones[z].second = sub_node(i, j, j + 1, true, zones[z].second);
          }
      }
    return zones;
  }

  double mindlin_deresiewicz_line_energy(double r)
  {
    if (!(r >= 0.0 && r <= 1.0))
      throw std::invalid_argument("Q*/(fP) = " + std::to_string(r) + ": the line-contact energy needs 0 <= r <= 1");
    if (r == 1.0)
      return 0.5;
    // The series where the closed form cancels (r^3/6 out of terms of size r): at r = 0.05
    // its terms fall by 20x each, twelve reach round-off.
    if (r < 0.05)
      {
        double sum = 0, rn = r * r;
        for (int n = 3; n <= 16; ++n)
          {
            rn *= r;
            sum += rn / (n * (n - 1.0));
          }
        return sum;
      }
    return r - 0.5 * r * r + (1.0 - r) * std::log1p(-r);
  }

  double interpolate(const std::vector<double> &x, const std::vector<double> &y, double t)
  {
    const std::size_t n = x.size();
    if (n == 0 || t < x.front() || t > x.back())
      return 0.0;
    if (n == 1)
      return y[0];
    std::size_t i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), t) - x.begin());
    i = std::min(std::max<std::size_t>(i, 1), n - 1) - 1;
    const double h = x[i + 1] - x[i];
    auto secant = [&](std::size_t k) { return (y[k + 1] - y[k]) / (x[k + 1] - x[k]); };
    // Fritsch-Carlson slopes: harmonic mean of neighbouring secants, 0 at a local extremum.
    auto slope = [&](std::size_t k) {
      if (k == 0)
        return secant(0);
      if (k == n - 1)
        return secant(n - 2);
      const double s0 = secant(k - 1), s1 = secant(k);
      if (s0 * s1 <= 0)
        return 0.0;
      const double w0 = 2 * (x[k + 1] - x[k]) + (x[k] - x[k - 1]), w1 = (x[k + 1] - x[k]) + 2 * (x[k] - x[k - 1]);
      return (w0 + w1) / (w0 / s0 + w1 / s1);
    };
    const double u = (t - x[i]) / h, u2 = u * u, u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * y[i] + (u3 - 2 * u2 + u) * h * slope(i) + (-2 * u3 + 3 * u2) * y[i + 1] +
           (u3 - u2) * h * slope(i + 1);
  }

  double interpolate_traction(const std::vector<double> &x, const std::vector<double> &y, double t)
  {
    // Contact tractions vanish like sqrt(1 - (x/a)^2) at smooth edges: interpolate
    // g = y / sqrt(1 - x^2), which is smooth, over the nodes strictly inside the contact,
    // extend g to the edges linearly, and multiply back.
    if (!(std::abs(t) < 1.0))
      return 0.0;
    std::vector<double> xi, g;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (std::abs(x[i]) < 1.0 - 1e-12)
        {
          xi.push_back(x[i]);
          g.push_back(y[i] / std::sqrt(1.0 - x[i] * x[i]));
        }
    if (xi.size() < 2)
      return 0.0;
    const std::size_t n = xi.size();
    const double g_left = g[0] + (g[0] - g[1]) * (-1.0 - xi[0]) / (xi[0] - xi[1]);
    const double g_right = g[n - 1] + (g[n - 1] - g[n - 2]) * (1.0 - xi[n - 1]) / (xi[n - 1] - xi[n - 2]);
    xi.insert(xi.begin(), -1.0);
    g.insert(g.begin(), g_left);
    xi.push_back(1.0);
    g.push_back(g_right);
    return interpolate(xi, g, t) * std::sqrt(1.0 - t * t);
  }

  std::vector<double> x_over_reference_a(const TractionProfile &p, const TractionProfile &ref)
  {
    // Same load, so the same a_H: x/a_ref = (x/a)(a/a_H)/(a_ref/a_H).
    std::vector<double> x;
    for (double v : p.x_over_a)
      x.push_back(v * p.a_over_aH / ref.a_over_aH);
    return x;
  }

  TractionDifference traction_difference_at(const TractionProfile &ref, const TractionProfile &other, bool shear,
                                            const std::vector<double> &t_over_ref_a)
  {
    // Each profile is interpolated in its own x/a (edge factor sqrt(1 - (x/a)^2)) and
    // evaluated at the same physical point, t in x/a_ref -> t a_ref/a_other in x/a_other.
    const std::vector<double> &xr = ref.x_over_a, &xo = other.x_over_a;
    const double scale = ref.a_over_aH / other.a_over_aH;
    const std::vector<double> &yr = shear ? ref.q_over_pH : ref.p_over_pH;
    const std::vector<double> &yo = shear ? other.q_over_pH : other.p_over_pH;
    // Every other node (keeping both ends) for the interpolation-error estimate.
    auto thin = [](const std::vector<double> &v) {
      std::vector<double> w;
      for (std::size_t i = 0; i < v.size(); i += 2)
        w.push_back(v[i]);
      if ((v.size() - 1) % 2)
        w.push_back(v.back());
      return w;
    };
    const auto xr2 = thin(xr), yr2 = thin(yr), xo2 = thin(xo), yo2 = thin(yo);
    TractionDifference d;
    d.difference.reserve(t_over_ref_a.size());
    d.interpolation_error.reserve(t_over_ref_a.size());
    for (const double t : t_over_ref_a)
      {
        const double a = interpolate_traction(xr, yr, t), b = interpolate_traction(xo, yo, t * scale);
        d.difference.push_back(b - a);
        // The change from every other node is the error at twice the spacing; at the
        // interpolant's order (at least 2: the monotone limiter flattens extrema) the error
        // at the nodes' own spacing is a third of it.
        d.interpolation_error.push_back((std::abs(interpolate_traction(xr2, yr2, t) - a) +
                                         std::abs(interpolate_traction(xo2, yo2, t * scale) - b)) / 3.0);
      }
    return d;
  }

  TractionDiscrepancy traction_discrepancy(const TractionProfile &ref, const TractionProfile &other, bool shear,
                                           unsigned int n)
  {
    if (n < 3)
      throw std::invalid_argument("traction_discrepancy: n = " + std::to_string(n) + ": must be >= 3");
    // Over the union of both contacts (the other may be wider), per unit length of the
    // reference's contact (2 a_ref).
    const double X  = std::max(1.0, other.a_over_aH / ref.a_over_aH);
    const double dx = 2.0 * X / (n - 1);
    std::vector<double> t(n);
    for (unsigned int k = 0; k < n; ++k)
      t[k] = -X + k * dx;
    const TractionDifference diff = traction_difference_at(ref, other, shear, t);
    TractionDiscrepancy d;
    double sum = 0, sum_interp = 0;
    for (unsigned int k = 0; k < n; ++k)
      {
        const double e = std::abs(diff.difference[k]), err = diff.interpolation_error[k];
        const double w = (k == 0 || k + 1 == n) ? 0.5 : 1.0;
        sum += w * e * e * dx;
        if (e > d.linf)
          {
            d.linf      = e;
            d.x_of_linf = t[k];
          }
        d.interpolation_error = std::max(d.interpolation_error, err);
        sum_interp += w * err * err * dx;
      }
    d.l2                     = std::sqrt(sum / 2.0); // RMS per unit reference contact width
    d.interpolation_error_l2 = std::sqrt(sum_interp / 2.0);
    return d;
  }
  namespace
  {
    // Johnson eq. 4.50: m^2, n^2 = (sqrt((a^2 - x^2 + z^2)^2 + 4 x^2 z^2) +- (a^2 - x^2 + z^2))/2,
    // m with the sign of z, and n here with the sign of -x: the signs of the x-odd terms are
    // fixed by the integrated Flamant solution (tests/unit/test_half_plane.cc), not by memory
    // of a printed convention.
    std::pair<double, double> mcewen_m_n(double x, double z, double a)
    {
      const double k = a * a - x * x + z * z, r = std::sqrt(k * k + 4 * x * x * z * z);
      const double m = std::sqrt(std::max(0.0, 0.5 * (r + k))), n = std::sqrt(std::max(0.0, 0.5 * (r - k)));
      return {z < 0 ? -m : m, x < 0 ? n : -n};
    }
  } // namespace

  HalfPlaneStress half_plane_hertz_pressure(double x, double z, double a, double p0)
  {
    const auto [m, n] = mcewen_m_n(x, z, a);
    const double d    = m * m + n * n;
    HalfPlaneStress s;
    if (!(d > 0)) // on the surface at the edge: p = 0 there
      return s;
    s.sigma_x = -(p0 / a) * (m * (1 + (z * z + n * n) / d) - 2 * z);
    s.sigma_z = -(p0 / a) * m * (1 - (z * z + n * n) / d);
    s.tau_xz  = (p0 / a) * n * ((m * m - z * z) / d);
    return s;
  }

  HalfPlaneStress half_plane_hertz_shear(double x, double z, double a, double q0)
  {
    const auto [m, n] = mcewen_m_n(x, z, a);
    const double d    = m * m + n * n;
    HalfPlaneStress s;
    if (!(d > 0))
      return s;
    s.sigma_x = -(q0 / a) * (n * (2 - (z * z - m * m) / d) + 2 * x); // surface: -2 q0 x/a inside
    s.sigma_z = (q0 / a) * n * ((m * m - z * z) / d);
    s.tau_xz  = -(q0 / a) * (m * (1 + (z * z + n * n) / d) - 2 * z);
    return s;
  }

  HalfPlaneStress half_plane_cattaneo_mindlin(double x, double z, double a, double p0, double f, double c)
  {
    HalfPlaneStress s = half_plane_hertz_pressure(x, z, a, p0);
    if (f == 0.0 || c >= a)
      return s;
    const HalfPlaneStress q1 = half_plane_hertz_shear(x, z, a, f * p0);
    s.sigma_x += q1.sigma_x;
    s.sigma_z += q1.sigma_z;
    s.tau_xz += q1.tau_xz;
    if (c > 0)
      {
        const HalfPlaneStress q2 = half_plane_hertz_shear(x, z, c, f * p0 * c / a);
        s.sigma_x -= q2.sigma_x;
        s.sigma_z -= q2.sigma_z;
        s.tau_xz -= q2.tau_xz;
      }
    return s;
  }
} // namespace stripcheck::compare
