# libFuzzer targets (scripts/fuzz.sh builds and runs them). Reached from the top-level
# CMakeLists.txt by `if(DAYFLUX_FUZZ) add_subdirectory(fuzz) endif()`, placed after the
# dayflux_cli target, in a build configured with clang:
#
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DDAYFLUX_FUZZ=ON -DDAYFLUX_SANITIZE=ON \
#       -DDAYFLUX_TESTS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
#
# DAYFLUX_SANITIZE builds everything with -fsanitize=address,undefined; here the two libraries
# also get -fsanitize=fuzzer-no-link (coverage instrumentation, so that libFuzzer sees which
# branches of the loader an input reaches), and only the fuzzer executables get
# -fsanitize=fuzzer, which links libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DAYFLUX_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()
if(NOT DAYFLUX_SANITIZE)
  message(FATAL_ERROR "DAYFLUX_FUZZ needs -DDAYFLUX_SANITIZE=ON (the fuzzers run under ASan + UBSan)")
endif()
if(NOT TARGET dayflux_lib OR NOT TARGET dayflux_cli)
  message(FATAL_ERROR "add_subdirectory(fuzz) must come after the dayflux_lib and dayflux_cli targets")
endif()

include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
check_cxx_source_compiles([[
  #include <cstddef>
  #include <cstdint>
  extern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }
]] DAYFLUX_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
if(NOT DAYFLUX_HAVE_LIBFUZZER)
  message(FATAL_ERROR "clang cannot link -fsanitize=fuzzer: install libclang-rt-14-dev "
                      "(apt-get install -y clang libclang-rt-14-dev)")
endif()

target_compile_options(dayflux_lib PRIVATE -fsanitize=fuzzer-no-link)
target_compile_options(dayflux_cli PRIVATE -fsanitize=fuzzer-no-link)

# Debian ships tinygltf as a shared library built without sanitizers or coverage, and most of
# what a malformed file reaches (JSON to tinygltf::Model, buffer and data-URI handling) is
# inside it. The fuzzers therefore carry their own instrumented copy of its implementation:
# symbols defined in the executable take precedence over libtinygltf.so, and --as-needed then
# drops the shared library. stb_image stays Debian's (it is fuzzed upstream, by OSS-Fuzz).
add_library(dayflux_fuzz_tinygltf OBJECT ${CMAKE_CURRENT_LIST_DIR}/tinygltf_impl.cpp)
target_link_libraries(dayflux_fuzz_tinygltf PRIVATE TinyGLTF::TinyGLTF PkgConfig::STB
                      nlohmann_json::nlohmann_json)
target_compile_options(dayflux_fuzz_tinygltf PRIVATE -fsanitize=fuzzer-no-link -w)

foreach(name gltf pts options)
  add_executable(fuzz_${name} ${CMAKE_CURRENT_LIST_DIR}/fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE dayflux_cli)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer -Wall -Wextra)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer -Wl,--as-needed)
endforeach()
target_sources(fuzz_gltf PRIVATE $<TARGET_OBJECTS:dayflux_fuzz_tinygltf>)
# fuzz_gltf's heap budget leaves out what stb_image allocates (see fuzz_gltf.cpp).
target_link_options(fuzz_gltf PRIVATE -Wl,--wrap=stbi_load_from_memory
                    -Wl,--wrap=stbi_load_16_from_memory -Wl,--wrap=stbi_image_free)
