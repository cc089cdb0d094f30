// Errors: bad input (scene files, command line) is a SceneError carrying "FILE:LINE";
// the app turns it into one line on stderr and exit status 2.
#pragma once
#include <fmt/format.h>

#include <stdexcept>
#include <string>

namespace haze {

// Where a value came from in a scene file; line 0 means "the file as a whole".
struct SourceLoc {
  std::string file;
  int line = 0;
  std::string str() const {
    if (file.empty()) return "haze";
    return line > 0 ? fmt::format("{}:{}", file, line) : file;
  }
};

class InputError : public std::runtime_error {
 public:
  InputError(const SourceLoc& loc, const std::string& what)
      : std::runtime_error(loc.str() + ": " + what) {}
  explicit InputError(const std::string& what) : std::runtime_error("haze: " + what) {}
};

template <typename... Args>
[[noreturn]] void throwInput(const SourceLoc& loc, fmt::format_string<Args...> f, Args&&... args) {
  throw InputError(loc, fmt::format(f, std::forward<Args>(args)...));
}

}  // namespace haze
