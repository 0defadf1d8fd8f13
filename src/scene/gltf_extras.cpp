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

namespace {

double fraction(const tinygltf::Value& shade, const char* key, const std::string& element, const Diagnostics& diag) {
  if (!shade.Has(key)) diag.fail(element, std::string("needs \"") + key + "\" (0..1)");
  const tinygltf::Value& v = shade.Get(key);
  if (!v.IsNumber()) diag.fail(element + "." + key, "expected a number");
  const double x = v.GetNumberAsDouble();
  if (!(x >= 0 && x <= 1)) diag.fail(element + "." + key, "must be within 0..1");
  return x;
}

}  // namespace

std::optional<ShadeGroup> shadeFrom(const tinygltf::Value& extras, const std::string& owner,
                                    const Diagnostics& diag) {
  if (!extras.IsObject() || !extras.Has("dayflux")) return std::nullopt;
  const tinygltf::Value& dayflux = extras.Get("dayflux");
  if (!dayflux.IsObject() || !dayflux.Has("shade")) return std::nullopt;
  const tinygltf::Value& shade = dayflux.Get("shade");
  const std::string element = owner + ".extras.dayflux.shade";
  if (!shade.IsObject()) diag.fail(element, "expected an object with transmittance and reflectance");
  for (const std::string& key : shade.Keys()) {
    if (key != "group" && key != "transmittance" && key != "reflectance" && key != "operable" &&
        key != "closed_glazing") {
      diag.fail(element + "." + key, "unknown key (group, transmittance, reflectance, operable, closed_glazing)");
    }
  }
  ShadeGroup g;
  g.identifier = owner;
  if (shade.Has("group")) {
    if (!shade.Get("group").IsString() || shade.Get("group").Get<std::string>().empty()) {
      diag.fail(element + ".group", "expected a non-empty string");
    }
    g.identifier = shade.Get("group").Get<std::string>();
  }
  if (shade.Has("closed_glazing")) {
    // Switched glazing: the glTF material its windows become when closed (the loader converts it).
    const tinygltf::Value& m = shade.Get("closed_glazing");
    if (!m.IsInt() || m.Get<int>() < 0) diag.fail(element + ".closed_glazing", "expected a glTF material index");
    if (shade.Has("transmittance") || shade.Has("reflectance")) {
      diag.fail(element, "switched glazing (closed_glazing) has no transmittance or reflectance of its own");
    }
    g.closed_glazing = m.Get<int>();
  } else {
    g.transmittance = fraction(shade, "transmittance", element, diag);
    g.reflectance = fraction(shade, "reflectance", element, diag);
    if (g.transmittance + g.reflectance > 1) diag.fail(element, "transmittance and reflectance sum to more than 1");
  }
  if (shade.Has("operable")) {
    if (!shade.Get("operable").IsBool()) diag.fail(element + ".operable", "expected true or false");
    g.operable = shade.Get("operable").Get<bool>();
  }
  g.defined_by = element;
  return g;
}

}  // namespace dayflux::gltf
