#pragma once
// Shared test helpers: temporary directories and the GL back-end a GL test runs on.
#include <filesystem>
#include <string>

namespace dayflux::test {

// A fresh empty directory under the system temp dir, removed when the object goes away.
class TempDir {
 public:
  explicit TempDir(const std::string& tag);
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

std::string readFile(const std::filesystem::path& p);
void writeFile(const std::filesystem::path& p, const std::string& content);

}  // namespace dayflux::test
