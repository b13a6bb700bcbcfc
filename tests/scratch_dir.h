#pragma once
// For tests that run the vfsolve executable or write files: a command runner
// that captures exit status, output and time, and a scratch folder per test
// (named after the process and the test, so parallel ctest runs never meet).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace vfs::testing {

struct CommandResult {
  int status;          // exit code, or -1 when the command did not exit normally
  std::string output;  // stdout and stderr together
  double seconds;      // wall time
};

// Runs `cmd_line` through the shell, stdout and stderr to `log`, which is read and removed.
inline CommandResult run_command(const std::string& cmd_line, const std::filesystem::path& log) {
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = std::system((cmd_line + " > " + log.string() + " 2>&1").c_str());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  std::filesystem::remove(log);
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, ss.str(), s};
}

// A unique log path under the system temp folder, for tests without a ScratchDir.
inline std::filesystem::path temp_log(const std::string& tag) {
  return std::filesystem::temp_directory_path() /
         ("vfsolve_" + tag + "_" + std::to_string(::getpid()) + ".log");
}

// `vfsolve ARGS`, with optional environment assignments before it ("A=1 B=2").
inline CommandResult run_vfsolve(const std::string& args, const std::filesystem::path& log,
                                 const std::string& env = "") {
  return run_command(env + (env.empty() ? "" : " ") + VFSOLVE_EXE + " " + args, log);
}

// An empty folder per test, removed afterwards.
class ScratchDir : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name)
      if (c == '/') c = '_';  // parameterised tests: "Prefix/Suite", "Test/0"
    dir_ = std::filesystem::temp_directory_path() / ("vfsolve_" + std::to_string(::getpid()) + "_" + name);
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return path(name);
  }
  CommandResult vfsolve(const std::string& args, const std::string& env = "") {
    return run_vfsolve(args, dir_ / "command.log", env);
  }
  // Is a temporary result file (`*.tmp*`) left behind?
  bool leftovers() const {
    for (const auto& e : std::filesystem::directory_iterator(dir_))
      if (e.path().string().find(".tmp") != std::string::npos) return true;
    return false;
  }
  std::filesystem::path dir_;
};

}  // namespace vfs::testing
