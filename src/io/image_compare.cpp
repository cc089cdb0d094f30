#include "io/image_compare.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "core/error.h"

namespace haze {

namespace {
void checkPixelCount(const Image& im, const char* what) {
  if (im.width < 0 || im.height < 0 || im.pixels.size() != size_t(im.width) * size_t(im.height))
    throw InputError(fmt::format("{} is {}x{} but holds {} pixels", what, im.width, im.height,
                                 im.pixels.size()));
}

void checkComparable(const Image& img, const Image& ref) {
  checkPixelCount(img, "image");
  checkPixelCount(ref, "reference");
  if (img.width != ref.width || img.height != ref.height)
    throw InputError(fmt::format("image is {}x{} but reference is {}x{}", img.width, img.height,
                                 ref.width, ref.height));
}

// One channel's relative squared error, (v - r)^2 / (r^2 + 0.01).
double relSquaredError(double v, double r) { return (v - r) * (v - r) / (r * r + kRelMseEpsilon); }
}  // namespace

ImageDiff compareImages(const Image& img, const Image& ref, const Image* mask, int worstCount) {
  checkComparable(img, ref);
  if (mask) {
    checkPixelCount(*mask, "mask");
    if (mask->width != ref.width || mask->height != ref.height)
      throw InputError(fmt::format("mask is {}x{} but reference is {}x{}", mask->width,
                                   mask->height, ref.width, ref.height));
  }

  // Worse pixels first; equal errors in row-major order.
  auto worse = [](const WorstPixel& a, const WorstPixel& b) {
    if (a.relErr != b.relErr) return a.relErr > b.relErr;
    return a.y != b.y ? a.y < b.y : a.x < b.x;
  };
  size_t k = size_t(std::max(worstCount, 0));
  ImageDiff d;
  double sumSq = 0, sumRel = 0, sumDiff = 0;
  // The k worst so far, as a heap whose front is the least bad of them.
  std::vector<WorstPixel>& heap = d.worst;
  heap.reserve(std::min(k, ref.pixels.size()));
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      if (mask && !(mask->at(x, y).maxValue() > 0)) continue;
      const Color &v = img.at(x, y), &r = ref.at(x, y);
      double pixelRel = 0;
      for (int c = 0; c < 3; ++c) {
        double diff = double(v[c]) - double(r[c]);
        double sq = diff * diff;
        sumSq += sq;
        sumDiff += diff;
        double rel = relSquaredError(v[c], r[c]);
        sumRel += rel;
        pixelRel += rel;
      }
      pixelRel /= 3;
      if (std::isnan(pixelRel)) pixelRel = std::numeric_limits<double>::infinity();
      ++d.pixels;
      if (k == 0) continue;
      WorstPixel p{x, y, v, r, pixelRel};
      if (heap.size() < k) {
        heap.push_back(p);
        std::push_heap(heap.begin(), heap.end(), worse);
      } else if (worse(p, heap.front())) {
        std::pop_heap(heap.begin(), heap.end(), worse);
        heap.back() = p;
        std::push_heap(heap.begin(), heap.end(), worse);
      }
    }
  std::sort_heap(heap.begin(), heap.end(), worse);
  if (d.pixels == 0) return d;

  double n = 3.0 * double(d.pixels);
  d.rmse = std::sqrt(sumSq / n);
  d.relMse = sumRel / n;
  d.meanBias = sumDiff / n;
  return d;
}

Image errorImage(const Image& img, const Image& ref, double lo, double hi) {
  checkComparable(img, ref);
  // Stops of the ramp, evenly spaced in log10(relErr) between lo and hi.
  static const Color kStops[] = {
      {0.0f, 0.0f, 0.0f},   {0.05f, 0.03f, 0.35f}, {0.45f, 0.05f, 0.55f}, {0.85f, 0.15f, 0.25f},
      {1.0f, 0.55f, 0.05f}, {1.0f, 0.95f, 0.3f},   {1.0f, 1.0f, 1.0f}};
  constexpr int kLast = int(std::size(kStops)) - 1;
  Image out;
  out.width = ref.width;
  out.height = ref.height;
  out.pixels.resize(ref.pixels.size());
  const double span = std::log10(hi) - std::log10(lo);
  for (size_t i = 0; i < ref.pixels.size(); ++i) {
    double e = 0;
    for (int c = 0; c < 3; ++c) e += relSquaredError(img.pixels[i][c], ref.pixels[i][c]);
    e /= 3;
    double u = std::isfinite(e) ? (e > 0 ? (std::log10(e) - std::log10(lo)) / span : 0.0) : 1.0;
    float f = float(std::clamp(u, 0.0, 1.0)) * float(kLast);
    int k = std::min(int(f), kLast - 1);
    float t = f - float(k);
    out.pixels[i] = kStops[k] * (1 - t) + kStops[k + 1] * t;
  }
  return out;
}

}  // namespace haze
