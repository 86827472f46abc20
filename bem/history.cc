// Load-history regimes (adhesive, frictional, mindlin): note sections 7-9.
#include "bem/bem.h"

namespace stripcheck::bem
{
  Solution solve_history(const Problem &problem)
  {
    throw InvalidArgument("regime = " + to_string(problem.regime) + ": the BEM has no solver for it in this build");
  }
} // namespace stripcheck::bem
