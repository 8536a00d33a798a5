#include "study/baseline_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "drivesweep/io/number_format.hpp"
#include "drivesweep/model/validation.hpp"
#include "drivesweep/study/battery_limit_rule.hpp"
#include "drivesweep/study/study_loader.hpp"

namespace drivesweep {
namespace {

// The parameters a baseline names, with their values.
using NamedValues = std::vector<std::pair<const ParameterInfo*, double>>;

class BaselineReader {
 public:
  BaselineReader(const JsonField& v, const StudyGivens& givens, Diagnostics& diagnostics,
                 Study& study)
      : v_(v), givens_(givens), diag_(diagnostics), study_(study) {}

  // An object of parameter values, or a design file's name (relative to the study).
  void read(std::optional<nlohmann::json>& document) {
    if (v_.json().is_string()) {
      read_design_file(document);
      return;
    }
    if (!v_.expect_object("must be an object of parameter values or the name of a design file"))
      return;
    NamedValues named;
    bool read_all = true;  // each value read, so that only the rules between them are left
    v_.for_each_parameter([&](const ParameterInfo& info, const JsonField& value) {
      if (const std::string rule = givens_.model_rule(model(), info); !rule.empty()) {
        value.value_problem(rule);
      } else if (!value.json().is_number()) {
        value.value_problem("must be a number: a baseline is one design");
      } else if (const auto x = value.parameter_value(info)) {
        named.emplace_back(&info, *x);
        return;
      }
      read_all = false;
    });
    if (read_all) set_baseline("", named);
  }

 private:
  [[nodiscard]] DriveModel model() const noexcept { return study_.simulation.model; }

  // The design file `simulate` reads: a study whose parameters are all scalars, of the study's
  // model. Its problems are reported at /baseline, each with the design file's own place.
  void read_design_file(std::optional<nlohmann::json>& document) {
    const std::string name = v_.json().get<std::string>();
    const std::string path =
        (std::filesystem::path(v_.file()).parent_path() / name).lexically_normal().string();
    Study design;
    try {
      const JsonDocument doc = read_json_file(path);
      if (doc.root.contains("baseline")) {
        throw InputError(path + ": /baseline: a design file has no baseline of its own");
      }
      design = load_study(doc);
      document = doc.root;
    } catch (const InputError& e) {
      for (const std::string& p : e.problems()) v_.value_problem("in the design file: " + p);
      return;
    }
    for (const std::string& w : design.warnings) diag_.warn(w);
    if (!givens_.model_unread && design.simulation.model != model()) {
      v_.value_problem("the design file's model is \"" +
                       std::string(to_string(design.simulation.model)) + "\", the study's \"" +
                       std::string(to_string(model())) + "\": they must be the same");
      return;
    }
    NamedValues named;
    for (const ParameterAxis& axis : design.axes) {
      if (axis.same_as != nullptr) continue;  // applied below, from its chain's end
      if (axis.values.size() != 1 || axis.continuous) {
        v_.value_problem("in the design file: " + path + ": /parameters/" +
                         std::string(axis.parameter->name) + " = " + axis.written +
                         "; a baseline is one design: give a single value");
        return;
      }
      named.emplace_back(axis.parameter, axis.values.front());
    }
    for (const ParameterAxis& axis : design.axes) {
      if (axis.same_as != nullptr)
        named.emplace_back(axis.parameter, design.base.*design.link_root(axis)->member);
    }
    set_baseline(name, named);
  }

  // The study's base design, the named values over it, then the study's same_as links into the
  // parameters the baseline does not name; the rules between parameters checked on the result
  // (reported at /baseline/NAME for parameters, at /baseline for a design file).
  void set_baseline(const std::string& source, const NamedValues& named) {
    if (!diag_.empty()) return;  // the study's own problems first: a same_as chain may not end
    Baseline b{source, study_.base};
    for (const auto& [p, x] : named) b.design.*p->member = x;
    for (const ParameterAxis& axis : study_.axes) {
      const bool named_here =
          std::ranges::any_of(named, [&](const auto& n) { return n.first == axis.parameter; });
      if (axis.same_as != nullptr && !named_here) {
        b.design.*axis.parameter->member = b.design.*study_.link_root(axis)->member;
      }
    }
    const std::vector<RangeProblem> problems = validate(b.design, model());
    for (const RangeProblem& p : problems) {
      const std::string rule =
          p.rule == kBatteryLimitRule
              ? battery_limit_rule(b.design.battery_voltage_v, b.design.motors_per_side,
                                   b.design.battery_resistance_ohm)
              : p.rule;
      if (source.empty()) {
        v_.place().child(p.field).value_problem(format_value(p.value), rule);
      } else {
        v_.value_problem("gives the design " + p.field + " = " + format_value(p.value) +
                         ", which " + rule);
      }
    }
    if (problems.empty()) study_.baseline = std::move(b);
  }

  const JsonField& v_;
  const StudyGivens& givens_;
  Diagnostics& diag_;
  Study& study_;
};

}  // namespace

void read_baseline(const JsonField& v, const StudyGivens& givens, Diagnostics& diagnostics,
                   Study& study, std::optional<nlohmann::json>& document) {
  BaselineReader(v, givens, diagnostics, study).read(document);
}

}  // namespace drivesweep
