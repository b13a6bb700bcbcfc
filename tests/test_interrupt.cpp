// SIGINT / SIGTERM at random moments of `vfsolve run` and during the write of
// `vfsolve radiate` (app/interrupt.h): no result and no temporary file is
// ever left behind, an existing result is byte-identical afterwards unless
// the command had completed, and an interrupt during the computation says
// how far it got.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/scratch_dir.h"
#include "io/result_file.h"

extern char** environ;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Two facing plates of n × n patches at height `gap`: n = 24, gap = 0.05 is
// about half a second of adaptive integration on 2 threads, little writing.
std::string plates(int n, double gap = 0.5) {
  std::ostringstream s;
  s << "surfaces:\n"
       "  - {name: lower, type: rectangle, origin: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0], "
       "patches: [" << n << ", " << n << "]}\n"
       "  - {name: upper, type: rectangle, origin: [0, 0, " << gap << "], u: [0, 1, 0], v: [1, 0, 0], "
       "patches: [" << n << ", " << n << "]}\n";
  return s.str();
}

struct Outcome {
  bool exited = false;
  int status = 0;  // exit code, or the signal that ended it
  std::string log;
};

class Interrupt : public vfs::testing::ScratchDir {
 protected:
  // Starts `vfsolve ARGS`, stdout and stderr to run.log.
  pid_t spawn(const std::vector<std::string>& args) {
    std::vector<std::string> argv_s{VFSOLVE_EXE};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    const std::string log = path("run.log");
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, VFSOLVE_EXE, &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    EXPECT_EQ(rc, 0);
    return pid;
  }

  Outcome wait_for(pid_t pid) {
    int st = 0;
    EXPECT_EQ(waitpid(pid, &st, 0), pid);
    Outcome o;
    o.exited = WIFEXITED(st);
    o.status = o.exited ? WEXITSTATUS(st) : WTERMSIG(st);
    o.log = slurp(path("run.log"));
    return o;
  }

  std::vector<std::string> temporaries() const {
    std::vector<std::string> t;
    for (const auto& e : fs::directory_iterator(dir_))
      if (e.path().filename().string().find(".tmp") != std::string::npos)
        t.push_back(e.path().filename().string());
    return t;
  }

  // A pre-existing result (of another scene) that interrupted runs must not touch.
  std::string existing_result() {
    const std::string small = write("small.yaml", plates(1));
    Outcome o = wait_for(spawn({"run", small, "-o", path("out.h5"), "-q"}));
    EXPECT_EQ(o.status, 0) << o.log;
    return slurp(path("out.h5"));
  }

  // The invariants after any interrupted run: no temporary; the old file
  // untouched unless the run completed, in which case it is the full result.
  void expect_clean(const Outcome& o, const std::string& before,
                    const vfs::ViewFactorResult& reference, const std::string& when) {
    EXPECT_TRUE(temporaries().empty()) << when << ": left " << temporaries().front();
    ASSERT_TRUE(fs::exists(path("out.h5"))) << when;
    const std::string after = slurp(path("out.h5"));
    if (after == before) return;
    const bool completed = o.exited && (o.status == 0 || o.log.find("it is kept") != std::string::npos);
    ASSERT_TRUE(completed) << when << ": result changed by an interrupted run\n" << o.log;
    EXPECT_TRUE(vfs::read_result(path("out.h5")).view_factors == reference.view_factors) << when;
  }

};

TEST_F(Interrupt, DuringTheComputationReportsProgressAndWritesNothing) {
  const std::string scene = write("plates.yaml", plates(24, 0.05));
  std::string before = existing_result();
  const std::vector<std::string> args{"run", scene, "-o", path("out.h5"), "-q", "--threads", "2"};
  // How long a full run takes here (sanitized builds are slower).
  const auto t0 = Clock::now();
  Outcome full = wait_for(spawn({"run", scene, "-o", path("ref.h5"), "-q", "--threads", "2"}));
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  ASSERT_EQ(full.status, 0) << full.log;
  ASSERT_GT(seconds, 0.15) << "scene too fast to interrupt";

  std::mt19937 rng(20261213);
  // Inside the computation: it is the first part of the run, the write the rest.
  std::uniform_real_distribution<double> moment(0.15, 0.55);
  int in_computation = 0, interrupted = 0;
  for (int k = 0; k < 12 && interrupted < 4; ++k) {
    const int sig = k % 2 ? SIGTERM : SIGINT;
    const pid_t pid = spawn(args);
    std::this_thread::sleep_for(std::chrono::duration<double>(moment(rng) * seconds));
    kill(pid, sig);
    const Outcome o = wait_for(pid);
    ASSERT_TRUE(o.exited) << o.log;
    if (o.status == 0) {  // a loaded machine ran it faster than the reference: not a kill
      before = existing_result();
      continue;
    }
    EXPECT_EQ(o.status, 128 + sig) << o.log;
    // The computation is short next to the write on this scene: a kill may
    // land in the write, which must be clean too (DuringTheWrite tests that
    // path) but is not the kill this test is after; try again.
    if (o.log.find("interrupted while writing") != std::string::npos) {
      EXPECT_TRUE(temporaries().empty());
      EXPECT_EQ(slurp(path("out.h5")), before) << "existing result touched";
      continue;
    }
    ++interrupted;
    EXPECT_NE(o.log.find(sig == SIGINT ? "interrupted (SIGINT) after" : "interrupted (SIGTERM) after"),
              std::string::npos) << o.log;
    // On a loaded machine a kill may land just after the assembly: also clean.
    const bool rows = o.log.find("patch rows") != std::string::npos;
    EXPECT_TRUE(rows || o.log.find("after the computation") != std::string::npos) << o.log;
    in_computation += rows ? 1 : 0;
    EXPECT_NE(o.log.find("nothing written"), std::string::npos) << o.log;
    EXPECT_TRUE(temporaries().empty());
    EXPECT_EQ(slurp(path("out.h5")), before) << "existing result touched";
  }
  EXPECT_GE(interrupted, 2) << "the runs finished before the signal";
  EXPECT_GE(in_computation, 1) << "no kill landed inside the assembly";
}

TEST_F(Interrupt, DuringTheWriteRemovesTheTemporary) {
  // Many patches at a fixed low order: the computation is quick, the write
  // of the dense matrix is not; the kill comes once the temporary exists.
  const std::string scene = write("plates.yaml", plates(30));
  const std::string before = existing_result();
  const std::vector<std::string> args{"run", scene, "-o", path("out.h5"), "-q", "--order", "1"};
  const vfs::ViewFactorResult reference = [&] {
    Outcome o = wait_for(spawn({"run", scene, "-o", path("ref.h5"), "-q", "--order", "1"}));
    EXPECT_EQ(o.status, 0) << o.log;
    return vfs::read_result(path("ref.h5"));
  }();
  fs::remove(path("ref.h5"));

  std::mt19937 rng(7);
  std::uniform_int_distribution<int> delay_us(0, 20000);
  int hit_write = 0;
  for (int k = 0; k < 3; ++k) {
    const int sig = k % 2 ? SIGTERM : SIGINT;
    const pid_t pid = spawn(args);
    const auto give_up = Clock::now() + std::chrono::seconds(60);
    while (temporaries().empty() && Clock::now() < give_up)
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));
    kill(pid, sig);
    const Outcome o = wait_for(pid);
    if (o.log.find("interrupted while writing") != std::string::npos) {
      ++hit_write;
      EXPECT_TRUE(o.exited);
      EXPECT_EQ(o.status, 128 + sig) << o.log;
    }
    expect_clean(o, before, reference, "kill " + std::to_string(k));
  }
  EXPECT_GE(hit_write, 1) << "no kill landed inside the write";
}

TEST_F(Interrupt, DuringTheRadiateWriteLeavesTheResultUntouched) {
  // radiate copies the whole result (here 1 800 patches, a 26 MB matrix) into
  // a temporary with /radiation added and renames it over the result.
  std::string scene = plates(30);
  const std::string radiative = "emissivity: 0.8, temperature: ";
  scene.replace(scene.find("patches: [30, 30]}"), 0, radiative + "400, ");
  scene.replace(scene.rfind("patches: [30, 30]}"), 0, radiative + "300, ");
  scene += "ambient_temperature: 0\n";
  const std::string yaml = write("plates.yaml", scene);
  Outcome made = wait_for(spawn({"run", yaml, "-o", path("out.h5"), "-q", "--order", "1"}));
  ASSERT_EQ(made.status, 0) << made.log;
  const std::string before = slurp(path("out.h5"));

  int hit_write = 0;
  for (int k = 0; k < 3; ++k) {
    const int sig = k % 2 ? SIGTERM : SIGINT;
    const pid_t pid = spawn({"radiate", path("out.h5"), "-q"});
    const auto give_up = Clock::now() + std::chrono::seconds(60);
    while (temporaries().empty() && Clock::now() < give_up)
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    kill(pid, sig);
    const Outcome o = wait_for(pid);
    EXPECT_TRUE(temporaries().empty()) << "kill " << k << ": left " << temporaries().front();
    const std::string after = slurp(path("out.h5"));
    if (after != before) {  // the rename came first: radiate completed
      EXPECT_TRUE(o.exited && o.status == 0) << "kill " << k << ": file changed\n" << o.log;
      std::ofstream(path("out.h5"), std::ios::binary) << before;
      continue;
    }
    EXPECT_TRUE(o.exited) << o.log;
    EXPECT_EQ(o.status, 128 + sig) << o.log;
    if (o.log.find("interrupted while writing") != std::string::npos) ++hit_write;
  }
  EXPECT_GE(hit_write, 1) << "no kill landed inside the write";
}

TEST_F(Interrupt, AtRandomMomentsLeavesNoPartialFile) {
  const std::string scene = write("plates.yaml", plates(24, 0.05));
  const std::string before = existing_result();
  const std::vector<std::string> args{"run", scene, "-o", path("out.h5"), "-q", "--threads", "2"};
  const auto t0 = Clock::now();
  Outcome full = wait_for(spawn({"run", scene, "-o", path("ref.h5"), "-q", "--threads", "2"}));
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  ASSERT_EQ(full.status, 0) << full.log;
  const vfs::ViewFactorResult reference = vfs::read_result(path("ref.h5"));
  fs::remove(path("ref.h5"));

  std::mt19937 rng(42);
  std::uniform_real_distribution<double> moment(0.0, 1.1);  // from start-up to past the end
  for (int k = 0; k < 6; ++k) {
    const int sig = k % 2 ? SIGTERM : SIGINT;
    const double at = moment(rng) * seconds;
    const pid_t pid = spawn(args);
    std::this_thread::sleep_for(std::chrono::duration<double>(at));
    kill(pid, sig);
    const Outcome o = wait_for(pid);
    expect_clean(o, before, reference, "kill at " + std::to_string(at) + " s");
    const char* phase = !o.exited ? "start-up (default action)"
                        : o.log.find("patch rows") != std::string::npos ? "computation"
                        : o.log.find("while writing") != std::string::npos ? "write"
                        : o.log.find("after the computation") != std::string::npos ? "after computing"
                        : "completed";
    std::printf("kill %d (%s) at %.3f of %.3f s: %s, status %d\n", k,
                sig == SIGINT ? "SIGINT" : "SIGTERM", at, seconds, phase, o.status);
    // Refresh the pre-existing file if a run completed before the kill.
    if (slurp(path("out.h5")) != before)
      std::ofstream(path("out.h5"), std::ios::binary) << before;
  }
}

}  // namespace
