// Output of the deal.II model (fem/fem.h): the VTU fields (output_results) and the samples
// of the final stresses for pictures and line plots (cells_near_contact, stresses on the line
// of symmetry and on the strip-base interface). Split from model.cc by concern.
#include "fem/fem.h"

#include "fem/model_impl.h"
#include "meshes/meshes.h"

#include <deal.II/base/quadrature.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/data_out.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace stripcheck::fem
{
  using namespace dealii;
  using namespace internal;

  // One VTU of a displacement field: displacement, stresses, von Mises, the contact-surface
  // fields (state and pressure; shear and slip when given) and the material. Every rank holds
  // the whole mesh and field (a split solve gathers it on every rank); the caller lets rank 0
  // write.
  void StripRollerModel::Impl::write_fields(const Vector<double> &u, const Vector<double> &contact,
                                            const Vector<double> *shear, const std::filesystem::path &file) const
  {
    StressPostprocessor stress(prm.strip, prm.roller);
    DataOut<2>          out;
    out.attach_dof_handler(dof_handler);
    out.add_data_vector(u, std::vector<std::string>{"displacement", "displacement"}, DataOut<2>::type_dof_data,
                        std::vector<DataComponentInterpretation::DataComponentInterpretation>(
                          2, DataComponentInterpretation::component_is_part_of_vector));
    out.add_data_vector(u, stress);
    out.add_data_vector(contact, std::vector<std::string>{"contact_state", "contact_pressure"});
    if (shear)
      out.add_data_vector(*shear, std::vector<std::string>{"contact_shear", "contact_slip"});
    Vector<float> material(tria->n_active_cells());
    for (const auto &cell : tria->active_cell_iterators())
      material[cell->active_cell_index()] = cell->material_id();
    out.add_data_vector(material, "material_id");
    out.build_patches(fe.degree); // (add_data_vector is collective on a parallel mesh)
    if (rank != 0)
      return;
    std::ofstream f(file);
    if (!f)
      throw std::runtime_error("cannot write " + file.string());
    // Compressed binary (zlib, base64) at deal.II's fastest level: the default best
    // compression spent more time than the solve on the Mindlin scene.
    DataOutBase::VtkFlags flags;
    flags.compression_level = DataOutBase::VtkFlags::best_speed;
    out.set_flags(flags);
    out.write_vtu(f);
  }

  void StripRollerModel::Impl::output_results(const std::string &dir, const std::string &stem, bool steps) const
  {
    if (history_path)
      {
        output_history(dir, stem, steps);
        return;
      }
    // Contact state (1 open, 3 slip: frictionless contact slips everywhere) and pressure as
    // nodal fields on the contact surfaces.
    // Shear and slip as in the history regimes (frictionless: no shear; the slip is the
    // relative tangential displacement roller - strip), so every VTU has the same fields.
    Vector<double> contact(dof_handler.n_dofs()), shear(dof_handler.n_dofs());
    for (std::size_t i = 0; i < pairs.size(); ++i)
      {
        const double code = active[i] ? 3.0 : 1.0;
        const double p    = result.nodes[i].pressure;
        contact(pairs[i].strip_x) = contact(pairs[i].roller_x) = code;
        contact(pairs[i].strip_y) = contact(pairs[i].roller_y) = p;
        shear(pairs[i].strip_y) = shear(pairs[i].roller_y) =
          solution(pairs[i].roller_x) - solution(pairs[i].strip_x);
      }
    const std::filesystem::path d(dir);
    write_fields(solution, contact, &shear, d / (stem + ".vtu"));
    if (rank != 0)
      return;
    std::ofstream f(d / (stem + ".pvd"));
    DataOutBase::write_pvd_record(f, std::vector<std::pair<double, std::string>>{{1.0, stem + ".vtu"}});
  }

  void StripRollerModel::output_results(const std::string &dir, const std::string &stem, bool steps) const
  {
    if (!impl_->done)
      throw std::logic_error("StripRollerModel::output_results before run()");
    impl_->output_results(dir, stem, steps);
  }

  std::vector<StripRollerModel::CellStress> StripRollerModel::cells_near_contact(double half_width) const
  {
    if (!impl_->done)
      throw std::logic_error("StripRollerModel::cells_near_contact before run()");
    const Impl  &m = *impl_;
    const double b = m.prm.strip_semi_thickness;
    // The stresses at the cell's own vertices (unit-square corners, in deal.II's vertex
    // order 0 1 2 3 = (0,0) (1,0) (0,1) (1,1)), from the cell's field: no averaging across
    // cells, so the picture shows the discrete field as it is.
    const std::vector<Point<2>> corners{Point<2>(0, 0), Point<2>(1, 0), Point<2>(1, 1), Point<2>(0, 1)};
    const Quadrature<2>         quadrature(corners);
    FEValues<2>                 values(m.fe, quadrature, update_gradients | update_quadrature_points);
    std::vector<std::vector<Tensor<1, 2>>> grads(4, std::vector<Tensor<1, 2>>(2));
    std::vector<CellStress> cells;
    for (const auto &cell : m.dof_handler.active_cell_iterators())
      {
        const Point<2> c = cell->center();
        if (std::abs(c[0]) > half_width || std::abs(c[1] - b) > half_width)
          continue;
        values.reinit(cell);
        values.get_function_gradients(m.solution, grads);
        const bool      roller = cell->material_id() == meshes::roller_material;
        const Material &mat    = roller ? m.prm.roller : m.prm.strip;
        CellStress      cs{};
        cs.body = roller ? 1 : 0;
        for (unsigned int q = 0; q < 4; ++q)
          {
            Tensor<2, 2> g;
            for (unsigned int i = 0; i < 2; ++i)
              g[i] = grads[q][i];
            const auto s    = internal::plane_strain_stress(g, mat);
            cs.x[q]         = values.quadrature_point(q)[0];
            cs.y[q]         = values.quadrature_point(q)[1];
            cs.stress_xx[q] = s[0];
            cs.stress_yy[q] = s[1];
            cs.stress_xy[q] = s[2];
            cs.von_mises[q] = s[4];
          }
        cells.push_back(cs);
      }
    return cells;
  }

  namespace
  {
    // The stresses on the cell faces that `on_line` accepts (both vertices), 5 points per
    // face from the cell's own field.
    template <typename Accept>
    std::vector<StripRollerModel::StressSample>
    sample_faces(const FESystem<2> &fe, const DoFHandler<2> &dof_handler, const Vector<double> &u, const Problem &prm,
                 const Accept &on_line)
    {
      std::vector<Point<1>> points;
      for (int k = 0; k <= 4; ++k)
        points.emplace_back(0.25 * k);
      FEFaceValues<2> values(fe, Quadrature<1>(points), update_gradients | update_quadrature_points);
      std::vector<std::vector<Tensor<1, 2>>> grads(points.size(), std::vector<Tensor<1, 2>>(2));
      std::vector<StripRollerModel::StressSample> out;
      for (const auto &cell : dof_handler.active_cell_iterators())
        for (unsigned int f = 0; f < GeometryInfo<2>::faces_per_cell; ++f)
          {
            const auto face = cell->face(f);
            if (!on_line(cell->center(), face->vertex(0), face->vertex(1)))
              continue;
            values.reinit(cell, f);
            values.get_function_gradients(u, grads);
            const bool      roller = cell->material_id() == meshes::roller_material;
            const Material &mat    = roller ? prm.roller : prm.strip;
            for (unsigned int q = 0; q < points.size(); ++q)
              {
                Tensor<2, 2> g;
                for (unsigned int i = 0; i < 2; ++i)
                  g[i] = grads[q][i];
                const auto   st = internal::plane_strain_stress(g, mat);
                const auto   x  = values.quadrature_point(q);
                out.push_back({x[0], x[1], roller ? 1u : 0u, st[0], st[1], st[2], st[3], st[4]});
              }
          }
      return out;
    }
  } // namespace

  std::vector<StripRollerModel::StressSample> StripRollerModel::stresses_on_symmetry_line(double height_above) const
  {
    if (!impl_->done)
      throw std::logic_error("StripRollerModel::stresses_on_symmetry_line before run()");
    const Impl  &m   = *impl_;
    const double tol = 1e-9 * m.prm.strip_semi_thickness, top = m.prm.strip_semi_thickness + height_above;
    // The mesh line through the axis: x = 0, or where the contact zone's offset moved it.
    const meshes::Spec spec = mesh_spec(m.prm);
    auto on_axis = [&](const Point<2> &p) { return std::abs(p[0] - meshes::axis_line_x(spec, p[1])) < tol; };
    auto v = sample_faces(m.fe, m.dof_handler, m.solution, m.prm,
                          [&](const Point<2> &centre, const Point<2> &v0, const Point<2> &v1) {
                            return centre[0] > meshes::axis_line_x(spec, centre[1]) && on_axis(v0) && on_axis(v1) &&
                                   std::min(v0[1], v1[1]) < top - tol;
                          });
    std::stable_sort(v.begin(), v.end(), [](const StressSample &a, const StressSample &b) { return a.y < b.y; });
    return v;
  }

  std::vector<StripRollerModel::StressSample> StripRollerModel::stresses_on_base(double half_width) const
  {
    if (!impl_->done)
      throw std::logic_error("StripRollerModel::stresses_on_base before run()");
    const Impl  &m   = *impl_;
    const double tol = 1e-9 * m.prm.strip_semi_thickness;
    auto v = sample_faces(m.fe, m.dof_handler, m.solution, m.prm,
                          [&](const Point<2> &, const Point<2> &v0, const Point<2> &v1) {
                            return std::abs(v0[1]) < tol && std::abs(v1[1]) < tol &&
                                   std::min(std::abs(v0[0]), std::abs(v1[0])) < half_width;
                          });
    std::stable_sort(v.begin(), v.end(), [](const StressSample &a, const StressSample &b) { return a.x < b.x; });
    return v;
  }

} // namespace stripcheck::fem
