#include "drivesweep/study/study_loader.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>

#include "drivesweep/io/input_error.hpp"
#include "drivesweep/io/json_field.hpp"
#include "drivesweep/io/json_fingerprint.hpp"
#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/validation.hpp"
#include "drivesweep/study/output_folder.hpp"
#include "study/axis_reader.hpp"
#include "study/baseline_reader.hpp"
#include "study/constraints_section.hpp"
#include "study/design_rules.hpp"
#include "study/match_section.hpp"
#include "study/objective_section.hpp"
#include "study/part_axes.hpp"
#include "study/parts_reader.hpp"
#include "study/report_section.hpp"
#include "study/search_section.hpp"
#include "study/section_rules.hpp"
#include "study/study_givens.hpp"
#include "study/uncertainty_section.hpp"

namespace drivesweep {
namespace {

// The results identify every document the study was read from: its own, its parts file's and
// its baseline design file's.
std::uint64_t documents_hash(const nlohmann::json& study,
                             const std::optional<nlohmann::json>& parts,
                             const std::optional<nlohmann::json>& baseline) {
  if (!parts && !baseline) return json_fingerprint(study);
  nlohmann::json documents = nlohmann::json::array();
  documents.push_back(study);
  if (parts) documents.push_back(*parts);
  if (baseline) documents.push_back(*baseline);
  return json_fingerprint(documents);
}

// Reads one study document section by section, collecting every problem with its JSON pointer;
// the rules between sections are checked once the sections they relate are read.
class StudyReader {
 public:
  explicit StudyReader(const JsonDocument& doc) : doc_(doc), root_(doc, diag_), givens_(root_) {}

  Study read() {
    study_.path = doc_.path;
    study_.name = default_study_name(doc_.path);
    root_.check_keys({"$schema", "name", "description", "model", "parameters", "simulation",
                      "constraints", "objective", "search", "output", "report", "baseline", "parts",
                      "uncertainty", "match"});
    if (const auto v = root_.member("$schema")) {
      (void)v->string("must be a string: the path or URL of drivesweep's study schema");
    }
    if (const auto v = root_.member("name")) {
      if (auto name = v->string()) study_.name = std::move(*name);
    }
    study_.output_folder = output_folder_name(study_.name, default_study_name(doc_.path));
    if (const auto v = root_.member("description")) {
      if (auto description = v->string()) study_.description = std::move(*description);
    }
    if (const auto v = root_.member("model")) read_model(*v);
    if (const auto v = root_.member("parts")) {
      parts_ = read_parts(*v, doc_.path, model(), diag_, parts_document_);
      parts_unread_ = !parts_;
    }
    if (const auto v = root_.member("parameters")) read_parameters(*v);
    if (const auto v = root_.member("simulation")) read_simulation(*v);
    if (const auto v = root_.member("objective")) read_objective_section(*v, study_);
    if (const auto v = root_.member("constraints")) read_constraints_section(*v, givens_, study_);
    if (const auto v = root_.member("search")) read_search(*v);
    if (const auto v = root_.member("output")) read_output(*v);
    check_search_takes_parts(study_, givens_);
    check_same_as_links(study_, givens_);
    check_centre_of_gravity(study_, givens_);
    check_belt_clearances(study_, givens_);
    check_physical_design(study_, givens_);
    const MetricInputs inputs = givens_.metric_inputs(study_);
    check_metric_needs(study_, inputs, givens_);
    if (const auto v = root_.member("report")) {
      read_report_section(*v, inputs, study_);
      check_sensitivity_battery_limit(study_, givens_);
    }
    if (const auto v = root_.member("baseline")) {
      read_baseline(*v, givens_, diag_, study_, baseline_document_);
    }
    if (const auto v = root_.member("uncertainty")) {
      study_.uncertainty = read_uncertainty_section(*v, study_, !givens_.model_unread);
      rank_by_worst_scenario_by_default();
    }
    check_scenario_keys(study_, givens_);
    read_match_section(root_, !givens_.model_unread, study_);
    diag_.throw_if_any();
    if (parts_) study_.parts = std::move(*parts_);
    study_.hash = documents_hash(doc_.root, parts_document_, baseline_document_);
    study_.warnings = diag_.warnings();
    return std::move(study_);
  }

 private:
  // --- model and parameters ---------------------------------------------------------------
  [[nodiscard]] DriveModel model() const noexcept { return study_.simulation.model; }

  void read_model(const JsonField& v) {
    if (const auto m = v.parsed(parse_drive_model, "must be \"spec\" or \"physical\"")) {
      study_.simulation.model = *m;
    } else {
      givens_.model_unread = true;  // which parameters and metrics it allows is unknown
    }
  }

  void read_parameters(const JsonField& params) {
    if (!params.expect_object()) return;
    AxisReader axes;
    std::map<const ParameterInfo*, ParameterAxis> by_parameter;
    std::map<const ParameterInfo*, std::string> set_by_part;  // the kind that sets it
    auto read_part_kind = [&](const JsonMember& m) {
      const PartKind* kind = parts_ ? parts_->find(m.key) : nullptr;
      // Parts that failed to read may name any key: they are reported already.
      if (kind == nullptr) return parts_unread_ && find_parameter(m.key) == nullptr;
      if (auto part_axes = read_part_axis(*kind, m.value)) {
        for (ParameterAxis& a : *part_axes) {
          set_by_part.emplace(a.parameter, kind->name);
          givens_.set_by_parts.insert(std::string(a.parameter->name));
          by_parameter.insert_or_assign(a.parameter, std::move(a));
        }
      }
      return true;
    };
    params.for_each_parameter(
        [&](const ParameterInfo& info, const JsonField& value) {
          if (const std::string rule = givens_.model_rule(model(), info); !rule.empty()) {
            value.value_problem(rule);
            return;
          }
          if (auto axis = axes.read(info, value)) by_parameter.emplace(&info, std::move(*axis));
        },
        read_part_kind);
    for (const auto& [p, kind] : set_by_part) {
      if (params.has(p->name)) {
        params.member(kind)->value_problem("sets " + std::string(p->name) + ", which /parameters/" +
                                           std::string(p->name) +
                                           " sets too; give it one way, by the part or directly");
      }
    }
    for (const auto& p : parameter_table()) {
      auto it = by_parameter.find(&p);
      if (it == by_parameter.end()) continue;
      if (it->second.values.size() == 1 && it->second.same_as == nullptr) {
        study_.base.*p.member = it->second.values.front();
      }
      study_.axes.push_back(std::move(it->second));
    }
  }

  // --- simulation, search, output ---------------------------------------------------------
  void read_simulation(const JsonField& v) {
    v.check_keys({"method", "time_step_s", "total_time_s"});
    if (const auto m = v.member("method")) {
      if (const auto method = m->parsed(parse_method, "must be \"exact\" or \"euler\"")) {
        study_.simulation.method = *method;
      }
    }
    bool ok = true;
    if (const auto x = v.member("time_step_s")) {
      ok = assign(x->positive(), study_.simulation.time_step_s) && ok;
    }
    if (const auto x = v.member("total_time_s")) {
      ok = assign(x->positive(), study_.simulation.total_time_s) && ok;
    }
    if (!ok) return;
    for (const RangeProblem& p : validate(study_.simulation)) {
      v.place().child(p.field).value_problem(format_value(p.value), p.rule);
    }
  }

  // Stores a value that was read; false when there is none (its problem is reported).
  static bool assign(const std::optional<double>& read, double& out) {
    if (read) out = *read;
    return read.has_value();
  }

  void read_search(const JsonField& v) {
    const auto m = v.member("method");
    if (m && m->json().is_string() && m->json().get<std::string>() == "nlopt") {
      study_.search = SearchMethod::nlopt;
      read_nlopt_search_section(v, study_.search_options);
      return;
    }
    v.check_keys({"method"});
    if (m && (!m->json().is_string() || m->json().get<std::string>() != "grid")) {
      m->value_problem("must be \"grid\" or \"nlopt\"");
    }
  }

  void read_output(const JsonField& v) {
    v.check_keys({"top"});
    if (const auto t = v.member("top")) {
      if (const auto top = t->whole_number(1, 1e6, "must be a whole number from 1 to 1000000")) {
        study_.top = static_cast<std::size_t>(*top);
      }
    }
  }

  // An uncertain study's objective without a statistic ranks by the worst scenario; so does one
  // whose "uncertainty" block was refused, so that its other keys are checked as uncertain.
  void rank_by_worst_scenario_by_default() {
    if (study_.objective && !study_.objective->statistic) {
      study_.objective->statistic = RobustStatistic{RobustStatistic::Kind::worst, 0};
    }
  }

  const JsonDocument& doc_;
  Diagnostics diag_;
  JsonField root_;
  StudyGivens givens_;
  Study study_;
  std::optional<PartCatalog> parts_;
  bool parts_unread_ = false;                        // "parts" given, with problems
  std::optional<nlohmann::json> parts_document_;     // a parts file's, which the hash covers
  std::optional<nlohmann::json> baseline_document_;  // a design file's, likewise
};

}  // namespace

std::string default_study_name(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

Study load_study(const JsonDocument& doc) { return StudyReader(doc).read(); }

Study load_study_file(const std::filesystem::path& path) {
  return load_study(read_json_file(path));
}

}  // namespace drivesweep
