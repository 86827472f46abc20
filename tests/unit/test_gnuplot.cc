// compare::run_gnuplot on several scripts at once (the plots of one output folder run side
// by side): each script's own success is reported, a failing one does not stop the others,
// and every good script's PNG is made in the folder.
#include "compare/compare.h"
#include "scratch.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

using namespace stripcheck;

TEST(Gnuplot, ScriptsRunSideBySideEachWithItsOwnOutcome)
{
  const fs::path out = stripcheck::testing::scratch_root() / "unit-gnuplot";
  fs::remove_all(out);
  std::vector<std::pair<std::string, std::string>> scripts;
  for (int i = 0; i < 5; ++i)
    scripts.emplace_back("plot" + std::to_string(i) + ".gp",
                         i == 2 ? std::string("this is not gnuplot\n")
                                : "set terminal pngcairo size 200,150\nset output 'plot" + std::to_string(i) +
                                    ".png'\nplot sin(" + std::to_string(i + 1) + "*x)\n");
  std::vector<bool> made;
  {
    compare::OutputFolder folder(out, "test");
    made = compare::run_gnuplot(folder, scripts);
    folder.commit();
  }
  ASSERT_EQ(made.size(), scripts.size());
  for (int i = 0; i < 5; ++i)
    {
      EXPECT_EQ(made[i], i != 2) << scripts[i].first;
      EXPECT_TRUE(fs::is_regular_file(out / scripts[i].first)) << "the script is kept: " << scripts[i].first;
      if (i != 2)
        {
          EXPECT_GT(fs::file_size(out / ("plot" + std::to_string(i) + ".png")), 100u) << i;
        }
    }
  EXPECT_FALSE(fs::exists(out / "plot2.png"));
  fs::remove_all(out);
}
