// Output folders never delete what stripcheck did not write (issue "Trust", section 1):
// every refused target leaves a user's file untouched and exits 2; folders stripcheck made
// are replaced entry by entry, and only the entries it wrote.
#include "stripcheck_cli.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace
{
  using namespace stripcheck::testing;

  const std::string scene = std::string(STRIPCHECK_SOURCE_DIR) + "/compare/scenes/default.prm";
  // The cheapest solve: frictionless BEM at S = 10 (milliseconds).
  const std::string fast = " --set \"bem/elements per half-width=10\"";

  /// A fresh folder in this process's scratch space holding one user file.
  fs::path user_folder(const std::string &name)
  {
    const fs::path d = scratch(name);
    fs::remove_all(d);
    fs::create_directories(d);
    std::ofstream(d / "thesis.tex") << "my only copy\n";
    return d;
  }

  void expect_user_file_intact(const fs::path &folder)
  {
    EXPECT_TRUE(fs::is_regular_file(folder / "thesis.tex")) << folder;
    EXPECT_EQ(slurp(folder / "thesis.tex"), "my only copy\n") << folder;
  }

  /// No hidden partial or old sibling left in `folder`.
  void expect_no_leftovers(const fs::path &folder)
  {
    for (const auto &e : fs::directory_iterator(folder))
      {
        const std::string n = e.path().filename().string();
        EXPECT_EQ(n.find(".partial-"), std::string::npos) << n;
        EXPECT_EQ(n.find(".old-"), std::string::npos) << n;
      }
  }

  void expect_refused(const RunResult &r, const std::string &fragment)
  {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("output folder"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("nothing was written or removed"), std::string::npos) << r.err;
  }
} // namespace

TEST(OutputFolder, WorkingFolderIsRefused)
{
  const fs::path d = user_folder("cwd");
  expect_refused(run_in(d, "solve " + scene + " --out ." + fast), "working folder");
  expect_refused(run_in(d, "solve " + scene + " --out ./" + fast), "working folder");
  expect_refused(run_in(d, "solve " + scene + " --out " + d.string() + fast), "working folder");
  expect_user_file_intact(d);
  expect_no_leftovers(d);
}

TEST(OutputFolder, AncestorsOfTheWorkingFolderAreRefused)
{
  const fs::path d = user_folder("ancestor");
  fs::create_directories(d / "a" / "b");
  expect_refused(run_in(d / "a" / "b", "solve " + scene + " --out .." + fast), "working folder");
  expect_refused(run_in(d / "a" / "b", "solve " + scene + " --out ../.." + fast), "working folder");
  expect_refused(run_in(d / "a" / "b", "solve " + scene + " --out " + d.string() + fast), "working folder");
  expect_user_file_intact(d);
  expect_no_leftovers(d);
  expect_no_leftovers(d / "a");
}

TEST(OutputFolder, RootAndHomeAreRefused)
{
  const fs::path d = user_folder("home");
  expect_refused(run_in(d, "solve " + scene + " --out /" + fast), "root folder");
  // HOME pointed at a scratch folder: never the real home of whoever runs the tests.
  const fs::path elsewhere = scratch("home-cwd");
  fs::create_directories(elsewhere);
  expect_refused(run_in(elsewhere, "solve " + scene + " --out " + d.string() + fast, "HOME=" + d.string()),
                 "home folder");
  expect_refused(run_in(elsewhere, "solve " + scene + " --out " + d.string() + "/" + fast, "HOME=" + d.string() + "/"),
                 "home folder");
  expect_user_file_intact(d);
  expect_no_leftovers(d);
}

TEST(OutputFolder, ForeignFolderIsRefused)
{
  const fs::path base = scratch("foreign");
  const fs::path d    = user_folder("foreign/results");
  for (const char *command : {"solve", "mesh", "compare"})
    expect_refused(run_in(base, std::string(command) + " " + scene + " --out results" + fast), "not made by stripcheck");
  expect_refused(run_in(base, "paper --figure 3 --out results"), "not made by stripcheck");
  // Even an empty folder a user made is theirs.
  fs::create_directories(base / "empty");
  expect_refused(run_in(base, "solve " + scene + " --out empty" + fast), "not made by stripcheck");
  EXPECT_TRUE(fs::is_empty(base / "empty"));
  expect_user_file_intact(d);
  expect_no_leftovers(base);
  expect_no_leftovers(d);
}

TEST(OutputFolder, ExistingFileIsRefused)
{
  const fs::path d = user_folder("file-target");
  expect_refused(run_in(d, "solve " + scene + " --out thesis.tex" + fast), "is a file");
  // The scene file itself.
  fs::copy_file(scene, d / "scene.prm");
  const std::string before = slurp(d / "scene.prm");
  expect_refused(run_in(d, "solve scene.prm --out scene.prm" + fast), "is a file");
  EXPECT_EQ(slurp(d / "scene.prm"), before);
  // Below a regular file.
  expect_refused(run_in(d, "solve " + scene + " --out thesis.tex/sub" + fast), "is a file");
  expect_user_file_intact(d);
  expect_no_leftovers(d);
}

TEST(OutputFolder, UnwritablePlaceIsRefusedWithItsReason)
{
  const fs::path d = user_folder("proc");
  const RunResult r = run_in(d, "solve " + scene + " --out /proc/stripcheck-x" + fast);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("cannot make"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("filesystem error"), std::string::npos) << r.err; // no raw library message
  expect_user_file_intact(d);
}

TEST(OutputFolder, OwnFolderIsReplacedButForeignEntriesInsideSurvive)
{
  const fs::path base = scratch("own");
  fs::remove_all(base);
  fs::create_directories(base);
  ASSERT_EQ(run_in(base, "solve " + scene + " --out res" + fast).exit_code, 0);
  ASSERT_TRUE(fs::is_regular_file(base / "res" / ".stripcheck"));
  const std::string marker = slurp(base / "res" / ".stripcheck");
  EXPECT_NE(marker.find("command: stripcheck solve"), std::string::npos) << marker;
  EXPECT_NE(marker.find("  summary.json"), std::string::npos) << marker;

  // A second run replaces it whole (nothing foreign inside).
  const std::string first = slurp(base / "res" / "parameters.prm");
  ASSERT_EQ(run_in(base, "solve " + scene + " --out res" + fast + " --set \"load/b over a=2\"").exit_code, 0);
  EXPECT_NE(slurp(base / "res" / "parameters.prm"), first);

  // A user's file put inside survives the next run; stripcheck's files are renewed.
  std::ofstream(base / "res" / "thesis.tex") << "my only copy\n";
  std::ofstream(base / "res" / "summary.json") << "stale";
  ASSERT_EQ(run_in(base, "solve " + scene + " --out res" + fast).exit_code, 0);
  expect_user_file_intact(base / "res");
  EXPECT_NE(slurp(base / "res" / "summary.json"), "stale");
  EXPECT_EQ(slurp(base / "res" / "parameters.prm"), first);
  expect_no_leftovers(base);
  expect_no_leftovers(base / "res");

  // A failing run (bad input) changes nothing.
  EXPECT_EQ(run_in(base, "solve " + scene + " --out res --set \"material/poisson ratio=0.7\"").exit_code, 2);
  EXPECT_EQ(slurp(base / "res" / "parameters.prm"), first);
  expect_user_file_intact(base / "res");
}

TEST(OutputFolder, UserFileWithTheNameOfANewEntryIsRefused)
{
  // A marked folder with a user file under a name stripcheck would write, but did not.
  const fs::path base = scratch("collide");
  fs::remove_all(base);
  fs::create_directories(base);
  ASSERT_EQ(run_in(base, "mesh " + scene + " --out res" + fast).exit_code, 0);
  std::ofstream(base / "res" / "summary.json") << "mine";
  const RunResult r = run_in(base, "solve " + scene + " --out res" + fast);
  expect_refused(r, "was not written by stripcheck");
  EXPECT_EQ(slurp(base / "res" / "summary.json"), "mine");
  EXPECT_TRUE(fs::exists(base / "res" / "mesh.vtu"));
  expect_no_leftovers(base);
}

TEST(OutputFolder, MarkerCannotNameAPathOutsideTheFolder)
{
  // A hand-edited marker listing "../victim" must not move anything outside the folder.
  const fs::path base = scratch("tamper");
  fs::remove_all(base);
  fs::create_directories(base);
  ASSERT_EQ(run_in(base, "solve " + scene + " --out res" + fast).exit_code, 0);
  std::ofstream(base / "victim") << "keep\n";
  std::ofstream(base / "res" / "thesis.tex") << "my only copy\n";
  std::ofstream(base / "res" / ".stripcheck", std::ios::app) << "  ../victim\n  ..\n  /etc\n";
  ASSERT_EQ(run_in(base, "solve " + scene + " --out res" + fast).exit_code, 0);
  EXPECT_EQ(slurp(base / "victim"), "keep\n");
  expect_user_file_intact(base / "res");
}

TEST(OutputFolder, DefaultFoldersAndParentsAreMarked)
{
  // out/ (made on the way to out/<scene>) carries an empty marker: stripcheck made it but
  // wrote nothing in it, so a later --out out replaces nothing that is there.
  const fs::path base = scratch("defaults-out");
  fs::remove_all(base);
  fs::create_directories(base);
  ASSERT_EQ(run_in(base, "solve " + scene + fast).exit_code, 0);
  EXPECT_TRUE(fs::exists(base / "out" / "default" / "summary.json"));
  EXPECT_TRUE(fs::is_regular_file(base / "out" / ".stripcheck"));
  ASSERT_EQ(run_in(base, "solve " + scene + " --out out" + fast).exit_code, 0);
  EXPECT_TRUE(fs::exists(base / "out" / "default" / "summary.json"));
  EXPECT_TRUE(fs::exists(base / "out" / "summary.json"));
}

TEST(OutputFolder, AllPaperFiguresLeaveSingleFigureOutputsAlone)
{
  // `paper --figure N` writes out/paper/fig-N/; `paper` (all) replaces only what it wrote.
  // Figure 3 is the cheap one; the full `paper` run is exercised in Cli.PaperFigures.
  const fs::path base = scratch("paper");
  fs::remove_all(base);
  fs::create_directories(base);
  ASSERT_EQ(run_in(base, "paper --figure 3").exit_code, 0);
  ASSERT_TRUE(fs::exists(base / "out" / "paper" / "fig-3" / "fig-3.csv"));
  std::ofstream(base / "out" / "paper" / "notes.txt") << "mine";
  // Replacing out/paper with the output of another single figure, written there directly,
  // must keep fig-3/ and the user's notes: the same entry-by-entry rule as `paper`.
  ASSERT_EQ(run_in(base, "paper --figure 4 --out out/paper").exit_code, 0);
  EXPECT_TRUE(fs::exists(base / "out" / "paper" / "fig-4.csv"));
  EXPECT_TRUE(fs::exists(base / "out" / "paper" / "fig-3" / "fig-3.csv"));
  EXPECT_EQ(slurp(base / "out" / "paper" / "notes.txt"), "mine");
  ASSERT_EQ(run_in(base, "paper --figure 3 --out out/paper").exit_code, 0);
  EXPECT_FALSE(fs::exists(base / "out" / "paper" / "fig-4.csv")); // its own earlier entry, replaced
  EXPECT_TRUE(fs::exists(base / "out" / "paper" / "fig-3" / "fig-3.csv"));
  EXPECT_EQ(slurp(base / "out" / "paper" / "notes.txt"), "mine");
}
