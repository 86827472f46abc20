// Independent solves spread over MPI ranks (issue 15): `converge` and `paper` run many solves
// that do not depend on one another; under `mpirun -np N` each rank runs a share of them,
// every rank then holds every result (packed to bytes, exchanged, unpacked: the doubles bit
// for bit), and rank 0 alone writes and prints. Serial (no mpirun, or -np 1) the jobs run in
// their given order on the one process, exactly as before.
//
// Kept in the front end: the `compare` library knows neither the solvers nor MPI.
#pragma once

#include "compare/compare.h"

#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace stripcheck::app::ranks
{
  /// The MPI world (initialised on first use, by the FEM's session): size and this rank.
  unsigned int n_ranks();
  unsigned int this_rank();
  /// True while this rank runs a job of spread(): a spread() inside a job runs its jobs on
  /// this rank alone, in order (the other ranks are busy with their own jobs).
  bool in_job();

  /// A byte buffer written field by field (doubles as their 8 bytes: exact).
  class Packer
  {
  public:
    void put(double v) { raw(&v, sizeof v); }
    void put(std::uint64_t v) { raw(&v, sizeof v); }
    void put(const std::string &s)
    {
      put(static_cast<std::uint64_t>(s.size()));
      buffer_.append(s);
    }
    void put(const std::vector<double> &v)
    {
      put(static_cast<std::uint64_t>(v.size()));
      for (double x : v)
        put(x);
    }
    std::string &&take() { return std::move(buffer_); }

  private:
    void        raw(const void *p, std::size_t n) { buffer_.append(static_cast<const char *>(p), n); }
    std::string buffer_;
  };

  /// Reads what a Packer wrote, in the same order; throws std::runtime_error on a short buffer
  /// (a defect: exit 7).
  class Unpacker
  {
  public:
    explicit Unpacker(const std::string &buffer) : buffer_(buffer) {}
    double        real() { return get<double>(); }
    std::uint64_t count() { return get<std::uint64_t>(); }
    std::string   text();
    std::vector<double> reals();
    bool          done() const { return at_ == buffer_.size(); }

  private:
    template <typename T>
    T get()
    {
      T v;
      need(sizeof v);
      std::memcpy(&v, buffer_.data() + at_, sizeof v);
      at_ += sizeof v;
      return v;
    }
    void               need(std::size_t n) const;
    const std::string &buffer_;
    std::size_t        at_ = 0;
  };

  /// A whole profile (every field, the coarser levels of its estimate included).
  void                     pack(Packer &p, const compare::TractionProfile &profile);
  compare::TractionProfile unpack_profile(Unpacker &u);

  /// Run job(i) for i = 0 .. cost.size()-1 and return every result on every rank, in job
  /// order. Serial (or inside another spread's job): in index order. Under mpirun -np N > 1: the jobs dealt out by the
  /// longest-processing-time rule (largest cost first, each to the rank with the least cost
  /// so far: every rank computes the same deal from the same costs), each rank running its
  /// own largest first; the results exchanged as bytes (job returns them packed). A job
  /// that throws does not stop the others; afterwards every rank rethrows the exception of
  /// the first failing job in job order (its type and fields kept for the documented exit
  /// codes), which is what the serial run throws.
  std::vector<std::string> spread_bytes(const std::vector<double> &cost,
                                        const std::function<std::string(std::size_t)> &job);

  /// f() on rank 0 alone (e.g. the check of the output folder); an exception it throws is
  /// rethrown on every rank, so that every rank takes the same path and none is left
  /// waiting in an exchange the others have abandoned. Serial: f().
  void on_root(const std::function<void()> &f);

  /// spread_bytes with the packing done for the caller; serial: no packing at all.
  template <typename T>
  std::vector<T> spread(const std::vector<double> &cost, const std::function<T(std::size_t)> &job,
                        const std::function<void(Packer &, const T &)> &pack_one,
                        const std::function<T(Unpacker &)>             &unpack_one)
  {
    std::vector<T> out;
    if (n_ranks() == 1 || in_job())
      {
        for (std::size_t i = 0; i < cost.size(); ++i)
          out.push_back(job(i));
        return out;
      }
    const std::vector<std::string> bytes = spread_bytes(cost, [&](std::size_t i) {
      Packer p;
      pack_one(p, job(i));
      return std::string(p.take());
    });
    for (const auto &b : bytes)
      {
        Unpacker u(b);
        out.push_back(unpack_one(u));
      }
    return out;
  }
} // namespace stripcheck::app::ranks
