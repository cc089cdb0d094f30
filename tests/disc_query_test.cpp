// Tests of the beam query (photons/disc_query.h), for every structure (Embree's discs and
// haze's BVH) against brute force in double precision: uniform photons with fixed and
// variable radii, Gaussian clusters, degenerate sets (coincident and coplanar photons, a
// lattice); rays from inside and outside the cloud with segments of several lengths,
// infinite included. The returned set must equal the brute-force one, except for photons
// within a tiny distance of the query's boundary (|d2 - r^2| < 1e-4 r^2, or t within 1e-5
// of tMin or tMax), where float rounding may decide either way: those are counted, and
// must be rare. No index may be returned twice; t and d2 must match brute force within
// 1e-4 (relative). Also: the empty set, a single sphere hit and missed (the segment is
// on the projection t, half open), rays along an axis through the centres, rebuilding,
// and (BVH) the same result for any thread count.
#include "photons/disc_query.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "core/rng.h"

namespace haze {
namespace {

struct Structure {
  std::string name;
  std::unique_ptr<DiscQuery> (*make)();
};

class DiscQueryTest : public testing::TestWithParam<Structure> {
 protected:
  std::unique_ptr<DiscQuery> make() const { return GetParam().make(); }
};

struct Photons {
  std::vector<Vec3> centers;
  std::vector<float> radii;
};

struct Segment {
  float tMin, tMax;
};

Vec3 uniformIn(Rng& rng, const Vec3& lo, const Vec3& hi) {
  Vec3 u(rng.next1D(), rng.next1D(), rng.next1D());
  return lo + (hi - lo) * u;
}

Vec3 uniformDirection(Rng& rng) {
  float z = 1.0f - 2.0f * rng.next1D(), phi = 2.0f * kPi * rng.next1D();
  float s = std::sqrt(std::max(0.0f, 1.0f - z * z));
  return normalize(Vec3(s * std::cos(phi), s * std::sin(phi), z));
}

float gaussian(Rng& rng) {
  float u1 = 1.0f - rng.next1D(), u2 = rng.next1D();
  return std::sqrt(-2.0f * std::log(u1)) * std::cos(2.0f * kPi * u2);
}

Photons uniformPhotons(uint64_t seed, int n, float rLo, float rHi) {
  Rng rng(seed);
  Photons p;
  for (int i = 0; i < n; ++i) {
    p.centers.push_back(uniformIn(rng, Vec3(0), Vec3(1)));
    p.radii.push_back(rLo + (rHi - rLo) * rng.next1D());
  }
  return p;
}

// Tight Gaussian clusters (sigma 1e-3 .. 3e-2) with small radii, over a sparse uniform
// background with large ones.
Photons clusteredPhotons() {
  Rng rng(21);
  Photons p;
  for (int c = 0; c < 12; ++c) {
    Vec3 mu = uniformIn(rng, Vec3(0.1f), Vec3(0.9f));
    float sigma = 1e-3f * std::pow(30.0f, rng.next1D());
    for (int i = 0; i < 1500; ++i) {
      p.centers.push_back(mu + Vec3(gaussian(rng), gaussian(rng), gaussian(rng)) * sigma);
      p.radii.push_back(sigma * (0.2f + rng.next1D()));
    }
  }
  for (int i = 0; i < 2000; ++i) {
    p.centers.push_back(uniformIn(rng, Vec3(0), Vec3(1)));
    p.radii.push_back(0.03f + 0.05f * rng.next1D());
  }
  return p;
}

// 3000 photons at one point (radii 0.01 .. 0.2), 3000 in the plane z = 0.5, and a few
// uniform ones: the build must fall back from SAH where the centres do not spread.
Photons degeneratePhotons() {
  Rng rng(22);
  Photons p;
  for (int i = 0; i < 3000; ++i) {
    p.centers.push_back(Vec3(0.25f, 0.5f, 0.75f));
    p.radii.push_back(0.01f + 0.19f * rng.next1D());
  }
  for (int i = 0; i < 3000; ++i) {
    Vec3 x = uniformIn(rng, Vec3(0), Vec3(1));
    x.z = 0.5f;
    p.centers.push_back(x);
    p.radii.push_back(0.02f);
  }
  for (int i = 0; i < 500; ++i) {
    p.centers.push_back(uniformIn(rng, Vec3(0), Vec3(1)));
    p.radii.push_back(0.05f);
  }
  return p;
}

// Rays from inside the unit cube in random directions, from around it toward a random
// point of it, and from around it in random directions; a few along the axes.
std::vector<Ray> makeRays(uint64_t seed, int n) {
  Rng rng(seed);
  std::vector<Ray> rays;
  for (int i = 0; i < n; ++i) {
    Ray r;
    if (i % 3 == 0) {
      r.o = uniformIn(rng, Vec3(0), Vec3(1));
      r.d = uniformDirection(rng);
    } else if (i % 3 == 1) {
      r.o = uniformIn(rng, Vec3(-1.5f), Vec3(2.5f));
      r.d = normalize(uniformIn(rng, Vec3(0), Vec3(1)) - r.o);
    } else {
      r.o = uniformIn(rng, Vec3(-1.5f), Vec3(2.5f));
      r.d = uniformDirection(rng);
    }
    if (i % 17 == 5) {
      int axis = int(rng.nextU32() % 3);
      float sign = rng.next1D() < 0.5f ? -1.0f : 1.0f;
      r.d = Vec3(-0.0f, 0.0f, -0.0f);  // signed zeros on the other axes
      r.d[axis] = sign;
      r.o[axis] = sign > 0 ? -0.5f : 1.5f;
    }
    rays.push_back(r);
  }
  return rays;
}

const std::vector<Segment>& segments() {
  static const std::vector<Segment> s = {
      {0.0f, kInfinity}, {0.0f, 0.25f},
      {0.1f, 0.6f},      {0.5f, 0.52f},
      {1.0f, kInfinity}, {0.0f, 3.0f},
      {2.0f, 2.7f},      {0.0f, std::numeric_limits<float>::infinity()}};
  return s;
}

struct Tally {
  size_t expected = 0, boundary = 0, boundaryMismatches = 0;
};

// Compares one query's result with brute force in double precision.
void checkQuery(const DiscQuery& q, const Photons& p, const Ray& ray, Segment s,
                std::vector<DiscHit>& out, Tally& tally, const std::string& what) {
  out.clear();
  q.query(ray, s.tMin, s.tMax, out);
  const size_t n = p.centers.size();
  // -1: no hit; 0: hit; position in `out` + 1 where returned.
  std::vector<int> seen(n, 0);
  const std::span<const uint32_t> order = q.order();
  for (size_t k = 0; k < out.size(); ++k) {
    ASSERT_LT(out[k].index, order.size()) << what;
    const uint32_t i = order[out[k].index];
    ASSERT_LT(i, n) << what;
    ASSERT_EQ(seen[i], 0) << what << ": photon " << i << " returned twice";
    seen[i] = int(k) + 1;
  }
  for (size_t i = 0; i < n; ++i) {
    const Vec3& c = p.centers[i];
    double v[3] = {double(c.x) - ray.o.x, double(c.y) - ray.o.y, double(c.z) - ray.o.z};
    double d[3] = {ray.d.x, ray.d.y, ray.d.z};
    double t = v[0] * d[0] + v[1] * d[1] + v[2] * d[2];
    double d2 = 0;
    for (int a = 0; a < 3; ++a) d2 += (v[a] - t * d[a]) * (v[a] - t * d[a]);
    double r2 = double(p.radii[i]) * double(p.radii[i]);
    bool hit = t >= s.tMin && t < s.tMax && d2 < r2;
    bool nearBoundary =
        std::abs(d2 - r2) < 1e-4 * r2 || std::abs(t - s.tMin) < 1e-5 || std::abs(t - s.tMax) < 1e-5;
    // Photons far outside the cylinder cannot be near its boundary either.
    if (nearBoundary && (d2 < 2 * r2) && t > s.tMin - 1e-5 && t < s.tMax + 1e-5) ++tally.boundary;
    tally.expected += hit;
    bool got = seen[i] > 0;
    if (got != hit) {
      ASSERT_TRUE(nearBoundary) << what << ": photon " << i << (hit ? " missed" : " extra")
                                << ", t " << t << ", d2 " << d2 << ", r2 " << r2;
      ++tally.boundaryMismatches;
    }
    if (got) {
      const DiscHit& h = out[size_t(seen[i] - 1)];
      EXPECT_NEAR(h.t, t, 1e-4 * std::max(std::abs(t), 1.0)) << what << ": photon " << i;
      EXPECT_NEAR(h.d2, d2, 1e-4 * std::max(d2, 0.01 * r2)) << what << ": photon " << i;
      EXPECT_EQ(h.r2, p.radii[i] * p.radii[i]) << what << ": photon " << i;
    }
  }
}

void checkSet(const DiscQuery& q, const Photons& p, uint64_t raySeed, int rays,
              const std::string& set, Vec3 offset = Vec3(0.0f)) {
  std::vector<Ray> rs = makeRays(raySeed, rays);
  for (Ray& r : rs) r.o += offset;
  std::vector<DiscHit> out;
  Tally tally;
  for (size_t r = 0; r < rs.size(); ++r)
    for (const Segment& s : segments()) {
      std::string what = set + ", ray " + std::to_string(r) + ", segment [" +
                         std::to_string(s.tMin) + ", " + std::to_string(s.tMax) + ")";
      checkQuery(q, p, rs[r], s, out, tally, what);
      if (testing::Test::HasFatalFailure()) return;
    }
  std::printf(
      "[ %s ] %s: %zu expected hits, %zu photons near the boundary, %zu decided "
      "differently\n",
      q.name().c_str(), set.c_str(), tally.expected, tally.boundary, tally.boundaryMismatches);
  EXPECT_GT(tally.expected, size_t(1000)) << set;
  EXPECT_LE(tally.boundaryMismatches, std::max<size_t>(5, tally.expected / 10000)) << set;
}

TEST_P(DiscQueryTest, UniformFixedRadii) {
  std::unique_ptr<DiscQuery> q = make();
  for (float r : {0.02f, 0.06f}) {
    Photons p = uniformPhotons(r < 0.05f ? 1 : 2, 20000, r, r);
    q->build(p.centers, p.radii);
    checkSet(*q, p, 101, 150, "uniform, r = " + std::to_string(r));
    if (HasFatalFailure()) return;
  }
}

TEST_P(DiscQueryTest, UniformVariableRadii) {
  std::unique_ptr<DiscQuery> q = make();
  Photons p = uniformPhotons(3, 20000, 0.01f, 0.1f);
  q->build(p.centers, p.radii);
  checkSet(*q, p, 102, 150, "uniform, r in [0.01, 0.1)");
}

// Far from the origin, where a float's ulp (6e-5 at 1000) is large against the photons'
// spacing: the quantised bounds must still hold every sphere (rays start near the
// photons, so the brute force's c - o stays exact).
TEST_P(DiscQueryTest, FarFromTheOrigin) {
  if (std::string(GetParam().name) == "embree")
    GTEST_SKIP() << "Embree's disc points miss spheres near their rim this far out (d2 0.1 % "
                    "inside r2): a limit of Embree's own test, not of haze's quantised bounds";
  std::unique_ptr<DiscQuery> q = make();
  Photons p = uniformPhotons(5, 20000, 0.01f, 0.1f);
  const Vec3 offset(1000.0f, -700.0f, 1500.0f);
  for (Vec3& c : p.centers) c += offset;
  q->build(p.centers, p.radii);
  checkSet(*q, p, 105, 150, "uniform, r in [0.01, 0.1), offset", offset);
}

TEST_P(DiscQueryTest, Clustered) {
  std::unique_ptr<DiscQuery> q = make();
  Photons p = clusteredPhotons();
  q->build(p.centers, p.radii);
  checkSet(*q, p, 103, 150, "clustered");
}

// Every photon has one position in the structure's order (padding, if any, at the end).
TEST_P(DiscQueryTest, OrderNamesEveryPhotonOnce) {
  std::unique_ptr<DiscQuery> q = make();
  Photons p = clusteredPhotons();
  q->build(p.centers, p.radii);
  const std::span<const uint32_t> order = q->order();
  const size_t n = p.centers.size();
  ASSERT_GE(order.size(), n);
  ASSERT_LT(order.size(), n + 8);
  std::vector<int> count(n, 0);
  for (size_t i = 0; i < n; ++i) {
    ASSERT_LT(order[i], n);
    ++count[order[i]];
  }
  EXPECT_EQ(std::count(count.begin(), count.end(), 1), ptrdiff_t(n));
}

TEST_P(DiscQueryTest, Degenerate) {
  std::unique_ptr<DiscQuery> q = make();
  Photons p = degeneratePhotons();
  q->build(p.centers, p.radii);
  checkSet(*q, p, 104, 150, "degenerate");
}

TEST_P(DiscQueryTest, Empty) {
  std::unique_ptr<DiscQuery> q = make();
  q->build({}, {});
  std::vector<DiscHit> out;
  q->query({Vec3(0), Vec3(1, 0, 0)}, 0.0f, kInfinity, out);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(q->name(), GetParam().name);
}

// One sphere of radius 0.25 at (0.5, 0.5, 0.5); rays along x (exact float values).
TEST_P(DiscQueryTest, SingleSphere) {
  std::unique_ptr<DiscQuery> q = make();
  q->build({Vec3(0.5f)}, {0.25f});
  std::vector<DiscHit> out;
  auto query = [&](Vec3 o, Vec3 d, float tMin, float tMax) {
    out.clear();
    q->query({o, d}, tMin, tMax, out);
    return out.size();
  };
  ASSERT_EQ(query(Vec3(0, 0.5f, 0.625f), Vec3(1, 0, 0), 0.0f, kInfinity), 1u);
  EXPECT_EQ(q->order()[out[0].index], 0u);
  EXPECT_FLOAT_EQ(out[0].t, 0.5f);
  EXPECT_FLOAT_EQ(out[0].d2, 0.015625f);
  EXPECT_EQ(query(Vec3(0, 0.5f, 0.875f), Vec3(1, 0, 0), 0.0f, kInfinity), 0u);   // passes by
  EXPECT_EQ(query(Vec3(0, 0.5f, 0.5f), Vec3(0, 1, 0), 0.0f, kInfinity), 0u);     // misses
  EXPECT_EQ(query(Vec3(0, 0.5f, 0.625f), Vec3(-1, 0, 0), 0.0f, kInfinity), 0u);  // behind
  EXPECT_EQ(query(Vec3(1, 0.5f, 0.625f), Vec3(-1, 0, 0), 0.0f, kInfinity), 1u);  // from +x
  // [tMin, tMax) is on the projection t = 0.5: half open, although the ray crosses the
  // sphere over t in (0.28, 0.72) either way.
  EXPECT_EQ(query(Vec3(0, 0.5f, 0.625f), Vec3(1, 0, 0), 0.5f, 0.6f), 1u);
  EXPECT_EQ(query(Vec3(0, 0.5f, 0.625f), Vec3(1, 0, 0), 0.3f, 0.5f), 0u);
  EXPECT_EQ(query(Vec3(0, 0.5f, 0.625f), Vec3(1, 0, 0), 0.3f, 0.45f), 0u);
  EXPECT_EQ(query(Vec3(0, 0.5f, 0.625f), Vec3(1, 0, 0), 0.55f, 0.7f), 0u);
  // Inside the sphere, at its centre: t = 0, d2 = 0.
  ASSERT_EQ(query(Vec3(0.5f), Vec3(0, 0, 1), 0.0f, 1.0f), 1u);
  EXPECT_EQ(out[0].t, 0.0f);
  EXPECT_EQ(out[0].d2, 0.0f);
}

// A 20^3 lattice of spacing 0.05, radius 0.03; rays along the axes through lattice
// lines hit exactly the 20 centres on the line (d2 = 0), the neighbouring lines being
// 0.05 away. The segment ends lie between centres.
TEST_P(DiscQueryTest, AlongAxisThroughCentres) {
  std::unique_ptr<DiscQuery> q = make();
  Photons p;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 20; ++k) {
        p.centers.push_back(Vec3(0.05f * float(i), 0.05f * float(j), 0.05f * float(k)));
        p.radii.push_back(0.03f);
      }
  q->build(p.centers, p.radii);
  std::vector<DiscHit> out;
  for (int axis = 0; axis < 3; ++axis)
    for (float sign : {1.0f, -1.0f})
      for (int line = 0; line < 20; line += 3) {
        Ray ray;
        ray.o = Vec3(0.05f * float(line), 0.05f * float(19 - line), 0.05f * float(line / 2));
        ray.o[axis] = sign > 0 ? -1.0f : 1.95f;
        ray.d = Vec3(0.0f);
        ray.d[axis] = sign;
        out.clear();
        q->query(ray, 0.0f, kInfinity, out);
        ASSERT_EQ(out.size(), 20u) << "axis " << axis << ", sign " << sign << ", line " << line;
        std::vector<int> steps;
        for (const DiscHit& h : out) {
          EXPECT_LT(h.d2, 1e-10f);
          Vec3 c = p.centers[q->order()[h.index]];
          EXPECT_NEAR(h.t, dot(c - ray.o, ray.d), 1e-5f);
          steps.push_back(int(std::lround((h.t - 1.0f) / 0.05f)));
        }
        std::sort(steps.begin(), steps.end());
        for (int s = 0; s < 20; ++s) EXPECT_EQ(steps[size_t(s)], s);
        // 1.125 .. 1.525: the centres at t = 1.15 .. 1.50, 8 of them.
        out.clear();
        q->query(ray, 1.125f, 1.525f, out);
        EXPECT_EQ(out.size(), 8u);
      }
}

// A second build() replaces the first set.
TEST_P(DiscQueryTest, Rebuild) {
  std::unique_ptr<DiscQuery> q = make();
  Photons a = uniformPhotons(5, 5000, 0.05f, 0.05f);
  q->build(a.centers, a.radii);
  std::vector<DiscHit> out;
  q->query({Vec3(0.5f, 0.5f, -1), Vec3(0, 0, 1)}, 0.0f, kInfinity, out);
  EXPECT_GT(out.size(), 0u);
  q->build({Vec3(0.5f, 0.5f, 0.5f), Vec3(2, 2, 2)}, {0.1f, 0.1f});
  out.clear();
  q->query({Vec3(0.5f, 0.5f, -1), Vec3(0, 0, 1)}, 0.0f, kInfinity, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].index, 0u);
  EXPECT_NEAR(out[0].t, 1.5f, 1e-6f);
  q->build({}, {});
  out.clear();
  q->query({Vec3(0.5f, 0.5f, -1), Vec3(0, 0, 1)}, 0.0f, kInfinity, out);
  EXPECT_TRUE(out.empty());
}

INSTANTIATE_TEST_SUITE_P(Structures, DiscQueryTest,
                         testing::Values(Structure{"bvh", makeBvhDiscQuery},
                                         Structure{"embree", makeEmbreeDiscQuery}),
                         [](const testing::TestParamInfo<Structure>& info) {
                           return info.param.name;
                         });

// The BVH is the same for any thread count: the same hits in the same order.
TEST(BvhDiscQuery, SameForAnyThreadCount) {
  Photons p = uniformPhotons(6, 300000, 0.005f, 0.02f);
  std::unique_ptr<DiscQuery> one = makeBvhDiscQuery(), all = makeBvhDiscQuery();
  tbb::task_arena(1).execute([&] { one->build(p.centers, p.radii); });
  all->build(p.centers, p.radii);
  EXPECT_EQ(one->bytes(), all->bytes());
  EXPECT_GT(one->bytes(), p.centers.size() * 16);
  std::vector<DiscHit> a, b;
  for (const Ray& r : makeRays(7, 50)) {
    a.clear();
    b.clear();
    one->query(r, 0.0f, kInfinity, a);
    all->query(r, 0.0f, kInfinity, b);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].index, b[i].index);
      EXPECT_EQ(a[i].t, b[i].t);
    }
  }
}

}  // namespace
}  // namespace haze
