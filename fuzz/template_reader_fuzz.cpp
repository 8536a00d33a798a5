// libFuzzer target: the bytes as the calculator's DrivetrainInputTemplate.txt, read as
// `drivesweep import` and `simulate TEMPLATE.txt` read it. InputError is the expected answer to
// bad input (exit 2); anything else escaping, a crash or a sanitizer report is a bug. A template
// that reads must import to a design JSON that `simulate` reads back as the same design.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "drivesweep/io/design_writer.hpp"
#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/json_document.hpp"
#include "drivesweep/io/template_reader.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/study/study_loader.hpp"

namespace {

using namespace drivesweep;

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "template_reader_fuzz: %s\n", what.c_str());
  std::abort();
}

// `import` then `simulate DESIGN.json`: one design, equal to the template's, bit for bit.
void check_round_trip(const TemplateContents& t) {
  const std::string json = design_json("fuzz", t.design, t.settings);
  Study study;
  try {
    study = load_study(parse_json_text(json, "fuzz.json"));
  } catch (const InputError& e) {
    fail("the imported design does not load: " + e.problems().front() + "\n" + json);
  }
  for (const ParameterAxis& a : study.axes) {
    if (a.same_as != nullptr || a.values.size() != 1) fail("imported " + a.written + "\n" + json);
  }
  for (const ParameterInfo& p : parameter_table()) {
    if (study.base.*p.member != t.design.*p.member) fail("imported " + std::string(p.name));
  }
  const SimulationSettings& s = study.simulation;
  if (s.method != t.settings.method || s.time_step_s != t.settings.time_step_s ||
      s.total_time_s != t.settings.total_time_s) {
    fail("imported settings differ\n" + json);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  (void)looks_like_template(text);  // how `simulate` tells a template from JSON
  TemplateContents contents;
  try {
    contents = parse_template(text, "fuzz.txt");
  } catch (const InputError& e) {
    if (e.problems().empty()) fail("InputError without a problem");
    return 0;
  }
  check_round_trip(contents);
  return 0;
}
