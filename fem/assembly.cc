// Assembly of the model behind fem/fem.h (step-8's assemble_system): the stiffness of both
// bodies, the far loads (Flamant's field, or the disc's hub), and the contact's active pairs,
// tied by constraints (augmented Lagrangian) or by penalty springs. Split out of model.cc by
// concern.
#include "fem/fem.h"

#include "fem/model_impl.h"
#include "meshes/meshes.h"

#include <deal.II/base/index_set.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/base/mpi.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>
#include <deal.II/lac/vector_memory.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>
#include <deal.II/numerics/vector_tools.h>

#include <Amesos.h>
#include <Epetra_MultiVector.h>
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

namespace stripcheck::fem
{
  using namespace dealii;
  using namespace internal;

  void StripRollerModel::Impl::cell_loads(const DoFHandler<2>::active_cell_iterator &cell,
                                          FEFaceValues<2> &ffv, double P, double tangential, double x0,
                                          Vector<double> &cr) const
  {
    const FEValuesExtractors::Vector u(0);
    const unsigned int               nd = fe.n_dofs_per_cell(), nq = ffv.n_quadrature_points;
    const double                     b  = prm.strip_semi_thickness;
    cr = 0;
    if (!cell->at_boundary())
      return;
    if (P != 0.0 && prm.loading == Problem::Loading::uniform_pressure)
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == meshes::roller_top)
          {
            ffv.reinit(cell, f);
            const double p = P / (2 * mesh_info.roller_size);
            for (unsigned int k = 0; k < nq; ++k)
              for (unsigned int i = 0; i < nd; ++i)
                cr(i) -= p * ffv[u].value(i, k)[1] * ffv.JxW(k);
          }
    if (tangential != 0.0 && prm.loading == Problem::Loading::flamant)
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == meshes::strip_end)
          {
            // The strip carries the tangential force to both ends equally, as the infinite
            // strip does: a uniform traction (tangential/(2b), 0) on each end face (the
            // force on the roller is `tangential`, so the strip gets -tangential from the
            // contact and tangential/2 from each end).
            ffv.reinit(cell, f);
            for (unsigned int k = 0; k < nq; ++k)
              for (unsigned int i = 0; i < nd; ++i)
                cr(i) += ffv[u].value(i, k)[0] * tangential / (2 * b) * ffv.JxW(k);
          }
    if ((P != 0.0 || tangential != 0.0) && prm.loading == Problem::Loading::flamant && !disc())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary() && (cell->face(f)->boundary_id() == meshes::roller_side ||
                                             cell->face(f)->boundary_id() == meshes::roller_top))
          {
            ffv.reinit(cell, f);
            for (unsigned int k = 0; k < nq; ++k)
              {
                // Flamant: sigma = sigma_rr e_r e_r, sigma_rr = -2 (F . e_r)/(pi r) for the
                // force F = (tangential, P) on the roller at the contact centre (normal part
                // into the roller, +y).
                const Point<2> &x = ffv.quadrature_point(k);
                const double    X = x[0] - x0, Y = x[1] - b, r2 = X * X + Y * Y;
                const double    srr_over_r = -2 * (tangential * X + P * Y) / (M_PI * r2 * r2); // sigma_rr / r^2
                const Tensor<1, 2> er({X, Y});                               // r e_r
                const Tensor<1, 2> t = srr_over_r * (er * ffv.normal_vector(k)) * er;
                for (unsigned int i = 0; i < nd; ++i)
                  cr(i) += ffv[u].value(i, k) * t * ffv.JxW(k);
              }
          }
  }

  // The axle: the force -(tangential, P) on the rigid hub, its master DoFs (the share w of
  // the model: 1/2 on the half model); none where the master is pinned (history path: the
  // pin's reaction is the hub force, closed by the contact's force balance). The load
  // position does not enter: the hub carries the couple.
  void StripRollerModel::Impl::hub_loads(const AffineConstraints<double> &c, double P, double tangential,
                                         Vector<double> &rhs) const
  {
    if (!disc() || prm.loading != Problem::Loading::flamant)
      return;
    const double w = mesh_spec(prm).full_width ? 1.0 : 0.5;
    if (hub_y != numbers::invalid_dof_index && !c.is_constrained(hub_y))
      rhs(hub_y) -= w * P;
    if (hub_x != numbers::invalid_dof_index && !c.is_constrained(hub_x))
      rhs(hub_x) -= w * tangential;
  }

  // Elastic stiffness (step-8, material per body) and the far-boundary half-plane traction
  // of the load P (times load_scale), distributed with the constraints `c`.
  template <typename Matrix>
  void StripRollerModel::Impl::assemble_system(const AffineConstraints<double> &c, double load_scale, Matrix &matrix,
                                               Vector<double> &rhs, double tangential, double x0) const
  {
    matrix = 0;
    rhs    = 0;
    const QGauss<2> q(fe.degree + 1);
    const QGauss<1> fq(fe.degree + 6); // the Flamant traction varies on the scale r: integrate it well
    FEValues<2>     fv(fe, q, update_gradients | update_JxW_values);
    FEFaceValues<2> ffv(fe, fq, update_values | update_quadrature_points | update_normal_vectors | update_JxW_values);
    const unsigned int nd = fe.n_dofs_per_cell();
    FullMatrix<double> cm(nd, nd);
    Vector<double>     cr(nd);
    std::vector<types::global_dof_index> dofs(nd);
    const FEValuesExtractors::Vector     u(0);
    // The shape functions' strains and divergences at one quadrature point, read once per
    // point rather than once per pair (i, j): the same sums in the same order (step-8's
    // bilinear form), at a fraction of the extractor calls.
    std::vector<SymmetricTensor<2, 2>> eps(nd);
    std::vector<double>                div(nd);
    const double P = prm.normal_load * load_scale;
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        if (!cell->is_locally_owned() || (!cell_rank.empty() && cell_rank[cell->active_cell_index()] != rank))
          continue;
        const Material &m = cell->material_id() == meshes::roller_material ? prm.roller : prm.strip;
        const double    mu = m.shear_modulus, lambda = 2 * mu * m.poisson_ratio / (1 - 2 * m.poisson_ratio);
        fv.reinit(cell);
        cm = 0;
        for (unsigned int k = 0; k < q.size(); ++k)
          {
            for (unsigned int i = 0; i < nd; ++i)
              {
                eps[i] = fv[u].symmetric_gradient(i, k);
                div[i] = fv[u].divergence(i, k);
              }
            const double w = fv.JxW(k);
            for (unsigned int i = 0; i < nd; ++i)
              for (unsigned int j = i; j < nd; ++j)
                cm(i, j) += (2 * mu * scalar_product(eps[i], eps[j]) + lambda * div[i] * div[j]) * w;
          }
        for (unsigned int i = 0; i < nd; ++i)
          for (unsigned int j = 0; j < i; ++j)
            cm(i, j) = cm(j, i);
        cell_loads(cell, ffv, P, tangential, x0, cr);
        cell->get_dof_indices(dofs);
        c.distribute_local_to_global(cm, cr, dofs, matrix, rhs);
      }
    matrix.compress(VectorOperation::add);
    hub_loads(c, P, tangential, rhs);
  }

  template void StripRollerModel::Impl::assemble_system(const AffineConstraints<double> &, double,
                                                        TrilinosWrappers::SparseMatrix &, Vector<double> &, double,
                                                        double) const;
  template void StripRollerModel::Impl::assemble_system(const AffineConstraints<double> &, double,
                                                        SparseMatrix<double> &, Vector<double> &, double,
                                                        double) const;

  void StripRollerModel::Impl::assemble_loads(double load_scale, Vector<double> &rhs, double tangential,
                                              double x0) const
  {
    rhs = 0;
    const QGauss<1> fq(fe.degree + 6); // as in assemble_system
    FEFaceValues<2> ffv(fe, fq, update_values | update_quadrature_points | update_normal_vectors | update_JxW_values);
    Vector<double>  cr(fe.n_dofs_per_cell());
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    const double                         P = prm.normal_load * load_scale;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned() && cell->at_boundary())
        {
          cell_loads(cell, ffv, P, tangential, x0, cr);
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < dofs.size(); ++i)
            rhs(dofs[i]) += cr(i);
        }
    AffineConstraints<double> none;
    none.close();
    hub_loads(none, P, tangential, rhs);
  }

  // The linear system of the current active set: augmented Lagrangian — each active pair
  // is the exact constraint u_y(roller) = u_y(strip) - g0 (the multiplier is its reaction,
  // recovered afterwards); penalty — a spring k = eps w on each active pair.
  void StripRollerModel::Impl::assemble_contact(double load_scale)
  {
    if (prm.method == ContactMethod::augmented_lagrangian)
      {
        constraints.clear();
        constraints.merge(fixed_constraints);
        for (std::size_t i = 0; i < pairs.size(); ++i)
          if (active[i])
            {
              constraints.add_line(pairs[i].roller_y);
              constraints.add_entry(pairs[i].roller_y, pairs[i].strip_y, 1.0);
              constraints.set_inhomogeneity(pairs[i].roller_y, -initial_gap(pairs[i].x));
            }
        constraints.close();
        assemble_system(constraints, load_scale, system_matrix, system_rhs);
      }
    else
      {
        constraints.clear();
        constraints.merge(fixed_constraints);
        constraints.close();
        assemble_system(constraints, load_scale, system_matrix, system_rhs);
        for (std::size_t i = 0; i < pairs.size(); ++i)
          if (active[i])
            {
              const auto  &p  = pairs[i];
              const double k  = p.spring, g0 = initial_gap(p.x);
              system_matrix.add(p.roller_y, p.roller_y, k);
              system_matrix.add(p.strip_y, p.strip_y, k);
              system_matrix.add(p.roller_y, p.strip_y, -k);
              system_matrix.add(p.strip_y, p.roller_y, -k);
              system_rhs(p.roller_y) -= k * g0;
              system_rhs(p.strip_y) += k * g0;
            }
        system_matrix.compress(VectorOperation::add);
      }
  }
} // namespace stripcheck::fem
