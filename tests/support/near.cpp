#include "support/near.hpp"

#include <cmath>
#include <iomanip>

namespace drivesweep::test {

double relative_error(double got, double want) { return std::fabs(got - want) / std::fabs(want); }

::testing::AssertionResult near_rel(double got, double want, double tol) {
  const double err = std::fabs(got - want);
  if (err <= tol * std::fabs(want)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << std::setprecision(17) << "got " << got << ", want " << want << ", relative error "
         << err / std::fabs(want) << " > " << tol;
}

}  // namespace drivesweep::test
