// `stripcheck paper`: regenerate the source paper's figures (data CSV + PNG plot).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace stripcheck::app
{
  /// Figures this build can regenerate, in the paper's numbering.
  std::vector<int> paper_figures();

  /// Write figure `figure` (CSV + PNG + a short note) into `out`, replacing it whole.
  /// Returns the one-line statement of what the figure shows, for the index.
  std::string write_paper_figure(int figure, const std::filesystem::path &out, const std::string &command);

  /// Every figure into one folder, with an index page (index.md).
  void write_all_paper_figures(const std::filesystem::path &out, const std::string &command);
} // namespace stripcheck::app
