// compareImages against figures worked out by hand, and `haze diff` as a script meets it:
// figures on stdout and in JSON, exit status 2 with one line for mismatched sizes and
// unreadable files.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "core/error.h"
#include "io/image_compare.h"
#include "io/image_io.h"
#include "test_files.h"

namespace fs = std::filesystem;
using haze::Color;
using haze::Image;

namespace {

Image makeImage(int w, int h, std::vector<Color> px) {
  Image im;
  im.width = w;
  im.height = h;
  im.pixels = std::move(px);
  return im;
}

fs::path tempDir() {
  static fs::path dir = haze::test::processTempDir("diff_test");
  return dir;
}
using haze::test::slurp;

using Result = haze::test::RunResult;

Result runHaze(const std::string& args) { return haze::test::runHazeBinary(args, tempDir()); }

size_t lineCount(const std::string& s) {
  size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// 2x1: pixel (0,0) is off by (0, 1, 2) from a reference of 1; pixel (1,0) is 0 against a
// reference of 0.5.
Image twoImg() { return makeImage(2, 1, {Color(1, 2, 3), Color(0)}); }
Image twoRef() { return makeImage(2, 1, {Color(1), Color(0.5f)}); }

}  // namespace

TEST(ImageDiff, TwoPixelsMatchFiguresByHand) {
  haze::ImageDiff d = haze::compareImages(twoImg(), twoRef(), nullptr);
  EXPECT_EQ(d.pixels, 2u);
  // Squared differences 0, 1, 4 and 3 x 0.25 over 6 channel values.
  EXPECT_NEAR(d.rmse, std::sqrt(5.75 / 6), 1e-12);
  // Differences 0 + 1 + 2 - 3 x 0.5 over 6.
  EXPECT_NEAR(d.meanBias, 1.5 / 6, 1e-12);
  // (0 + 1 + 4) / (1 + 0.01) and 3 x 0.25 / (0.25 + 0.01), over 6.
  double rel0 = 5 / 1.01, rel1 = 0.75 / 0.26;
  EXPECT_NEAR(d.relMse, (rel0 + rel1) / 6, 1e-12);
  ASSERT_EQ(d.worst.size(), 2u);
  EXPECT_EQ(d.worst[0].x, 0);
  EXPECT_EQ(d.worst[0].y, 0);
  EXPECT_EQ(d.worst[0].value, Color(1, 2, 3));
  EXPECT_EQ(d.worst[0].reference, Color(1));
  EXPECT_NEAR(d.worst[0].relErr, rel0 / 3, 1e-12);
  EXPECT_EQ(d.worst[1].x, 1);
  EXPECT_EQ(d.worst[1].value, Color(0));
  EXPECT_EQ(d.worst[1].reference, Color(0.5f));
  EXPECT_NEAR(d.worst[1].relErr, rel1 / 3, 1e-12);
}

TEST(ImageDiff, IdenticalImagesGiveZero) {
  Image a = twoRef();
  haze::ImageDiff d = haze::compareImages(a, a, nullptr);
  EXPECT_EQ(d.rmse, 0);
  EXPECT_EQ(d.relMse, 0);
  EXPECT_EQ(d.meanBias, 0);
  EXPECT_EQ(d.pixels, 2u);
}

TEST(ImageDiff, BiasHasASign) {
  Image ref = makeImage(2, 1, {Color(1), Color(2)});
  Image low = makeImage(2, 1, {Color(0.5f), Color(1.5f)});
  haze::ImageDiff d = haze::compareImages(low, ref, nullptr);
  EXPECT_NEAR(d.meanBias, -0.5, 1e-12);
  EXPECT_NEAR(d.rmse, 0.5, 1e-12);
}

TEST(ImageDiff, MaskRestrictsThePixels) {
  // 3x1; the mask keeps pixel 0 (one channel > 0) and pixel 2, drops pixel 1 (zero) — and
  // pixel 1 holds the largest error.
  Image img = makeImage(3, 1, {Color(2), Color(100), Color(1, 1, 4)});
  Image ref = makeImage(3, 1, {Color(1), Color(0), Color(1)});
  Image mask = makeImage(3, 1, {Color(0, 0, 1), Color(0), Color(0.5f)});
  haze::ImageDiff d = haze::compareImages(img, ref, &mask);
  EXPECT_EQ(d.pixels, 2u);
  // Squared differences 1, 1, 1 and 0, 0, 9 over 6.
  EXPECT_NEAR(d.rmse, std::sqrt(12.0 / 6), 1e-12);
  EXPECT_NEAR(d.meanBias, 6.0 / 6, 1e-12);
  EXPECT_NEAR(d.relMse, 12.0 / 1.01 / 6, 1e-12);
  ASSERT_EQ(d.worst.size(), 2u);
  EXPECT_EQ(d.worst[0].x, 2);
  EXPECT_EQ(d.worst[1].x, 0);

  // Negative mask values do not select a pixel either; with nothing selected all is 0.
  Image none = makeImage(3, 1, {Color(0), Color(-1), Color(0)});
  haze::ImageDiff e = haze::compareImages(img, ref, &none);
  EXPECT_EQ(e.pixels, 0u);
  EXPECT_EQ(e.rmse, 0);
  EXPECT_EQ(e.relMse, 0);
  EXPECT_EQ(e.meanBias, 0);
  EXPECT_TRUE(e.worst.empty());
}

TEST(ImageDiff, WorstPixelsLargestFirstTiesInRowMajorOrder) {
  // 3x2 reference of 0; errors chosen so the order is (1,1), (0,0) and (2,1) tied, (1,0).
  Image ref = makeImage(3, 2, std::vector<Color>(6, Color(0)));
  Image img = makeImage(3, 2, {Color(2), Color(1), Color(0), Color(0), Color(5), Color(2)});
  haze::ImageDiff d = haze::compareImages(img, ref, nullptr, 4);
  ASSERT_EQ(d.worst.size(), 4u);
  int want[4][2] = {{1, 1}, {0, 0}, {2, 1}, {1, 0}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(d.worst[size_t(i)].x, want[i][0]) << i;
    EXPECT_EQ(d.worst[size_t(i)].y, want[i][1]) << i;
  }
  EXPECT_NEAR(d.worst[0].relErr, 25 / 0.01, 1e-9);
  for (size_t i = 1; i < d.worst.size(); ++i) EXPECT_GE(d.worst[i - 1].relErr, d.worst[i].relErr);

  EXPECT_EQ(haze::compareImages(img, ref, nullptr).worst.size(), 5u);  // default 5
  EXPECT_EQ(haze::compareImages(img, ref, nullptr, 100).worst.size(), 6u);
  EXPECT_TRUE(haze::compareImages(img, ref, nullptr, 0).worst.empty());
}

TEST(ImageDiff, NonFinitePixelsRankWorst) {
  float nan = std::numeric_limits<float>::quiet_NaN();
  Image ref = makeImage(2, 1, {Color(0), Color(0)});
  Image img = makeImage(2, 1, {Color(100), Color(nan, 0, 0)});
  haze::ImageDiff d = haze::compareImages(img, ref, nullptr);
  ASSERT_EQ(d.worst.size(), 2u);
  EXPECT_EQ(d.worst[0].x, 1);
  EXPECT_TRUE(std::isinf(d.worst[0].relErr));
  EXPECT_TRUE(std::isnan(d.rmse));
}

TEST(ImageDiff, SizeMismatchThrowsInputError) {
  Image a = makeImage(2, 1, {Color(0), Color(0)});
  Image b = makeImage(1, 2, {Color(0), Color(0)});
  try {
    haze::compareImages(a, b, nullptr);
    FAIL() << "no exception";
  } catch (const haze::InputError& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find("2x1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("1x2"), std::string::npos) << msg;
  }
  Image mask = makeImage(1, 1, {Color(1)});
  EXPECT_THROW(haze::compareImages(a, a, &mask), haze::InputError);
  Image broken = makeImage(2, 2, {Color(0)});  // 1 pixel for 2x2
  EXPECT_THROW(haze::compareImages(broken, broken, nullptr), haze::InputError);
}

TEST(DiffCli, PrintsTheFiguresAndWritesJson) {
  fs::path a = tempDir() / "a.exr", b = tempDir() / "b.pfm", js = tempDir() / "diff.json";
  haze::writeImage(a.string(), twoImg());
  haze::writeImage(b.string(), twoRef());
  fs::remove(js);
  Result r = runHaze("diff " + a.string() + " " + b.string() + " --json " + js.string());
  ASSERT_EQ(r.status, 0) << r.err;
  haze::ImageDiff d = haze::compareImages(twoImg(), twoRef(), nullptr);
  EXPECT_NE(r.out.find(fmt::format("RMSE:      {:.6g}", d.rmse)), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(fmt::format("relMSE:    {:.6g}", d.relMse)), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(fmt::format("mean bias: {:.6g}", d.meanBias)), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  0, 0: (1, 2, 3) / (1, 1, 1)"), std::string::npos) << r.out;

  std::string j = slurp(js);
  EXPECT_NE(j.find(fmt::format("\"rmse\": {}", d.rmse)), std::string::npos) << j;
  EXPECT_NE(j.find(fmt::format("\"relMSE\": {}", d.relMse)), std::string::npos) << j;
  EXPECT_NE(j.find(fmt::format("\"meanBias\": {}", d.meanBias)), std::string::npos) << j;
  EXPECT_NE(j.find("\"pixels\": 2"), std::string::npos) << j;
  EXPECT_NE(j.find("{\"x\": 0, \"y\": 0, \"value\": [1, 2, 3], \"reference\": [1, 1, 1]"),
            std::string::npos)
      << j;
  EXPECT_NE(j.find("{\"x\": 1, \"y\": 0, \"value\": [0, 0, 0], \"reference\": [0.5, 0.5, 0.5]"),
            std::string::npos)
      << j;
}

TEST(DiffCli, MaskCountsOnlySelectedPixels) {
  fs::path a = tempDir() / "ma.exr", b = tempDir() / "mb.exr", m = tempDir() / "mm.exr";
  haze::writeImage(a.string(), twoImg());
  haze::writeImage(b.string(), twoRef());
  haze::writeImage(m.string(), makeImage(2, 1, {Color(0), Color(1)}));
  Result r = runHaze("diff " + a.string() + " " + b.string() + " --mask " + m.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("pixels:    1 of 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(fmt::format("RMSE:      {:.6g}", 0.5)), std::string::npos) << r.out;

  fs::path small = tempDir() / "msmall.exr";
  haze::writeImage(small.string(), makeImage(1, 1, {Color(1)}));
  Result bad = runHaze("diff " + a.string() + " " + b.string() + " --mask " + small.string());
  EXPECT_EQ(bad.status, 2) << bad.err;
  EXPECT_EQ(lineCount(bad.err), 1u) << bad.err;
  EXPECT_NE(bad.err.find(small.string()), std::string::npos) << bad.err;
}

TEST(DiffCli, MismatchedSizesExitTwoWithOneLine) {
  fs::path a = tempDir() / "s4x2.exr", b = tempDir() / "s3x2.exr";
  haze::writeImage(a.string(), makeImage(4, 2, std::vector<Color>(8, Color(1))));
  haze::writeImage(b.string(), makeImage(3, 2, std::vector<Color>(6, Color(1))));
  Result r = runHaze("diff " + a.string() + " " + b.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1u) << r.err;
  for (const std::string& s : {a.string(), b.string(), std::string("4x2"), std::string("3x2")})
    EXPECT_NE(r.err.find(s), std::string::npos) << "stderr: " << r.err << "expected " << s;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(DiffCli, MissingOrUnreadableFileExitsTwo) {
  fs::path a = tempDir() / "present.exr";
  haze::writeImage(a.string(), twoImg());
  fs::path missing = tempDir() / "missing.exr";
  Result r = runHaze("diff " + a.string() + " " + missing.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(missing.string()), std::string::npos) << r.err;

  fs::path junk = tempDir() / "junk.exr";
  std::ofstream(junk) << "not an image";
  Result j = runHaze("diff " + junk.string() + " " + a.string());
  EXPECT_EQ(j.status, 2) << j.err;
  EXPECT_NE(j.err.find(junk.string()), std::string::npos) << j.err;

  Result usage = runHaze("diff " + a.string());
  EXPECT_EQ(usage.status, 2) << usage.err;

  // An impossible --json path fails before anything is printed.
  fs::path noDir = tempDir() / "no_such_dir" / "diff.json";
  Result json = runHaze("diff " + a.string() + " " + a.string() + " --json " + noDir.string());
  EXPECT_EQ(json.status, 2) << json.err;
  EXPECT_EQ(lineCount(json.err), 1u) << json.err;
  EXPECT_TRUE(json.out.empty()) << json.out;
}
