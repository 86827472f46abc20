#include "bem/bem.h"

#include <algorithm>
#include <cmath>

namespace stripcheck::bem
{
  std::string to_string(Regime r)
  {
    switch (r)
      {
        case Regime::frictionless: return "frictionless";
        case Regime::sliding: return "sliding";
        case Regime::adhesive: return "adhesive";
        case Regime::frictional: return "frictional";
        case Regime::mindlin: return "mindlin";
        case Regime::fretting: return "fretting";
      }
    return "unknown";
  }

  std::string to_string(NodeState s)
  {
    switch (s)
      {
        case NodeState::open: return "open";
        case NodeState::stick: return "stick";
        case NodeState::slip: return "slip";
      }
    return "unknown";
  }

  double Solution::pmax_over_pH() const
  {
    return p_over_pH.empty() ? 0.0 : *std::max_element(p_over_pH.begin(), p_over_pH.end());
  }

  double Solution::extra(const std::string &key, double fallback) const
  {
    for (const auto &[k, v] : extra_numbers)
      if (k == key)
        return v;
    return fallback;
  }

  double Solution::qmax_over_pH() const
  {
    double m = 0.0;
    for (double q : q_over_pH)
      m = std::max(m, std::abs(q));
    return m;
  }

  double Solution::max_q_over_p() const
  {
    double m = 0.0;
    for (std::size_t i = 0; i < p_over_pH.size(); ++i)
      if (p_over_pH[i] > 0.0)
        m = std::max(m, std::abs(q_over_pH[i]) / p_over_pH[i]);
    return m;
  }
} // namespace stripcheck::bem
