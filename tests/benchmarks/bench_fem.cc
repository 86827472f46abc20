// FEM half of the speed/accuracy trade (a benchmark, not a test): refinement levels 1..6
// (N = 2^level elements per Hertz half-width, quadratic elements by default), the DOFs,
// cells, peak memory, contact iterations, time per solve, and the error in a/a_H and
// p_max/p_H against the BEM at S = 640 and against its Richardson extrapolation
// 2 X(640) - X(320) (the BEM's own error at S = 640 is ~1e-4 in a/a_H: below that level
// compare with the extrapolation).
//   build-fem/tests/benchmarks/bench_fem [--b_over_a=1] [--order=2] [--solver=direct|amg]
#include "bem/bem.h"
#include "fem/fem.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <sys/resource.h>

using namespace stripcheck;

namespace
{
  double       B_arg     = 1.0;
  unsigned int order_arg = 2;
  bool         amg_arg   = false;

  struct Reference
  {
    double A640, p640, A_rich, p_rich;
  };
  const Reference &reference()
  {
    static const Reference r = [] {
      const bem::Solution s640 = bem::solve_frictionless_or_sliding(bem::InfluenceTable(640, B_arg), 0.0);
      const bem::Solution s320 = bem::solve_frictionless_or_sliding(bem::InfluenceTable(320, B_arg), 0.0);
      return Reference{s640.a_over_aH, s640.pmax_over_pH(), 2 * s640.a_over_aH - s320.a_over_aH,
                       2 * s640.pmax_over_pH() - s320.pmax_over_pH()};
    }();
    return r;
  }

  void BM_fem_solve(benchmark::State &state)
  {
    const Reference &ref = reference();
    // The load of the reference b/a (b = 1, R = 1000, mu = 1, nu = 0.3).
    const double aH = (1.0 / B_arg) / ref.A_rich;
    fem::Problem p;
    p.normal_load                   = M_PI * aH * aH / (4 * 0.7 * 1000);
    p.element_order                 = order_arg;
    p.elements_per_hertz_half_width = std::pow(2.0, static_cast<double>(state.range(0)));
    p.linear_solver                 = amg_arg ? fem::LinearSolver::amg_cg : fem::LinearSolver::direct;
    fem::Result r{};
    for (auto _ : state)
      {
        r = fem::solve(p);
        benchmark::DoNotOptimize(r.nodes.data()); // not a double lvalue: benchmark 1.7 + GCC 12 zeroes it
      }
    const double A = r.contact_half_width / r.hertz_half_width, P = r.pmax / r.hertz_peak_pressure;
    state.counters["N"]                 = p.elements_per_hertz_half_width;
    state.counters["n_dofs"]            = r.n_dofs;
    state.counters["n_cells"]           = r.n_cells;
    state.counters["iterations"]        = r.nonlinear_iterations;
    state.counters["errA_bem640_pct"]   = 100 * (A / ref.A640 - 1);
    state.counters["errP_bem640_pct"]   = 100 * (P / ref.p640 - 1);
    state.counters["errA_rich_pct"]     = 100 * (A / ref.A_rich - 1);
    state.counters["errP_rich_pct"]     = 100 * (P / ref.p_rich - 1);
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    state.counters["peak_rss_MiB"] = u.ru_maxrss / 1024.0;
  }

  // The Mindlin history run of issue 5 (b/a = 1 by a_H: b/a_H = 0.92, f = 0.2, Q/fP = 0.5,
  // 40 + 20 increments) at N = 2^level: whole-run time, time and iterations per increment,
  // the stick boundaries, and their change from the level before (the convergence the
  // "1 % of a" aim is read from).
  void BM_fem_mindlin(benchmark::State &state)
  {
    const double aH = (1.0 / 0.92);
    fem::Problem p;
    p.regime                        = fem::Regime::mindlin;
    p.friction_coefficient          = 0.2;
    p.tangential_load_ratio         = 0.5;
    p.normal_load                   = M_PI * aH * aH / (4 * 0.7 * 1000);
    p.element_order                 = order_arg;
    p.elements_per_hertz_half_width = std::pow(2.0, static_cast<double>(state.range(0)));
    fem::Result r{};
    for (auto _ : state)
      {
        r = fem::solve(p);
        benchmark::DoNotOptimize(r.nodes.data());
      }
    double x1 = 1e300, x2 = -1e300, seconds = 0;
    unsigned int iterations = 0;
    for (std::size_t i = 0; i < r.nodes.size(); ++i)
      if (r.nodes[i].state == fem::NodeState::stick)
        {
          x1 = std::min(x1, i > 0 ? 0.5 * (r.nodes[i].x + r.nodes[i - 1].x) : r.nodes[i].x);
          x2 = std::max(x2, i + 1 < r.nodes.size() ? 0.5 * (r.nodes[i].x + r.nodes[i + 1].x) : r.nodes[i].x);
        }
    for (const auto &s : r.steps)
      {
        seconds += s.seconds;
        iterations += s.n_iterations;
      }
    const double a = r.contact_half_width, c0 = -r.eccentricity;
    static double last_x1 = 0, last_x2 = 0;
    state.counters["N"]                  = p.elements_per_hertz_half_width;
    state.counters["n_dofs"]             = r.n_dofs;
    state.counters["n_steps"]            = r.steps.size();
    state.counters["ms_per_step"]        = 1e3 * seconds / r.steps.size();
    state.counters["iterations_per_step"] = double(iterations) / r.steps.size();
    state.counters["setup_s"]            = r.assembly_seconds + r.factorization_seconds;
    state.counters["stick_start_over_a"] = (x1 - c0) / a;
    state.counters["stick_end_over_a"]   = (x2 - c0) / a;
    state.counters["change_start_over_a"] = (x1 - c0) / a - last_x1;
    state.counters["change_end_over_a"]   = (x2 - c0) / a - last_x2;
    last_x1 = (x1 - c0) / a;
    last_x2 = (x2 - c0) / a;
  }
} // namespace

BENCHMARK(BM_fem_solve)->DenseRange(1, 6)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_fem_mindlin)->DenseRange(1, 5)->Unit(benchmark::kMillisecond)->Iterations(1);

int main(int argc, char **argv)
{
  for (int i = 1; i < argc; ++i)
    {
      if (std::strncmp(argv[i], "--b_over_a=", 11) == 0)
        B_arg = std::atof(argv[i] + 11);
      else if (std::strncmp(argv[i], "--order=", 8) == 0)
        order_arg = static_cast<unsigned int>(std::atoi(argv[i] + 8));
      else if (std::strcmp(argv[i], "--solver=amg") == 0)
        amg_arg = true;
    }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
