// libFuzzer target: the bytes as a study file, read as `drivesweep validate FILE` reads it (the
// JSON reader, the study loader, the run-readiness check and the description). InputError is the
// expected answer to bad input (exit 2); anything else escaping, a crash or a sanitizer report is
// a bug. For a grid study that passes, every design must also meet the parameter rules.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/json_document.hpp"
#include "drivesweep/model/validation.hpp"
#include "drivesweep/report/search_report.hpp"
#include "drivesweep/search/run_readiness.hpp"
#include "drivesweep/study/study_description.hpp"
#include "drivesweep/study/study_loader.hpp"
#include "drivesweep/sweep/grid.hpp"

namespace {

using namespace drivesweep;

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "study_loader_fuzz: %s\n", what.c_str());
  std::abort();
}

// What `validate` prints after the checks pass; only its being computable matters here.
void describe(const Study& study) {
  std::string out = study.name + describe_simulation(study) + describe_objective(study);
  for (const std::string& c : describe_constraints(study)) out += c;
  if (study.search == SearchMethod::nlopt) out += describe_search_settings(study.search_options);
  if (out.empty()) fail("empty description");
}

// Designs of a loaded grid study must meet every parameter rule: `simulate` and `run` evaluate
// them unchecked. Checked: the last design, and each value of each varying axis (up to 64 each).
void check_design(const Grid& grid, std::uint64_t index) {
  for (const RangeProblem& p : validate(grid.design_at(index))) {
    fail("design " + std::to_string(index) + " of a loaded study breaks a rule: " + p.field +
         " = " + std::to_string(p.value) + "; " + p.rule);
  }
}

void check_grid_designs(const Study& study) {
  if (study.search != SearchMethod::grid) return;
  const Grid grid(study);
  const double raw = raw_grid_size(study);
  if (raw < 0x1p53 && static_cast<double>(grid.size()) != raw) {
    fail("grid size " + std::to_string(grid.size()) + " differs from the raw grid size");
  }
  check_design(grid, grid.size() - 1);
  check_design(grid, 0);
  for (std::size_t k = 0; k < grid.varying().size(); ++k) {
    const std::size_t n = std::min<std::size_t>(grid.varying()[k]->values.size(), 64);
    for (std::size_t i = 1; i < n; ++i) check_design(grid, i * grid.stride(k));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const Study study = load_study(parse_json_text(text, "fuzz.json"));
    check_ready_to_run(study, study.search, kDefaultMaxDesigns);
    describe(study);
    check_grid_designs(study);
  } catch (const InputError& e) {
    if (e.problems().empty()) fail("InputError without a problem");
  }
  return 0;
}
