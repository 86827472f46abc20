// Independent solves over MPI ranks: the deal, the exchange, the packing (ranks.h).
#include "compare/app/ranks.h"

#include "bem/bem.h"
#include "compare/app/scene.h"
#include "fem/fem.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <limits>
#include <new>
#include <numeric>
#include <stdexcept>

namespace stripcheck::app::ranks
{
  unsigned int n_ranks() { return fem::mpi_size(); }
  unsigned int this_rank() { return fem::mpi_rank(); }

  namespace
  {
    unsigned int job_depth = 0; // spread() jobs running on this rank (0 or 1; nested: more)
  }
  bool in_job() { return job_depth > 0; }

  void Unpacker::need(std::size_t n) const
  {
    if (at_ + n > buffer_.size())
      throw std::runtime_error("ranks: a result buffer from another rank is short (" + std::to_string(buffer_.size()) +
                               " bytes, field at " + std::to_string(at_) + " needs " + std::to_string(n) + ")");
  }
  std::string Unpacker::text()
  {
    const std::uint64_t n = count();
    need(n);
    std::string s = buffer_.substr(at_, n);
    at_ += n;
    return s;
  }
  std::vector<double> Unpacker::reals()
  {
    const std::uint64_t n = count();
    need(n * sizeof(double));
    std::vector<double> v(n);
    for (auto &x : v)
      x = real();
    return v;
  }

  namespace
  {
    void put_estimate(Packer &p, const compare::Estimate &e)
    {
      p.put(e.value);
      p.put(e.raw);
      p.put(e.error);
    }
    compare::Estimate get_estimate(Unpacker &u)
    {
      compare::Estimate e;
      e.value = u.real();
      e.raw   = u.real();
      e.error = u.real();
      return e;
    }
    void put_pairs(Packer &p, const std::vector<std::pair<double, double>> &v)
    {
      p.put(static_cast<std::uint64_t>(v.size()));
      for (const auto &[a, b] : v)
        {
          p.put(a);
          p.put(b);
        }
    }
    std::vector<std::pair<double, double>> get_pairs(Unpacker &u)
    {
      std::vector<std::pair<double, double>> v(u.count());
      for (auto &[a, b] : v)
        {
          a = u.real();
          b = u.real();
        }
      return v;
    }
    void put_strings(Packer &p, const std::vector<std::string> &v)
    {
      p.put(static_cast<std::uint64_t>(v.size()));
      for (const auto &s : v)
        p.put(s);
    }
    std::vector<std::string> get_strings(Unpacker &u)
    {
      std::vector<std::string> v(u.count());
      for (auto &s : v)
        s = u.text();
      return v;
    }
  } // namespace

  void pack(Packer &p, const compare::TractionProfile &t)
  {
    p.put(t.solver);
    p.put(t.regime);
    p.put(t.x_over_a);
    p.put(t.p_over_pH);
    p.put(t.q_over_pH);
    put_strings(p, t.state);
    put_pairs(p, t.stick_zones);
    for (double v : {t.b_over_a, t.a_over_aH, t.e_over_a, t.normal_load, t.contact_half_width, t.wall_seconds})
      p.put(v);
    p.put(static_cast<std::uint64_t>(t.locate_peak_between_nodes));
    p.put(static_cast<std::uint64_t>(t.n_unknowns));
    p.put(static_cast<std::uint64_t>(t.extra_numbers.size()));
    for (const auto &[k, v] : t.extra_numbers)
      {
        p.put(k);
        p.put(v);
      }
    for (const auto *lists : {&t.extra_lists, &t.extra_columns})
      {
        p.put(static_cast<std::uint64_t>(lists->size()));
        for (const auto &[k, v] : *lists)
          {
            p.put(k);
            p.put(v);
          }
      }
    p.put(static_cast<std::uint64_t>(t.extra_files.size()));
    for (const auto &[k, v] : t.extra_files)
      {
        p.put(k);
        p.put(v);
      }
    put_estimate(p, t.a_over_aH_estimate);
    put_estimate(p, t.pmax_over_pH_estimate);
    put_estimate(p, t.e_over_a_estimate);
    put_pairs(p, t.stick_zones_error);
    put_strings(p, t.warnings);
    p.put(t.error_estimate_method);
    p.put(static_cast<std::uint64_t>(t.coarser.size()));
    for (const auto &c : t.coarser)
      pack(p, c);
    p.put(t.coarser_h_ratio);
  }

  compare::TractionProfile unpack_profile(Unpacker &u)
  {
    compare::TractionProfile t;
    t.solver      = u.text();
    t.regime      = u.text();
    t.x_over_a    = u.reals();
    t.p_over_pH   = u.reals();
    t.q_over_pH   = u.reals();
    t.state       = get_strings(u);
    t.stick_zones = get_pairs(u);
    for (double *v : {&t.b_over_a, &t.a_over_aH, &t.e_over_a, &t.normal_load, &t.contact_half_width, &t.wall_seconds})
      *v = u.real();
    t.locate_peak_between_nodes = u.count() != 0;
    t.n_unknowns = static_cast<unsigned int>(u.count());
    t.extra_numbers.resize(u.count());
    for (auto &[k, v] : t.extra_numbers)
      {
        k = u.text();
        v = u.real();
      }
    for (auto *lists : {&t.extra_lists, &t.extra_columns})
      {
        lists->resize(u.count());
        for (auto &[k, v] : *lists)
          {
            k = u.text();
            v = u.reals();
          }
      }
    t.extra_files.resize(u.count());
    for (auto &[k, v] : t.extra_files)
      {
        k = u.text();
        v = u.text();
      }
    t.a_over_aH_estimate    = get_estimate(u);
    t.pmax_over_pH_estimate = get_estimate(u);
    t.e_over_a_estimate     = get_estimate(u);
    t.stick_zones_error     = get_pairs(u);
    t.warnings              = get_strings(u);
    t.error_estimate_method = u.text();
    t.coarser.resize(u.count());
    for (auto &c : t.coarser)
      c = unpack_profile(u);
    t.coarser_h_ratio = u.real();
    return t;
  }

  namespace
  {
    // A job's outcome on the wire: a kind byte, then the result or the exception's fields.
    enum Kind : char
    {
      ok = 0,
      input_error,
      bem_invalid,
      bem_no_convergence,
      fem_invalid,
      fem_no_convergence,
      invalid_solution,
      non_finite,
      output_failed,
      out_of_memory,
      other
    };

    std::string failure(Kind k, const std::string &what, double n_it = 0, double residual = 0, double n1 = 0,
                        double n2 = 0)
    {
      Packer p;
      p.put(what);
      for (double v : {n_it, residual, n1, n2})
        p.put(v);
      return std::string(1, k) + p.take();
    }

    /// The job's outcome, never an exception (a throwing job must not leave this rank out
    /// of the exchange: the others would wait for it forever).
    std::string outcome(const std::function<std::string(std::size_t)> &job, std::size_t i)
    {
      struct InJob
      {
        InJob() { ++job_depth; }
        ~InJob() { --job_depth; }
      };
      try
        {
          const InJob in;
          return std::string(1, ok) + job(i);
        }
      catch (const InputError &e)
        {
          return failure(input_error, e.what());
        }
      catch (const bem::InvalidArgument &e)
        {
          return failure(bem_invalid, e.what());
        }
      catch (const bem::NoConvergence &e)
        {
          return failure(bem_no_convergence, e.what(), e.n_iterations, e.residual, e.n_stick_nodes, e.n_slip_nodes);
        }
      catch (const fem::InvalidArgument &e)
        {
          return failure(fem_invalid, e.what());
        }
      catch (const fem::NoConvergence &e)
        {
          return failure(fem_no_convergence, e.what(), e.n_iterations, e.residual, e.n_active, e.n_open);
        }
      catch (const compare::InvalidSolution &e)
        {
          return failure(invalid_solution, e.what());
        }
      catch (const compare::NonFiniteResult &e)
        {
          return failure(non_finite, e.what());
        }
      catch (const compare::OutputFailed &e)
        {
          return failure(output_failed, e.what());
        }
      catch (const std::bad_alloc &)
        {
          return failure(out_of_memory, "");
        }
      catch (const std::exception &e)
        {
          return failure(other, e.what());
        }
      catch (...)
        {
          return failure(other, "an unknown exception");
        }
    }

    /// Wait for a non-blocking exchange, sleeping between tests: a rank that has finished its
    /// share early then leaves its core to the ranks still working (a blocking collective
    /// of Open MPI polls at full speed, which on an oversubscribed node slows the others).
    void wait_idle(MPI_Request &request)
    {
      for (int done = 0;;)
        {
          MPI_Test(&request, &done, MPI_STATUS_IGNORE);
          if (done)
            return;
          std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
    }

    [[noreturn]] void rethrow(const std::string &bytes, std::size_t job, unsigned int rank)
    {
      const std::string rest = bytes.substr(1);
      Unpacker f(rest);
      const std::string what = f.text();
      const double n_it = f.real(), residual = f.real(), n1 = f.real(), n2 = f.real();
      auto n = [](double v) { return static_cast<unsigned int>(v); };
      switch (static_cast<Kind>(bytes[0]))
        {
          case input_error:
            throw InputError(what);
          case bem_invalid:
            throw bem::InvalidArgument(what);
          case bem_no_convergence:
            throw bem::NoConvergence(what, n(n_it), residual, n(n1), n(n2));
          case fem_invalid:
            throw fem::InvalidArgument(what);
          case fem_no_convergence:
            throw fem::NoConvergence(what, n(n_it), residual, n(n1), n(n2));
          case invalid_solution:
            throw compare::InvalidSolution(what);
          case non_finite:
            throw compare::NonFiniteResult(what);
          case output_failed:
            throw compare::OutputFailed(what);
          case out_of_memory:
            throw std::bad_alloc();
          default:
            throw std::runtime_error(what + " (job " + std::to_string(job) + " on rank " + std::to_string(rank) + ")");
        }
    }
  } // namespace

  void on_root(const std::function<void()> &f)
  {
    if (n_ranks() == 1 || in_job())
      return f();
    std::string bytes;
    if (this_rank() == 0)
      bytes = outcome(
        [&](std::size_t) {
          f();
          return std::string();
        },
        0);
    unsigned long long size = bytes.size();
    MPI_Request        request;
    MPI_Ibcast(&size, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD, &request);
    wait_idle(request);
    bytes.resize(size);
    MPI_Ibcast(bytes.data(), static_cast<int>(size), MPI_CHAR, 0, MPI_COMM_WORLD, &request);
    wait_idle(request);
    if (bytes[0] != ok)
      rethrow(bytes, 0, 0);
  }

  std::vector<std::string> spread_bytes(const std::vector<double> &cost,
                                        const std::function<std::string(std::size_t)> &job)
  {
    const std::size_t  n_jobs = cost.size();
    if (n_ranks() == 1 || in_job())
      {
        std::vector<std::string> results;
        for (std::size_t i = 0; i < n_jobs; ++i)
          results.push_back(job(i));
        return results;
      }
    const unsigned int n = n_ranks(), me = this_rank();
    // The deal (longest processing time first; ties by index, so every rank agrees).
    std::vector<std::size_t> order(n_jobs);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
    std::vector<unsigned int> owner(n_jobs, 0);
    std::vector<double>       load(n, 0.0);
    for (const std::size_t i : order)
      {
        const auto r = static_cast<unsigned int>(std::min_element(load.begin(), load.end()) - load.begin());
        owner[i]     = r;
        load[r] += std::max(cost[i], 0.0);
      }
    // My jobs, largest first; then my results in job order, each with its length.
    std::vector<std::string> mine(n_jobs);
    for (const std::size_t i : order)
      if (owner[i] == me)
        mine[i] = outcome(job, i);
    Packer send;
    for (std::size_t i = 0; i < n_jobs; ++i)
      if (owner[i] == me)
        send.put(mine[i]);
    std::string bytes = send.take();
    // The exchange: every rank gets every rank's results. MPI counts are ints: a rank whose
    // results reach 2 GB sends -1 instead, and every rank then refuses the exchange alike
    // (none is left waiting).
    const bool too_big = bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max());
    if (too_big)
      bytes.clear();
    int              my_size = too_big ? -1 : static_cast<int>(bytes.size());
    std::vector<int> sizes(n), offsets(n, 0);
    MPI_Request      request;
    MPI_Iallgather(&my_size, 1, MPI_INT, sizes.data(), 1, MPI_INT, MPI_COMM_WORLD, &request);
    wait_idle(request);
    long long total = 0;
    for (unsigned int r = 0; r < n; ++r)
      {
        if (sizes[r] < 0)
          throw std::runtime_error("ranks: the results of rank " + std::to_string(r) +
                                   " reach 2 GB, more than one MPI message carries");
        offsets[r] = static_cast<int>(std::min<long long>(total, std::numeric_limits<int>::max()));
        total += sizes[r];
      }
    if (total > std::numeric_limits<int>::max())
      throw std::runtime_error("ranks: the results of all ranks reach 2 GB (" + std::to_string(total) +
                               " bytes), more than one MPI exchange carries");
    std::string all(static_cast<std::size_t>(total), '\0');
    MPI_Iallgatherv(bytes.data(), my_size, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR,
                    MPI_COMM_WORLD, &request);
    wait_idle(request);
    std::vector<std::string> results(n_jobs);
    for (unsigned int r = 0; r < n; ++r)
      {
        const std::string part = all.substr(offsets[r], sizes[r]);
        Unpacker          u(part);
        for (std::size_t i = 0; i < n_jobs; ++i)
          if (owner[i] == r)
            results[i] = u.text();
        if (!u.done())
          throw std::runtime_error("ranks: rank " + std::to_string(r) + " sent more than its results");
      }
    for (std::size_t i = 0; i < n_jobs; ++i)
      {
        if (results[i].empty())
          throw std::runtime_error("ranks: job " + std::to_string(i) + " came back empty");
        if (results[i][0] != ok)
          rethrow(results[i], i, owner[i]);
        results[i].erase(0, 1);
      }
    return results;
  }
} // namespace stripcheck::app::ranks
