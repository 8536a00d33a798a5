#pragma once
// Exact unit conversions and physical constants used at the model's boundary (spec Section 11.3).

#include <numbers>

namespace drivesweep::units {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kKgPerLb = 0.45359237;                   // exact definition of the pound
inline constexpr double kMetresPerInch = 0.0254;                 // exact definition of the inch
inline constexpr double kMillimetresPerInch = 25.4;              // likewise
inline constexpr double kMetresPerFoot = 0.3048;                 // exact definition of the foot
inline constexpr double kStandardGravity = 9.80665;              // m/s^2, eq. (61)
inline constexpr double kMetresPerSecondPerMph = 0.44704;        // exact: 1 mph = 0.44704 m/s
inline constexpr double kRadPerSecondPerRpm = 2.0 * kPi / 60.0;  // eqs. (65), (66)

[[nodiscard]] constexpr double mph_from_m_per_s(double v) noexcept {
  return v / kMetresPerSecondPerMph;
}
[[nodiscard]] constexpr double m_per_s_from_mph(double v) noexcept {
  return v * kMetresPerSecondPerMph;
}

}  // namespace drivesweep::units
