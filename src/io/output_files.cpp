#include "io/output_files.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace dayflux {

namespace fs = std::filesystem;

OutputFiles::OutputFiles(const std::string& dir) : dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw InputError("option --out", "", "cannot create the directory '" + dir + "'" +
                                             (ec ? ": " + ec.message() : ""));
  }
}

OutputFiles::~OutputFiles() {
  for (const auto& [tmp, final_name] : staged_) {
    std::error_code ec;
    fs::remove(tmp, ec);
  }
}

std::string OutputFiles::stage(const std::string& name) {
  const std::string tmp =
      (fs::path(dir_) / ("." + name + ".partial-" + std::to_string(getpid()))).string();
  staged_.emplace_back(tmp, (fs::path(dir_) / name).string());
  return tmp;
}

void OutputFiles::write(const std::string& name, const std::string& content) {
  const std::string path = stage(name);
  std::ofstream out(path, std::ios::binary);
  out << content;
  out.close();
  if (!out) throw InternalError("cannot write " + path);
}

void OutputFiles::commit() {
  for (const auto& [tmp, final_name] : staged_) {
    std::error_code ec;
    fs::rename(tmp, final_name, ec);
    if (ec) throw InternalError("cannot rename " + tmp + " to " + final_name + ": " + ec.message());
  }
  staged_.clear();
}

}  // namespace dayflux
