#include "study/parts_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "drivesweep/io/json_document.hpp"

namespace drivesweep {
namespace {

// One entry of a kind's list; nullopt after reporting its problems.
std::optional<Part> read_part(const JsonField& v, DriveModel model,
                              std::vector<const ParameterInfo*>& parameters) {
  if (!v.check_keys({"name", "parameters", "mass_g", "per_robot", "source", "notes"})) {
    return std::nullopt;
  }
  Part part;
  bool ok = true;
  if (const auto name = v.member("name")) {
    if (auto s = name->string()) {
      part.name = std::move(*s);
    } else {
      ok = false;
    }
  } else {
    v.problem("needs \"name\": what the study calls the part");
    ok = false;
  }
  for (const char* key : {"source", "notes"}) {
    if (const auto text = v.member(key)) {
      auto s = text->string();
      if (!s) ok = false;
      (key[0] == 's' ? part.source : part.notes) = s.value_or("");
    }
  }
  if (const auto mass = v.member("mass_g")) {
    part.mass_g = mass->non_negative();
    ok = part.mass_g.has_value() && ok;
  }
  if (const auto count = v.member("per_robot")) {
    part.per_robot = count->whole_number(1, kMostPerRobot, "must be a whole number from 1 to 1000");
    ok = part.per_robot.has_value() && ok;
  }
  const auto params = v.member("parameters");
  if (!params) {
    v.problem("needs \"parameters\": the parameters the part sets");
    return std::nullopt;
  }
  if (!params->expect_object()) return std::nullopt;
  std::vector<std::pair<const ParameterInfo*, double>> set;
  std::size_t unused = 0;  // checked, but not set: the study's model does not use them
  params->for_each_parameter([&](const ParameterInfo& info, const JsonField& value) {
    if (!uses(model, info)) {
      // A part's catalogue entry describes the part for either model (a motor's thermal data
      // beside its speed constant); a study takes what its own model uses.
      ok = value.parameter_value(info).has_value() && ok;
      ++unused;
    } else if (const auto x = value.parameter_value(info)) {
      set.emplace_back(&info, *x);
    } else {
      ok = false;
    }
  });
  // A key that names no parameter was reported by for_each_parameter: the part is not read, so
  // that the kind's parameters are those of parts read whole.
  if (!ok || set.size() + unused != params->members().size()) return std::nullopt;
  if (set.empty()) {
    params->problem(unused == 0 ? "must set at least one parameter"
                                : "must set at least one parameter the study's model uses");
    return std::nullopt;
  }
  std::ranges::sort(set, [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<const ParameterInfo*> these;
  for (const auto& [info, x] : set) {
    these.push_back(info);
    part.values.push_back(x);
  }
  if (parameters.empty()) {
    parameters = these;
  } else if (these != parameters) {
    std::string names;
    for (const ParameterInfo* p : parameters)
      names += (names.empty() ? "" : ", ") + std::string(p->name);
    params->problem("must set the same parameters as the kind's first part (" + names + ")");
    return std::nullopt;
  }
  return part;
}

std::optional<PartKind> read_kind(const JsonMember& m, DriveModel model) {
  PartKind kind{.name = m.key, .parameters = {}, .parts = {}};
  if (find_parameter(m.key) != nullptr) {
    m.value.problem(
        "a part kind cannot be named after a parameter; name the kind of part, e.g. "
        "\"motor\"");
    return std::nullopt;
  }
  if (!m.value.json().is_array() || m.value.json().empty()) {
    m.value.value_problem("must be a non-empty list of parts");
    return std::nullopt;
  }
  bool ok = true;
  std::set<std::string> names;
  for (const JsonField& entry : m.value.elements()) {
    auto part = read_part(entry, model, kind.parameters);
    if (!part) {
      ok = false;
      continue;
    }
    if (!names.insert(part->name).second) {
      entry.member("name")->value_problem("names two parts of \"" + kind.name +
                                          "\"; each needs its own name");
      ok = false;
      continue;
    }
    if (part->per_robot && kind.is_motor()) {
      entry.member("per_robot")
          ->problem("a motor is counted once per motor (2 x motors_per_side); leave per_robot out");
      ok = false;
      continue;
    }
    kind.parts.push_back(std::move(*part));
  }
  if (!ok) return std::nullopt;
  // parameter_table order, so that a part axis's leader comes first.
  std::vector<std::size_t> order(kind.parameters.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto table_index = [](const ParameterInfo* p) { return p - parameter_table().data(); };
  std::ranges::sort(order, [&](std::size_t a, std::size_t b) {
    return table_index(kind.parameters[a]) < table_index(kind.parameters[b]);
  });
  auto reorder = [&](auto& list) {
    auto copy = list;
    for (std::size_t i = 0; i < order.size(); ++i) list[i] = copy[order[i]];
  };
  reorder(kind.parameters);
  for (Part& p : kind.parts) reorder(p.values);
  return kind;
}

std::optional<PartCatalog> read_catalog(const JsonField& v, DriveModel model) {
  if (!v.expect_object("must be an object of part kinds, or the name of a parts file")) {
    return std::nullopt;
  }
  PartCatalog catalog;
  bool ok = true;
  for (const JsonMember& m : v.members()) {
    auto kind = read_kind(m, model);
    if (!kind) {
      ok = false;
      continue;
    }
    for (const PartKind& other : catalog.kinds) {
      for (const ParameterInfo* p : kind->parameters) {
        if (std::ranges::find(other.parameters, p) != other.parameters.end()) {
          m.value.problem("sets " + std::string(p->name) + ", which the kind \"" + other.name +
                          "\" sets too; a parameter belongs to one kind");
          ok = false;
        }
      }
    }
    catalog.kinds.push_back(std::move(*kind));
  }
  if (!ok) return std::nullopt;
  return catalog;
}

}  // namespace

bool PartKind::is_motor() const noexcept {
  return std::ranges::any_of(parameters, [](const ParameterInfo* p) {
    return p->member == &Design::motor_kv_rpm_per_volt;
  });
}

const Part* PartKind::find(std::string_view part_name) const noexcept {
  for (const Part& p : parts) {
    if (p.name == part_name) return &p;
  }
  return nullptr;
}

const PartKind* PartCatalog::find(std::string_view kind_name) const noexcept {
  for (const PartKind& k : kinds) {
    if (k.name == kind_name) return &k;
  }
  return nullptr;
}

std::optional<PartCatalog> read_parts(const JsonField& v, const std::string& study_path,
                                      DriveModel model, Diagnostics& diagnostics,
                                      std::optional<nlohmann::json>& document) {
  if (!v.json().is_string()) return read_catalog(v, model);
  const std::string name = v.json().get<std::string>();
  const std::string path =
      (std::filesystem::path(study_path).parent_path() / name).lexically_normal().string();
  JsonDocument doc;
  try {
    doc = read_json_file(path);
  } catch (const InputError& e) {
    for (const std::string& p : e.problems()) v.value_problem("cannot read the parts file: " + p);
    return std::nullopt;
  }
  const JsonField root(doc, diagnostics);
  auto catalog = read_catalog(root, model);
  if (catalog) catalog->source = name;
  document = std::move(doc.root);
  return catalog;
}

}  // namespace drivesweep
