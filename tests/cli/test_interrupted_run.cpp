// A long run as a user meets it: forecast before any work starts, and stopped by SIGTERM (a
// batch system's kill, Ctrl-C's cousin) it leaves no --out folder behind.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "support.h"

extern char** environ;

using dayflux::test::readFile;
using dayflux::test::TempDir;

TEST_CASE("cli: a run of many minutes is forecast first; killed, it leaves no --out folder") {
  TempDir dir("interrupted");
  const auto out = dir.path() / "result";
  const auto log = (dir.path() / "stderr.txt").string();
  // The office at 3 cm elements and a 10 cm grid: a quarter of an hour by the forecast.
  const std::vector<std::string> args = {DAYFLUX_EXE, "solve", std::string(DAYFLUX_EXAMPLES) + "/office.gltf",
                                         "--element-size", "0.03", "--grid", "0.85:0.1",
                                         "--out", out.string()};
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  REQUIRE(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) == 0);
  posix_spawn_file_actions_destroy(&actions);

  // Wait until the run has started meshing (the forecast is printed before it), then stop it.
  std::string said;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    said = readFile(log);
    if (said.find("meshing") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  CHECK(std::filesystem::is_directory(out));  // made before any work, so a typo costs nothing
  kill(pid, SIGTERM);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  said = readFile(log);
  CAPTURE(said);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGTERM);
  const size_t forecast = said.find("this run may take about ");
  const size_t meshing = said.find("meshing");
  REQUIRE(forecast != std::string::npos);
  REQUIRE(meshing != std::string::npos);
  CHECK(forecast < meshing);
  CHECK(said.find(" minutes (a rough estimate", forecast) != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(out));
}
