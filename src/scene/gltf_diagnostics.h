#pragma once
// How the glTF loader reports problems: an InputError naming the file and the glTF element,
// warnings one line each (without the file name, which is Scene::file), and the formatting that
// makes text taken from the file safe to put in such a line. Every part of the loader reports
// through this, so that all its messages read alike.
#include <cstddef>
#include <glm/glm.hpp>
#include <string>
#include <utility>
#include <vector>

namespace dayflux::gltf {

class Diagnostics {
 public:
  // Warnings go to `warnings` (Scene::warnings), which must outlive this object.
  Diagnostics(std::string path, std::vector<std::string>& warnings)
      : path_(std::move(path)), warnings_(&warnings) {}

  const std::string& path() const { return path_; }
  // Throws InputError(path, element, what); `element` may be empty for the file as a whole.
  [[noreturn]] void fail(const std::string& element, const std::string& what) const;
  void warn(const std::string& message) { warnings_->push_back(message); }

 private:
  std::string path_;
  std::vector<std::string>* warnings_;
};

// "meshes[2]": how messages name an element of a top-level array.
std::string indexed(const char* array, size_t i);
// "mesh 7 does not exist (3 meshes)": the one message for a reference to a missing element.
std::string doesNotExist(const char* kind, long long index, size_t count, const char* kinds);

// Names and strings from the file go into one-line messages: no control characters, and no
// bytes that are not UTF-8 (parse errors quote what was read, which may be binary).
std::string printable(const std::string& s);
// printable(s) in single quotes.
std::string inQuotes(const std::string& s);

std::string formatNumber(double v);          // %g
std::string formatVec(const glm::dvec3& v);  // (x, y, z), each %g

}  // namespace dayflux::gltf
