// `stripcheck mesh`: the FEM mesh of a scene.
#include "compare/app/cli.h"

#include "bem/bem.h"
#include "compare/app/compare_command.h"
#include "compare/app/converge_command.h"
#include "compare/app/paper.h"
#include "compare/app/run_bem.h"
#include "compare/app/run_fem.h"
#include "fem/fem.h"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace stripcheck::app::cli
{
  int mesh(const Args &args, const Context &ctx)
  {
    if (args.scene.empty())
      throw InputError("mesh: needs a scene file (stripcheck mesh SCENE.prm)");
    const Scene  scene = read_scene(args.scene, args.overrides);
    const std::string out   = output_folder(args, "out/" + scene.name + "-mesh");
    compare::OutputFolder folder(out, ctx.command_line);
    const std::string     info = write_fem_mesh(scene, (folder.path() / "mesh.vtu").string());
    folder.commit();
    std::cout << "stripcheck mesh " << args.scene << ": " << info << "\n  written to " << out << "/mesh.vtu\n";
    return 0;
  }

} // namespace stripcheck::app::cli
