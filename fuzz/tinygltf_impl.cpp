// tinygltf's implementation, compiled with the fuzzers' instrumentation (see CMakeLists.txt).
// The macros are those Debian builds libtinygltf.so with: nlohmann::json and stb_image from
// their own packages.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
