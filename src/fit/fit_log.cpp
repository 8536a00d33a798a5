#include "drivesweep/fit/fit_log.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/number_format.hpp"
#include "drivesweep/io/text_file.hpp"
#include "drivesweep/model/units.hpp"

namespace drivesweep {
namespace {

// A column the reader knows: its names (the log format's first, then the calculator's), what it
// measures and the factor to SI. Motion columns in the order one is chosen when a log has
// several (the calculator's CSV has speed and distance).
struct KnownColumn {
  std::string_view names[3];
  LoggedQuantity quantity;
  double si_per_unit;
  bool is_motion;
};

constexpr KnownColumn kColumns[] = {
    {{"speed_m_s", "speed_m_per_s", ""}, LoggedQuantity::speed, 1.0, true},
    {{"speed_mph", "Speed(mph)", ""}, LoggedQuantity::speed, units::kMetresPerSecondPerMph, true},
    {{"distance_m", "Distance(m)", ""}, LoggedQuantity::distance, 1.0, true},
    {{"distance_ft", "", ""}, LoggedQuantity::distance, units::kMetresPerFoot, true},
    {{"motor_erpm", "", ""},
     LoggedQuantity::motor_speed,
     0.0,
     true},  // factor: from the pole pairs
    {{"battery_current_a", "pack_current_a", "PackCurrent(A)"},
     LoggedQuantity::battery_current,
     1.0,
     false},
    {{"battery_voltage_v", "pack_voltage_v", "PackVoltage(V)"},
     LoggedQuantity::battery_voltage,
     1.0,
     false},
    {{"phase_current_a", "PhaseCurrent(A)", ""}, LoggedQuantity::phase_current, 1.0, false},
};

constexpr std::string_view kConfigurationBlock = "--- CONFIGURATION SPECS ---";

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string_view> split_cells(std::string_view line) {
  std::vector<std::string_view> cells;
  while (true) {
    const auto comma = line.find(',');
    cells.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) return cells;
    line.remove_prefix(comma + 1);
  }
}

struct Line {
  std::size_t number;
  std::string_view text;
};

std::vector<Line> split_lines(std::string_view text) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  std::vector<Line> lines;
  std::size_t number = 1;
  while (!text.empty()) {
    const auto end = text.find('\n');
    lines.push_back({number++, text.substr(0, end)});
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

// The index of the header line: the first non-blank one, or the first after the blank line
// that ends simulate's configuration block.
std::size_t header_index(const std::vector<Line>& lines) {
  std::size_t i = 0;
  while (i < lines.size() && trim(lines[i].text).empty()) ++i;
  if (i < lines.size() && trim(lines[i].text) == kConfigurationBlock) {
    while (i < lines.size() && !trim(lines[i].text).empty()) ++i;
    while (i < lines.size() && trim(lines[i].text).empty()) ++i;
  }
  return i;
}

const KnownColumn* known_column(std::string_view name) {
  for (const KnownColumn& c : kColumns) {
    for (std::string_view n : c.names) {
      if (!n.empty() && n == name) return &c;
    }
  }
  return nullptr;
}

struct ReadColumn {
  std::size_t cell;     // index in the row
  double time_scale;    // for the time column: s per unit
  LogChannel* channel;  // null for the time column
};

// The value of a non-empty cell, or throws naming the line and column.
double cell_value(std::string_view cell, const std::string& where) {
  double x = 0;
  std::string_view digits = cell;
  if (digits.size() > 1 && digits[0] == '+') digits.remove_prefix(1);
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), x);
  if (ec == std::errc::result_out_of_range || (ec == std::errc() && !std::isfinite(x))) {
    throw InputError(where + " = " + std::string(cell) + "; must be a finite number");
  }
  if (ec != std::errc() || end != digits.data() + digits.size()) {
    throw InputError(where + " = \"" + std::string(cell) + "\"; must be a number");
  }
  return x;
}

class LogBuilder {
 public:
  LogBuilder(const std::string& name, const LogReadOptions& options)
      : name_(name), options_(options) {
    log_.path = name;
  }

  void read_header(const Line& header) {
    header_line_ = header.number;
    const std::vector<std::string_view> cells = split_cells(header.text);
    double number = 0;
    const std::string_view first = cells.front();
    if (std::from_chars(first.data(), first.data() + first.size(), number).ec == std::errc()) {
      throw InputError(at(header_line_) +
                       "no header: the first line must name the columns "
                       "(time_s or time_ms, and a motion column such as "
                       "speed_mph), not hold numbers");
    }
    const KnownColumn* motion = nullptr;
    for (const KnownColumn& k : kColumns) {
      if (!k.is_motion || motion != nullptr) continue;
      for (std::string_view c : cells) {
        if (known_column(c) == &k) motion = &k;
      }
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::string_view c = cells[i];
      if (c == "time_s" || c == "Time(s)" || c == "time_ms") {
        if (!time_cell_) {
          time_cell_ = i;
          time_scale_ = c == "time_ms" ? 1e-3 : 1.0;
          time_name_ = std::string(c);
          log_.time_column = time_name_;
          continue;
        }
      }
      const KnownColumn* k = known_column(c);
      const bool wanted =
          k != nullptr && (!k->is_motion || k == motion) &&
          std::none_of(log_.channels.begin(), log_.channels.end(),
                       [&](const LogChannel& ch) { return ch.quantity == k->quantity; });
      if (!wanted) {
        if (!c.empty()) log_.ignored_columns.emplace_back(c);
        continue;
      }
      add_channel(*k, c, i, k == motion);
    }
    if (!time_cell_) {
      throw InputError(at(header_line_) + "no time column: the header needs time_s or time_ms");
    }
    if (motion == nullptr) {
      throw InputError(at(header_line_) +
                       "no motion column: the header needs one of speed_mph, speed_m_s, "
                       "distance_m, distance_ft, motor_erpm");
    }
  }

  void read_row(const Line& line) {
    if (trim(line.text).empty()) return;
    const std::vector<std::string_view> cells = split_cells(line.text);
    const std::string_view time_cell = *time_cell_ < cells.size() ? cells[*time_cell_] : "";
    if (time_cell.empty()) {  // a row with no time: skipped whole
      ++log_.skipped_cells;
      return;
    }
    const double t = cell_value(time_cell, at(line.number) + "column " + time_name_) * time_scale_;
    if (!log_.time_s.empty() && !(t > log_.time_s.back())) {
      throw InputError(at(line.number) + "column " + time_name_ + " = " + std::string(time_cell) +
                       "; time must increase (the row before has " +
                       format_value(log_.time_s.back() / time_scale_) + ")");
    }
    log_.time_s.push_back(t);
    for (std::size_t c = 0; c < log_.channels.size(); ++c) {
      LogChannel& ch = log_.channels[c];
      const std::string_view cell = cells_[c] < cells.size() ? cells[cells_[c]] : "";
      if (cell.empty()) {
        ++log_.skipped_cells;
        ch.values.push_back(std::numeric_limits<double>::quiet_NaN());
        continue;
      }
      ch.values.push_back(cell_value(cell, at(line.number) + "column " + ch.column));
    }
  }

  [[nodiscard]] FitLog take() { return std::move(log_); }
  [[nodiscard]] std::string at(std::size_t line) const {
    return name_ + ":" + std::to_string(line) + ": ";
  }

 private:
  void add_channel(const KnownColumn& k, std::string_view name, std::size_t cell, bool motion) {
    LogChannel ch{std::string(name), k.quantity, k.si_per_unit, {}};
    if (k.quantity == LoggedQuantity::motor_speed) {
      if (!options_.pole_pairs) {
        throw InputError(at(header_line_) +
                         "column motor_erpm: needs --pole-pairs N (electrical "
                         "rpm is the motor's rpm times its pole pairs; the "
                         "spec's motor has 6)");
      }
      ch.si_per_unit = units::kRadPerSecondPerRpm / *options_.pole_pairs;
    }
    const auto pos = motion ? log_.channels.begin() : log_.channels.end();
    const auto cell_pos = motion ? cells_.begin() : cells_.end();
    log_.channels.insert(pos, std::move(ch));
    cells_.insert(cell_pos, cell);
  }

  const std::string& name_;
  const LogReadOptions& options_;
  FitLog log_;
  std::vector<std::size_t> cells_;  // each channel's cell index
  std::optional<std::size_t> time_cell_;
  double time_scale_ = 1.0;
  std::string time_name_;
  std::size_t header_line_ = 1;
};

}  // namespace

std::string_view to_string(LoggedQuantity q) noexcept {
  switch (q) {
    case LoggedQuantity::speed:
      return "speed";
    case LoggedQuantity::distance:
      return "distance";
    case LoggedQuantity::motor_speed:
      return "motor_speed";
    case LoggedQuantity::battery_current:
      return "battery_current";
    case LoggedQuantity::battery_voltage:
      return "battery_voltage";
    case LoggedQuantity::phase_current:
      return "phase_current";
  }
  return "?";
}

std::size_t FitLog::motion_samples() const noexcept {
  const std::vector<double>& v = motion().values;
  return static_cast<std::size_t>(
      std::count_if(v.begin(), v.end(), [](double x) { return !std::isnan(x); }));
}

FitLog parse_fit_log(std::string_view text, const std::string& name,
                     const LogReadOptions& options) {
  const std::vector<Line> lines = split_lines(text);
  const std::size_t header = header_index(lines);
  if (header >= lines.size()) {
    throw InputError(name +
                     ": no header: the first line must name the columns (time_s or "
                     "time_ms, and a motion column such as speed_mph)");
  }
  LogBuilder builder(name, options);
  builder.read_header(lines[header]);
  for (std::size_t i = header + 1; i < lines.size(); ++i) builder.read_row(lines[i]);
  return builder.take();
}

FitLog read_fit_log(const std::filesystem::path& path, const LogReadOptions& options) {
  return parse_fit_log(read_text_file(path), path.string(), options);
}

}  // namespace drivesweep
