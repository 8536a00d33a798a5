#include "drivesweep/sweep/belt_fit.hpp"

#include <algorithm>
#include <cmath>

#include "drivesweep/model/belt_geometry.hpp"
#include "drivesweep/model/units.hpp"

namespace drivesweep {
namespace {

// The centre distance rises with the belt's length, so the stock belt closest to the chassis's
// centre distance is the longest one shorter than the belt that fits there exactly or the
// shortest one at least as long; a belt too short to clear the pulleys is passed over.
class ClosestBelt {
 public:
  ClosestBelt(const BeltDrive& belt, double big_radius, double small_radius, double pitch_in)
      : belt_(belt), big_(big_radius), small_(small_radius), pitch_in_(pitch_in) {}

  // Considers a belt of `teeth`; true when it clears the pulleys.
  bool consider(double teeth) noexcept {
    const double c = open_belt_center_distance(big_, small_, teeth * pitch_in_);
    if (std::isnan(c)) return false;
    const double error = c - belt_.center_distance_in;
    if (std::isnan(best_.teeth) || std::fabs(error) < std::fabs(best_.center_error_in)) {
      best_.teeth = teeth;
      best_.center_error_in = error;
    }
    return true;
  }
  [[nodiscard]] BeltFit result() const noexcept {
    BeltFit fit = best_;
    fit.fits = !std::isnan(fit.teeth) && std::fabs(fit.center_error_in) <= belt_.tolerance_in;
    return fit;
  }

 private:
  const BeltDrive& belt_;
  double big_, small_, pitch_in_;
  BeltFit best_;
};

}  // namespace

BeltFit fit_belt(const BeltDrive& belt, double pulley_teeth, double motor_pulley_teeth) noexcept {
  const double pitch_in = belt.pitch_mm / units::kMillimetresPerInch;
  const double big = pulley_pitch_radius(std::max(pulley_teeth, motor_pulley_teeth), pitch_in);
  const double small = pulley_pitch_radius(std::min(pulley_teeth, motor_pulley_teeth), pitch_in);
  // The belt, in teeth, that runs exactly at the chassis's centre distance (or with the pulleys
  // touching, when they would at that distance).
  const double exact_teeth =
      open_belt_length(big, small, std::max(belt.center_distance_in, big + small)) / pitch_in;
  ClosestBelt closest(belt, big, small, pitch_in);
  if (belt.any_length()) {
    // Shorter first, so that a tie goes to the shorter belt.
    const double below = std::floor(exact_teeth);
    if (below >= 1.0) (void)closest.consider(below);
    for (double teeth = below + 1.0; !closest.consider(teeth); teeth += 1.0) {
    }
    return closest.result();
  }
  const std::vector<double>& stock = belt.lengths_teeth;
  auto at = std::lower_bound(stock.begin(), stock.end(), exact_teeth);
  if (at != stock.begin()) (void)closest.consider(*(at - 1));
  while (at != stock.end() && !closest.consider(*at)) ++at;
  return closest.result();
}

}  // namespace drivesweep
