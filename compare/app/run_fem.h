// Front-end wiring of the FEM: scene -> fem::Problem (with the load P: the scene's, or the
// BEM's P for the scene's b/a) -> solver-neutral TractionProfile; and the mesh command.
#pragma once

#include "compare/app/scene.h"
#include "compare/compare.h"
#include "fem/fem.h"

#include <memory>
#include <string>

namespace stripcheck::app
{
  /// The normal load of the scene: `load/normal load`, or, when the scene gives b/a, the P
  /// that the BEM (at the scene's S) finds for that b/a.
  double scene_normal_load(const Scene &scene);

  /// The FEM problem of a scene at load P (throws InputError for what the FEM cannot do).
  fem::Problem fem_problem(const Scene &scene, double normal_load);

  /// A FEM result as a solver-neutral profile: contact-surface nodes mirrored to x < 0, up
  /// to x = 1.25 a; p/p_H; state slip (in contact, frictionless) or open.
  compare::TractionProfile fem_profile(const Scene &scene, const fem::Result &result);

  struct FemRun
  {
    compare::TractionProfile               profile;
    std::unique_ptr<fem::StripRollerModel> model; // for output_results
  };
  /// Solve the scene with the FEM at load P (fem::InvalidArgument becomes InputError). An
  /// automatic N (scene.h) starts at automatic_start_elements and is refined until the
  /// a/a_H and p_max/p_H error bars meet the scene's target error (README, "Error bars").
  FemRun run_fem_at(const Scene &scene, double normal_load);
  /// The automatic N's first N at load P: max(8, 2 a_H/b) (the estimate's coarsest level,
  /// about N/2, then has h <= b), at most the N k cap.
  double automatic_start_elements(const Scene &scene, double normal_load);
  /// Solve the scene with the FEM at its own load (scene_normal_load).
  FemRun run_fem(const Scene &scene);

  /// The gnuplot script of subsurface.png (prefix: the files' prefix, "" or "fem-"): the FEM
  /// stresses along x = 0 and along the strip-base interface beside the half-plane field, from
  /// PREFIXsubsurface_axis.csv and PREFIXsubsurface_base.csv (which run_fem_at adds to the
  /// profile's extra files); the axis shown to 5 a_H (or b) either side of the contact.
  std::string subsurface_plot_script(const std::string &prefix, const std::string &title, double b_over_aH);

  /// Write the FEM mesh of the scene (sized from its load; an automatic N at its first N) as
  /// VTU; returns a one-line summary.
  std::string write_fem_mesh(const Scene &scene, const std::string &file);
} // namespace stripcheck::app
