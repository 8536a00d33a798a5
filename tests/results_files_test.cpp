// Tests of the three result files of a run (docs/design-review.md, "The results files"):
// results.csv, results.json and report.md. Expected column names are the documented ones, written
// out here.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "drivesweep/model/design.hpp"
#include "drivesweep/model/metrics.hpp"
#include "drivesweep/model/parameters.hpp"
#include "drivesweep/report/design_review.hpp"
#include "drivesweep/report/report_markdown.hpp"
#include "drivesweep/report/results_csv.hpp"
#include "drivesweep/report/results_json.hpp"
#include "drivesweep/study/study.hpp"
#include "drivesweep/sweep/sweep.hpp"
#include "support/by_hand.hpp"
#include "support/study_text.hpp"

namespace drivesweep {
namespace {

using namespace test::spec_units;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const std::vector<std::string> kParameters{
    "total_weight_lb",       "friction_coefficient",     "motor_kv_rpm_per_volt",
    "battery_voltage_v",     "current_limit_a",          "speed_factor",
    "drivetrain_efficiency", "gearbox_reduction",        "front_wheel_diameter_in",
    "front_pulley_teeth",    "front_motor_pulley_teeth", "rear_wheel_diameter_in",
    "rear_pulley_teeth",     "rear_motor_pulley_teeth"};
const std::vector<std::string> kOptionalParameters{
    "front_pulley_inertia_kg_m2", "rear_pulley_inertia_kg_m2", "rotor_inertia_kg_m2",
    "cog_from_rear_contact_in", "cog_to_front_contact_in"};
const std::vector<std::string> kMetrics{
    "k_sys_front_m_per_rad", "k_sys_rear_m_per_rad",      "wheel_speed_mismatch_percent",
    "top_speed_mph",         "stall_torque_nm",           "traction_limit_torque_nm",
    "traction_ratio",        "traction_limited_at_stall", "pushing_force_robot_n",
    "max_accel_g",           "traction_limited_time_s",   "traction_current_limit_a",
    "time_to_distance_s",    "speed_at_end_mph"};
const std::vector<std::string> kLoadMetrics{"front_normal_load_n", "rear_normal_load_n"};

constexpr std::string_view kTimeStudy = R"({
  "name": "files-time",
  "parameters": {
    "current_limit_a": [60, 80, 100],
    "front_pulley_teeth": [20, 22, 18],
    "rear_pulley_teeth": {"same_as": "front_pulley_teeth"}
  },
  "constraints": {"limits": [{"metric": "traction_ratio", "min": 1}]},
  "objective": {"minimize": "time_to_distance_s", "distance_ft": 16},
  "output": {"top": 4}
})";

constexpr std::string_view kSpeedStudy = R"({
  "name": "files-speed",
  "parameters": {
    "gearbox_reduction": [15, 19],
    "rotor_inertia_kg_m2": 1e-6,
    "front_pulley_inertia_kg_m2": 2e-6,
    "rear_pulley_inertia_kg_m2": 3e-6,
    "cog_from_rear_contact_in": 3,
    "cog_to_front_contact_in": 2
  },
  "objective": {"maximize": "top_speed_mph"},
  "output": {"top": 2}
})";

using test::study_from;

SweepResult sweep(const Study& study) {
  SweepOptions options;
  options.jobs = 2;
  options.top = study.top;
  return run_sweep(study, options);
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(text);
  while (std::getline(in, cell, sep)) out.push_back(cell);
  if (!text.empty() && text.back() == sep) out.emplace_back();
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

std::vector<std::string> concat(std::initializer_list<std::vector<std::string>> parts) {
  std::vector<std::string> out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// A cell that is a whole number written in full reads back to the same double.
::testing::AssertionResult reads_back(const std::string& cell, double want) {
  char* end = nullptr;
  const double got = std::strtod(cell.c_str(), &end);
  if (cell.empty() || end != cell.c_str() + cell.size()) {
    return ::testing::AssertionFailure() << "'" << cell << "' is not a number";
  }
  if (got != want) return ::testing::AssertionFailure() << "'" << cell << "' reads " << got;
  return ::testing::AssertionSuccess();
}

// A result built by hand: the Table 5 design, then one whose time to distance was not reached
// and whose speed at the end could not be computed.
SweepResult hand_built(const Study& study) {
  SweepResult r;
  r.counts.total = 1000;
  r.counts.feasible = 7;
  r.counts.by_verdict[static_cast<std::size_t>(Verdict::ride_height)] = 123;
  r.counts.by_verdict[static_cast<std::size_t>(Verdict::wheel_speed_match)] = 456;
  r.counts.by_verdict[static_cast<std::size_t>(Verdict::limits)] = 89;
  r.counts.by_limit = {89};  // the study's one limit, traction_ratio >= 1
  r.counts.by_verdict[static_cast<std::size_t>(Verdict::unreachable)] = 325;
  Candidate a;
  a.rank = 1;
  a.grid_index = 17;
  a.metrics = compute_metrics(a.design, study.simulation, 16 * kFt);
  Candidate b;
  b.rank = 2;
  b.grid_index = 4;
  b.design.current_limit_a = 60;
  b.metrics = compute_metrics(b.design, study.simulation, 16 * kFt);
  b.metrics[Metric::time_to_distance_s] = kInf;
  b.metrics[Metric::speed_at_end_mph] = kNaN;
  b.metrics[Metric::traction_limited_time_s] = -kInf;
  r.candidates = {a, b};
  return r;
}

// --- results.csv -----------------------------------------------------------------------------

TEST(ResultsFiles, CsvHeaderIsRankThenEveryParameterThenEveryMetric) {
  const Study study = study_from(kTimeStudy);
  const std::vector<std::string> rows = lines(results_csv(study, sweep(study)));
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(split(rows.front(), ','), concat({{"rank"}, kParameters, kMetrics}));
}

TEST(ResultsFiles, CsvHeaderHasTheOptionalParametersAndNormalLoadsWhenTheStudySetsThem) {
  const Study study = study_from(kSpeedStudy);
  const std::vector<std::string> rows = lines(results_csv(study, sweep(study)));
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(split(rows.front(), ','),
            concat({{"rank"}, kParameters, kOptionalParameters, kMetrics, kLoadMetrics}));
}

// A physical study lists the physical model's parameters (not speed_factor: that model does not
// use it) and its sprint metrics; the battery limit and heat capacity when set, and with the
// heat capacity the temperature rise.
TEST(ResultsFiles, CsvOfAPhysicalStudyHasThatModelsParametersAndMetrics) {
  const std::vector<std::string> physical_parameters{"motor_resistance_ohm",
                                                     "motor_no_load_current_a", "motors_per_side",
                                                     "battery_resistance_ohm"};
  const std::vector<std::string> sprint_metrics{"peak_battery_current_a", "min_battery_voltage_v",
                                                "sprint_charge_mah", "sprint_energy_j",
                                                "sprint_motor_heat_j"};
  std::vector<std::string> spec_parameters = kParameters;
  std::erase(spec_parameters, "speed_factor");
  const Study plain = study_from(R"({"model": "physical",
    "parameters": {"motor_resistance_ohm": 0.05, "current_limit_a": [60, 80]},
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 16}})");
  EXPECT_EQ(split(lines(results_csv(plain, sweep(plain))).front(), ','),
            concat({{"rank"},
                    spec_parameters,
                    physical_parameters,
                    {"rolling_resistance_coefficient"},
                    kMetrics,
                    sprint_metrics}));
  const Study all = study_from(R"({"model": "physical",
    "parameters": {"motor_resistance_ohm": 0.05, "esc_battery_current_limit_a": 60,
                   "motor_heat_capacity_j_per_k": [40, 80]},
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 16}})");
  EXPECT_EQ(split(lines(results_csv(all, sweep(all))).front(), ','),
            concat({{"rank"},
                    spec_parameters,
                    physical_parameters,
                    {"esc_battery_current_limit_a", "rolling_resistance_coefficient",
                     "motor_heat_capacity_j_per_k"},
                    kMetrics,
                    sprint_metrics,
                    {"sprint_temperature_rise_k"}}));
}

TEST(ResultsFiles, CsvHasOneRowPerCandidateWithItsValues) {
  const Study study = study_from(kTimeStudy);
  const SweepResult result = sweep(study);
  ASSERT_EQ(result.candidates.size(), 4u);
  const std::vector<std::string> rows = lines(results_csv(study, result));
  ASSERT_EQ(rows.size(), result.candidates.size() + 1);
  const std::vector<std::string> header = split(rows.front(), ',');
  for (std::size_t i = 0; i < result.candidates.size(); ++i) {
    const Candidate& c = result.candidates[i];
    const std::vector<std::string> cells = split(rows[i + 1], ',');
    ASSERT_EQ(cells.size(), header.size()) << "row " << i + 1;
    EXPECT_EQ(cells[0], std::to_string(i + 1));
    for (std::size_t col = 1; col < header.size(); ++col) {
      if (const ParameterInfo* p = find_parameter(header[col])) {
        EXPECT_TRUE(reads_back(cells[col], c.design.*p->member)) << header[col];
      } else {
        const std::optional<Metric> m = parse_metric(header[col]);
        ASSERT_TRUE(m.has_value()) << header[col];
        if (info(*m).is_boolean) {
          EXPECT_EQ(cells[col], c.metrics[*m] != 0.0 ? "true" : "false") << header[col];
        } else {
          EXPECT_TRUE(reads_back(cells[col], c.metrics[*m])) << header[col];
        }
      }
    }
  }
}

TEST(ResultsFiles, CsvWritesUnreachedAndUnknownValuesAsEmptyCellsNeverNanOrInf) {
  const Study study = study_from(kTimeStudy);
  const std::string csv = results_csv(study, hand_built(study));
  EXPECT_EQ(lower(csv).find("nan"), std::string::npos) << csv;
  EXPECT_EQ(lower(csv).find("inf"), std::string::npos) << csv;
  const std::vector<std::string> rows = lines(csv);
  ASSERT_EQ(rows.size(), 3u);
  const std::vector<std::string> header = split(rows[0], ',');
  const std::vector<std::string> second = split(rows[2], ',');
  ASSERT_EQ(second.size(), header.size());
  const auto column = [&](std::string_view name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  EXPECT_EQ(second[column("time_to_distance_s")], "");
  EXPECT_EQ(second[column("speed_at_end_mph")], "");
  EXPECT_EQ(second[column("traction_limited_time_s")], "");
  EXPECT_TRUE(reads_back(second[column("current_limit_a")], 60.0));
  EXPECT_NE(split(rows[1], ',')[column("time_to_distance_s")], "");
}

TEST(ResultsFiles, CsvOfAResultWithoutCandidatesIsTheHeaderOnly) {
  const Study study = study_from(kTimeStudy);
  SweepResult empty;
  empty.counts.total = 9;
  empty.counts.by_verdict[static_cast<std::size_t>(Verdict::limits)] = 9;
  EXPECT_EQ(lines(results_csv(study, empty)).size(), 1u);
}

// --- results.json ----------------------------------------------------------------------------

TEST(ResultsFiles, JsonHasStudyVersionHashCountsAndCandidates) {
  const Study study = study_from(kTimeStudy);
  const SweepResult result = sweep(study);
  const nlohmann::json j =
      nlohmann::json::parse(results_json(study, result, make_design_review(study, result)));
  EXPECT_EQ(j.at("study"), "files-time");
  ASSERT_TRUE(j.at("version").is_string());
  EXPECT_EQ(j.at("version"), DRIVESWEEP_VERSION);
  ASSERT_TRUE(j.at("study_hash").is_string());
  EXPECT_FALSE(j.at("study_hash").get<std::string>().empty());

  const nlohmann::json& counts = j.at("counts");
  EXPECT_EQ(counts.at("total"), result.counts.total);
  EXPECT_EQ(counts.at("total"), 9u);
  EXPECT_EQ(counts.at("feasible"), result.counts.feasible);
  const nlohmann::json& rejected = counts.at("rejected");
  EXPECT_EQ(rejected.size(), 4u);
  EXPECT_EQ(rejected.at("ride_height"), result.counts.rejected(Verdict::ride_height));
  EXPECT_EQ(rejected.at("wheel_speed_match"), result.counts.rejected(Verdict::wheel_speed_match));
  EXPECT_EQ(rejected.at("limits"), result.counts.rejected(Verdict::limits));
  EXPECT_EQ(rejected.at("unreachable"), result.counts.rejected(Verdict::unreachable));

  const nlohmann::json& candidates = j.at("candidates");
  ASSERT_TRUE(candidates.is_array());
  ASSERT_EQ(candidates.size(), result.candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const Candidate& c = result.candidates[i];
    const nlohmann::json& cj = candidates[i];
    EXPECT_EQ(cj.at("rank"), i + 1);
    const nlohmann::json& params = cj.at("parameters");
    EXPECT_EQ(params.size(), kParameters.size());
    for (const std::string& name : kParameters) {
      EXPECT_EQ(params.at(name).get<double>(), c.design.*find_parameter(name)->member) << name;
    }
    const nlohmann::json& metrics = cj.at("metrics");
    EXPECT_EQ(metrics.size(), kMetrics.size());
    for (const std::string& name : kMetrics) {
      const Metric m = *parse_metric(name);
      if (info(m).is_boolean) {
        EXPECT_EQ(metrics.at(name), c.metrics[m] != 0.0) << name;
      } else {
        EXPECT_EQ(metrics.at(name).get<double>(), c.metrics[m]) << name;
      }
    }
  }
}

TEST(ResultsFiles, JsonWritesUnreachedAndUnknownValuesAsNullNeverNanOrInf) {
  const Study study = study_from(kTimeStudy);
  const SweepResult result = hand_built(study);
  const std::string text = results_json(study, result, make_design_review(study, result));
  EXPECT_EQ(lower(text).find("nan"), std::string::npos) << text;
  EXPECT_EQ(lower(text).find("inf"), std::string::npos) << text;
  const nlohmann::json j = nlohmann::json::parse(text);
  const nlohmann::json& second = j.at("candidates").at(1).at("metrics");
  EXPECT_TRUE(second.at("time_to_distance_s").is_null());
  EXPECT_TRUE(second.at("speed_at_end_mph").is_null());
  EXPECT_TRUE(second.at("traction_limited_time_s").is_null());
  EXPECT_TRUE(second.at("top_speed_mph").is_number());
  EXPECT_TRUE(j.at("candidates").at(0).at("metrics").at("time_to_distance_s").is_number());
}

TEST(ResultsFiles, JsonCountsAreTheResultsCounts) {
  const Study study = study_from(kTimeStudy);
  const SweepResult result = hand_built(study);
  const nlohmann::json counts =
      nlohmann::json::parse(results_json(study, result, make_design_review(study, result)))
          .at("counts");
  // evaluated: 7 + 123 + 456 + 89 + 325, the whole grid.
  EXPECT_EQ(counts, nlohmann::json::parse(R"({"total": 1000, "evaluated": 1000, "feasible": 7,
      "rejected": {"ride_height": 123, "wheel_speed_match": 456, "limits": 89, "unreachable": 325},
      "rejected_by_limit": [{"limit": "traction_ratio >= 1", "rejected": 89}]})"));
}

TEST(ResultsFiles, JsonCountsOfAnInterruptedRunSayHowManyWereEvaluated) {
  const Study study = study_from(kTimeStudy);
  SweepResult result = hand_built(study);
  result.interrupted = true;
  result.counts.total = 5000;  // the same 1000 judged of a grid five times as large
  const nlohmann::json counts =
      nlohmann::json::parse(results_json(study, result, make_design_review(study, result)))
          .at("counts");
  EXPECT_EQ(counts.at("total"), 5000);
  EXPECT_EQ(counts.at("evaluated"), 1000);
}

TEST(ResultsFiles, NothingFeasibleNamesTheConstraintThatRemovedTheLastDesigns) {
  // Most designs fail the wheel-speed match, checked before the limits; the 89 left are all
  // rejected by the limit, which is what made the difference.
  const Study study = study_from(kTimeStudy);
  SweepResult result = hand_built(study);
  result.counts.feasible = 0;
  result.counts.by_verdict[static_cast<std::size_t>(Verdict::unreachable)] = 0;
  result.candidates.clear();
  const std::string json = results_json(study, result, make_design_review(study, result));
  EXPECT_EQ(nlohmann::json::parse(json).at("counts").at("last_designs_rejected_by"),
            "traction_ratio >= 1");
  const std::string md = report_markdown(study, result, make_design_review(study, result));
  EXPECT_NE(md.find("No design meets every constraint: traction_ratio >= 1 removed the last "
                    "designs standing: it rejected the 89 that met every constraint applied "
                    "before it."),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| - of those, first failing `traction_ratio >= 1` | 89 |"), std::string::npos)
      << md;
}

TEST(ResultsFiles, JsonStudyHashTellsStudiesApart) {
  const Study a = study_from(kTimeStudy);
  const Study b = study_from(kSpeedStudy);
  const auto hash = [](const Study& s) {
    return nlohmann::json::parse(
               results_json(s, SweepResult{}, make_design_review(s, SweepResult{})))
        .at("study_hash");
  };
  EXPECT_EQ(hash(a), hash(study_from(kTimeStudy)));
  EXPECT_NE(hash(a), hash(b));
}

// --- report.md -------------------------------------------------------------------------------

// The cells of every Markdown table row ("| a | b |"), trimmed, bold marks removed.
std::vector<std::vector<std::string>> table_rows(const std::vector<std::string>& text) {
  std::vector<std::vector<std::string>> out;
  for (const std::string& line : text) {
    if (line.empty() || line.front() != '|') continue;
    std::vector<std::string> cells;
    for (std::string cell : split(line.substr(1), '|')) {
      cell.erase(std::remove(cell.begin(), cell.end(), '*'), cell.end());
      const auto b = cell.find_first_not_of(' ');
      const auto e = cell.find_last_not_of(' ');
      cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    if (!cells.empty() && cells.back().empty()) cells.pop_back();
    out.push_back(cells);
  }
  return out;
}

bool has_cell(const std::vector<std::vector<std::string>>& rows, const std::string& value) {
  for (const auto& row : rows) {
    if (std::find(row.begin(), row.end(), value) != row.end()) return true;
  }
  return false;
}

bool has_line_with(const std::string& text, std::string_view a, std::string_view b) {
  for (const std::string& line : lines(text)) {
    if (line.find(a) != std::string::npos && line.find(b) != std::string::npos) return true;
  }
  return false;
}

// The rows of the last table of the report (the ranked designs), header and rule dropped.
std::vector<std::vector<std::string>> ranked_rows(const std::string& report) {
  const std::vector<std::string> all = lines(report);
  std::size_t start = all.size();
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i].rfind("## ", 0) == 0) start = i;
  }
  const std::vector<std::string> section(all.begin() + static_cast<std::ptrdiff_t>(start),
                                         all.end());
  std::vector<std::vector<std::string>> rows = table_rows(section);
  if (rows.size() >= 2) rows.erase(rows.begin(), rows.begin() + 2);
  return rows;
}

TEST(ResultsFiles, ReportStatesTheObjectiveTheCountsAndOneRowPerCandidate) {
  const Study study = study_from(kTimeStudy);
  const SweepResult result = hand_built(study);
  const std::string report = report_markdown(study, result, make_design_review(study, result));
  EXPECT_TRUE(has_line_with(report, "minimize", "time_to_distance_s")) << report;
  const auto rows = table_rows(lines(report));
  for (std::uint64_t n : {1000u, 7u, 123u, 456u, 89u, 325u}) {
    EXPECT_TRUE(has_cell(rows, std::to_string(n))) << n << " missing from\n" << report;
  }
  const auto ranked = ranked_rows(report);
  ASSERT_EQ(ranked.size(), result.candidates.size()) << report;
  for (std::size_t i = 0; i < ranked.size(); ++i) {
    ASSERT_FALSE(ranked[i].empty());
    EXPECT_EQ(ranked[i][0], std::to_string(i + 1));
  }
  EXPECT_EQ(lower(report).find("nan"), std::string::npos) << report;
  EXPECT_EQ(lower(report).find("inf"), std::string::npos) << report;
}

TEST(ResultsFiles, ReportOfARunHasARowPerCandidateAndTheMaximisedObjective) {
  const Study study = study_from(kSpeedStudy);
  const SweepResult result = sweep(study);
  ASSERT_EQ(result.candidates.size(), 2u);
  const std::string report = report_markdown(study, result, make_design_review(study, result));
  EXPECT_TRUE(has_line_with(report, "maximize", "top_speed_mph")) << report;
  EXPECT_TRUE(has_cell(table_rows(lines(report)), std::to_string(result.counts.total)));
  EXPECT_EQ(ranked_rows(report).size(), 2u) << report;
}

// The fixed parameters' notes say whose default a value is: the spec's Table 5 for the spec
// model's parameters (speed_factor among them), docs/physical-model.md for the physical ones.
TEST(ResultsFiles, ReportNotesWhoseDefaultEachFixedParameterIs) {
  const std::string spec =
      "| speed_factor | 0.85 | spec default (Table 5); an assumption, never "
      "measured (spec 11.2) |";
  const Study spec_study = study_from(kSpeedStudy);
  const SweepResult spec_result = sweep(spec_study);
  EXPECT_NE(report_markdown(spec_study, spec_result, make_design_review(spec_study, spec_result))
                .find(spec),
            std::string::npos);
  const Study physical = study_from(R"({"model": "physical",
    "parameters": {"motor_resistance_ohm": 0.05, "current_limit_a": [60, 80]},
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 16}})");
  const SweepResult result = sweep(physical);
  const std::string report =
      report_markdown(physical, result, make_design_review(physical, result));
  EXPECT_NE(
      report.find("| rolling_resistance_coefficient | 0 | default (docs/physical-model.md) |"),
      std::string::npos)
      << report;
  EXPECT_NE(report.find("| total_weight_lb | 30 | spec default (Table 5) |"), std::string::npos);
  EXPECT_NE(report.find("| motor_resistance_ohm | 0.05 | set by the study; an estimate until "
                        "measured |"),
            std::string::npos);
}

// Under a weight budget the robot's mass is no fixed value (Table 5's would be wrong): each
// design's is the base plus its parts, which the report says instead of a row.
TEST(ResultsFiles, ReportGivesTheWeightBudgetsMassNoFixedRow) {
  const Study study = study_from(R"({
    "parts": {"motor": [{"name": "m", "parameters": {"motor_kv_rpm_per_volt": 1400},
                         "mass_g": 200}]},
    "parameters": {"motor": "m", "front_pulley_teeth": [18, 20]},
    "constraints": {"weight": {"base_lb": 26.5, "max_lb": 30}},
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 16}})");
  const SweepResult result = sweep(study);
  ASSERT_FALSE(result.candidates.empty());
  // Two motors of 200 g on the 26.5 lb base.
  EXPECT_DOUBLE_EQ(result.candidates.front().design.total_weight_lb, 26.5 + 400.0 / 453.59237);
  const std::string report = report_markdown(study, result, make_design_review(study, result));
  EXPECT_EQ(report.find("| total_weight_lb |"), std::string::npos) << report;
  EXPECT_NE(report.find("`total_weight_lb` is each design's own under the weight budget: the 26.5 "
                        "lb base plus its chosen parts"),
            std::string::npos)
      << report;
}

// report.md's Constraints section lists every constraint the counts count: the belts and the
// weight budget too, each as the study gives it.
TEST(ResultsFiles, ReportConstraintsListEveryConstraintTheCountsCount) {
  const Study study = study_from(R"({
    "parts": {"motor": [{"name": "m", "parameters": {"motor_kv_rpm_per_volt": 1400},
                         "mass_g": 200}]},
    "parameters": {"motor": "m", "front_pulley_teeth": [18, 20], "rear_pulley_teeth": [18, 20]},
    "constraints": {
      "wheel_speed_match": {"max_mismatch_percent": 0.5},
      "belts": {"front": {"pitch_mm": 5, "center_distance_in": 3.25, "tolerance_in": 0.05,
                          "lengths_teeth": [45, 50, 60]},
                "rear": {"pitch_mm": 5, "center_distance_in": 3.5, "lengths_teeth": "any"}},
      "weight": {"base_lb": 26.5, "max_lb": 30},
      "limits": [{"metric": "traction_ratio", "min": 1.0}]},
    "objective": {"minimize": "time_to_distance_s", "distance_ft": 16}})");
  const SweepResult result = sweep(study);
  const std::string report = report_markdown(study, result, make_design_review(study, result));
  const auto begin = report.find("## Constraints\n\n");
  const auto end = report.find("## Parameters");
  ASSERT_NE(begin, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  const std::string section = report.substr(begin, end - begin);
  EXPECT_EQ(section,
            "## Constraints\n\n"
            "- wheel_speed_match: |K_front - K_rear| / K_front <= 0.5 %\n"
            "- belt: front 5 mm pitch, a stock length (3 listed) at 3.25 in between the shafts, "
            "within 0.05 in\n"
            "- belt: rear 5 mm pitch, any whole number of teeth at 3.5 in between the shafts, "
            "within 0 in\n"
            "- weight: 26.5 lb base + the chosen parts <= 30 lb\n"
            "- limit: traction_ratio >= 1\n\n");
  // Each of them is a row of the counts.
  for (const char* row : {"| rejected: wheel-speed match |", "| rejected: belts |",
                          "| rejected: weight |", "| rejected: metric limits |"}) {
    EXPECT_NE(report.find(row), std::string::npos) << row;
  }
}

}  // namespace
}  // namespace drivesweep
