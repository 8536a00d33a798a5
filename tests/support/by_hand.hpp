#pragma once
// What the tests compute by hand, independently of the code under test: the spec's fixed
// constants (Section 11.3) and K_sys (eqs. 62-64), and the rank key's rounding to 40
// significant bits that evaluator.hpp documents.

#include <numbers>

#include "drivesweep/model/design.hpp"

namespace drivesweep::test {

// For formulas by hand: `using namespace test::spec_units;`.
namespace spec_units {
inline constexpr double kLb = 0.45359237;  // kg per lb, eq. (60)
inline constexpr double kG = 9.80665;      // m/s^2, eq. (61)
inline constexpr double kIn = 0.0254;      // m per in, eq. (62)
inline constexpr double kFt = 0.3048;      // m per ft, the definition of the foot
inline constexpr double kMph = 0.44704;    // m/s per mph, exact
inline constexpr double kPi = std::numbers::pi;
}  // namespace spec_units

// K = r / (G R) with r = d / 2 in metres and R = driven / motor teeth, eqs. (62)-(64).
[[nodiscard]] double k_front_by_hand(const Design& d);
[[nodiscard]] double k_rear_by_hand(const Design& d);
// 100 |K_front - K_rear| / K_front, eq. (23)'s mismatch in percent.
[[nodiscard]] double mismatch_percent_by_hand(const Design& d);

// x rounded to 40 significant bits, ties to even, by the add-and-subtract trick: for
// |x| < 2^e, |x| + 2^(e+12) has its last bit worth 2^(e-40). 0 and non-finite x unchanged.
[[nodiscard]] double rounded_to_40_bits(double x);

}  // namespace drivesweep::test
