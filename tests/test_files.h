// Temporary files and process runs for the tests that run the haze binary.
#pragma once
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace haze::test {

// A directory of this test process's own, /tmp/haze_<name>_<pid>, made on first use and
// removed when the process exits normally.
inline std::filesystem::path processTempDir(const std::string& name) {
  namespace fs = std::filesystem;
  // The directories this process made; the set outlives its cleaner, made after it.
  static std::set<fs::path> made;
  static struct Cleaner {
    ~Cleaner() {
      std::error_code ec;
      for (const fs::path& d : made) fs::remove_all(d, ec);
    }
  } cleaner;
  fs::path d = fs::temp_directory_path() / ("haze_" + name + "_" + std::to_string(getpid()));
  if (made.insert(d).second) fs::create_directories(d);
  return d;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

struct RunResult {
  int status = -1;
  std::string err, out;
};

// Runs the haze binary with args, capturing stdout and stderr in files under dir.
inline RunResult runHazeBinary(const std::string& args, const std::filesystem::path& dir) {
  std::filesystem::path errFile = dir / "stderr.txt", outFile = dir / "stdout.txt";
  std::string cmd =
      std::string(HAZE_BINARY) + " " + args + " >" + outFile.string() + " 2>" + errFile.string();
  int rc = std::system(cmd.c_str());
  RunResult r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.err = slurp(errFile);
  r.out = slurp(outFile);
  return r;
}

struct InterruptResult {
  bool exited = false;  // exited normally (not by a signal)
  int status = -1;      // its exit status
  double waited = 0;    // seconds from SIGINT to exit
  std::string err;      // what it wrote on stderr
};

// Starts the haze binary with args, sends SIGINT after delayMs and waits for it to end;
// its stderr goes to errFile.
inline InterruptResult interruptHazeBinary(const std::vector<std::string>& args, int delayMs,
                                           const std::filesystem::path& errFile) {
  std::vector<std::string> all{HAZE_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  InterruptResult r;
  pid_t pid = fork();
  if (pid < 0) return r;
  if (pid == 0) {
    if (!std::freopen(errFile.c_str(), "w", stderr)) _exit(126);
    execv(HAZE_BINARY, argv.data());
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(delayMs));
  kill(pid, SIGINT);
  int status = 0;
  auto t0 = std::chrono::steady_clock::now();
  waitpid(pid, &status, 0);
  r.waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.exited = WIFEXITED(status);
  r.status = r.exited ? WEXITSTATUS(status) : -1;
  r.err = slurp(errFile);
  return r;
}

}  // namespace haze::test
