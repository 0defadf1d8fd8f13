#include "io/output_files.h"

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace dayflux {

namespace fs = std::filesystem;

namespace {

const char* const kSummary = "summary.json";
// What every dayflux result may hold besides the files its summary.json lists (sensors.csv and
// hourly.csv are not in that list).
const char* const kFixedNames[] = {"summary.json", "sensors.csv", "mesh.glb", "annual.csv", "hourly.csv"};

// Left behind by a run that was killed before it could clean up (see stage()).
bool isPartial(const std::string& name) {
  return name.size() > 1 && name[0] == '.' && name.find(".partial-") != std::string::npos;
}

// A name from an earlier summary.json is only ever a plain file name in the folder: whatever it
// says, nothing outside the folder is touched.
bool isPlainName(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos &&
         name.find('\0') == std::string::npos;
}

// The created folders of the live OutputFiles, in plain arrays a signal handler may read:
// written before the count that publishes them, and unpublished before they go away.
constexpr int kMaxSignalFolders = 16;
char g_signal_folders[kMaxSignalFolders][4096];
volatile std::sig_atomic_t g_signal_folder_count = 0;

// The same for the files staged so far (their partial names), which go first.
constexpr int kMaxSignalFiles = 128;
char g_signal_files[kMaxSignalFiles][4096];
volatile std::sig_atomic_t g_signal_file_count = 0;

void publishStagedForSignals(const std::string& path) {
  const int n = g_signal_file_count;
  if (n == kMaxSignalFiles || path.size() >= sizeof g_signal_files[0]) return;
  std::memcpy(g_signal_files[n], path.c_str(), path.size() + 1);
  g_signal_file_count = n + 1;
}

void publishForSignals(const std::vector<std::string>& folders) {
  g_signal_folder_count = 0;
  int n = 0;
  for (const auto& f : folders) {
    if (n == kMaxSignalFolders || f.size() >= sizeof g_signal_folders[0]) break;
    std::memcpy(g_signal_folders[n], f.c_str(), f.size() + 1);
    ++n;
  }
  g_signal_folder_count = n;
}

}  // namespace

void OutputFiles::removeCreatedFoldersNow() noexcept {
  // unlink and rmdir are async-signal-safe; the folders go only once empty.
  for (int i = g_signal_file_count - 1; i >= 0; --i) unlink(g_signal_files[i]);
  for (int i = g_signal_folder_count - 1; i >= 0; --i) rmdir(g_signal_folders[i]);
}

OutputFiles::OutputFiles(const std::string& dir) : dir_(dir) {
  fs::path path(dir);
  if (!path.empty() && path.filename().empty()) path = path.parent_path();  // "out/"
  std::error_code ec;
  std::vector<std::string> missing;
  for (fs::path p = path; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    missing.push_back(p.string());
    if (p == p.parent_path()) break;
  }
  fs::create_directories(path, ec);
  if (ec || !fs::is_directory(path)) {
    throw InputError("option --out", "", "cannot create the directory '" + dir + "'" +
                                             (ec ? ": " + ec.message() : ""));
  }
  created_.assign(missing.rbegin(), missing.rend());
  if (!created_.empty()) {
    publishForSignals(created_);
    return;
  }

  bool has_summary = false, foreign = false;
  std::set<std::string> present;
  for (const auto& entry : fs::directory_iterator(path, ec)) {
    const std::string name = entry.path().filename().string();
    present.insert(name);
    if (name == kSummary) {
      has_summary = true;
    } else if (!isPartial(name)) {
      foreign = true;
    }
  }
  if (ec) throw InputError("option --out", "", "cannot read the directory '" + dir + "': " + ec.message());
  if (!has_summary) {
    if (foreign) {
      throw InputError("option --out", "", "'" + dir + "' is not empty and holds no earlier dayflux "
                                           "result (no summary.json): give a new or empty folder");
    }
    for (const auto& name : present) stale_.push_back(name);  // only partial files
    return;
  }
  nlohmann::json summary;
  {
    std::ifstream in(path / kSummary, std::ios::binary);
    summary = nlohmann::json::parse(in, nullptr, false);
  }
  if (!summary.is_object()) {
    throw InputError("option --out", "", "'" + dir + "' holds a summary.json that is not a dayflux "
                                         "result: give a new or empty folder");
  }
  std::set<std::string> earlier(std::begin(kFixedNames), std::end(kFixedNames));
  if (summary.contains("files") && summary["files"].is_array()) {
    for (const auto& f : summary["files"]) {
      if (f.is_string() && isPlainName(f.get<std::string>())) earlier.insert(f.get<std::string>());
    }
  }
  for (const auto& name : present) {
    const bool ours = earlier.count(name) || isPartial(name);
    if (ours && fs::is_regular_file(path / name, ec)) stale_.push_back(name);
  }
}

OutputFiles::~OutputFiles() {
  if (!created_.empty()) g_signal_folder_count = 0;
  g_signal_file_count = 0;
  std::error_code ec;
  for (const auto& [tmp, final_name] : staged_) fs::remove(tmp, ec);
  if (committed_) return;
  // Innermost first; fs::remove leaves a folder that is not empty, so nothing but what this
  // run made can go.
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) fs::remove(*it, ec);
}

std::string OutputFiles::stage(const std::string& name) {
  const std::string tmp =
      (fs::path(dir_) / ("." + name + ".partial-" + std::to_string(getpid()))).string();
  staged_.emplace_back(tmp, (fs::path(dir_) / name).string());
  publishStagedForSignals(tmp);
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
  const fs::path dir(dir_);
  std::set<std::string> fresh;
  for (const auto& [tmp, final_name] : staged_) fresh.insert(fs::path(final_name).filename().string());
  auto remove = [&](const std::string& name) {
    std::error_code ec;
    fs::remove(dir / name, ec);
    if (ec) throw InternalError("cannot remove " + (dir / name).string() + " of the earlier result: " + ec.message());
  };
  // The earlier summary.json first: should this be interrupted, the folder holds no summary.json
  // and a later run refuses it rather than mixing what is left with its own files.
  if (std::find(stale_.begin(), stale_.end(), kSummary) != stale_.end()) remove(kSummary);
  auto rename = [](const std::string& from, const std::string& to) {
    std::error_code ec;
    fs::rename(from, to, ec);
    if (ec) throw InternalError("cannot rename " + from + " to " + to + ": " + ec.message());
  };
  std::string summary_tmp, summary_final;
  for (const auto& [tmp, final_name] : staged_) {
    if (fs::path(final_name).filename() == kSummary) {
      summary_tmp = tmp;
      summary_final = final_name;
    } else {
      rename(tmp, final_name);
    }
  }
  for (const auto& name : stale_) {
    if (name != kSummary && !fresh.count(name)) remove(name);
  }
  if (!summary_tmp.empty()) rename(summary_tmp, summary_final);
  staged_.clear();
  stale_.clear();
  committed_ = true;
  g_signal_file_count = 0;
  if (!created_.empty()) g_signal_folder_count = 0;
}

}  // namespace dayflux
