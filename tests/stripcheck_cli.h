// Shared by the tests that drive the stripcheck executable: run it, read its files.
#pragma once

#include "scratch.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>
#include <sys/wait.h>
#include <unistd.h>

namespace stripcheck::testing
{
  namespace fs = std::filesystem;

  struct RunResult
  {
    int         exit_code;
    std::string out, err;
  };

  inline std::string slurp(const fs::path &p)
  {
    std::ifstream     f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  }

  /// The number a summary.json (or comparison.json) holds under "key": NaN when the key is
  /// missing or holds no number (null, a string, an array).
  inline double summary_number(const std::string &json, const std::string &key)
  {
    const std::regex re("\"" + key + "\": (-?[0-9.eE+-]+)");
    std::smatch      m;
    return std::regex_search(json, m, re) ? std::stod(m[1]) : std::nan("");
  }

  /// The normal load P that gives b/a_H on the default scene (b = 1, R = 1000, mu = 1:
  /// P = pi a_H^2/(4 (1 - nu) R)), to 17 digits, for `--set "load/normal load=..."`.
  inline std::string normal_load_at(double b_over_aH, double nu)
  {
    const double       aH = 1.0 / b_over_aH;
    std::ostringstream s;
    s.precision(17);
    s << M_PI * aH * aH / (4 * (1 - nu) * 1000.0);
    return s.str();
  }

  /// The comma-separated fields of one CSV line (no quoting: stripcheck writes none).
  inline std::vector<std::string> csv_fields(const std::string &line)
  {
    std::vector<std::string> v;
    std::istringstream       l(line);
    for (std::string c; std::getline(l, c, ',');)
      v.push_back(c);
    return v;
  }

  /// Run `stripcheck ARGS`, capturing stdout, stderr and the exit code.
  inline RunResult run(const std::string &args)
  {
    const fs::path    o = scratch("stdout.txt"), e = scratch("stderr.txt");
    const std::string cmd = std::string(STRIPCHECK_EXE) + " " + args + " >" + o.string() + " 2>" + e.string();
    const int         status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(o), slurp(e)};
  }

  /// Run `mpirun -np N stripcheck ARGS` (as root in CI, oversubscribed on a small machine).
  inline RunResult run_parallel(unsigned n, const std::string &args)
  {
    ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1); // CI runs as root
    ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    const fs::path    o = scratch("mpi-stdout.txt"), e = scratch("mpi-stderr.txt");
    // Bounded: a collective that one rank never reaches must fail the test, not hang it.
    const std::string cmd = "timeout 180 mpirun -np " + std::to_string(n) + " --oversubscribe " + std::string(STRIPCHECK_EXE) + " " +
                            args + " >" + o.string() + " 2>" + e.string();
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(o), slurp(e)};
  }

  inline std::string scene_path(const std::string &name)
  {
    return std::string(STRIPCHECK_SOURCE_DIR) + "/compare/scenes/" + name + ".prm";
  }
} // namespace stripcheck::testing

namespace stripcheck::testing
{
  /// Run `stripcheck ARGS` from the folder `cwd`, with `env` (e.g. "HOME=/x") set.
  inline RunResult run_in(const fs::path &cwd, const std::string &args, const std::string &env = "")
  {
    const fs::path    o = scratch("stdout.txt"), e = scratch("stderr.txt");
    const std::string cmd = "cd '" + cwd.string() + "' && " + (env.empty() ? "" : "env " + env + " ") +
                            std::string(STRIPCHECK_EXE) + " " + args + " >" + o.string() + " 2>" + e.string();
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(o), slurp(e)};
  }
} // namespace stripcheck::testing
