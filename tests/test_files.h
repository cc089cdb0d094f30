// Temporary files for the tests that run the haze binary.
#pragma once
#include <unistd.h>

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

}  // namespace haze::test
