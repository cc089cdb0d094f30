// The `haze` command line, parsed and run in two steps.
#pragma once
#include <memory>
#include <optional>

namespace haze {

class CommandLine {
 public:
  CommandLine();
  ~CommandLine();
  // Parses the arguments. Returns an exit status if the program should end now (help
  // printed: 0; a usage error, printed as one line: 2), nothing if run() should follow.
  std::optional<int> parse(int argc, const char* const* argv);
  // Runs the parsed command: 0 success, 2 bad input (one line), 1 internal error.
  int run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace haze
