#include "drivesweep/io/json_fingerprint.hpp"

#include <string_view>
#include <vector>

namespace drivesweep {
namespace {

using nlohmann::json;

// FNV-1a, 64 bit, fed piece by piece (the offset basis as the header says).
class Fnv1a {
 public:
  void add(std::string_view text) noexcept {
    for (const char ch : text) {
      hash_ ^= static_cast<unsigned char>(ch);
      hash_ *= 1099511628211ULL;
    }
  }
  [[nodiscard]] std::uint64_t value() const noexcept { return hash_; }

 private:
  std::uint64_t hash_ = 1469598103934665603ULL;
};

// An array or object whose members are being written.
struct Open {
  const json* container;
  json::const_iterator next;
  bool first;
};

}  // namespace

std::uint64_t json_fingerprint(const json& value) {
  Fnv1a hash;
  std::vector<Open> open;
  // Writes a scalar whole (dump() of a scalar does not recurse), or opens a container.
  const auto begin = [&](const json& v) {
    if (v.is_array() || v.is_object()) {
      hash.add(v.is_array() ? "[" : "{");
      open.push_back(Open{&v, v.cbegin(), true});
    } else {
      hash.add(v.dump());
    }
  };
  begin(value);
  while (!open.empty()) {
    Open& top = open.back();
    if (top.next == top.container->cend()) {
      hash.add(top.container->is_array() ? "]" : "}");
      open.pop_back();
      continue;
    }
    if (!top.first) hash.add(",");
    top.first = false;
    if (top.container->is_object()) hash.add(json(top.next.key()).dump() + ":");
    const json& member = *top.next;
    ++top.next;
    begin(member);  // may grow `open`: `top` is not used after this
  }
  return hash.value();
}

}  // namespace drivesweep
