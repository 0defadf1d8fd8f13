#pragma once
// Shared test helpers: temporary directories, files, and running a program as a user would.
#include <filesystem>
#include <string>
#include <vector>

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

struct ProgramRun {
  int status = -1;  // exit status, or 128 + the signal that ended it
  std::string out, err;
};

// Runs `exe` with `args` (no shell involved in the arguments) and collects its exit status and
// output.
ProgramRun runProgram(const std::string& exe, const std::vector<std::string>& args);

}  // namespace dayflux::test
