#pragma once
// A study: which design parameters vary and over which buildable values, the simulation
// settings, the constraints, the objective and the output options (docs/study-format.md).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/model/simulation_settings.hpp"
#include "drivesweep/study/belt_drive.hpp"
#include "drivesweep/study/part_catalog.hpp"
#include "drivesweep/study/report_options.hpp"
#include "drivesweep/study/search_options.hpp"
#include "drivesweep/study/uncertainty.hpp"
#include "drivesweep/study/weight_budget.hpp"

namespace drivesweep {

// The values one parameter takes in a study.
struct ParameterAxis {
  const ParameterInfo* parameter = nullptr;
  std::vector<double> values;              // discrete values, in the study's order
  const ParameterInfo* same_as = nullptr;  // set: takes the value of that parameter
  bool continuous = false;                 // a bare {"from","to"}: only an optimiser can use it
  double from = 0, to = 0;                 // the interval or range bounds, for reports
  std::string written;                     // how the study wrote it, e.g. "12..40 step 1"
  // A part axis (docs/parts-and-belts.md) sets several parameters at once, one axis each: the first
  // in parameter_table order leads and holds the parts; the others follow it (zipped_with is the
  // leader), taking their value i whenever it takes its value i.
  const ParameterInfo* zipped_with = nullptr;
  std::string part_kind;                // the leader's: "motor"
  std::vector<std::string> part_names;  // the leader's: one per value
  std::vector<double> part_mass_g;      // the leader's: one per value, 0 when not given
  std::vector<std::optional<double>> part_per_robot;  // the leader's: one per value, as given
  bool part_per_motor = false;  // the leader's: its kind sets the motor (its mass per motor)

  [[nodiscard]] bool varies() const noexcept {
    return same_as == nullptr && zipped_with == nullptr && values.size() > 1;
  }
  // Whether the axis's values vary over the grid, as its own or as a part axis's follower.
  [[nodiscard]] bool takes_several_values() const noexcept {
    return same_as == nullptr && values.size() > 1;
  }
  [[nodiscard]] bool is_part_axis() const noexcept { return !part_kind.empty(); }
};

struct WheelSpeedMatch {
  // Exactly one is set: the mismatch in percent of K_front, or the calculator's own
  // |K_front - K_rear| criterion (it used 1e-4 m/rad).
  std::optional<double> max_mismatch_percent;
  std::optional<double> max_k_sys_difference_m_per_rad;
};

inline constexpr double kRideHeightRoundOffIn = 1e-9;

// The rear wheel radius minus the front one, in inches: what the ride height constrains.
[[nodiscard]] inline double wheel_radius_difference_in(const Design& d) noexcept {
  return (d.rear_wheel_diameter_in - d.front_wheel_diameter_in) / 2.0;
}

struct RideHeight {
  double rear_radius_minus_front_radius_in = 0.5;
  double tolerance_in = 0.0;  // 0 means equal up to round-off (kRideHeightRoundOffIn)

  // A tolerance of 0: the wheels must differ by exactly the offset (one follows from the other).
  [[nodiscard]] bool within_round_off() const noexcept { return !(tolerance_in > 0.0); }
  // The tolerance the check applies: tolerance_in, or kRideHeightRoundOffIn when it is 0.
  [[nodiscard]] double applied_tolerance_in() const noexcept {
    return within_round_off() ? kRideHeightRoundOffIn : tolerance_in;
  }
  // How far d's wheel radius difference is from rear_radius_minus_front_radius_in, in inches;
  // the design meets the ride height when this is at most applied_tolerance_in().
  [[nodiscard]] double deviation_in(const Design& d) const noexcept {
    return std::fabs(wheel_radius_difference_in(d) - rear_radius_minus_front_radius_in);
  }
};

struct MetricLimit {
  Metric metric = Metric::traction_ratio;
  std::optional<double> min;
  std::optional<double> max;
  // An uncertain study's limit holds in every scenario, or (set) in at least this share of them.
  std::optional<double> probability;

  // The bounds, an absent one infinite.
  [[nodiscard]] double lower() const noexcept {
    return min.value_or(-std::numeric_limits<double>::infinity());
  }
  [[nodiscard]] double upper() const noexcept {
    return max.value_or(std::numeric_limits<double>::infinity());
  }
  // Whether a metric value x is within the limit; NaN never is (it compares false).
  [[nodiscard]] bool met_by(double x) const noexcept { return x >= lower() && x <= upper(); }
};

struct Constraints {
  std::optional<RideHeight> ride_height;
  std::optional<WheelSpeedMatch> wheel_speed_match;
  std::optional<Belts> belts;
  std::optional<WeightBudget> weight;
  std::vector<MetricLimit> limits;
};

// The objective's "then": what breaks a tie on the objective before grid order does.
struct ThenObjective {
  Metric metric = Metric::time_to_distance_s;
  bool maximize = false;
};

struct Objective {
  Metric metric = Metric::time_to_distance_s;
  bool maximize = false;
  // An uncertain study's statistic across the scenarios (the loader sets "worst" when the study
  // gives none); none in a study without an uncertainty block.
  std::optional<RobustStatistic> statistic;
  // Breaks a tie on the objective (an uncertain study's by the same statistic across the
  // scenarios); none: the smaller wheel-speed mismatch does (kSecondaryObjective).
  std::optional<ThenObjective> then;
};

enum class SearchMethod { grid, nlopt };

// The current design a study's answer is compared with ("baseline"): its parameters over the
// study's base design, same_as links it leaves alone applied.
struct Baseline {
  std::string source;  // the design file's name as the study gives it, or "" for parameters
  Design design;
};

// Grid indices are 64-bit: no grid (or combination of a search's discrete axes) beyond about
// 2^63 designs can be enumerated, whatever --max-designs allows. The loader lists no axis that
// would take the listed ones past it, so that memory stays bounded.
inline constexpr double kMaxIndexableDesigns = 9.2e18;

struct Study {
  std::string path;  // as given, for messages and reports
  std::string name;
  std::string output_folder;  // where run writes without --out: the name made safe
  std::string description;
  std::uint64_t hash = 0;           // of the study's canonical JSON (and its baseline file's)
  Design base;                      // Table 5 defaults overlaid with the study's scalars
  std::vector<ParameterAxis> axes;  // every parameter the study names, in parameter_table order
  PartCatalog parts;                // the parts it chooses from (no kinds without "parts")
  SimulationSettings simulation;
  std::shared_ptr<const Match> match;  // the "match" simulation.match points to; none without one
  Constraints constraints;
  std::optional<Objective> objective;
  std::optional<double> distance_m;  // for time_to_distance_s
  SearchMethod search = SearchMethod::grid;
  SearchOptions search_options;  // the NLopt settings when search is nlopt
  std::size_t top = 20;
  ReportOptions report;  // the "report" block: Pareto front, sensitivity, plots
  std::optional<Baseline> baseline;
  // The assumptions the designs are judged across ("uncertainty"); none: the nominal values only.
  std::optional<Uncertainty> uncertainty;
  // Values the study may hold but probably does not mean ("<file>: <pointer> = 60; outside the
  // plausible range ..."): shown as warnings by the commands that read it.
  std::vector<std::string> warnings;

  [[nodiscard]] const ParameterAxis* axis(const ParameterInfo* p) const noexcept;
  // The end of a's same_as chain: the parameter with values of its own (or left out of the
  // study, at its base value). Precondition: a.same_as is set and the chain has no cycle.
  [[nodiscard]] const ParameterInfo* link_root(const ParameterAxis& a) const noexcept;
};

}  // namespace drivesweep
