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
// exception (it escapes and aborts), a hang (-timeout), one huge allocation (-malloc_limit_mb),
// or more live heap during one load than the budget (1 GiB). The last is what a file that makes
// the loader repeat bounded work many times looks like (tests/test_regressions.cpp: primitives
// sharing a zero-filled accessor each took 190 MB at this limit). max_triangles is 2 million, a
// tenth of the command line's, so that the per-accessor and per-scene limits are reachable (an
// accessor without data may hold 6 million zero positions, 144 MB) while a legitimate worst case
// (those positions and 2 million triangles) stays below the budget. DAYFLUX_FUZZ_HEAP_MB
// overrides the budget (to check that the oracle fires).
//
// What stb_image allocates while decoding a texture is not counted (the link wraps its entry
// points, see CMakeLists.txt). The loader bounds it only for PNG and JPEG (image size from the
// header, PNG chunks within the data: tests/data/regressions/
// png-idat-length-past-end-allocates-2gb.gltf); the other formats stb reads reach it unchecked,
// and one legitimately large texture (2^26 pixels) may take hundreds of MB inside the decoder.
// Any single allocation still counts against -malloc_limit_mb (the RSS limit, 2 GiB, unless
// given), and dayflux's own allocations all count.
#include <sanitizer/allocator_interface.h>
#include <unistd.h>

#include <atomic>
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

constexpr size_t kMaxTriangles = 2'000'000;
constexpr size_t kDefaultHeapBudgetMb = 1024;

// Live heap during one load, from the sanitizer allocator's hooks. Blocks allocated before the
// load and freed during it make `live` dip below zero; the peak is measured from the start.
std::atomic<bool> g_tracking{false};
thread_local int g_in_decoder = 0;  // > 0 inside stb_image (not counted)
std::atomic<long long> g_live{0};
std::atomic<long long> g_peak{0};

void onMalloc(const volatile void*, size_t size) {
  if (!g_tracking.load(std::memory_order_relaxed) || g_in_decoder > 0) return;
  const long long now = g_live.fetch_add((long long)size, std::memory_order_relaxed) + (long long)size;
  long long peak = g_peak.load(std::memory_order_relaxed);
  while (now > peak && !g_peak.compare_exchange_weak(peak, now, std::memory_order_relaxed)) {
  }
}

void onFree(const volatile void* p) {
  if (!g_tracking.load(std::memory_order_relaxed) || g_in_decoder > 0 || p == nullptr) return;
  g_live.fetch_sub((long long)__sanitizer_get_allocated_size(p), std::memory_order_relaxed);
}

size_t heapBudgetMb() {
  static const size_t mb = [] {
    const char* env = std::getenv("DAYFLUX_FUZZ_HEAP_MB");
    return env != nullptr && std::atoll(env) > 0 ? size_t(std::atoll(env)) : kDefaultHeapBudgetMb;
  }();
  return mb;
}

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

// -Wl,--wrap=...: tinygltf's calls into stb_image land here (what stb allocates, and frees with
// stbi_image_free, stays out of the count).
extern "C" {
unsigned char* __real_stbi_load_from_memory(const unsigned char*, int, int*, int*, int*, int);
unsigned short* __real_stbi_load_16_from_memory(const unsigned char*, int, int*, int*, int*, int);
void __real_stbi_image_free(void*);

unsigned char* __wrap_stbi_load_from_memory(const unsigned char* b, int n, int* x, int* y, int* c,
                                            int req) {
  ++g_in_decoder;
  unsigned char* r = __real_stbi_load_from_memory(b, n, x, y, c, req);
  --g_in_decoder;
  return r;
}
unsigned short* __wrap_stbi_load_16_from_memory(const unsigned char* b, int n, int* x, int* y,
                                                int* c, int req) {
  ++g_in_decoder;
  unsigned short* r = __real_stbi_load_16_from_memory(b, n, x, y, c, req);
  --g_in_decoder;
  return r;
}
void __wrap_stbi_image_free(void* p) {
  ++g_in_decoder;
  __real_stbi_image_free(p);
  --g_in_decoder;
}
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  __sanitizer_install_malloc_and_free_hooks(&onMalloc, &onFree);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const bool glb_name = size > 0 && (data[0] & 4) != 0;
  const std::string path = dir() + (glb_name ? "/input.glb" : "/input.gltf");
  writeInput(path, data, size);

  dayflux::LoadOptions options;
  options.max_triangles = kMaxTriangles;
  g_live = 0;
  g_peak = 0;
  g_tracking = true;
  try {
    const dayflux::Scene scene = dayflux::loadGltf(path, options);
    g_tracking = false;
    checkScene(scene);
  } catch (const dayflux::InputError& e) {
    g_tracking = false;
    dayflux::fuzz::expectCleanMessage(e.what(), path);
  }
  const long long peak_mb = g_peak.load() >> 20;
  expect(peak_mb <= (long long)heapBudgetMb(), "loadGltf's live heap exceeded the budget",
         std::to_string(peak_mb) + " MB at its peak, budget " + std::to_string(heapBudgetMb()) +
             " MB (DAYFLUX_FUZZ_HEAP_MB)");
  std::remove(path.c_str());
  return 0;
}
