// Temporary files and process runs for the tests that run the haze binary.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace haze::test {

// A directory of this test process's own, /tmp/haze_<name>_<pid>, made on first use.
inline std::filesystem::path processTempDir(const std::string& name) {
  namespace fs = std::filesystem;
  fs::path d = fs::temp_directory_path() / ("haze_" + name + "_" + std::to_string(getpid()));
  fs::create_directories(d);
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

}  // namespace haze::test
