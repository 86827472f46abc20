// Mesh and DoFs of the model behind fem/fem.h (step-8's make_grid and setup_system): the
// strip and roller mesh from meshes/, the vector-valued FE space, the contact pairs, the
// boundary constraints and the sparsity pattern. Split out of model.cc by concern.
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

  void StripRollerModel::Impl::make_grid()
  {
    meshes::Spec s = mesh_spec(prm);
    if (prm.loading == Problem::Loading::uniform_pressure) // the block as wide as the strip
      s.roller_size_factor = (s.uniform_zone_factor * aH + s.strip_length_factor * s.strip_semi_thickness) / aH;
    tria = std::make_unique<Triangulation<2>>(); // every rank its own copy (see model_impl.h)
    mesh_info = meshes::build(s, *tria);
    dof_handler.reinit(*tria);
    h         = mesh_info.element_size;
    uniform_zone_end = mesh_info.uniform_zone_end;
    eps       = prm.penalty_factor * prm.strip.youngs_modulus() / h;
  }

  void StripRollerModel::Impl::setup_system()
  {
    dof_handler.distribute_dofs(fe);
    const unsigned int n = dof_handler.n_dofs();
    all_dofs             = complete_index_set(n);
    locally_owned        = dof_handler.locally_owned_dofs();

    const std::vector<Point<2>> support = all_support_points();
    make_fixed_constraints(support);
    make_contact_pairs(support);
    pair_weights_and_surface_mass();

    load.reinit(n);
    system_rhs.reinit(n);
    solution.reinit(n);
    result.n_dofs  = n;
    result.n_cells = tria->n_active_cells();
    // The history path condenses K onto the pairs with its own constrained matrix and sparse
    // Cholesky (history.cc): it needs the loads, not the unconstrained K nor the active-set
    // system's pattern (that pattern, the two Trilinos matrices and K's assembly were 0.6 s
    // of the 2.1 s solve of Mindlin N = 32; measured 2026-12-16).
    if (history_path)
      {
        assemble_loads(1.0, load);
        return;
      }
    make_full_system();
  }

  // The constraints every run has: symmetry, the base, and the disc's rigid hub (its DoFs
  // tied to a master per component).
  void StripRollerModel::Impl::make_fixed_constraints(const std::vector<Point<2>> &support)
  {
    // Symmetry (u_x = 0 on x = 0) and the base (u_y = 0).
    fixed_constraints.clear();
    const FEValuesExtractors::Scalar ux(0), uy(1);
    const Functions::ZeroFunction<2> zero(2);
    // The strip's far end is free: a fixed end restrains its Poisson expansion under the load,
    // an axial strain that shows as a 1/L error in the shear wherever the contact sticks
    // (adhesive b/a = 0.343: q(0.3a)/p_H = -0.1778, -0.1804, -0.1819, -0.1827 for strip
    // length factors 8, 16, 32, 64 with the end held, BEM -0.1840). The half model is held
    // in x by symmetry; the full model by a pin at the centre of the base (history.cc).
    for (auto id : {meshes::strip_symmetry, meshes::roller_symmetry})
      VectorTools::interpolate_boundary_values(dof_handler, id, zero, fixed_constraints, fe.component_mask(ux));
    VectorTools::interpolate_boundary_values(dof_handler, meshes::strip_base, zero, fixed_constraints,
                                             fe.component_mask(uy));
    hub_x = hub_y = numbers::invalid_dof_index;
    if (disc())
      {
        // The rigid hub (fem.h, Problem::roller_model): each hub DoF follows the master of its
        // component, the hub node at the bottom of the hub (x = 0); in the half model the
        // hub's u_x is 0 (symmetry).
        const Point<2> bottom(0.0, prm.strip_semi_thickness + prm.roller_radius - mesh_info.hub_radius);
        const bool     full = mesh_spec(prm).full_width;
        for (unsigned int comp = 0; comp < 2; ++comp)
          {
            const IndexSet s = DoFTools::extract_boundary_dofs(dof_handler, fe.component_mask(comp == 0 ? ux : uy),
                                                               {meshes::roller_hub});
            types::global_dof_index master = *s.begin();
            for (auto d : s)
              if (support[d].distance(bottom) < support[master].distance(bottom))
                master = d;
            const bool held = comp == 0 && !full;
            for (auto d : s)
              if ((held || d != master) && !fixed_constraints.is_constrained(d))
                {
                  fixed_constraints.add_line(d);
                  if (!held)
                    fixed_constraints.add_entry(d, master, 1.0);
                }
            (comp == 0 ? hub_x : hub_y) = held ? numbers::invalid_dof_index : master;
          }
      }
    fixed_constraints.close();
  }

  // The contact pairs: strip-top and roller-bottom support points at the same x, by x.
  void StripRollerModel::Impl::make_contact_pairs(const std::vector<Point<2>> &support)
  {
    const FEValuesExtractors::Scalar ux(0), uy(1);
    auto collect = [&](meshes::BoundaryId id, unsigned int comp) {
      std::map<long long, types::global_dof_index> m;
      const IndexSet s = DoFTools::extract_boundary_dofs(dof_handler, fe.component_mask(comp == 0 ? ux : uy), {id});
      for (auto d : s)
        m[std::llround(support[d][0] / h * 1e6)] = d;
      return m;
    };
    const auto sy = collect(meshes::strip_top, 1), ry = collect(meshes::roller_bottom, 1);
    const auto sx = collect(meshes::strip_top, 0), rx = collect(meshes::roller_bottom, 0);
    pairs.clear();
    for (const auto &[key, d] : sy)
      {
        const auto r = ry.find(key);
        if (r == ry.end())
          continue;
        Pair p;
        p.x        = support[d][0];
        p.strip_y  = d;
        p.roller_y = r->second;
        p.strip_x  = sx.at(key);
        p.roller_x = rx.at(key);
        p.weight   = 0;
        pairs.push_back(p);
      }
  }

  // The pairs' tributary weights and penalty springs, and their surface mass matrix.
  void StripRollerModel::Impl::pair_weights_and_surface_mass()
  {
    // Tributary weights w_i = int_top phi_i ds (positive for Lagrange elements on
    // equispaced/Gauss–Lobatto points up to degree 4).
    std::map<types::global_dof_index, double> w;
    const QGauss<1>   fq(fe.degree + 1);
    FEFaceValues<2>   fv(fe, fq, update_values | update_JxW_values);
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    // Each strip-top face with fv and dofs set to it (the weights and the surface mass).
    auto on_strip_top = [&](const auto &on_face) {
      for (const auto &cell : dof_handler.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == meshes::strip_top)
            {
              fv.reinit(cell, f);
              cell->get_dof_indices(dofs);
              on_face();
            }
    };
    on_strip_top([&] {
      for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
        if (fe.system_to_component_index(i).first == 1)
          for (unsigned int q = 0; q < fq.size(); ++q)
            w[dofs[i]] += fv.shape_value(i, q) * fv.JxW(q);
    });
    for (auto &p : pairs)
      {
        p.weight = w[p.strip_y];
        p.spring = eps * p.weight;
      }
    // Consistent surface mass matrix of the pairs (banded: pairs are ordered by x).
    std::map<types::global_dof_index, unsigned int> index;
    for (unsigned int i = 0; i < pairs.size(); ++i)
      index[pairs[i].strip_y] = i;
    band = fe.degree;
    surface_mass.assign(pairs.size(), std::vector<double>(2 * band + 1, 0.0));
    on_strip_top([&] {
      for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
        {
          const auto ii = index.find(dofs[i]);
          if (fe.system_to_component_index(i).first != 1 || ii == index.end())
            continue;
          for (unsigned int j = 0; j < fe.n_dofs_per_cell(); ++j)
            {
              const auto jj = index.find(dofs[j]);
              if (fe.system_to_component_index(j).first != 1 || jj == index.end())
                continue;
              double m = 0;
              for (unsigned int q = 0; q < fq.size(); ++q)
                m += fv.shape_value(i, q) * fv.shape_value(j, q) * fv.JxW(q);
              const int d = static_cast<int>(jj->second) - static_cast<int>(ii->second);
              if (std::abs(d) <= static_cast<int>(band))
                surface_mass[ii->second][band + d] += m;
            }
        }
    });
  }

  // The full system's pattern and its unconstrained stiffness K with the load (the
  // frictionless active-set path, model.cc).
  void StripRollerModel::Impl::make_full_system()
  {
    const unsigned int n = dof_handler.n_dofs();
    // Sparsity: K plus everything that condensing any subset of pairs (or a penalty spring)
    // couples: each cell's dofs, with every roller dof of a pair joined by its strip partner.
    std::map<types::global_dof_index, types::global_dof_index> partner;
    for (const auto &p : pairs)
      partner[p.roller_y] = p.strip_y;
    dsp.reinit(n, n);
    std::vector<types::global_dof_index> cd(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        cell->get_dof_indices(cd);
        std::vector<types::global_dof_index> ext = cd;
        for (auto d : cd)
          {
            const auto it = partner.find(d);
            if (it != partner.end())
              ext.push_back(it->second);
          }
        for (auto i : ext)
          for (auto j : ext)
            dsp.add(i, j);
        if (disc()) // the hub's ties couple its cells to the master DoFs
          fixed_constraints.add_entries_local_to_global(cd, dsp, true);
      }
    stiffness.reinit(locally_owned, locally_owned, dsp, MPI_COMM_SELF);
    system_matrix.reinit(locally_owned, locally_owned, dsp, MPI_COMM_SELF);
    AffineConstraints<double> none;
    none.close();
    assemble_system(none, 1.0, stiffness, load);
  }

  // Support points of every DoF (the map form works on the shared parallel mesh too, where
  // every DoF is locally relevant).
  std::vector<Point<2>> StripRollerModel::Impl::all_support_points() const
  {
    std::map<types::global_dof_index, Point<2>> m;
    DoFTools::map_dofs_to_support_points(MappingQ1<2>(), dof_handler, m);
    std::vector<Point<2>> v(dof_handler.n_dofs());
    for (const auto &[d, x] : m)
      v[d] = x;
    return v;
  }

  // The far-boundary loads of one cell (assemble_system, assemble_loads): zero unless the
  // cell has a loaded boundary face.
} // namespace stripcheck::fem
