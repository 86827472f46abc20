// `stripcheck converge`: the speed/accuracy studies.
#include "compare/app/cli.h"

#include "bem/bem.h"
#include "compare/app/compare_command.h"
#include "compare/app/converge_command.h"
#include "compare/app/paper.h"
#include "compare/app/ranks.h"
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
  int converge(const Args &args, const Context &ctx)
  {
    if (args.scene.empty())
      throw InputError("converge: needs a scene file (stripcheck converge SCENE.prm --solver bem|fem|both)");
    if (!args.solver_given)
      throw InputError("converge: needs --solver bem|fem|both");
    const Scene scene = read_scene(args.scene, args.overrides);
    std::string out;
    ranks::on_root([&] { out = output_folder(args, "out/" + scene.name + "-converge"); });
    // Under mpirun the solves are spread over the ranks and every rank ends with the whole
    // study; rank 0 alone writes and prints.
    const ConvergenceStudy cs = app::converge(args.scene, args.overrides, args.solver, args.study);
    if (ctx.quiet_rank)
      return 0;
    compare::OutputFolder folder(out, ctx.command_line);
    folder.write("converge.csv", cs.csv);
    folder.write("converge.md", cs.markdown);
    folder.write("parameters.prm", scene.resolved_prm);
    const bool plotted = compare::run_gnuplot(folder, "converge.gp", cs.plot);
    folder.commit();
    std::cout << "stripcheck converge " << args.scene << " (" << args.solver << ", " << args.study << ")\n";
    for (const auto &line : cs.summary)
      std::cout << "  " << line << "\n";
    std::cout << "  table in " << out << "/converge.md" << (plotted ? "" : " (gnuplot failed: no PNG)") << "\n";
    return 0;
  }

} // namespace stripcheck::app::cli
