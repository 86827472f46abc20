// `stripcheck paper`: the source paper's figures.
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
  int paper(const Args &args, const Context &ctx)
  {
    if (!args.scene.empty())
      throw InputError("paper: takes no scene file");
    if (args.figure_given)
      {
        bool known = false;
        for (int f : paper_figures())
          known = known || f == args.figure;
        if (!known)
          {
            std::string list;
            for (int f : paper_figures())
              list += (list.empty() ? "" : "|") + std::to_string(f);
            throw InputError("option --figure = " + std::to_string(args.figure) + ": must be one of " + list);
          }
        std::string out;
        ranks::on_root([&] { out = output_folder(args, "out/paper/fig-" + std::to_string(args.figure)); });
        const std::string title = write_paper_figure(args.figure, out, ctx.command_line);
        if (!ctx.quiet_rank)
          std::cout << "Fig. " << args.figure << ": " << title << "\n"
                    << "  written to " << out << "/\n";
        return 0;
      }
    // Under mpirun the figures (and the solves of those that spread them) go over the ranks;
    // rank 0 alone writes and prints.
    std::string out;
    ranks::on_root([&] { out = output_folder(args, "out/paper"); });
    write_all_paper_figures(out, ctx.command_line);
    if (!ctx.quiet_rank)
      std::cout << "all figures written to " << out << "/ (index.md)\n";
    return 0;
  }
} // namespace stripcheck::app::cli
