// Recomputes the FEM edge-offset table beta_k(xi) of fem/model.cc (edge_offset(): table[5][32]
// and nu_shift(): b16[6][32]) from Hertz runs, and compares it with the table compiled in.
// A tool, not a test: it prints C++ rows to paste into fem/model.cc.
//
// Method (the one the table was made with). Hertz scene: R = 1000, mu = 1, b = 1, a_H = 1e-3
// (b/a_H = 1000), where the exact contact half-width is a = a_H (1 - 0.1303 (a_H/b)^2) =
// a_H (1 - 1.303e-7). For one row (order k, nu, N) the FEM runs at the M = 32 meshes
// N_j = N + j/M, j = 0..M-1 (h = a_H/N_j), which sweep the position xi = frac(a_u/h) of the
// discrete edge through one element (a_u = Result::contact_half_width_uncorrected, the
// bracket estimate, which does not depend on Problem::edge_correction). Each run gives
//   beta_j = (a_u - a) / h                     measured offset at xi_j,
//   c_j    = Result::edge_offset / h           offset the compiled table applies at xi_j
// (the run has edge_correction = true; its bracket estimate is the edge_correction = false
// one, so one solve gives both). The new row is the periodic linear interpolation of
// (xi_j, beta_j) at xi = i/32, i = 0..31; the compiled row is reconstructed from (xi_j, c_j)
// the same way, so the printed entry difference is the interpolated difference beta - c (the
// compiled table itself is not public). The largest |beta_j - c_j| (the error the compiled
// correction leaves at the sample, in element sizes; its error in a/a_H is that over N_j) is
// printed too, against the heavy test's tolerance (FemEdge.OffsetTableReproducesHeavy:
// |a/a_H - exact| < 1e-4, 2e-4 for nu >= 0.4, i.e. |beta - c| < 1e-4 N, 2e-4 N).
//
// Rows (the "row" names of --rows):
//   k1      table[0]: k = 1, N = 24, nu = 0.3 (the compiled row is the constant 0.2593: the
//           k = 1 offset does not depend on xi; paste the mean, printed below the row)
//   k2      table[1]: k = 2, N = 16, nu = 0.3   (also b16[2])
//   k2n32   table[2]: k = 2, N = 32, nu = 0.3
//   k3      table[3]: k = 3, N = 12, nu = 0.3
//   k4      table[4]: k = 4, N = 8,  nu = 0.3
//   nu0, nu0.2, nu0.4, nu0.45, nu0.49   b16[r]: k = 2, N = 16 at that nu (nu_shift())
//   table   = k1,k2,k2n32,k3,k4;   nu = nu0,nu0.2,k2,nu0.4,nu0.45,nu0.49;   all = table,nu
// A complete group is printed as the whole C++ initialiser (as in fem/model.cc).
//
// Usage (build: cmake --build <build> --target calibrate_fem_edge):
//   <build>/tests/benchmarks/calibrate_fem_edge              quick: the k2 row (32 solves,
//       75 s alone on the 2-core dev machine, Release; ~3 min with another job running)
//   <build>/tests/benchmarks/calibrate_fem_edge --rows=all   the full table: 11 rows, 352
//       solves, ~20 min (per solve, alone: k1 0.7 s, k2 and the nu rows ~2 s, k2n32 ~8 s,
//       k3 ~6 s, k4 ~10 s); prints both initialisers to paste over those in fem/model.cc.
//   Exit status 1 if an entry differs from the compiled table by more than the tolerance.
//   options: --rows=LIST (comma separated, see above), --order=K and --nu=NU (shorthand: the
//       k = K row; for K = 2 the N = 16 row at NU), --samples=M (positions per element,
//       default 32 as in the table), --quiet (no per-solve lines)
#include "fem/fem.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace stripcheck;

namespace
{
  constexpr double R = 1000, mu = 1, b = 1, aH = 1e-3;
  constexpr double exact_over_aH = 1 - 0.1303 * (aH / b) * (aH / b); // Hertz, finite b

  struct Row
  {
    std::string  name;
    unsigned int order;
    double       N, nu;
    std::string  where; // its place in fem/model.cc
  };

  const std::vector<Row> &rows()
  {
    static const std::vector<Row> r = {
      {"k1", 1, 24, 0.3, "table[0]"},      {"k2", 2, 16, 0.3, "table[1] = b16[2]"},
      {"k2n32", 2, 32, 0.3, "table[2]"},   {"k3", 3, 12, 0.3, "table[3]"},
      {"k4", 4, 8, 0.3, "table[4]"},       {"nu0", 2, 16, 0.0, "b16[0]"},
      {"nu0.2", 2, 16, 0.2, "b16[1]"},     {"nu0.4", 2, 16, 0.4, "b16[3]"},
      {"nu0.45", 2, 16, 0.45, "b16[4]"},   {"nu0.49", 2, 16, 0.49, "b16[5]"}};
    return r;
  }
  const Row &row_named(const std::string &name)
  {
    return *std::find_if(rows().begin(), rows().end(), [&](const Row &r) { return r.name == name; });
  }
  const std::vector<std::string> table_group = {"k1", "k2", "k2n32", "k3", "k4"};
  const std::vector<std::string> nu_group    = {"nu0", "nu0.2", "k2", "nu0.4", "nu0.45", "nu0.49"};

  struct Calibrated
  {
    std::vector<double> beta, compiled; // at xi = i/32
    double              max_sample_diff = 0, tolerance = 0, seconds = 0;
    unsigned int        exact_nodes     = 0; // compiled entries recovered exactly (of 32)
  };

  // Periodic linear interpolation of samples (xi in [0, 1)) at x.
  double periodic_interpolate(const std::vector<std::pair<double, double>> &pts, double x)
  {
    const std::size_t n = pts.size();
    if (n == 1)
      return pts[0].second;
    for (std::size_t m = 0; m < n; ++m)
      {
        const auto  &p = pts[m], &q = pts[(m + 1) % n];
        const double xa = p.first, xb = q.first + (m + 1 == n ? 1.0 : 0.0);
        const double xx = x < xa ? x + 1 : x;
        if (xx >= xa && xx <= xb)
          return xb > xa ? p.second + (q.second - p.second) * (xx - xa) / (xb - xa) : p.second;
      }
    return pts[0].second; // not reached for sorted samples
  }

  // The compiled row at xi = i/32 from its samples (xi_j, c_j): the compiled offset is linear
  // in xi on each cell [i/32, (i+1)/32] (edge_offset() interpolates its table linearly), so two
  // samples in a cell give both its nodes, and one sample in a cell with one node known gives
  // the other; nodes left unknown are interpolated between the samples around them (exact
  // unless the compiled row has a kink there). Counts the nodes recovered exactly. (For k = 2
  // the compiled offset also varies with N over N..N+1, by up to ~3e-5 h at N = 16: the
  // recovery, and so the differences, are exact to that level.)
  std::vector<double> compiled_nodes(const std::vector<std::pair<double, double>> &pts, unsigned int &exact)
  {
    std::vector<std::vector<std::pair<double, double>>> cell(32); // (t in the cell, value)
    for (const auto &p : pts)
      {
        const int c = std::min(31, static_cast<int>(std::floor(p.first * 32)));
        cell[c].push_back({p.first * 32 - c, p.second});
      }
    std::vector<double> T(32, 0.0);
    std::vector<bool>   known(32, false);
    for (int c = 0; c < 32; ++c)
      if (cell[c].size() >= 2)
        {
          const auto p = *std::min_element(cell[c].begin(), cell[c].end());
          const auto q = *std::max_element(cell[c].begin(), cell[c].end());
          if (q.first - p.first > 0.05)
            {
              const double slope = (q.second - p.second) / (q.first - p.first);
              T[c]               = p.second - slope * p.first;
              T[(c + 1) % 32]    = p.second + slope * (1 - p.first);
              known[c] = known[(c + 1) % 32] = true;
            }
        }
    for (bool changed = true; changed;)
      {
        changed = false;
        for (int c = 0; c < 32; ++c)
          {
            const int l = c, r = (c + 1) % 32;
            if (known[l] == known[r] || cell[c].empty())
              continue;
            // the sample farthest from the known node
            auto best = cell[c].front();
            for (const auto &s : cell[c])
              if (known[l] ? s.first > best.first : s.first < best.first)
                best = s;
            const double d = known[l] ? best.first : 1 - best.first;
            if (d < 0.05)
              continue;
            const int    k = known[l] ? r : l, n = known[l] ? l : r;
            T[k]          = T[n] + (best.second - T[n]) / d;
            known[k]      = true;
            changed       = true;
          }
      }
    exact = 0;
    for (int i = 0; i < 32; ++i)
      if (known[i])
        ++exact;
      else
        T[i] = periodic_interpolate(pts, i / 32.0);
    return T;
  }

  Calibrated calibrate(const Row &row, unsigned int M, bool quiet)
  {
    const auto   t0 = std::chrono::steady_clock::now();
    const double P  = M_PI * mu * aH * aH / (4 * (1 - row.nu) * R);
    std::vector<std::pair<double, double>> measured, compiled;
    Calibrated out;
    out.tolerance = (row.nu < 0.4 ? 1e-4 : 2e-4) * row.N;
    for (unsigned int j = 0; j < M; ++j)
      {
        fem::Problem p;
        p.strip                         = {mu, row.nu};
        p.roller                        = p.strip;
        p.roller_radius                 = R;
        p.strip_semi_thickness          = b;
        p.normal_load                   = P;
        p.element_order                 = row.order;
        p.elements_per_hertz_half_width = row.N + double(j) / M;
        p.edge_correction               = true; // a_u is the edge_correction = false estimate
        const fem::Result r  = fem::solve(p);
        const double      au = r.contact_half_width_uncorrected, h = r.h;
        const double      xi = au / h - std::floor(au / h);
        const double      beta = (au - exact_over_aH * r.hertz_half_width) / h, c = r.edge_offset / h;
        measured.push_back({xi, beta});
        compiled.push_back({xi, c});
        out.max_sample_diff = std::max(out.max_sample_diff, std::abs(beta - c));
        if (!quiet)
          std::printf("  %-6s N = %8.5f  xi = %.5f  beta = %.5f  compiled = %.5f  diff = %+.5f  (%.1f s)\n",
                      row.name.c_str(), p.elements_per_hertz_half_width, xi, beta, c, beta - c, r.wall_seconds);
        std::fflush(stdout);
      }
    std::sort(measured.begin(), measured.end());
    std::sort(compiled.begin(), compiled.end());
    for (int i = 0; i < 32; ++i)
      out.beta.push_back(periodic_interpolate(measured, i / 32.0));
    out.compiled = compiled_nodes(compiled, out.exact_nodes);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  }

  std::string row_text(const std::vector<double> &v, const char *format)
  {
    std::string s = "{";
    char        buf[32];
    for (std::size_t i = 0; i < v.size(); ++i)
      {
        std::snprintf(buf, sizeof buf, format, v[i]);
        s += buf;
        if (i + 1 < v.size())
          s += ", ";
      }
    return s + "}";
  }

  std::vector<double> difference(const Calibrated &c)
  {
    std::vector<double> d;
    for (std::size_t i = 0; i < c.beta.size(); ++i)
      d.push_back(c.beta[i] - c.compiled[i]);
    return d;
  }
  double max_abs(const std::vector<double> &v)
  {
    double m = 0;
    for (double x : v)
      m = std::max(m, std::abs(x));
    return m;
  }

  // A row as pasted into fem/model.cc: 5 decimals; k = 1 as the constant mean (4 decimals).
  std::string paste_row(const Row &row, const Calibrated &c)
  {
    if (row.order != 1)
      return row_text(c.beta, "%.5f");
    double mean = 0;
    for (double v : c.beta)
      mean += v / c.beta.size();
    return row_text(std::vector<double>(c.beta.size(), mean), "%.4f");
  }

  void print_group(const char *header, const std::vector<std::string> &names,
                   const std::map<std::string, Calibrated> &done)
  {
    std::printf("\n// %s\n      %s = {\n", header, names.size() == 5 ? "static const double table[5][32]"
                                                                           : "static const double b16[6][32]");
    for (std::size_t n = 0; n < names.size(); ++n)
      {
        if (names.size() == 5 && names[n] == "k2n32")
          std::printf("        // k = 2 again, calibrated at N = 32 (for the O(h^2) part of the offset)\n");
        std::printf("        %s%s\n", paste_row(row_named(names[n]), done.at(names[n])).c_str(),
                    n + 1 < names.size() ? "," : "};");
      }
  }

  [[noreturn]] void usage(const char *msg)
  {
    std::fprintf(stderr,
                 "calibrate_fem_edge: %s\nusage: calibrate_fem_edge [--rows=LIST] [--order=K [--nu=NU]] "
                 "[--samples=M] [--quiet]\n  rows: k1 k2 k2n32 k3 k4 nu0 nu0.2 nu0.4 nu0.45 nu0.49 table nu all "
                 "(default k2)\n",
                 msg);
    std::exit(2);
  }
} // namespace

int main(int argc, char **argv)
{
  std::vector<std::string> wanted;
  int                      order = -1;
  double                   nu    = 0.3;
  unsigned int             M     = 32;
  bool                     quiet = false;
  auto split = [&](const std::string &list) {
    std::stringstream s(list);
    std::string       item;
    while (std::getline(s, item, ','))
      if (item == "table")
        wanted.insert(wanted.end(), table_group.begin(), table_group.end());
      else if (item == "nu")
        wanted.insert(wanted.end(), nu_group.begin(), nu_group.end());
      else if (item == "all")
        {
          wanted.insert(wanted.end(), table_group.begin(), table_group.end());
          wanted.insert(wanted.end(), nu_group.begin(), nu_group.end());
        }
      else
        wanted.push_back(item);
  };
  for (int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      if (a.rfind("--rows=", 0) == 0)
        split(a.substr(7));
      else if (a.rfind("--order=", 0) == 0)
        order = std::atoi(a.c_str() + 8);
      else if (a.rfind("--nu=", 0) == 0)
        nu = std::atof(a.c_str() + 5);
      else if (a.rfind("--samples=", 0) == 0)
        M = static_cast<unsigned int>(std::atoi(a.c_str() + 10));
      else if (a == "--quiet")
        quiet = true;
      else
        usage(("unknown option " + a).c_str());
    }
  if (order != -1)
    {
      if (order < 1 || order > 4)
        usage("--order must be 1..4");
      if (order != 2 && nu != 0.3)
        usage("orders 1, 3, 4 are calibrated at nu = 0.3 only");
      std::string name = order == 2 ? "k2" : "k" + std::to_string(order);
      if (order == 2 && nu != 0.3)
        {
          std::ostringstream s;
          s << "nu" << nu;
          name = s.str();
        }
      wanted.push_back(name);
    }
  if (wanted.empty())
    wanted.push_back("k2");
  if (M < 2)
    usage("--samples must be >= 2");
  // Unique, in the order of rows().
  std::vector<const Row *> pending;
  for (const auto &w : wanted)
    {
      const auto it = std::find_if(rows().begin(), rows().end(), [&](const Row &r) { return r.name == w; });
      if (it == rows().end())
        usage(("no row " + w + " (the table has nu = 0, 0.2, 0.3, 0.4, 0.45, 0.49 for k = 2)").c_str());
      if (std::find(pending.begin(), pending.end(), &*it) == pending.end())
        pending.push_back(&*it);
    }

  const auto t0 = std::chrono::steady_clock::now();
  std::printf("calibrate_fem_edge: Hertz, b/a_H = %g, exact a/a_H = 1 - %.4g, %u positions per element\n",
              b / aH, 1 - exact_over_aH, M);
  std::map<std::string, Calibrated> done;
  for (const Row *r : pending)
    {
      if (!quiet)
        std::printf("%s: k = %u, N = %g + j/%u, nu = %g\n", r->name.c_str(), r->order, r->N, M, r->nu);
      done[r->name] = calibrate(*r, M, quiet);
    }

  // The rows, in fem/model.cc's layout, each with its difference from the compiled table.
  double worst_entry = 0, worst_sample = 0;
  bool   within      = true;
  for (const Row *r : pending)
    {
      const Calibrated &c = done[r->name];
      const auto        d = difference(c);
      std::printf("\n// %s: k = %u, N = %g, nu = %g (%.0f s)\n", r->where.c_str(), r->order, r->N, r->nu, c.seconds);
      std::printf("        %s,\n", paste_row(*r, c).c_str());
      if (r->order == 1)
        std::printf("// (k = 1 is pasted as its mean, as compiled; resolved in xi:)\n//      %s\n",
                    row_text(c.beta, "%.5f").c_str());
      std::printf("// minus the compiled table (max |.| %.2e, heavy-test tolerance %.1e: %s; %u/32 compiled "
                  "entries recovered exactly):\n        %s\n",
                  max_abs(d), c.tolerance, max_abs(d) < c.tolerance ? "ok" : "EXCEEDED", c.exact_nodes,
                  row_text(d, "%+.5f").c_str());
      std::printf("// max |beta - compiled| at the samples %.2e (the compiled correction's own error there, "
                  "incl. its interpolation between the 32 entries)\n",
                  c.max_sample_diff);
      worst_entry  = std::max(worst_entry, max_abs(d));
      worst_sample = std::max(worst_sample, c.max_sample_diff);
      within       = within && max_abs(d) < c.tolerance;
    }
  auto complete = [&](const std::vector<std::string> &g) {
    return std::all_of(g.begin(), g.end(), [&](const std::string &n) { return done.count(n) > 0; });
  };
  if (complete(table_group))
    print_group("edge_offset(): table", table_group, done);
  if (complete(nu_group))
    print_group("nu_shift(): b16, nu = 0, 0.2, 0.3, 0.4, 0.45, 0.49", nu_group, done);
  std::printf("\nmax |difference| over the entries %.2e, over the samples %.2e (%s); %.0f s\n", worst_entry,
              worst_sample, within ? "within the heavy test's tolerance" : "EXCEEDS the heavy test's tolerance",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return within ? 0 : 1;
}
