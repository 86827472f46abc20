#include "compare/compare.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <fstream>
#include <iomanip>
#include <random>
#include <sstream>

namespace stripcheck::compare
{
  namespace fs = std::filesystem;

  double TractionProfile::pmax_over_pH() const
  {
    if (locate_peak_between_nodes)
      return peak_between_nodes(x_over_a, p_over_pH);
    return p_over_pH.empty() ? 0.0 : *std::max_element(p_over_pH.begin(), p_over_pH.end());
  }

  Estimate TractionProfile::b_over_a_estimate() const
  {
    Estimate e;
    e.raw   = b_over_a;
    e.value = b_over_a;
    const Estimate &a = a_over_aH_estimate;
    if (a.estimated() && a.value > 0 && a_over_aH > 0)
      {
        e.value = b_over_a * a_over_aH / a.value;
        e.error = e.value * a.error / a.value;
      }
    return e;
  }

  double TractionProfile::extra(const std::string &key, double fallback) const
  {
    for (const auto &[k, v] : extra_numbers)
      if (k == key)
        return v;
    return fallback;
  }

  double TractionProfile::qmax_over_pH() const
  {
    double m = 0.0;
    for (double q : q_over_pH)
      m = std::max(m, std::abs(q));
    return m;
  }

  double TractionProfile::max_q_over_p() const
  {
    double m = 0.0;
    for (std::size_t i = 0; i < p_over_pH.size(); ++i)
      if (p_over_pH[i] > 0.0)
        m = std::max(m, std::abs(q_over_pH[i]) / p_over_pH[i]);
    return m;
  }

  Estimate richardson(const std::vector<std::pair<double, double>> &levels, double p)
  {
    Estimate e;
    if (levels.empty())
      return e;
    e.raw = e.value = levels.back().second;
    if (levels.size() < 2)
      return e;
    auto extrapolate = [p](const std::pair<double, double> &c, const std::pair<double, double> &f) {
      const double wc = std::pow(c.first, p), wf = std::pow(f.first, p);
      return (f.second * wc - c.second * wf) / (wc - wf);
    };
    // The remainder of an order-p extrapolation under a term B h^(p+1), per unit B.
    auto remainder = [p](double hc, double hf) {
      const double wc = std::pow(hc, p), wf = std::pow(hf, p);
      return wc * wf * (hf - hc) / (wc - wf);
    };
    const double floor = 1e-12;
    const std::size_t n = levels.size();
    e.value = extrapolate(levels[n - 2], levels[n - 1]);
    if (n == 2)
      {
        e.error = std::max(std::abs(e.value - e.raw), floor * std::max(1.0, std::abs(e.value)));
        return e;
      }
    const auto  &l0 = levels[n - 3], &l1 = levels[n - 2], &l2 = levels[n - 1];
    const double coarse = extrapolate(l0, l1);
    const double rf = remainder(l1.first, l2.first), rc = remainder(l0.first, l1.first);
    const double B  = (e.value - coarse) / (rf - rc);
    e.error         = std::max(3.0 * std::abs(B * rf), floor * std::max(1.0, std::abs(e.value)));
    return e;
  }

  std::vector<std::pair<double, double>> stick_zone_errors(const std::vector<std::pair<double, double>> &fine,
                                                           const std::vector<std::pair<double, double>> &coarse,
                                                           double h, double h_coarse, double rounding)
  {
    std::vector<std::pair<double, double>> e;
    if (fine.size() != coarse.size() || !(h_coarse > h))
      return e;
    const double w = h / (h_coarse - h);
    for (std::size_t i = 0; i < fine.size(); ++i)
      e.emplace_back(std::max(rounding, std::abs(fine[i].first - coarse[i].first) * w),
                     std::max(rounding, std::abs(fine[i].second - coarse[i].second) * w));
    return e;
  }

  void check_finite(const TractionProfile &p)
  {
    auto check = [](double v, const std::string &what) {
      if (!std::isfinite(v))
        throw NonFiniteResult("the " + what + " is not finite (" + std::to_string(v) + "): nothing written");
    };
    check(p.b_over_a, "b/a");
    check(p.a_over_aH, "a/a_H");
    check(p.e_over_a, "e/a");
    for (const auto &[e, what] : {std::pair<const Estimate *, const char *>{&p.a_over_aH_estimate, "a/a_H estimate"},
                                  {&p.pmax_over_pH_estimate, "p_max/p_H estimate"},
                                  {&p.e_over_a_estimate, "e/a estimate"}})
      {
        check(e->value, what);
        check(e->error, std::string(what) + " error");
      }
    for (const auto &[x1, x2] : p.stick_zones_error)
      {
        check(x1, "stick-zone start error");
        check(x2, "stick-zone end error");
      }
    check(p.normal_load, "normal load");
    check(p.contact_half_width, "contact half-width");
    for (std::size_t i = 0; i < p.x_over_a.size(); ++i)
      {
        check(p.x_over_a[i], "x/a of node " + std::to_string(i));
        check(p.p_over_pH[i], "p/p_H of node " + std::to_string(i));
        check(p.q_over_pH[i], "q/p_H of node " + std::to_string(i));
      }
    for (const auto &[name, v] : p.extra_numbers)
      check(v, name);
    for (const auto &[name, col] : p.extra_columns)
      for (std::size_t i = 0; i < col.size(); ++i)
        check(col[i], name + " of node " + std::to_string(i));
    for (const auto &[name, list] : p.extra_lists)
      for (std::size_t i = 0; i < list.size(); ++i)
        check(list[i], name + " entry " + std::to_string(i));
    for (const auto &[x1, x2] : p.stick_zones)
      {
        check(x1, "stick-zone start");
        check(x2, "stick-zone end");
      }
  }

  std::string json_number(double v)
  {
    std::ostringstream s;
    s << std::setprecision(12) << v;
    return s.str();
  }

  std::string summary_json(const TractionProfile &p)
  {
    std::ostringstream s;
    s << "{\n";
    s << "  \"solver\": \"" << p.solver << "\",\n";
    s << "  \"regime\": \"" << p.regime << "\",\n";
    auto num = [&](const std::string &k, double v) { s << "  \"" << k << "\": " << json_number(v) << ",\n"; };
    // Headline keys hold the best estimate; _raw the run's own resolution; _error |value -
    // exact| (JSON null where the run could not estimate it).
    auto est = [&](const std::string &k, const Estimate &e, double raw) {
      const bool has = e.estimated();
      num(k, has ? e.value : raw);
      num(k + "_raw", raw);
      s << "  \"" << k << "_error\": " << (has ? json_number(e.error) : std::string("null")) << ",\n";
    };
    est("b_over_a", p.b_over_a_estimate(), p.b_over_a);
    est("a_over_aH", p.a_over_aH_estimate, p.a_over_aH);
    est("pmax_over_pH", p.pmax_over_pH_estimate, p.pmax_over_pH());
    est("e_over_a", p.e_over_a_estimate, p.e_over_a);
    num("qmax_over_pH", p.qmax_over_pH());
    num("max_q_over_p", p.max_q_over_p());
    s << "  \"stick_zones\": [";
    for (std::size_t i = 0; i < p.stick_zones.size(); ++i)
      s << (i ? ", " : "") << "[" << json_number(p.stick_zones[i].first) << ", "
        << json_number(p.stick_zones[i].second) << "]";
    s << "],\n";
    s << "  \"stick_zones_error\": ";
    if (p.stick_zones_error.size() == p.stick_zones.size() && !p.stick_zones.empty())
      {
        s << "[";
        for (std::size_t i = 0; i < p.stick_zones_error.size(); ++i)
          s << (i ? ", " : "") << "[" << json_number(p.stick_zones_error[i].first) << ", "
            << json_number(p.stick_zones_error[i].second) << "]";
        s << "],\n";
      }
    else
      s << (p.stick_zones.empty() ? "[]" : "null") << ",\n";
    s << "  \"warnings\": [";
    for (std::size_t i = 0; i < p.warnings.size(); ++i)
      s << (i ? ", " : "") << "\"" << p.warnings[i] << "\"";
    s << "],\n";
    if (!p.error_estimate_method.empty())
      s << "  \"error_estimate_method\": \"" << p.error_estimate_method << "\",\n";
    num("normal_load", p.normal_load);
    num("contact_half_width", p.contact_half_width);
    s << "  \"n_unknowns\": " << p.n_unknowns << ",\n";
    for (const auto &[k, v] : p.extra_numbers)
      num(k, v);
    for (const auto &[k, list] : p.extra_lists)
      {
        s << "  \"" << k << "\": [";
        for (std::size_t i = 0; i < list.size(); ++i)
          s << (i ? ", " : "") << json_number(list[i]);
        s << "],\n";
      }
    s << "  \"wall_seconds\": " << json_number(p.wall_seconds) << "\n";
    s << "}\n";
    return s.str();
  }

  std::string tractions_csv(const TractionProfile &p)
  {
    std::ostringstream s;
    s << "x_over_a,p_over_pH,q_over_pH,state";
    for (const auto &c : p.extra_columns)
      s << "," << c.first;
    s << "\n" << std::setprecision(12);
    for (std::size_t i = 0; i < p.x_over_a.size(); ++i)
      {
        s << p.x_over_a[i] << "," << p.p_over_pH[i] << "," << p.q_over_pH[i] << "," << p.state[i];
        for (const auto &c : p.extra_columns)
          s << "," << c.second[i];
        s << "\n";
      }
    return s.str();
  }

  bool run_gnuplot(const OutputFolder &folder, const std::string &script_name, const std::string &script)
  {
    return run_gnuplot(folder, {{script_name, script}})[0];
  }

  std::vector<bool> run_gnuplot(const OutputFolder &folder,
                                const std::vector<std::pair<std::string, std::string>> &scripts)
  {
    for (const auto &[name, script] : scripts)
      folder.write(name, script);
    // Each plot a shell of its own (as std::system runs it), started without waiting; the
    // oldest is waited for before another starts, and only these pids are waited for (an
    // MPI singleton's own helper process is a child too).
    const std::size_t  jobs = std::max(1u, std::thread::hardware_concurrency());
    std::vector<bool>  ok(scripts.size(), false);
    std::deque<std::pair<pid_t, std::size_t>> running;
    auto wait_oldest = [&] {
      const auto [pid, i] = running.front();
      running.pop_front();
      int   status = 0;
      pid_t got    = 0;
      while ((got = waitpid(pid, &status, 0)) < 0 && errno == EINTR)
        ;
      ok[i] = got == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0;
    };
    for (std::size_t i = 0; i < scripts.size(); ++i)
      {
        if (running.size() >= jobs)
          wait_oldest();
        const std::string cmd =
          "cd '" + folder.path().string() + "' && gnuplot '" + scripts[i].first + "' >/dev/null 2>&1";
        const char *argv[] = {"sh", "-c", cmd.c_str(), nullptr};
        pid_t       pid    = 0;
        if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char *const *>(argv), environ) == 0)
          running.emplace_back(pid, i);
      }
    while (!running.empty())
      wait_oldest();
    return ok;
  }

  std::string traction_plot_script(const TractionProfile &p, const std::string &png)
  {
    std::ostringstream s;
    s << "set terminal pngcairo size 900,600 font 'Sans,11'\n"
      << "set output '" << png << "'\n"
      << "set datafile separator ','\n"
      << "set key top right\n"
      << "set grid\n"
      << "set xlabel 'x/a'\n"
      << "set ylabel 'traction / p_H'\n"
      << "set title '" << p.solver << ", " << p.regime << ": b/a = " << json_number(p.b_over_a)
      << ", a/a_H = " << json_number(p.a_over_aH) << "'\n"
      << "plot 'tractions.csv' skip 1 using 1:2 with linespoints pt 7 ps 0.6 title 'p/p_H', \\\n"
      << "     '' skip 1 using 1:3 with linespoints pt 5 ps 0.6 title 'q/p_H', \\\n"
      << "     '' skip 1 using 1:(strcol(4) eq 'stick' ? 0 : 1/0) with points pt 13 ps 1.2 lc rgb 'dark-green' title 'stick nodes'\n";
    return s.str();
  }
} // namespace stripcheck::compare
