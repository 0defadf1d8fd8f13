#pragma once
// Result files are written under temporary names and renamed into place only when every one of
// them is complete, so a failed run never leaves a partial sensors.csv that looks whole.
#include <string>
#include <vector>

namespace dayflux {

class OutputFiles {
 public:
  // Creates `dir` if missing; throws InputError("option --out", ...) if it cannot.
  explicit OutputFiles(const std::string& dir);
  ~OutputFiles();  // removes what was staged but not committed
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  // Path to write `name` to now (a temporary name in the directory).
  std::string stage(const std::string& name);
  void write(const std::string& name, const std::string& content);
  // Renames every staged file to its final name.
  void commit();
  const std::string& directory() const { return dir_; }

 private:
  std::string dir_;
  std::vector<std::pair<std::string, std::string>> staged_;  // temporary, final
};

}  // namespace dayflux
