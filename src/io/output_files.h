#pragma once
// Result files are written under temporary names and renamed into place only when every one of
// them is complete, so a failed run never leaves a partial sensors.csv that looks whole.
//
// The folder itself (--out):
//  - missing: created, and removed again (with any parent folders created for it) if the run
//    fails, i.e. if the OutputFiles is destroyed without commit();
//  - empty: used;
//  - holding an earlier dayflux result (a summary.json that parses as one): used, and that
//    result's files (those its summary.json lists, and the fixed names sensors.csv, mesh.glb,
//    annual.csv, hourly.csv, summary.json) are removed on commit(), so the folder never mixes
//    two runs; until commit() the earlier result stays whole, so a failed rerun loses nothing;
//  - anything else non-empty: refused (InputError naming --out), so a typo in --out never
//    deletes a user's unrelated files.
#include <string>
#include <vector>

namespace dayflux {

class OutputFiles {
 public:
  // Prepares `dir` as above; throws InputError("option --out", ...) if it cannot be used.
  explicit OutputFiles(const std::string& dir);
  ~OutputFiles();  // removes what was staged but not committed, and the folders it created
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  // Path to write `name` to now (a temporary name in the directory).
  std::string stage(const std::string& name);
  void write(const std::string& name, const std::string& content);
  // Renames every staged file to its final name and removes the earlier result's files that
  // this one does not replace. summary.json goes last: while it is missing the folder is never
  // taken for a complete result.
  void commit();
  const std::string& directory() const { return dir_; }
  // Files of an earlier result that commit() removes (for the tests and the messages).
  const std::vector<std::string>& staleFiles() const { return stale_; }

  // For a handler of SIGINT or SIGTERM (async-signal-safe): removes the files staged so far and
  // the folders that the OutputFiles alive now created, as its destructor would have.
  static void removeCreatedFoldersNow() noexcept;

 private:
  std::string dir_;
  std::vector<std::pair<std::string, std::string>> staged_;  // temporary, final
  std::vector<std::string> created_;  // folders this run made, outermost first
  std::vector<std::string> stale_;    // names in dir_ of the earlier result
  bool committed_ = false;
};

}  // namespace dayflux
