// Chi-square goodness-of-fit helpers for testing sampling routines against the
// densities they claim (the approach of the pbrt and Mitsuba test suites).
//
// A test draws N samples, sorts them into cells, integrates the claimed density over
// every cell (adaptive Gauss-Legendre cubature) to get the expected counts, pools the
// cells with fewer than 5 expected samples, and computes Pearson's statistic and its
// p-value from the regularised upper incomplete gamma function. A distribution is
// rejected at significance 0.01 over the whole suite, Sidak-corrected for the number of
// chi-square tests (kTestCount).
//
// Cells always include one "other" cell: samples that fall outside the binned domain or
// that the routine voided (pdf 0, a delta lobe counted apart). Its expected count is
// N * (1 - integral of the density over the binned domain), so a density that
// integrates to less than one over the domain is tested for the right total mass too.
#pragma once
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "core/vec.h"

namespace haze::chi2 {

// --- p-values ---------------------------------------------------------------------

// Regularised lower incomplete gamma P(a, x) by its power series (good for x < a + 1).
inline double gammaPSeries(double a, double x) {
  double term = 1.0 / a, sum = term;
  for (int n = 1; n < 100000; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * 1e-16) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Regularised upper incomplete gamma Q(a, x) by its continued fraction, evaluated with
// the modified Lentz method (good for x >= a + 1).
inline double gammaQFraction(double a, double x) {
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 100000; ++i) {
    double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-16) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

// Q(a, x) = Gamma(a, x) / Gamma(a).
inline double gammaQ(double a, double x) {
  if (x <= 0) return 1.0;
  return x < a + 1.0 ? 1.0 - gammaPSeries(a, x) : gammaQFraction(a, x);
}

// Probability that a chi-square variable with dof degrees of freedom exceeds stat.
inline double pValue(double stat, int dof) { return dof > 0 ? gammaQ(0.5 * dof, 0.5 * stat) : 1.0; }

// Number of chi-square tests in the suite (a slight overcount), for the Sidak correction.
constexpr int kTestCount = 120;
inline double significance(double alpha = 0.01, int tests = kTestCount) {
  return 1.0 - std::pow(1.0 - alpha, 1.0 / tests);
}

// --- Pearson's test ---------------------------------------------------------------

struct Result {
  double statistic = 0, pValue = 1;
  int dof = 0, pooledCells = 0;
  std::string error;    // a fatal failure (samples where the density is zero)
  std::string details;  // the worst cells, for the failure message
  bool passed(double alpha = significance()) const { return error.empty() && pValue >= alpha; }
  std::string summary() const {
    return fmt::format(
        "chi2 = {:.2f}, dof = {}, p = {:.3g} (threshold {:.3g}), {} cells pooled{}{}", statistic,
        dof, pValue, significance(), pooledCells, error.empty() ? "" : "\nERROR: " + error,
        "\n" + details);
  }
};

// A gtest expectation that the test passed; HAZE_CHI2_VERBOSE=1 in the environment
// prints every test's summary, not only the failures'.
inline void expectPassed(const Result& r, const std::string& what) {
  EXPECT_TRUE(r.passed()) << what << ": " << r.summary();
  if (std::getenv("HAZE_CHI2_VERBOSE"))
    std::printf("[chi2] %s: chi2 = %.1f, dof = %d, p = %.4f\n", what.c_str(), r.statistic, r.dof,
                r.pValue);
}

// Pearson's chi-square test of observed against expected counts. Cells expecting fewer
// than minExpected samples are pooled into one (as Mitsuba's test suite does).
inline Result pearson(const std::vector<double>& observed, const std::vector<double>& expected,
                      const std::function<std::string(size_t)>& label = nullptr,
                      double minExpected = 5.0) {
  Result r;
  std::vector<size_t> order(observed.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return expected[a] < expected[b]; });
  double pooledObs = 0, pooledExp = 0;
  struct Worst {
    double contribution;
    size_t cell;
  };
  std::vector<Worst> worst;
  for (size_t i : order) {
    double o = observed[i], e = std::max(expected[i], 0.0);
    if (e == 0.0) {
      if (o > 0 && r.error.empty())
        r.error = fmt::format("{} samples in a cell where none are expected ({})", o,
                              label ? label(i) : std::to_string(i));
      continue;
    }
    if (e < minExpected || (pooledExp > 0 && pooledExp < minExpected)) {
      pooledObs += o;
      pooledExp += e;
      ++r.pooledCells;
      continue;
    }
    double c = (o - e) * (o - e) / e;
    r.statistic += c;
    ++r.dof;
    worst.push_back({c, i});
  }
  if (pooledExp > 0) {
    r.statistic += (pooledObs - pooledExp) * (pooledObs - pooledExp) / pooledExp;
    ++r.dof;
    r.details += fmt::format("  pooled: observed {} expected {:.2f}\n", pooledObs, pooledExp);
  }
  r.dof -= 1;  // the total is fixed
  r.pValue = pValue(r.statistic, r.dof);
  std::sort(worst.begin(), worst.end(),
            [](const Worst& a, const Worst& b) { return a.contribution > b.contribution; });
  for (size_t k = 0; k < std::min<size_t>(worst.size(), 6); ++k) {
    size_t i = worst[k].cell;
    r.details += fmt::format("  cell {}: observed {} expected {:.2f} (chi2 +{:.2f})\n",
                             label ? label(i) : std::to_string(i), observed[i], expected[i],
                             worst[k].contribution);
  }
  return r;
}

// --- adaptive cubature --------------------------------------------------------------

namespace detail {
// Three-point Gauss-Legendre rule on [-1, 1].
constexpr double kGaussX[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
constexpr double kGaussW[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};

struct Estimate {
  double sum = 0, maxAbs = 0;
  bool zero = false, nonzero = false;  // whether some point value is zero / nonzero
  void merge(const Estimate& o) {
    sum += o.sum;
    maxAbs = std::max(maxAbs, o.maxAbs);
    zero = zero || o.zero;
    nonzero = nonzero || o.nonzero;
  }
};

template <class F>
Estimate gauss3x3(const F& f, double x0, double x1, double y0, double y1) {
  double hx = 0.5 * (x1 - x0), hy = 0.5 * (y1 - y0), mx = x0 + hx, my = y0 + hy;
  Estimate e;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double v = f(mx + hx * kGaussX[i], my + hy * kGaussX[j]);
      e.sum += kGaussW[i] * kGaussW[j] * v;
      e.maxAbs = std::max(e.maxAbs, std::abs(v));
      (v == 0.0 ? e.zero : e.nonzero) = true;
    }
  e.sum *= hx * hy;
  return e;
}

// Splits the cell in four until the four children agree with their parent to tol. A
// cell where the function is zero at some points and not at others holds an edge of
// its support, where the rule's error can hide (the points of parent and children may
// agree by chance): such a cell is split until it is too small to matter at all.
// Agreement to 1e-5 relative always suffices: the densities are evaluated in float.
template <class F>
double adapt(const F& f, double x0, double x1, double y0, double y1, const Estimate& whole,
             double tol, int depth, int minDepth, int maxDepth) {
  double xm = 0.5 * (x0 + x1), ym = 0.5 * (y0 + y1);
  Estimate q[4] = {gauss3x3(f, x0, xm, y0, ym), gauss3x3(f, xm, x1, y0, ym),
                   gauss3x3(f, x0, xm, ym, y1), gauss3x3(f, xm, x1, ym, y1)};
  Estimate all = whole;
  all.sum = 0;
  for (const Estimate& c : q) all.merge(c);
  // Points near the children's corners too: an edge of the support that only clips a
  // corner misses the Gauss points. (Just inside, so that a density that goes to zero
  // continuously at the cell's border, like a cosine, is not taken for an edge.)
  for (double fx : {0.01, 0.49, 0.51, 0.99})
    for (double fy : {0.01, 0.49, 0.51, 0.99}) {
      double v = f(x0 + fx * (x1 - x0), y0 + fy * (y1 - y0));
      all.maxAbs = std::max(all.maxAbs, std::abs(v));
      (v == 0.0 ? all.zero : all.nonzero) = true;
    }
  bool edge = all.zero && all.nonzero && 0.05 * (x1 - x0) * (y1 - y0) * all.maxAbs > tol;
  if (depth >= maxDepth ||
      (depth >= minDepth && !edge &&
       std::abs(all.sum - whole.sum) <= std::max(tol, 1e-5 * std::abs(all.sum))))
    return all.sum;
  double t = 0.5 * tol;
  return adapt(f, x0, xm, y0, ym, q[0], t, depth + 1, minDepth, maxDepth) +
         adapt(f, xm, x1, y0, ym, q[1], t, depth + 1, minDepth, maxDepth) +
         adapt(f, x0, xm, ym, y1, q[2], t, depth + 1, minDepth, maxDepth) +
         adapt(f, xm, x1, ym, y1, q[3], t, depth + 1, minDepth, maxDepth);
}
}  // namespace detail

// Integral of f(x, y) over [x0, x1] x [y0, y1] to about the absolute tolerance tol.
// minDepth levels of subdivision are always made, so that features larger than a
// 2^-minDepth part of the cell are not missed.
template <class F>
double integrate2D(const F& f, double x0, double x1, double y0, double y1, double tol,
                   int minDepth = 2, int maxDepth = 12) {
  return detail::adapt(f, x0, x1, y0, y1, detail::gauss3x3(f, x0, x1, y0, y1), tol, 0, minDepth,
                       maxDepth);
}

// --- binned tests -------------------------------------------------------------------

inline std::vector<double> uniformEdges(double lo, double hi, int n) {
  std::vector<double> e(size_t(n) + 1);
  for (int i = 0; i <= n; ++i) e[size_t(i)] = lo + (hi - lo) * i / n;
  e.front() = lo;
  e.back() = hi;
  return e;
}

// Edges over [lo, hi] that split the mixture (1 - mix) uniform + mix density/integral
// into n equal parts: fine bins where a peaked density puts its mass, uniform elsewhere.
inline std::vector<double> equalMassEdges(const std::function<double(double)>& density, double lo,
                                          double hi, int n, double mix = 0.5) {
  const int m = 200000;
  std::vector<double> cdf(size_t(m) + 1, 0.0);
  double h = (hi - lo) / m;
  for (int i = 0; i < m; ++i) cdf[size_t(i) + 1] = cdf[size_t(i)] + density(lo + (i + 0.5) * h) * h;
  double total = cdf.back();
  std::vector<double> e(size_t(n) + 1);
  e.front() = lo;
  e.back() = hi;
  size_t j = 0;
  for (int k = 1; k < n; ++k) {
    double target = double(k) / n;
    auto mass = [&](size_t i) { return (1.0 - mix) * double(i) / m + mix * cdf[i] / total; };
    while (j < size_t(m) && mass(j + 1) < target) ++j;
    double m0 = mass(j), m1 = mass(j + 1);
    double frac = m1 > m0 ? (target - m0) / (m1 - m0) : 0.0;
    e[size_t(k)] = lo + (double(j) + frac) * h;
  }
  return e;
}

// A grid of cells over [xEdges] x [yEdges] (edges increasing), plus the "other" cell.
class Grid {
 public:
  Grid(std::vector<double> xEdges, std::vector<double> yEdges, bool yPeriodic = false)
      : xe_(std::move(xEdges)), ye_(std::move(yEdges)), periodic_(yPeriodic) {
    counts_.assign(cellCount() + 1, 0.0);
  }
  size_t nx() const { return xe_.size() - 1; }
  size_t ny() const { return ye_.size() - 1; }
  size_t cellCount() const { return nx() * ny(); }
  double total() const { return total_; }
  double otherCount() const { return counts_.back(); }

  // Coordinates a rounding error outside the domain go to the nearest cell.
  void add(double x, double y) {
    total_ += 1;
    long i = find(xe_, x, false), j = find(ye_, y, periodic_);
    if (i < 0 || j < 0)
      counts_.back() += 1;
    else
      counts_[size_t(i) * ny() + size_t(j)] += 1;
  }
  void addOther(double n = 1) {
    total_ += n;
    counts_.back() += n;
  }

  // Integrates density(x, y) over every cell, each to a tenth of its own Poisson standard
  // deviation: integration error adds at most 1% to the cell's expected contribution.
  template <class F>
  void computeExpected(const F& density) {
    cellIntegral_.assign(cellCount(), 0.0);
    double n = std::max(total_, 1.0);
    for (size_t i = 0; i < nx(); ++i)
      for (size_t j = 0; j < ny(); ++j) {
        double x0 = xe_[i], x1 = xe_[i + 1], y0 = ye_[j], y1 = ye_[j + 1];
        double coarse = 0;
        const int k = 4;
        for (int a = 0; a < k; ++a)
          for (int b = 0; b < k; ++b)
            coarse +=
                detail::gauss3x3(density, x0 + (x1 - x0) * a / k, x0 + (x1 - x0) * (a + 1) / k,
                                 y0 + (y1 - y0) * b / k, y0 + (y1 - y0) * (b + 1) / k)
                    .sum;
        double tol = 0.1 * std::sqrt(std::max(n * std::abs(coarse), 1.0)) / n;
        cellIntegral_[i * ny() + j] = integrate2D(density, x0, x1, y0, y1, tol, 2, 14);
      }
  }
  // Integral of the density over the whole binned domain.
  double integral() const {
    return std::accumulate(cellIntegral_.begin(), cellIntegral_.end(), 0.0);
  }

  Result run(
      const std::function<std::string(double, double, double, double)>& cellName = nullptr) const {
    std::vector<double> expected(cellCount() + 1);
    for (size_t c = 0; c < cellCount(); ++c) expected[c] = total_ * cellIntegral_[c];
    expected.back() = std::max(0.0, total_ * (1.0 - integral()));
    auto label = [&](size_t c) -> std::string {
      if (c == cellCount()) return "other";
      size_t i = c / ny(), j = c % ny();
      if (cellName) return cellName(xe_[i], xe_[i + 1], ye_[j], ye_[j + 1]);
      return fmt::format("[{:.4f}, {:.4f}] x [{:.4f}, {:.4f}]", xe_[i], xe_[i + 1], ye_[j],
                         ye_[j + 1]);
    };
    Result r = pearson(counts_, expected, label);
    r.details += fmt::format("  other: observed {} expected {:.2f}; density integral {:.6f}\n",
                             counts_.back(), expected.back(), integral());
    return r;
  }

 private:
  static long find(const std::vector<double>& e, double v, bool periodic) {
    double lo = e.front(), hi = e.back(), w = hi - lo;
    if (periodic) {
      v = lo + std::fmod(v - lo, w);
      if (v < lo) v += w;
    }
    double eps = 1e-5 * w + 1e-6;
    if (!(v >= lo - eps && v <= hi + eps)) return -1;
    long i = long(std::upper_bound(e.begin(), e.end(), v) - e.begin()) - 1;
    return std::clamp(i, 0L, long(e.size()) - 2);
  }

  std::vector<double> xe_, ye_;
  bool periodic_;
  std::vector<double> counts_, cellIntegral_;
  double total_ = 0;
};

// A monotone change of variable for the polar coordinate of SphereTest: cells are
// uniform or given in t, and cos(theta) = cosOf(t). Lets a test bin (and integrate) in
// a coordinate where the density is smooth, e.g. the sphere-light silhouette.
struct CosWarp {
  std::function<double(double)> cosOf;  // t -> cos(theta)
  std::function<double(double)> tOf;    // cos(theta) -> t
};

// Directions binned in (t(cos theta), phi) about frame.n; the density to test is a
// solid-angle density, and d(omega) = |d cos / dt| dt dphi.
class SphereTest {
 public:
  SphereTest(const Frame& frame, std::vector<double> tEdges, int phiBins, CosWarp warp = {})
      : frame_(frame),
        warp_(std::move(warp)),
        tLo_(tEdges.front()),
        tHi_(tEdges.back()),
        grid_(std::move(tEdges), uniformEdges(0.0, 2.0 * M_PI, phiBins), true) {}
  // Whole sphere, uniform in cos(theta), about +z.
  explicit SphereTest(int cosBins = 20, int phiBins = 40, const Frame& frame = Frame())
      : SphereTest(frame, uniformEdges(-1.0, 1.0, cosBins), phiBins) {}

  void add(const Vec3& w) {
    Vec3 l = frame_.toLocal(w);
    double c = std::clamp(double(l.z) / double(length(l)), -1.0, 1.0);
    double phi = std::atan2(double(l.y), double(l.x));
    if (phi < 0) phi += 2.0 * M_PI;
    grid_.add(warp_.tOf ? warp_.tOf(c) : c, phi);
  }
  void addOther(double n = 1) { grid_.addOther(n); }
  double total() const { return grid_.total(); }

  Vec3 direction(double t, double phi) const {
    double c = cosOf(t), s = std::sqrt(std::max(0.0, 1.0 - c * c));
    return frame_.toWorld(Vec3(float(s * std::cos(phi)), float(s * std::sin(phi)), float(c)));
  }
  double cosOf(double t) const { return warp_.cosOf ? warp_.cosOf(t) : t; }
  double jacobian(double t) const {
    if (!warp_.cosOf) return 1.0;
    double h = 1e-6 * (tHi_ - tLo_);
    double a = std::max(tLo_, t - h), b = std::min(tHi_, t + h);
    return std::abs(warp_.cosOf(b) - warp_.cosOf(a)) / (b - a);
  }

  // pdf(world direction) -> solid-angle density.
  template <class Pdf>
  void computeExpected(const Pdf& pdf) {
    grid_.computeExpected(
        [&](double t, double phi) { return pdf(direction(t, phi)) * jacobian(t); });
  }
  // The same with the density given in the frame's spherical coordinates, pdf(cos, phi),
  // for tests that build directions in double precision themselves.
  template <class Pdf>
  void computeExpectedLocal(const Pdf& pdf) {
    grid_.computeExpected([&](double t, double phi) { return pdf(cosOf(t), phi) * jacobian(t); });
  }
  double integral() const { return grid_.integral(); }
  Result run() const {
    return grid_.run([&](double t0, double t1, double p0, double p1) {
      return fmt::format("cos [{:.4f}, {:.4f}] phi [{:.3f}, {:.3f}]", cosOf(t0), cosOf(t1), p0, p1);
    });
  }

 private:
  Frame frame_;
  CosWarp warp_;
  double tLo_, tHi_;
  Grid grid_;
};

// Integral of a solid-angle density over the whole sphere (about frame.n, with polar
// cells split by tEdges so a peak can be resolved), to about tol in total.
template <class Pdf>
double integrateSphere(const Pdf& pdf, const Frame& frame = Frame(),
                       std::vector<double> cosEdges = uniformEdges(-1.0, 1.0, 16),
                       double tol = 1e-7) {
  double sum = 0;
  size_t n = cosEdges.size() - 1;
  const int nPhi = 16;
  double cellTol = tol / double(n * nPhi);
  auto f = [&](double c, double phi) {
    double s = std::sqrt(std::max(0.0, 1.0 - c * c));
    return pdf(frame.toWorld(Vec3(float(s * std::cos(phi)), float(s * std::sin(phi)), float(c))));
  };
  for (size_t i = 0; i < n; ++i)
    for (int j = 0; j < nPhi; ++j)
      sum += integrate2D(f, cosEdges[i], cosEdges[i + 1], 2.0 * M_PI * j / nPhi,
                         2.0 * M_PI * (j + 1) / nPhi, cellTol, 1, 14);
  return sum;
}

// Mean and standard error of a stream of values.
struct MeanEstimate {
  double n = 0, m = 0, m2 = 0;  // Welford's running mean and sum of squared deviations
  void add(double v) {
    n += 1;
    double d = v - m;
    m += d / n;
    m2 += d * (v - m);
  }
  double mean() const { return m; }
  double standardError() const { return n < 2 ? 0.0 : std::sqrt(m2 / (n - 1) / n); }
};

// Relative difference, safe at zero.
inline double relDiff(double a, double b) {
  double d = std::abs(a - b), s = std::max(std::abs(a), std::abs(b));
  return s > 0 ? d / s : 0.0;
}

}  // namespace haze::chi2
