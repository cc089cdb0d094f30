// Replays, through the fuzz harness (fuzz/harness.h) in the normal build, every seed
// input (fuzz/seeds/) and every input a fuzzer ever found (tests/fuzz-regressions/): each
// must end in a clear error or load, never crash or throw anything else.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "harness.h"

namespace haze {
namespace {

namespace fs = std::filesystem;

void replay(const fs::path& dir, void (*fn)(const uint8_t*, size_t), int& count) {
  if (!fs::is_directory(dir)) return;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::ifstream f(e.path(), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(f)), {});
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(fn(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()));
    ++count;
  }
}

TEST(FuzzRegressions, SeedsAndFindingsEndCleanly) {
  const fs::path root(HAZE_SOURCE_DIR);
  const struct {
    const char* name;
    void (*fn)(const uint8_t*, size_t);
  } targets[] = {{"scene", fuzz::sceneFile},
                 {"vol", fuzz::volFile},
                 {"mesh", fuzz::meshFile},
                 {"cli", fuzz::commandLine},
                 {"serialized", fuzz::serializedFile}};
  for (const auto& t : targets) {
    int count = 0;
    replay(root / "fuzz" / "seeds" / t.name, t.fn, count);
    replay(root / "tests" / "fuzz-regressions" / t.name, t.fn, count);
    EXPECT_GT(count, 0) << t.name;
    std::printf("[ figures  ] fuzz %s: %d inputs replayed\n", t.name, count);
  }
}

}  // namespace
}  // namespace haze
