#include "meshes/meshes.h"

#include <deal.II/grid/tria.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace stripcheck::meshes
{
  namespace
  {
    std::string fmt(double v)
    {
      std::ostringstream s;
      s << v;
      return s.str();
    }
    void require(bool ok, const std::string &field, double value, const std::string &rule)
    {
      if (!ok)
        throw std::invalid_argument("mesh '" + field + "' = " + fmt(value) + ": " + rule);
    }

    // 0, h, 2h, .., n_u h, then cells growing by q until the last point reaches `length`.
    std::vector<double> graded_points(double h, unsigned int n_uniform, double q, double length)
    {
      std::vector<double> x{0.0};
      for (unsigned int i = 1; i <= n_uniform; ++i)
        x.push_back(i * h);
      double s = h;
      while (x.back() < length * (1 - 1e-12))
        {
          s *= q;
          x.push_back(x.back() + s);
        }
      return x;
    }

    // `prefix` (increasing from 0), continued by increments growing by q from its last one,
    // capped at `cap`, to end exactly at `length` (the increments after the prefix scaled).
    std::vector<double> continued_points(std::vector<double> prefix, double q, double cap, double length)
    {
      const std::size_t n0 = prefix.size();
      double s = n0 > 1 ? prefix[n0 - 1] - prefix[n0 - 2] : cap;
      std::vector<double> inc;
      double sum = 0, rest = length - prefix.back();
      while (sum < rest * (1 - 1e-12))
        {
          s = std::min(cap, s * q);
          inc.push_back(s);
          sum += s;
        }
      // Drop the last increment when that ends closer to the end, then scale to end there.
      if (inc.size() > 1 && std::abs(sum - inc.back() - rest) < std::abs(sum - rest))
        {
          sum -= inc.back();
          inc.pop_back();
        }
      double x = prefix.back();
      for (double v : inc)
        prefix.push_back(x += v * rest / sum);
      prefix.back() = length;
      return prefix;
    }

    std::size_t first_at_or_beyond(const std::vector<double> &x, double length)
    {
      for (std::size_t i = 0; i < x.size(); ++i)
        if (x[i] >= length * (1 - 1e-12))
          return i;
      return x.size() - 1;
    }

    // Spec::contact_zone_offset's weight at distance d from the contact centre in x, or from
    // the contact face in depth: 1 within 1.25 a_H (Spec::uniform_zone_factor a_H), falling
    // linearly to 0 at twice that.
    double offset_weight(const Spec &s, double d)
    {
      return std::clamp(2.0 - std::abs(d) / (s.uniform_zone_factor * s.hertz_half_width), 0.0, 1.0);
    }
  } // namespace

  double axis_line_x(const Spec &s, double y)
  {
    return s.contact_zone_offset * offset_weight(s, y - s.strip_semi_thickness);
  }

  void check(const Spec &s)
  {
    require(std::isfinite(s.strip_semi_thickness) && s.strip_semi_thickness > 0, "strip semi-thickness",
            s.strip_semi_thickness, "must be > 0");
    require(std::isfinite(s.hertz_half_width) && s.hertz_half_width > 0, "Hertz half-width",
            s.hertz_half_width, "must be > 0");
    require(std::isfinite(s.elements_per_hertz_half_width) && s.elements_per_hertz_half_width >= 1 &&
              s.elements_per_hertz_half_width <= 1000,
            "elements per Hertz half-width", s.elements_per_hertz_half_width, "must satisfy 1 <= N <= 1000");
    require(std::isfinite(s.strip_length_factor) && s.strip_length_factor > 0, "strip length factor",
            s.strip_length_factor, "must be > 0");
    require(std::isfinite(s.roller_size_factor) && s.roller_size_factor >= 2, "roller size factor",
            s.roller_size_factor, "must be >= 2");
    require(std::isfinite(s.grading_ratio) && s.grading_ratio > 1 && s.grading_ratio <= 2, "grading ratio",
            s.grading_ratio, "must satisfy 1 < q <= 2");
    require(std::isfinite(s.uniform_zone_factor) && s.uniform_zone_factor >= 1.25 && s.uniform_zone_factor <= 4,
            "uniform zone factor", s.uniform_zone_factor, "must satisfy 1.25 <= factor <= 4");
    if (s.roller == Roller::disc)
      {
        require(s.uniform_zone_factor == 1.25, "uniform zone factor", s.uniform_zone_factor,
                "must be 1.25 for the disc roller (its paired rim)");
        require(std::isfinite(s.roller_radius) && s.roller_radius > 0, "roller radius", s.roller_radius,
                "must be > 0 for the disc roller");
        require(s.hertz_half_width <= 0.25 * s.roller_radius, "a_H/R", s.hertz_half_width / s.roller_radius,
                "must be <= 0.25 for the disc roller (its paired rim, the contact zone 1.25 a_H, must lie "
                "within |x| <= R/2)");
        require(std::isfinite(s.hub_radius_factor) && s.hub_radius_factor > 0 && s.hub_radius_factor <= 0.5,
                "hub radius factor", s.hub_radius_factor, "must satisfy 0 < r_h/R <= 0.5");
        require(std::isfinite(s.max_element_factor) && s.max_element_factor > 0 && s.max_element_factor <= 0.5,
                "max element factor", s.max_element_factor, "must satisfy 0 < h_far/R <= 0.5");
        require(s.hertz_half_width / s.elements_per_hertz_half_width < s.max_element_factor * s.roller_radius,
                "elements per Hertz half-width", s.elements_per_hertz_half_width,
                "must make h = a_H/N smaller than the disc's far cells (max element factor R)");
      }
    require(std::isfinite(s.contact_zone_offset) &&
              std::abs(s.contact_zone_offset) <= 0.5 * (1 + 1e-9) * s.hertz_half_width / s.elements_per_hertz_half_width,
            "contact zone offset", s.contact_zone_offset, "must satisfy |offset| <= h/2 = a_H/(2N)");
    require(s.contact_zone_offset == 0 || s.full_width, "contact zone offset", s.contact_zone_offset,
            "must be 0 in the half model (its x = 0 is the symmetry line)");
    const double b_over_aH = s.strip_semi_thickness / s.hertz_half_width;
    require(b_over_aH >= 1e-3 && b_over_aH <= 1e4, "b/a_H", b_over_aH,
            "must lie in [1e-3, 1e4] for the finite-element mesh");
  }

  Info build(const Spec &s, dealii::Triangulation<2, 2> &tria)
  {
    check(s);
    const double b  = s.strip_semi_thickness;
    const double aH = s.hertz_half_width;
    const double h  = aH / s.elements_per_hertz_half_width;
    const double zone      = s.uniform_zone_factor;
    const auto   n_uniform = static_cast<unsigned int>(std::ceil(zone * s.elements_per_hertz_half_width - 1e-9));
    const double strip_length = zone * aH + s.strip_length_factor * b;
    const double roller_size  = s.roller_size_factor * aH;

    const bool   disc = s.roller == Roller::disc;
    const double R    = s.roller_radius;
    const std::vector<double> xs =
      graded_points(h, n_uniform, s.grading_ratio, std::max(strip_length, disc ? 0.5 * R : roller_size));
    const std::size_t nx_s = first_at_or_beyond(xs, strip_length);
    const std::size_t n_r  = first_at_or_beyond(xs, roller_size);

    // Strip: depth below the top, uniform h near the contact, graded to the base exactly.
    std::vector<double> depth{0.0};
    const double U = n_uniform * h;
    if (b <= U * (1 + 1e-12))
      {
        // A strip within the uniform zone: layers of height h_y from the contact face down,
        // the last one taking the remainder (merged into the layer above when under half a
        // layer). So the mesh near the contact is the same in units of h on every N, as the
        // error estimate's levels need (fem.h: their edge at the same fraction of an
        // element): only the base layer differs. With b split into ceil(b/h) equal layers
        // instead, their height jumped against h from level to level, and at b/a = 0.5 the
        // edge's extrapolations from different levels scattered by 1e-3 in a/a_H (bars of
        // 7e-3 at N = 8); with these layers they fall smoothly, and the a/a_H bars on the
        // estimates battery are 3e-4 to 1.8e-3 for b/a >= 0.3 (measured 2026-12-16). h_y = h/2 in strips up to b = a_H/2, whose
        // through-thickness field varies on the scale b: at b/a_H = 0.43, N = 8, a/a_H
        // moves by 2.7e-4 from 5 equal layers to 24 and by 1.7e-5 from 12 to 24, and with
        // layers h tall the adhesive b/a = 0.34 levels still scattered (a/a_H bar 5.4e-3,
        // against 8.2e-4 with h/2). Thicker strips keep h_y = h: at b/a = 1, layers h/2
        // gave bars alike (Mindlin N = 8: a/a_H 1.0e-3 with h/2, 1.4e-3 with h; p_max 2.0e-3
        // and 6.6e-4) for 23 % more cells and 23 % more time at N = 32.
        const double hy = b <= 0.5 * aH ? 0.5 * h : h;
        auto         n  = std::max(1u, static_cast<unsigned int>(std::floor(b / hy + 1e-9)));
        if (b - n * hy > 0.5 * hy)
          ++n;
        for (unsigned int j = 1; j < n; ++j)
          depth.push_back(j * hy);
        depth.push_back(b);
      }
    else
      {
        for (unsigned int j = 1; j <= n_uniform; ++j)
          depth.push_back(j * h);
        std::vector<double> inc;
        double sum = 0, c = h;
        while (sum < b - U)
          {
            c *= s.grading_ratio;
            inc.push_back(c);
            sum += c;
          }
        // Drop the last increment when that ends closer to b, then scale to end at b.
        if (inc.size() > 1 && std::abs(sum - inc.back() - (b - U)) < std::abs(sum - (b - U)))
          {
            sum -= inc.back();
            inc.pop_back();
          }
        double d = U;
        for (double v : inc)
          depth.push_back(d += v * (b - U) / sum);
        depth.back() = b;
      }
    std::vector<double> ys(depth.rbegin(), depth.rend());
    for (double &y : ys)
      y = b - y;
    ys.front() = 0.0;
    ys.back()  = b;
    const std::size_t ny_s = ys.size() - 1;

    std::vector<dealii::Point<2>>    vertices;
    std::vector<dealii::CellData<2>> cells;
    // The x grid of a body reaching xs[nx]: 0..xs[nx], or mirrored -xs[nx]..xs[nx].
    auto x_grid = [&](std::size_t nx) {
      std::vector<double> g;
      if (s.full_width)
        for (std::size_t i = nx; i > 0; --i)
          g.push_back(-xs[i]);
      for (std::size_t i = 0; i <= nx; ++i)
        g.push_back(xs[i]);
      return g;
    };
    auto add_body = [&](std::size_t nx_half, const std::vector<double> &yv, std::size_t ny, double y0,
                        unsigned int material) {
      const std::vector<double> xg = x_grid(nx_half);
      const std::size_t         nx = xg.size() - 1;
      const auto base = static_cast<unsigned int>(vertices.size());
      for (std::size_t j = 0; j <= ny; ++j)
        for (std::size_t i = 0; i <= nx; ++i)
          vertices.emplace_back(xg[i], y0 + yv[j]);
      auto vid = [&](std::size_t i, std::size_t j) { return base + static_cast<unsigned int>(j * (nx + 1) + i); };
      for (std::size_t j = 0; j < ny; ++j)
        for (std::size_t i = 0; i < nx; ++i)
          {
            dealii::CellData<2> c;
            c.vertices    = {vid(i, j), vid(i + 1, j), vid(i, j + 1), vid(i + 1, j + 1)};
            c.material_id = material;
            cells.push_back(c);
          }
    };
    add_body(nx_s, ys, ny_s, 0.0, strip_material);
    double       x_paired = 0, hub = 0;
    std::size_t  n_disc_cells = 0, disc_rim_begin = 0, disc_rim_end = 0; // the rim's vertex range
    if (!disc)
      add_body(n_r, xs, n_r, b, roller_material);
    else
      {
        // The disc (file comment). Arc length along the rim from the bottom: the strip's x
        // grid (arc R asin(x/R)) while x <= R/2 and its cells are below the far size, then
        // growing to the far size and on to the top (pi R). Depth from the rim: the same
        // grid, then growing to the hub.
        const double cap = s.max_element_factor * R;
        hub              = s.hub_radius_factor * R;
        std::vector<double> x_rim{0.0}, depth{0.0};
        for (std::size_t i = 1; i < xs.size() && xs[i] <= 0.5 * R && xs[i] - xs[i - 1] <= cap; ++i)
          x_rim.push_back(xs[i]);
        for (std::size_t i = 1; i < xs.size() && xs[i] <= 0.5 * (R - hub) && xs[i] - xs[i - 1] <= cap; ++i)
          depth.push_back(xs[i]);
        x_paired = x_rim.back();
        std::vector<double> arc;
        for (double x : x_rim)
          arc.push_back(R * std::asin(x / R));
        arc   = continued_points(arc, s.grading_ratio, cap, M_PI * R);
        depth = continued_points(depth, s.grading_ratio, cap, R - hub);
        // Rays: (sin, cos) of the angle phi from the downward vertical; the paired ones
        // exactly through x_i (sin = x_i/R).
        std::vector<double> sn, cs;
        for (std::size_t i = 0; i < arc.size(); ++i)
          {
            const double phi = arc[i] / R;
            if (i < x_rim.size())
              {
                sn.push_back(x_rim[i] / R);
                cs.push_back(std::sqrt(1 - sn.back() * sn.back()));
              }
            else
              {
                sn.push_back(i + 1 == arc.size() ? 0.0 : std::sin(phi));
                cs.push_back(i + 1 == arc.size() ? -1.0 : std::cos(phi));
              }
          }
        // Full model: phi from -pi to pi, the ray at +-pi shared (a closed ring).
        // rx: the rim vertex's x, exactly the strip's x_i on the paired rays.
        std::vector<double> rs, rc, rx; // rays in counter-clockwise order about the centre
        auto rim_x = [&](std::size_t i) { return i < x_rim.size() ? x_rim[i] : R * sn[i]; };
        if (s.full_width)
          for (std::size_t i = sn.size() - 1; i > 0; --i)
            {
              rs.push_back(-sn[i]);
              rc.push_back(cs[i]);
              rx.push_back(-rim_x(i));
            }
        for (std::size_t i = 0; i < sn.size(); ++i)
          {
            rs.push_back(sn[i]);
            rc.push_back(cs[i]);
            rx.push_back(rim_x(i));
          }
        const std::size_t n_rays = s.full_width ? rs.size() - 1 : rs.size(); // distinct rays
        const std::size_t n_seg  = s.full_width ? n_rays : n_rays - 1;
        const std::size_t nd     = depth.size() - 1;
        const auto        base   = static_cast<unsigned int>(vertices.size());
        disc_rim_begin           = base;
        disc_rim_end             = base + n_rays; // j = 0
        for (std::size_t j = 0; j <= nd; ++j)
          for (std::size_t i = 0; i < n_rays; ++i)
            {
              // x = (R - t) sin phi; y = b + t cos phi + R (1 - cos phi), the last term
              // written as R sin^2/(1 + cos) (no cancellation near the contact; cos = -1 at
              // the top ray, where sin = 0 exactly: 2R).
              const double t = depth[j], sv = rs[i], cv = rc[i];
              const double one_minus_cos = cv > 0 ? sv * sv / (1 + cv) : 1 - cv;
              const double x = j == 0 ? rx[i] : (R - t) * sv;
              vertices.emplace_back(x, b + t * cv + R * one_minus_cos);
            }
        auto vid = [&](std::size_t i, std::size_t j) {
          return base + static_cast<unsigned int>(j * n_rays + (i % n_rays));
        };
        for (std::size_t j = 0; j < nd; ++j)
          for (std::size_t i = 0; i < n_seg; ++i)
            {
              // Lexicographic: direction 1 along the rays' counter-clockwise order, 2 inward.
              dealii::CellData<2> c;
              c.vertices    = {vid(i, j), vid(i + 1, j), vid(i, j + 1), vid(i + 1, j + 1)};
              c.material_id = roller_material;
              cells.push_back(c);
            }
        n_disc_cells = n_seg * nd;
      }
    // The boundary ids below are read from the vertices before the move: the move changes
    // positions, never which face is which. (A strip end within the taper, L_strip < 2.5 a_H
    // for b < 0.16 a_H at the default length factor, moved off |x| = L_strip and was labelled
    // strip_top: its end tractions were lost and the contact's tangential force went into
    // the base pin, which at b/a_H = 0.04 in sliding took p_max/p_H from 1.388 to 2.14.)
    // (A copy only when the nodes move.)
    const std::vector<dealii::Point<2>>  moved_from = s.contact_zone_offset != 0 ? vertices : std::vector<dealii::Point<2>>{};
    const std::vector<dealii::Point<2>> &unmoved    = s.contact_zone_offset != 0 ? moved_from : vertices;
    if (s.contact_zone_offset != 0)
      {
        // Spec::contact_zone_offset: the weight is 1 within 1.25 a_H of the contact centre
        // in x and of the contact face in depth, falling linearly to 0 at 2.5 a_H. Cells
        // beyond 1.25 a_H are at least h wide and the move changes by at most (h/2)/(1.25 a_H)
        // per unit length, so no cell folds.
        for (std::size_t v = 0; v < vertices.size(); ++v)
          {
            dealii::Point<2> &x      = vertices[v];
            const double      weight = offset_weight(s, x[0]) * offset_weight(s, x[1] - b);
            x[0] += s.contact_zone_offset * weight;
            // A moved rim vertex lies within 2.5 a_H <= 0.63 R of the contact: on the lower
            // half of the circle, whose y is b + R - sqrt(R^2 - x^2).
            if (weight > 0 && v >= disc_rim_begin && v < disc_rim_end)
              x[1] = b + x[0] * x[0] / (R + std::sqrt(R * R - x[0] * x[0]));
          }
      }
    tria.create_triangulation(vertices, cells, dealii::SubCellData());

    Info info;
    info.element_size   = h;
    info.uniform_zone_end = n_uniform * h;
    info.strip_length   = xs[nx_s];
    info.roller_size    = xs[n_r];
    info.n_cells        = tria.n_active_cells();
    const std::size_t mirror = s.full_width ? 2 : 1;
    info.n_strip_cells  = static_cast<unsigned int>(mirror * nx_s * ny_s);
    info.n_roller_cells = static_cast<unsigned int>(disc ? n_disc_cells : mirror * n_r * n_r);
    if (disc)
      {
        info.roller_size      = R;
        info.hub_radius       = hub;
        info.contact_zone_end = x_paired;
      }

    for (const auto &cell : tria.active_cell_iterators())
      if (cell->material_id() == roller_material)
        info.largest_roller_cell = std::max(info.largest_roller_cell, cell->diameter());
    const double eps = 1e-9 * std::max({info.strip_length, info.roller_size, b});
    for (const auto &cell : tria.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary())
          {
            const auto   face = cell->face(f);
            const auto  &v0 = unmoved[face->vertex_index(0)], &v1 = unmoved[face->vertex_index(1)];
            const auto   c  = 0.5 * (v0 + v1); // the unmoved face's centre (faces are straight)
            if (cell->material_id() == strip_material)
              {
                if (!s.full_width && std::abs(c[0]) < eps)
                  face->set_boundary_id(strip_symmetry);
                else if (c[1] < eps)
                  face->set_boundary_id(strip_base);
                else if (std::abs(std::abs(c[0]) - info.strip_length) < eps)
                  face->set_boundary_id(strip_end);
                else
                  face->set_boundary_id(strip_top);
              }
            else if (disc)
              {
                // Faces of the disc: the symmetry line, the rim (paired near the contact:
                // roller_bottom; the rest free: roller_side), the hub.
                const double yc   = b + R;
                const double rho  = std::hypot(c[0], c[1] - yc);
                const bool   low  = std::max(std::abs(v0[0]), std::abs(v1[0])) <= x_paired * (1 + 1e-12) &&
                                   c[1] < yc;
                if (!s.full_width && std::abs(c[0]) < 1e-9 * R)
                  face->set_boundary_id(roller_symmetry);
                else if (rho > 0.5 * (R + hub))
                  face->set_boundary_id(low ? roller_bottom : roller_side);
                else
                  face->set_boundary_id(roller_hub);
              }
            else
              {
                if (!s.full_width && std::abs(c[0]) < eps)
                  face->set_boundary_id(roller_symmetry);
                else if (std::abs(c[1] - b) < eps)
                  face->set_boundary_id(roller_bottom);
                else if (std::abs(std::abs(c[0]) - info.roller_size) < eps)
                  face->set_boundary_id(roller_side);
                else
                  face->set_boundary_id(roller_top);
              }
          }
    return info;
  }

  Info write_vtu(const Spec &spec, const std::string &file_name)
  {
    dealii::Triangulation<2> tria;
    const Info               info = build(spec, tria);
    dealii::Vector<float>    material(tria.n_active_cells()), size(tria.n_active_cells());
    for (const auto &cell : tria.active_cell_iterators())
      {
        material[cell->active_cell_index()] = static_cast<float>(cell->material_id());
        size[cell->active_cell_index()]     = static_cast<float>(cell->diameter());
      }
    dealii::DataOut<2> out;
    out.attach_triangulation(tria);
    out.add_data_vector(material, "material_id_0strip_1roller");
    out.add_data_vector(size, "cell_diameter");
    out.build_patches();
    std::ofstream f(file_name);
    if (!f)
      throw std::runtime_error("cannot write '" + file_name + "'");
    out.write_vtu(f);
    return info;
  }
} // namespace stripcheck::meshes
