// BEM half of the speed/accuracy trade (a benchmark, not a test): the history regimes' whole
// incremental runs at S = 10, 20, 40; and for frictionless, for S = 5 .. 640 the time
// to build the kernel table and to assemble+solve, the dense-system memory, and the error in
// a/a_H and p_max/p_H against the finest result (S = 640) and against the Richardson
// extrapolation 2 X(640) - X(320) (the error is O(1/S), note 5.2).
//   build/tests/benchmarks/bench_bem [--b_over_a=1]
#include "bem/bem.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sys/resource.h>

using namespace stripcheck::bem;

namespace
{
  double B_arg = 1.0;

  struct Reference
  {
    double A_finest, p_finest, A_rich, p_rich;
  };
  const Reference &reference()
  {
    static const Reference r = [] {
      const Solution s640 = solve_frictionless_or_sliding(InfluenceTable(640, B_arg), 0.0);
      const Solution s320 = solve_frictionless_or_sliding(InfluenceTable(320, B_arg), 0.0);
      return Reference{s640.a_over_aH, s640.pmax_over_pH(), 2 * s640.a_over_aH - s320.a_over_aH,
                       2 * s640.pmax_over_pH() - s320.pmax_over_pH()};
    }();
    return r;
  }

  void BM_kernels(benchmark::State &state)
  {
    const unsigned S = state.range(0);
    for (auto _ : state)
      {
        InfluenceTable t(S, B_arg);
        benchmark::DoNotOptimize(t.kp(0));
      }
    state.counters["quadrature_points"] = InfluenceTable(S, B_arg).n_quadrature_points();
  }

  void BM_solve(benchmark::State &state)
  {
    const unsigned S = state.range(0);
    const InfluenceTable table(S, B_arg);
    Solution s;
    for (auto _ : state)
      {
        s = solve_frictionless_or_sliding(table, 0.0);
        benchmark::DoNotOptimize(s.p_over_pH.data()); // (a double by reference: benchmark 1.7 + GCC 12 zeroed it)
      }
    const Reference &r          = reference();
    const double     n          = s.n_unknowns;
    state.counters["n_unknowns"]    = n;
    state.counters["matrix_MiB"]    = n * n * 8.0 * 2 / (1024.0 * 1024.0); // matrix + LU factors
    state.counters["errA_finest"]   = std::abs(s.a_over_aH - r.A_finest);
    state.counters["errP_finest"]   = std::abs(s.pmax_over_pH() - r.p_finest);
    state.counters["errA_richardson"] = std::abs(s.a_over_aH - r.A_rich);
    state.counters["errP_richardson"] = std::abs(s.pmax_over_pH() - r.p_rich);
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    state.counters["peak_rss_MiB"] = u.ru_maxrss / 1024.0;
  }

  void BM_full_solve(benchmark::State &state)
  {
    Problem p;
    p.elements_per_half_width = state.range(0);
    p.size                    = {ContactSize::Kind::b_over_a, B_arg};
    for (auto _ : state)
      benchmark::DoNotOptimize(solve(p).a_over_aH);
  }
  // One history run timed, with its counters: increments, linear solves (the stick/slip
  // searches'), unknowns and factorisations.
  void run_history(benchmark::State &state, const Problem &p)
  {
    Solution s;
    for (auto _ : state)
      s = solve(p);
    unsigned solves = 0;
    for (const auto &r : s.steps)
      solves += r.n_solves;
    state.counters["n_increments"]    = s.steps.size();
    state.counters["n_linear_solves"] = solves;
    state.counters["n_unknowns"]      = s.n_unknowns;
    for (const auto &[name, value] : s.extra_numbers)
      if (name == "n_factorisations")
        state.counters["n_factorisations"] = value;
  }
  // The whole incremental runs of the history regimes (issue 3): b/a from 20 to 0.343
  // (adhesive, frictional f = 0.2) and to 1 then Q/(fP) = 0.5 (mindlin), steps of 1 % in a.
  template <Regime R>
  void BM_history(benchmark::State &state)
  {
    Problem p;
    p.regime                  = R;
    p.elements_per_half_width = state.range(0);
    p.size                    = {ContactSize::Kind::b_over_a, R == Regime::mindlin ? 1.0 : 0.343};
    p.friction_coefficient    = 0.2;
    p.tangential_load_ratio   = 0.5;
    run_history(state, p);
  }
  // Mindlin at the front end's automatic b/a step (0.04, bem/b over a step = 0): the issue-15
  // figure S = 160 against S = 40 (the same 103 steps at every S, so the ratio is the cost
  // per step's growth; 16x is O(S^2) a step). Measured 2026-12-17: 19.6 and 385 ms (19.6x)
  // before a recession's solve extended the last row update by its one row
  // (ReusedFactorisation::solve_row_replaced); after, 18.7-19.8 and 231-290 ms (12.4-14.6x,
  // three runs), the same 154 and 235 solves.
  void mindlin_automatic_step(benchmark::State &state, MindlinContact contact)
  {
    Problem p;
    p.regime                  = Regime::mindlin;
    p.elements_per_half_width = state.range(0);
    p.size                    = {ContactSize::Kind::b_over_a, 1.0};
    p.friction_coefficient    = 0.2;
    p.tangential_load_ratio   = 0.5;
    p.b_over_a_step           = 0.04;
    p.mindlin_contact         = contact;
    run_history(state, p);
  }
  void BM_mindlin_automatic_step(benchmark::State &state) { mindlin_automatic_step(state, MindlinContact::fixed); }
  // The same with the contact moving over the material (bem::MindlinContact::moving, the
  // front end's default since 2026-12-21): its stick rows' slope term in e changes K's e
  // column every increment. Until the solver took that column as a free column (one more
  // rank-one term, 2026-12-22) the reused factorisation was refreshed 33 times at S = 160
  // against 10: 14.0 / 410 ms (29x) in one run; after, 10 factorisations and 10.4-10.8 /
  // 181-195 ms (17-18x; three repetitions, two builds), the fixed contact's 11.7 / 175-180 ms
  // (15x) in the same runs.
  void BM_mindlin_moving_automatic_step(benchmark::State &state)
  {
    mindlin_automatic_step(state, MindlinContact::moving);
  }
} // namespace

BENCHMARK_TEMPLATE(BM_history, Regime::adhesive)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_history, Regime::frictional)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_history, Regime::mindlin)->Arg(10)->Arg(20)->Arg(40)->Arg(80)->Arg(160)->Unit(benchmark::kMillisecond);

BENCHMARK(BM_mindlin_automatic_step)->Arg(40)->Arg(160)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_mindlin_moving_automatic_step)->Arg(40)->Arg(160)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_kernels)->Arg(5)->Arg(10)->Arg(20)->Arg(40)->Arg(80)->Arg(160)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_solve)->Arg(5)->Arg(10)->Arg(20)->Arg(40)->Arg(80)->Arg(160)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_full_solve)->Arg(5)->Arg(10)->Arg(20)->Arg(40)->Arg(80)->Arg(160)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond);

int main(int argc, char **argv)
{
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], "--b_over_a=", 11) == 0)
      B_arg = std::atof(argv[i] + 11);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
