#include "study/uncertainty_section.hpp"

#include <array>
#include <cmath>
#include <span>
#include <string>
#include <string_view>

#include "drivesweep/io/number_format.hpp"
#include "study/axis_reader.hpp"

namespace drivesweep {
namespace {

// The keys of each distribution, "distribution" first.
std::span<const std::string_view> distribution_keys(DistributionKind kind) {
  static constexpr std::array<std::string_view, 3> kUniform{"distribution", "from", "to"};
  static constexpr std::array<std::string_view, 3> kNormal{"distribution", "mean", "sd"};
  static constexpr std::array<std::string_view, 4> kTriangular{"distribution", "from", "mode",
                                                               "to"};
  switch (kind) {
    case DistributionKind::uniform:
      return kUniform;
    case DistributionKind::normal:
      return kNormal;
    case DistributionKind::triangular:
      return kTriangular;
  }
  return kUniform;
}

class UncertaintyReader {
 public:
  UncertaintyReader(const JsonField& section, const Study& study, bool model_known)
      : section_(section), study_(study), model_known_(model_known) {}

  std::optional<Uncertainty> read() {
    if (!section_.check_keys({"parameters", "samples", "seed", "sampling"})) return std::nullopt;
    const auto params = section_.member("parameters");
    if (!params) {
      section_.problem(
          "needs \"parameters\": the uncertain parameters, each with its scenario values or a "
          "distribution");
      return std::nullopt;
    }
    read_parameters(*params);
    read_draw_settings();
    if (!ok_) return std::nullopt;
    check_pair_count();
    if (!ok_) return std::nullopt;
    return std::move(uncertainty_);
  }

 private:
  void fail() { ok_ = false; }

  void read_parameters(const JsonField& params) {
    if (!params.expect_object(
            "must be an object of uncertain parameters: NAME: scenario values or a "
            "distribution")) {
      return fail();
    }
    if (params.json().empty()) {
      params.problem("empty; name at least one uncertain parameter");
      return fail();
    }
    std::vector<UncertainParameter> read;
    params.for_each_parameter([&](const ParameterInfo& info, const JsonField& value) {
      if (auto p = read_parameter(info, value)) {
        read.push_back(std::move(*p));
      } else {
        fail();
      }
    });
    if (read.size() != params.json().size()) fail();  // an unknown name, reported
    // In parameter_table order, as the study's axes.
    for (const ParameterInfo& p : parameter_table()) {
      for (UncertainParameter& u : read) {
        if (u.parameter == &p) uncertainty_.parameters.push_back(std::move(u));
      }
    }
  }

  std::optional<UncertainParameter> read_parameter(const ParameterInfo& info,
                                                   const JsonField& value) {
    if (!is_an_assumption(info, value)) return std::nullopt;
    UncertainParameter p;
    p.parameter = &info;
    if (value.json().is_object() && value.has("distribution")) {
      p.distribution = read_distribution(info, value);
      if (!p.distribution) return std::nullopt;
      p.written = describe(*p.distribution);
      return p;
    }
    if (value.json().is_object() && value.has("same_as")) {
      value.problem(
          "scenario values are a value, a list, a {\"from\",\"to\",\"step\"|\"count\"} range "
          "or a {\"distribution\": ...}, not a same_as link");
      return std::nullopt;
    }
    auto axis = scenario_axes_.read(info, value);
    if (!axis) return std::nullopt;
    if (axis->continuous) {
      value.problem(
          "a bare interval gives no scenarios: add \"step\" or \"count\", or give a "
          "{\"distribution\": \"uniform\", \"from\", \"to\"}");
      return std::nullopt;
    }
    p.values = std::move(axis->values);
    p.written = std::move(axis->written);
    return p;
  }

  // An uncertain parameter is not a design choice: not swept, not linked, not set by the weight
  // budget, and it has a nominal.
  bool is_an_assumption(const ParameterInfo& info, const JsonField& value) const {
    const std::string name(info.name);
    if (model_known_) {
      if (const std::string rule = model_rule_violation(study_.simulation.model, info);
          !rule.empty()) {
        value.value_problem(rule);
        return false;
      }
    }
    if (name == "total_weight_lb" && study_.constraints.weight) {
      value.problem(
          "is set by /constraints/weight (its base_lb plus the chosen parts' masses), not an "
          "assumption: take it out of /uncertainty");
      return false;
    }
    if (const ParameterAxis* axis = study_.axis(&info)) {
      if (axis->same_as != nullptr) {
        value.problem("is /parameters/" + name + " = {\"same_as\": \"" +
                      std::string(axis->same_as->name) +
                      "\"}, a design choice, not an assumption: take the link out of "
                      "/parameters or the parameter out of /uncertainty");
        return false;
      }
      if (axis->varies() || axis->continuous) {
        value.problem("is swept in /parameters/" + name + " (" + axis->written +
                      "): a design choice, not an assumption; give it one value there (the "
                      "nominal) or take it out of /uncertainty");
        return false;
      }
    }
    for (const ParameterAxis& axis : study_.axes) {
      if (axis.same_as == &info) {
        value.problem("/parameters/" + std::string(axis.parameter->name) +
                      " is the same as it: a design choice, not an assumption; take the link "
                      "out of /parameters or the parameter out of /uncertainty");
        return false;
      }
    }
    if (is_not_given(info, study_.base.*info.member)) {
      value.problem("has no nominal value: give it one in /parameters/" + name +
                    " (the value the scenarios vary around)");
      return false;
    }
    return true;
  }

  static std::optional<Distribution> read_distribution(const ParameterInfo& info,
                                                       const JsonField& v) {
    const auto kind = v.member("distribution")
                          ->parsed(parse_distribution_kind,
                                   "not a distribution; must be \"uniform\", \"normal\" or "
                                   "\"triangular\"");
    if (!kind) return std::nullopt;
    if (!v.check_keys(distribution_keys(*kind))) return std::nullopt;
    if (info.is_integer) {
      v.problem(
          "a distribution draws real values; a whole-number parameter takes scenario "
          "values (a list or a range)");
      return std::nullopt;
    }
    bool ok = true;
    for (const std::string_view key : distribution_keys(*kind)) {
      if (!v.has(key)) {
        v.problem("a " + std::string(to_string(*kind)) + " distribution needs \"" +
                  std::string(key) + "\"");
        ok = false;
      }
    }
    if (!ok) return std::nullopt;
    Distribution d;
    d.kind = *kind;
    auto value_of = [&](std::string_view key, double& out) {
      const auto x = v.member(key)->parameter_value(info);
      if (x) out = *x;
      ok = x.has_value() && ok;
    };
    if (*kind == DistributionKind::normal) {
      value_of("mean", d.mean);
      const auto sd = v.member("sd")->positive();
      if (sd) d.sd = *sd;
      ok = sd.has_value() && ok;
      return ok ? std::optional(d) : std::nullopt;
    }
    value_of("from", d.from);
    value_of("to", d.to);
    if (*kind == DistributionKind::triangular) value_of("mode", d.mode);
    if (!ok) return std::nullopt;
    if (!(d.from < d.to)) {
      v.member("from")->value_problem("must be < \"to\" (" + format_value(d.to) +
                                      "): a distribution needs a width");
      return std::nullopt;
    }
    if (*kind == DistributionKind::triangular && !(d.mode >= d.from && d.mode <= d.to)) {
      v.member("mode")->value_problem("must be in [from, to] = [" + format_value(d.from) + ", " +
                                      format_value(d.to) + "]");
      return std::nullopt;
    }
    return d;
  }

  static std::string describe(const Distribution& d) {
    const std::string kind(to_string(d.kind));
    switch (d.kind) {
      case DistributionKind::uniform:
        return kind + "(" + format_value(d.from) + ", " + format_value(d.to) + ")";
      case DistributionKind::normal:
        return kind + "(mean " + format_value(d.mean) + ", sd " + format_value(d.sd) +
               ", truncated to the rule)";
      case DistributionKind::triangular:
        return kind + "(" + format_value(d.from) + ", " + format_value(d.mode) + ", " +
               format_value(d.to) + ")";
    }
    return kind;
  }

  // samples, seed and sampling: they draw the distributions, so they need some.
  void read_draw_settings() {
    const bool any_distribution = uncertainty_.distribution_count() > 0;
    for (const std::string_view key : {"samples", "seed", "sampling"}) {
      const auto v = section_.member(key);
      if (v && ok_ && !any_distribution) {
        v->problem(
            "draws the distributions, and /uncertainty/parameters gives none (its "
            "scenarios are the grid of its values): take it out");
        fail();
      }
    }
    if (const auto v = section_.member("samples")) {
      const auto n = v->whole_number(1, static_cast<double>(kMaxScenarios),
                                     "must be a whole number from 1 to 1e6 (1,000,000)");
      if (n) uncertainty_.samples = static_cast<std::uint64_t>(*n);
      if (!n) fail();
    } else if (any_distribution) {
      section_.problem("needs \"samples\": how many times to draw the distributions");
      fail();
    }
    if (const auto v = section_.member("seed")) {
      const auto s = v->whole_number(0, 9007199254740992.0,
                                     "must be a whole number from 0 to 2^53 = 9007199254740992");
      if (s) uncertainty_.seed = static_cast<std::uint64_t>(*s);
      if (!s) fail();
    }
    if (const auto v = section_.member("sampling")) {
      const auto s = v->parsed(parse_sampling, "must be \"sobol\" or \"random\"");
      if (s) uncertainty_.sampling = *s;
      if (!s) fail();
    }
  }

  // At most kMaxScenarios scenarios, and every (design, scenario) pair has a 64-bit index.
  void check_pair_count() {
    double designs = 1.0;
    for (const ParameterAxis& axis : study_.axes) {
      if (axis.same_as == nullptr && !axis.continuous) {
        designs *= static_cast<double>(axis.values.size());
      }
    }
    const double scenarios = uncertainty_.scenario_count();
    if (scenarios > static_cast<double>(kMaxScenarios)) {
      scenario_count_problem("gives " + format_value(scenarios) +
                             " scenarios, more than the 1e6 (1,000,000) a design may be "
                             "judged in");
      return;
    }
    if (scenarios * designs <= kMaxIndexableDesigns) return;
    scenario_count_problem("gives " + format_value(scenarios) + " scenarios, which with the " +
                           format_value(designs) +
                           " designs of /parameters make more (design, scenario) pairs than a "
                           "64-bit index holds (9.2e18)");
  }

  // A problem with the number of scenarios, at /uncertainty/samples when it gives that number,
  // else at /uncertainty/parameters, whose grid of values makes it.
  void scenario_count_problem(const std::string& what) {
    if (const auto samples = section_.member("samples")) {
      samples->value_problem(what);
    } else {
      section_.member("parameters")->problem(what);
    }
    fail();
  }

  const JsonField& section_;
  const Study& study_;
  bool model_known_;
  AxisReader scenario_axes_;  // the scenario grid has a 64-bit index too
  Uncertainty uncertainty_;
  bool ok_ = true;
};

}  // namespace

std::optional<Uncertainty> read_uncertainty_section(const JsonField& section, const Study& study,
                                                    bool model_known) {
  return UncertaintyReader(section, study, model_known).read();
}

}  // namespace drivesweep
