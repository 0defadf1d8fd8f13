// libFuzzer target: dayflux::loadGltf on arbitrary bytes, as .gltf and as .glb.
//
// loadGltf takes a path, so each input is written to a file in a private temporary directory
// (one per process, reused by every input, removed at exit). The name's extension comes from
// bit 2 of the first byte: '{', whitespace and other JSON starts give input.gltf, the GLB magic's
// 'g' gives input.glb, and one bit flip of the first byte tries the other name (the loader tells
// GLB from JSON by the magic; the name only changes the messages, e.g. the hint for a .glb that
// is not a GLB). External URIs resolve in that directory, which holds nothing but the input.
//
// Accepted outcomes: a Scene that keeps the loader's promises (checkScene), or an InputError of
// one line starting with the path. Anything else is a bug: a crash or sanitizer report, another
// exception (it escapes and aborts), a hang (-timeout), a large allocation (-rss_limit_mb /
// -malloc_limit_mb). max_triangles is small so that a valid but huge mesh is refused cheaply.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/error.h"
#include "daylight/glazing.h"
#include "fuzz_common.h"
#include "scene/gltf_loader.h"

namespace {

constexpr size_t kMaxTriangles = 20000;

std::string g_dir;

void removeDir() {
  std::error_code ec;
  if (!g_dir.empty()) std::filesystem::remove_all(g_dir, ec);
}

const std::string& dir() {
  if (g_dir.empty()) {
    std::string tmpl = (std::filesystem::temp_directory_path() / "dayflux-fuzz-gltf-XXXXXX").string();
    if (mkdtemp(tmpl.data()) == nullptr) {
      std::perror("mkdtemp");
      std::abort();
    }
    g_dir = tmpl;
    std::atexit(removeDir);
  }
  return g_dir;
}

void writeInput(const std::string& path, const uint8_t* data, size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr || (size > 0 && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
    std::perror(path.c_str());
    std::abort();
  }
}

using dayflux::fuzz::expect;
using dayflux::fuzz::finite;

// What gltf_loader.h and scene.h promise of a loaded scene.
void checkScene(const dayflux::Scene& scene) {
  expect(!scene.surfaces.empty(), "loadGltf returned a scene without surfaces");
  expect(scene.triangleCount() <= kMaxTriangles, "more triangles than LoadOptions::max_triangles",
         std::to_string(scene.triangleCount()));
  for (const dayflux::Material& m : scene.materials) {
    expect(finite(m.reflectance) && m.reflectance.x >= 0 && m.reflectance.y >= 0 &&
               m.reflectance.z >= 0 && m.reflectance.x < 1 && m.reflectance.y < 1 &&
               m.reflectance.z < 1,
           "material reflectance outside [0, 1)", m.name);
    expect(finite(m.luminance) && m.luminance.x >= 0 && m.luminance.y >= 0 && m.luminance.z >= 0,
           "material luminance negative or not finite", m.name);
    if (m.glazed) {
      // glazing.h: the loader turns values the optics cannot take into InputError; an
      // InternalError from here means one slipped through (it escapes and aborts).
      const double t = dayflux::transmittance(m.glazing, 0.5);
      expect(std::isfinite(t) && t >= 0 && t <= 1, "glazing transmittance outside [0, 1]", m.name);
      expect(finite(m.glazing.tint), "glazing tint not finite", m.name);
    }
  }
  for (const dayflux::Surface& s : scene.surfaces) {
    expect(s.material >= 0 && size_t(s.material) < scene.materials.size(),
           "surface material index out of range", s.name);
    expect(!s.triangles.empty(), "surface without triangles", s.name);
    if (dayflux::isTransition(s.role)) {
      expect(scene.materials[size_t(s.material)].glazed || s.role == dayflux::Role::Opening,
             "window surface with an unglazed material", s.name);
    }
    for (const dayflux::Triangle& t : s.triangles) {
      expect(finite(t.p[0]) && finite(t.p[1]) && finite(t.p[2]), "triangle not finite", s.name);
    }
  }
  for (const dayflux::Camera& c : scene.cameras) {
    expect(finite(c.position) && finite(c.direction) && finite(c.up) &&
               std::isfinite(c.yfov_degrees) && std::isfinite(c.aspect) && c.aspect > 0,
           "camera not finite", c.name);
  }
  for (const std::string& w : scene.warnings) {
    expect(w.find('\n') == std::string::npos && w.find('\r') == std::string::npos,
           "warning is not one line", w);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const bool glb_name = size > 0 && (data[0] & 4) != 0;
  const std::string path = dir() + (glb_name ? "/input.glb" : "/input.gltf");
  writeInput(path, data, size);

  dayflux::LoadOptions options;
  options.max_triangles = kMaxTriangles;
  try {
    const dayflux::Scene scene = dayflux::loadGltf(path, options);
    checkScene(scene);
  } catch (const dayflux::InputError& e) {
    dayflux::fuzz::expectCleanMessage(e.what(), path);
  }
  std::remove(path.c_str());
  return 0;
}
