#pragma once
// A logged sprint for `drivesweep fit` (docs/fitting.md, "How to log a sprint"): a CSV with a
// header, a time column (time_s or time_ms), one motion column (speed_mph, speed_m_s, distance_m,
// distance_ft, or motor_erpm with the motor's pole pairs) and optionally battery_current_a
// (the whole pack's), battery_voltage_v and phase_current_a (one motor's). The calculator's
// own CSVs are read too: `simulate --csv` (its configuration block, then Time(s),Speed(mph),...)
// and the spec calculator's (time_s,speed_m_per_s,...). Empty cells are skipped and counted.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace drivesweep {

// What a column measures, in SI units.
enum class LoggedQuantity {
  speed,            // m/s
  distance,         // m
  motor_speed,      // rad/s of the motor shaft
  battery_current,  // A, the pack's
  battery_voltage,  // V, at the pack's terminals
  phase_current,    // A, one motor's
};

[[nodiscard]] std::string_view to_string(LoggedQuantity q) noexcept;

struct LogChannel {
  std::string column;  // the log's own name, e.g. "speed_mph"
  LoggedQuantity quantity = LoggedQuantity::speed;
  double si_per_unit = 1.0;    // a logged value times this is in SI (0.44704 for mph)
  std::vector<double> values;  // in the logged unit, one per row; NaN where the cell was empty
};

struct FitLog {
  std::string path;
  std::string time_column;           // as the header names it: "time_s", "time_ms", "Time(s)"
  std::vector<double> time_s;        // strictly increasing
  std::vector<LogChannel> channels;  // the motion channel first
  std::size_t skipped_cells = 0;     // empty cells of the columns read (a row without time too)
  std::vector<std::string> ignored_columns;  // columns the fit does not read

  [[nodiscard]] const LogChannel& motion() const noexcept { return channels.front(); }
  // Rows whose motion cell is given.
  [[nodiscard]] std::size_t motion_samples() const noexcept;
};

struct LogReadOptions {
  std::optional<double> pole_pairs;  // needed by motor_erpm
};

// Throws InputError, one line naming the file, the line and the column: no header, no time or
// motion column, a cell that is not a finite number, time not increasing, motor_erpm without
// pole pairs.
[[nodiscard]] FitLog read_fit_log(const std::filesystem::path& path, const LogReadOptions& options);
// The same on text already read; `name` names it in messages.
[[nodiscard]] FitLog parse_fit_log(std::string_view text, const std::string& name,
                                   const LogReadOptions& options);

}  // namespace drivesweep
