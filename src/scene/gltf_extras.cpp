// What dayflux itself reads from glTF `extras` (see gltf_extras.h).
#include "scene/gltf_extras.h"

namespace dayflux::gltf {

std::optional<Role> roleFrom(const tinygltf::Value& extras, const std::string& owner,
                             const Diagnostics& diag) {
  // tinygltf's Value::Get(key) asserts that the value is an object: test before every Get.
  if (!extras.IsObject() || !extras.Has("dayflux")) return std::nullopt;
  const tinygltf::Value& dayflux = extras.Get("dayflux");
  if (!dayflux.IsObject()) {
    if (dayflux.Type() == tinygltf::NULL_TYPE) return std::nullopt;  // {} or null
    diag.fail(owner + ".extras.dayflux", "expected an object");
  }
  if (!dayflux.Has("role")) return std::nullopt;
  const tinygltf::Value& role = dayflux.Get("role");
  const std::string element = owner + ".extras.dayflux.role";
  if (!role.IsString()) diag.fail(element, "expected a string");
  const std::string& name = role.Get<std::string>();
  const std::optional<Role> r = parseRole(name);
  if (!r) {
    diag.fail(element, "unknown role " + inQuotes(name) +
                           " (expected interior, exterior, window or opening)");
  }
  return r;
}

}  // namespace dayflux::gltf
