// `stripcheck compare`'s report.html: one self-contained page per comparison (pictures
// beside it in the output folder, nothing fetched from a network), saying what
// comparison.md says, with the pictures a reader checks it by.
#pragma once

#include "compare/app/compare_command.h"
#include "compare/app/scene.h"

#include <string>
#include <utility>
#include <vector>

namespace stripcheck::app
{
  /// One figure of the report: the PNG it makes, the gnuplot script that makes it (run in
  /// the output folder, reading the data files there), and what it shows.
  struct ReportFigure
  {
    std::string png, script, caption;
  };

  /// The report's data files (name, content) and figures beyond the overlays, for a
  /// comparison: FEM - BEM with the combined error band; in the history regimes the stick
  /// zones through the load history and the slip u_rel of both solvers; the FEM mesh near
  /// the contact and its von Mises stress, with the contact region setting the colour scale.
  struct ReportFiles
  {
    std::vector<std::pair<std::string, std::string>> data;
    std::vector<ReportFigure>                        figures;
  };
  ReportFiles report_figures(const Scene &scene, const Comparison &comparison, const ComparisonReport &report);

  /// Timings of the run for the page (seconds).
  struct ReportTiming
  {
    double bem = 0, fem = 0, output = 0;
  };

  /// The page. `figures` are the ones actually made (a figure whose PNG gnuplot did not
  /// write is listed as missing, not shown broken).
  std::string report_html(const Scene &scene, const Comparison &comparison, const ComparisonReport &report,
                          const std::vector<std::pair<ReportFigure, bool>> &figures, const ReportTiming &timing);
} // namespace stripcheck::app
