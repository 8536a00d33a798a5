#pragma once
// Reader of the spec calculator's input file, DrivetrainInputTemplate.txt: one "Label: VALUE"
// line per input. Tolerant of spacing, CRLF and a UTF-8 BOM; strict about labels and values.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/simulation_settings.hpp"

namespace drivesweep {

// What a template sets: the 14 design inputs of Table 5 and the Euler loop's time_step_s and
// total_time_s.
struct TemplateContents {
  Design design;  // every design field the template sets; others keep defaults
  SimulationSettings settings{.method = Method::euler};  // the spec calculator's integrator
  // "<path>:<line>: <label> = 60; outside the plausible range ..." for values allowed but
  // unlikely (parameters.hpp, implausibility).
  std::vector<std::string> warnings;
};

// Reads the template at `path`. Throws InputError listing every problem, one line each
// ("<path>:<line>: <what>" or "<path>: <what>"): unopenable file, directory, empty file,
// a missing, duplicated, unparsable or out-of-range value, a missing line.
[[nodiscard]] TemplateContents read_template(const std::filesystem::path& path);

// Same as read_template on text already read; `path_for_messages` starts each message.
[[nodiscard]] TemplateContents parse_template(std::string_view text,
                                              const std::string& path_for_messages);

// True when the text has a "Gearbox Reduction" or "TotalSimulationTime (s)" label line: tells
// a template from a JSON design file.
[[nodiscard]] bool looks_like_template(std::string_view text);

}  // namespace drivesweep
