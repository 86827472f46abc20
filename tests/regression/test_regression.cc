// Regression: every folder under tests/regression/cases/ holds scene.prm and gold.txt; the
// scene is solved through the command line and summary.json is compared with the gold
// values (abs floor + relative tolerance, each with its reason in gold.txt). Stick zones
// are compared as boundary positions. A new folder is picked up without code changes.
#include "stripcheck_cli.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace
{
  using stripcheck::testing::slurp;

  double json_number(const std::string &json, const std::string &key)
  {
    const auto k = json.find("\"" + key + "\": ");
    if (k == std::string::npos)
      throw std::runtime_error("summary.json has no key " + key);
    return std::stod(json.substr(k + key.size() + 4));
  }

  std::vector<std::pair<double, double>> stick_zones(const std::string &json)
  {
    std::vector<std::pair<double, double>> z;
    auto k = json.find("\"stick_zones\": [");
    if (k == std::string::npos)
      throw std::runtime_error("summary.json has no stick_zones");
    k += 16;
    while (json[k] == '[' || json[k] == ',' || json[k] == ' ')
      {
        if (json[k] != '[')
          {
            ++k;
            continue;
          }
        std::size_t used = 0;
        const double a = std::stod(json.substr(k + 1), &used);
        const auto comma = json.find(',', k + 1 + used);
        const double b = std::stod(json.substr(comma + 1), &used);
        z.emplace_back(a, b);
        k = json.find(']', comma) + 1;
      }
    return z;
  }

  std::vector<fs::path> cases()
  {
    std::vector<fs::path> v;
    for (const auto &e : fs::directory_iterator(fs::path(STRIPCHECK_SOURCE_DIR) / "tests/regression/cases"))
      if (fs::exists(e.path() / "gold.txt") && fs::exists(e.path() / "scene.prm"))
        v.push_back(e.path());
    std::sort(v.begin(), v.end());
    return v;
  }

  // gold-tractions.csv (optional): the run's tractions.csv as recorded; compared column by
  // column (every numeric column) with the tolerance of its `tractions` line in gold.txt.
  void compare_tractions(const fs::path &gold, const fs::path &got, double abs_tol, double rel_tol)
  {
    auto read = [](const fs::path &p) {
      std::istringstream                  in(slurp(p));
      std::string                         line;
      std::vector<std::string>            header;
      std::vector<std::vector<std::string>> rows;
      std::getline(in, line);
      for (std::stringstream h(line); std::getline(h, line, ',');)
        header.push_back(line);
      while (std::getline(in, line))
        {
          std::vector<std::string> r;
          for (std::stringstream c(line); std::getline(c, line, ',');)
            r.push_back(line);
          rows.push_back(r);
        }
      return std::make_pair(header, rows);
    };
    const auto [gh, gr] = read(gold);
    const auto [h, r]   = read(got);
    ASSERT_EQ(gh, h) << "tractions.csv columns";
    ASSERT_EQ(gr.size(), r.size()) << "tractions.csv rows";
    for (std::size_t c = 0; c < gh.size(); ++c)
      {
        if (gh[c] == "state")
          continue; // node states are not compared node by node; the stick zones are
        for (std::size_t i = 0; i < gr.size(); ++i)
          {
            const double g = std::stod(gr[i][c]), v = std::stod(r[i][c]);
            EXPECT_NEAR(v, g, abs_tol + rel_tol * std::abs(g)) << gh[c] << " row " << i;
          }
      }
  }
} // namespace

class Regression : public ::testing::TestWithParam<fs::path>
{};

// One ctest per folder under tests/regression/cases/ (picked up by glob at discovery).
TEST_P(Regression, GoldFolder)
{
  const fs::path dir = GetParam();
  const fs::path out = stripcheck::testing::scratch_root() / "regression" / dir.filename();
  fs::remove_all(out);
  std::istringstream gold(slurp(dir / "gold.txt"));
  std::string        solver = "bem";
  std::vector<std::string> lines;
  for (std::string line; std::getline(gold, line);)
    {
      line = line.substr(0, line.find('#'));
      std::istringstream l(line);
      std::string        key;
      if (!(l >> key))
        continue;
      if (key == "solver")
        l >> solver;
      else
        lines.push_back(line);
    }
  const std::string cmd = std::string(STRIPCHECK_EXE) + " solve " + (dir / "scene.prm").string() + " --solver " +
                          solver + " --out " + out.string() + " > /dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
  const std::string json = slurp(out / "summary.json");
  int n_checks = 0;
  for (const std::string &line : lines)
    {
      std::istringstream l(line);
      std::string key;
      l >> key;
      if (key == "stick_zone")
        {
          std::size_t i;
          double x1, x2, tol;
          ASSERT_TRUE(l >> i >> x1 >> x2 >> tol) << line;
          const auto z = stick_zones(json);
          ASSERT_LT(i, z.size());
          EXPECT_NEAR(z[i].first, x1, tol) << "stick zone " << i << " start";
          EXPECT_NEAR(z[i].second, x2, tol) << "stick zone " << i << " end";
        }
      else if (key == "tractions")
        {
          double abs_tol, rel_tol;
          ASSERT_TRUE(l >> abs_tol >> rel_tol) << line;
          ASSERT_TRUE(fs::exists(dir / "gold-tractions.csv")) << dir;
          compare_tractions(dir / "gold-tractions.csv", out / "tractions.csv", abs_tol, rel_tol);
        }
      else
        {
          double value, abs_tol, rel_tol;
          ASSERT_TRUE(l >> value >> abs_tol >> rel_tol) << line;
          const bool take_abs = key.rfind("abs:", 0) == 0;
          const std::string name = take_abs ? key.substr(4) : key;
          double got = json_number(json, name);
          if (take_abs)
            got = std::abs(got);
          EXPECT_NEAR(got, value, abs_tol + rel_tol * std::abs(value)) << name;
        }
      ++n_checks;
    }
  EXPECT_GE(n_checks, 3);
}

INSTANTIATE_TEST_SUITE_P(Cases, Regression, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<fs::path> &info) {
                           std::string n = info.param.filename().string();
                           for (char &c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c)))
                               c = '_';
                           return n;
                         });
