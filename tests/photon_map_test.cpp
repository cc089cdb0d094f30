// Tests of the photon map (photons/photon_map.h) against brute force: k-nearest queries
// (the k - 1 strictly closer photons and the k-th distance, or everything within the
// maximum radius), fixed-radius visits, the kd-tree invariant, determinism of build(),
// the empty and one-photon edge cases; and of the photon record (photons/photon.h):
// the octahedral direction encoding and the 32-byte layout.
#include "photons/photon_map.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "core/rng.h"
#include "photons/photon.h"

namespace haze {
namespace {

const float kUnbounded = kInfinity * kInfinity;  // +inf: the unbounded query

// Each test photon carries its index in the input as power.r (exact in a float up to
// 2^24), so that results can be traced back after build() reorders the photons.
int idOf(const Photon& p) { return int(p.power.r); }

Photon makePhoton(const Vec3& p, int id) {
  return Photon(p, Vec3(0, 0, 1), Color(float(id), 1.0f, 2.0f), id % 7);
}

Vec3 uniformIn(Rng& rng, const Vec3& lo, const Vec3& hi) {
  Vec3 u(rng.next1D(), rng.next1D(), rng.next1D());
  return lo + (hi - lo) * u;
}

float gaussian(Rng& rng) {
  float u1 = 1.0f - rng.next1D(), u2 = rng.next1D();
  return std::sqrt(-2.0f * std::log(u1)) * std::cos(2.0f * float(M_PI) * u2);
}

struct Dataset {
  std::string name;
  std::vector<Photon> photons;
  std::vector<Vec3> queries;
};

// Query points: uniform in the cube, around it, far away, and on photons themselves.
std::vector<Vec3> makeQueries(Rng& rng, const std::vector<Photon>& ph, bool planar) {
  std::vector<Vec3> q;
  for (int i = 0; i < 120; ++i) {
    Vec3 x = uniformIn(rng, Vec3(0), Vec3(1));
    if (planar && i % 2 == 0) x.z = 0.5f;  // in the photons' plane, as in rendering
    q.push_back(x);
  }
  for (int i = 0; i < 30; ++i) q.push_back(uniformIn(rng, Vec3(-1), Vec3(2)));
  q.push_back(Vec3(10, 10, 10));
  q.push_back(Vec3(-7, 0.5f, 0.5f));
  q.push_back(Vec3(0.5f, 0.5f, 30));
  for (int i = 0; i < 15; ++i) q.push_back(ph[rng.nextU32() % ph.size()].p);
  return q;
}

// Uniform in the unit cube: coordinates are distinct almost surely, so distance ties
// at the k-th neighbour (checked below) are practically absent and the expected set
// is unique.
Dataset uniformSet() {
  Rng rng(11);
  Dataset d{"uniform", {}, {}};
  for (int i = 0; i < 30000; ++i)
    d.photons.push_back(makePhoton(uniformIn(rng, Vec3(0), Vec3(1)), i));
  d.queries = makeQueries(rng, d.photons, false);
  return d;
}

// Tight Gaussian clusters (sigma 1e-3 and 1e-2) over a sparse uniform background.
Dataset clusteredSet() {
  Rng rng(12);
  Dataset d{"clustered", {}, {}};
  std::vector<Vec3> centers;
  for (int c = 0; c < 8; ++c) centers.push_back(uniformIn(rng, Vec3(0.1f), Vec3(0.9f)));
  int id = 0;
  for (int i = 0; i < 16000; ++i) {
    const Vec3& c = centers[size_t(i) % centers.size()];
    float sigma = i % 2 ? 1e-3f : 1e-2f;
    Vec3 p = c + Vec3(gaussian(rng), gaussian(rng), gaussian(rng)) * sigma;
    d.photons.push_back(makePhoton(p, id++));
  }
  for (int i = 0; i < 2000; ++i)
    d.photons.push_back(makePhoton(uniformIn(rng, Vec3(0), Vec3(1)), id++));
  d.queries = makeQueries(rng, d.photons, false);
  for (const Vec3& c : centers) {
    d.queries.push_back(c);
    d.queries.push_back(c + Vec3(2e-3f, -1e-3f, 5e-4f));
  }
  return d;
}

// Coordinates on an 8^3 grid: about 12 photons on every position, so many exact
// duplicates and many distance ties (checked with the tie-aware rule below).
Dataset duplicateSet() {
  Rng rng(13);
  Dataset d{"duplicates", {}, {}};
  for (int i = 0; i < 6000; ++i) {
    auto g = [&] { return float(rng.nextU32() % 8) / 8.0f; };
    float x = g(), y = g(), z = g();
    d.photons.push_back(makePhoton(Vec3(x, y, z), i));
  }
  d.queries = makeQueries(rng, d.photons, false);
  d.queries.push_back(Vec3(0.5f, 0.5f, 0.5f));
  d.queries.push_back(Vec3(0.0625f, 0.0625f, 0.0625f));  // equidistant from 8 positions
  return d;
}

// Every photon on the plane z = 0.5 (as on a wall): zero extent along one axis.
Dataset planarSet() {
  Rng rng(14);
  Dataset d{"planar", {}, {}};
  for (int i = 0; i < 20000; ++i) {
    Vec3 p = uniformIn(rng, Vec3(0), Vec3(1));
    p.z = 0.5f;
    d.photons.push_back(makePhoton(p, i));
  }
  d.queries = makeQueries(rng, d.photons, true);
  return d;
}

std::vector<Dataset> allSets() {
  return {uniformSet(), clusteredSet(), duplicateSet(), planarSet()};
}

PhotonMap buildMap(const std::vector<Photon>& photons) {
  PhotonMap map(photons);
  map.build();
  return map;
}

struct Candidate {
  float d2;
  int id;
};

// Checks one knn result against the brute-force candidates `sorted` (the smallest
// distances, ascending, at least min(k, all) + 1 of them or all; computed with the
// same float expression as the map) given `inside`, the number of photons with
// d2 < maxRadius2. Ties: if several photons lie at the k-th distance, any k - 1 - m of
// them may be reported, where m photons are strictly closer. Returns whether the
// k-th distance was tied (the expected set was not unique).
bool checkKnn(const PhotonMap& map, const Vec3& x, int k, float maxRadius2,
              const std::vector<Candidate>& sorted, size_t inside, const KnnResult& res,
              const std::string& where) {
  // Each neighbour is a distinct photon with its true distance.
  std::vector<int> ids;
  for (const Neighbor& n : res.neighbors) {
    EXPECT_LT(n.index, map.size()) << where;
    if (n.index >= map.size()) return false;
    const Photon& ph = map[n.index];
    EXPECT_EQ(n.d2, lengthSquared(ph.p - x)) << where;
    ids.push_back(idOf(ph));
  }
  std::sort(ids.begin(), ids.end());
  EXPECT_TRUE(std::adjacent_find(ids.begin(), ids.end()) == ids.end())
      << where << ": a photon reported twice";

  if (inside < size_t(k)) {
    // Fewer than k within the maximum radius: all of them, and the maximum radius.
    EXPECT_EQ(res.radius2, maxRadius2) << where;
    std::vector<int> want;
    for (size_t i = 0; i < inside; ++i) want.push_back(sorted[i].id);
    std::sort(want.begin(), want.end());
    EXPECT_EQ(ids, want) << where << ": inside=" << inside;
    return false;
  }
  // The k-th distance, and the k - 1 nearest without it.
  float rk = sorted[size_t(k) - 1].d2;
  EXPECT_EQ(res.radius2, rk) << where;
  EXPECT_EQ(res.neighbors.size(), size_t(k) - 1) << where;
  for (const Neighbor& n : res.neighbors) EXPECT_LE(n.d2, rk) << where;
  std::vector<int> strictly;
  for (size_t i = 0; i < size_t(k) - 1 && sorted[i].d2 < rk; ++i) strictly.push_back(sorted[i].id);
  bool tied = sorted[size_t(k) - 2].d2 == rk;
  if (!tied) {
    std::sort(strictly.begin(), strictly.end());
    EXPECT_EQ(ids, strictly) << where;
  } else {
    for (int id : strictly)
      EXPECT_TRUE(std::binary_search(ids.begin(), ids.end(), id))
          << where << ": photon " << id << " is strictly closer than the k-th but missing";
  }
  return tied;
}

TEST(PhotonMapKnn, MatchesBruteForce) {
  const int ks[] = {2, 5, 120};
  const float radii2[] = {kUnbounded, 0.01f, 0.0025f};
  for (const Dataset& d : allSets()) {
    PhotonMap map = buildMap(d.photons);
    ASSERT_EQ(map.size(), d.photons.size());
    KnnResult res;  // reused across queries, as the renderer does
    int checks = 0, ties = 0, full = 0;
    for (size_t qi = 0; qi < d.queries.size(); ++qi) {
      const Vec3& x = d.queries[qi];
      std::vector<Candidate> all;
      all.reserve(d.photons.size());
      for (const Photon& p : d.photons) all.push_back({lengthSquared(p.p - x), idOf(p)});
      size_t m = std::min<size_t>(all.size(), 121);
      std::partial_sort(all.begin(), all.begin() + ptrdiff_t(m), all.end(),
                        [](const Candidate& a, const Candidate& b) { return a.d2 < b.d2; });
      for (float r2 : radii2) {
        size_t inside = 0;
        for (const Candidate& c : all) inside += c.d2 < r2;
        for (int k : ks) {
          map.knn(x, k, r2, res);
          std::string where = d.name + " query " + std::to_string(qi) + " k=" + std::to_string(k) +
                              " maxRadius2=" + std::to_string(r2);
          ties += checkKnn(map, x, k, r2, all, inside, res, where);
          full += inside >= size_t(k);
          ++checks;
          // knnNear, with hints below, at and above the answer: the same radius bit for
          // bit, and a valid neighbour set.
          const float exact = res.radius2;
          KnnResult near;
          for (float hint : {0.5f * exact, exact, 1.3f * exact, 10.0f * exact, kUnbounded}) {
            map.knnNear(x, k, r2, hint, near);
            ASSERT_EQ(near.radius2, exact) << where << " hint " << hint;
            checkKnn(map, x, k, r2, all, inside, near, where + " (knnNear)");
          }
        }
      }
    }
    // Both outcomes (k found; fewer than k inside the radius) are exercised.
    EXPECT_GT(full, checks / 4) << d.name;
    EXPECT_LT(full, checks) << d.name;
    if (d.name == "uniform") {
      EXPECT_LT(ties, 3) << "the exact-set check must be the common case";
    }
    if (d.name == "duplicates") {
      EXPECT_GT(ties, checks / 4) << "ties must be exercised";
    }
  }
}

// k at and beyond the number of photons.
TEST(PhotonMapKnn, KAtLeastThePhotonCount) {
  Rng rng(5);
  std::vector<Photon> ph;
  for (int i = 0; i < 50; ++i) ph.push_back(makePhoton(uniformIn(rng, Vec3(0), Vec3(1)), i));
  PhotonMap map = buildMap(ph);
  Vec3 x(0.3f, 0.6f, 0.2f);
  std::vector<float> d2;
  for (const Photon& p : ph) d2.push_back(lengthSquared(p.p - x));
  std::sort(d2.begin(), d2.end());
  KnnResult res;
  map.knn(x, 120, kUnbounded, res);
  EXPECT_EQ(res.neighbors.size(), 50u);
  EXPECT_EQ(res.radius2, kUnbounded);
  map.knn(x, 50, kUnbounded, res);
  EXPECT_EQ(res.neighbors.size(), 49u);
  EXPECT_EQ(res.radius2, d2.back());
  map.knn(x, 51, kUnbounded, res);
  EXPECT_EQ(res.neighbors.size(), 50u);
  EXPECT_EQ(res.radius2, kUnbounded);
}

TEST(PhotonMapRadius, ForEachInRadiusVisitsExactlyTheBruteForceSet) {
  for (const Dataset& d : allSets()) {
    PhotonMap map = buildMap(d.photons);
    int nonEmpty = 0;
    for (size_t qi = 0; qi < d.queries.size(); ++qi) {
      const Vec3& x = d.queries[qi];
      // A photon's own squared distance is among the radii: the ball is closed.
      float own = lengthSquared(d.photons[qi * 7919 % d.photons.size()].p - x);
      std::vector<float> radii2 = {0.0f, 0.0025f, 0.01f, own};
      if (qi % 40 == 0) radii2.push_back(kUnbounded);
      for (float r2 : radii2) {
        std::vector<int> got;
        map.forEachInRadius(x, r2, [&](const Photon& p, float pd2) {
          EXPECT_EQ(pd2, lengthSquared(p.p - x));
          got.push_back(idOf(p));
        });
        std::vector<int> want;
        for (const Photon& p : d.photons)
          if (lengthSquared(p.p - x) <= r2) want.push_back(idOf(p));
        std::sort(got.begin(), got.end());
        EXPECT_EQ(got, want) << d.name << " query " << qi << " radius2=" << r2;
        nonEmpty += !want.empty();
      }
    }
    EXPECT_GT(nonEmpty, int(d.queries.size())) << d.name;
  }
}

// The layout documented in photon_map.h: the node of [lo, hi) is the photon at
// lo + (hi - lo) / 2, the photons before it lie at or below it on its axis, those
// after it at or above.
void checkKdInvariant(const std::vector<Photon>& ph, uint32_t lo, uint32_t hi, int& bad) {
  if (hi - lo <= 1) return;
  uint32_t mid = lo + (hi - lo) / 2;
  int axis = ph[mid].axis;
  if (axis > 2) {
    ++bad;
    return;
  }
  float s = ph[mid].p[axis];
  for (uint32_t i = lo; i < mid; ++i) bad += ph[i].p[axis] > s;
  for (uint32_t i = mid + 1; i < hi; ++i) bad += ph[i].p[axis] < s;
  checkKdInvariant(ph, lo, mid, bad);
  checkKdInvariant(ph, mid + 1, hi, bad);
}

TEST(PhotonMapBuild, KdTreeInvariantAndPermutation) {
  for (const Dataset& d : allSets()) {
    PhotonMap map = buildMap(d.photons);
    int bad = 0;
    checkKdInvariant(map.photons(), 0, uint32_t(map.size()), bad);
    EXPECT_EQ(bad, 0) << d.name;
    // build() permutes: every input photon is there once, unchanged.
    std::vector<int> ids;
    for (const Photon& p : map.photons()) {
      const Photon& orig = d.photons[size_t(idOf(p))];
      EXPECT_TRUE(p.p == orig.p && p.wi.u == orig.wi.u && p.wi.v == orig.wi.v &&
                  p.depth == orig.depth && p.power.g == orig.power.g);
      ids.push_back(idOf(p));
    }
    std::sort(ids.begin(), ids.end());
    for (size_t i = 0; i < ids.size(); ++i) ASSERT_EQ(ids[i], int(i)) << d.name;
  }
}

bool samePhoton(const Photon& a, const Photon& b) {
  return a.p == b.p && a.power.r == b.power.r && a.power.g == b.power.g && a.power.b == b.power.b &&
         a.wi.u == b.wi.u && a.wi.v == b.wi.v && a.axis == b.axis && a.depth == b.depth;
}

// One query's answer in an order-independent form: (d2, position, id) sorted; the id
// is left out (-1) where coincident photons make it ambiguous.
using Answer = std::vector<std::tuple<float, float, float, float, int>>;
Answer answerOf(const PhotonMap& map, const KnnResult& res, bool withId) {
  Answer a;
  for (const Neighbor& n : res.neighbors) {
    const Photon& p = map[n.index];
    a.emplace_back(n.d2, p.p.x, p.p.y, p.p.z, withId ? idOf(p) : -1);
  }
  std::sort(a.begin(), a.end());
  a.emplace_back(res.radius2, 0.0f, 0.0f, 0.0f, -2);
  return a;
}

TEST(PhotonMapBuild, DeterministicAndIndependentOfInputOrder) {
  for (const Dataset& d : allSets()) {
    PhotonMap a = buildMap(d.photons), b = buildMap(d.photons);
    ASSERT_EQ(a.size(), b.size());
    size_t differ = 0;
    for (size_t i = 0; i < a.size(); ++i) differ += !samePhoton(a[i], b[i]);
    EXPECT_EQ(differ, 0u) << d.name << ": two builds of the same input differ";

    std::vector<Photon> shuffled = d.photons;
    Rng rng(99);
    for (size_t i = shuffled.size() - 1; i > 0; --i)
      std::swap(shuffled[i], shuffled[rng.nextU32() % (i + 1)]);
    PhotonMap s = buildMap(shuffled);
    bool withId = d.name != "duplicates";
    KnnResult ra, rs;
    for (const Vec3& x : d.queries) {
      for (int k : {5, 120}) {
        for (float r2 : {kUnbounded, 0.0025f}) {
          a.knn(x, k, r2, ra);
          s.knn(x, k, r2, rs);
          ASSERT_EQ(answerOf(a, ra, withId), answerOf(s, rs, withId)) << d.name << " k=" << k;
        }
      }
    }
  }
}

// Above 50000 photons build() recurses in parallel; one thread must give the same tree.
TEST(PhotonMapBuild, SameForAnyThreadCount) {
  Rng rng(21);
  std::vector<Photon> ph;
  for (int i = 0; i < 200000; ++i) ph.push_back(makePhoton(uniformIn(rng, Vec3(0), Vec3(1)), i));
  PhotonMap parallel = buildMap(ph);
  PhotonMap serial(ph);
  tbb::task_arena one(1);
  one.execute([&] { serial.build(); });
  size_t differ = 0;
  for (size_t i = 0; i < ph.size(); ++i) differ += !samePhoton(parallel[i], serial[i]);
  EXPECT_EQ(differ, 0u);
}

TEST(PhotonMapEdge, EmptyMap) {
  for (bool built : {false, true}) {
    PhotonMap map;
    if (built) map.build();
    EXPECT_TRUE(map.empty());
    EXPECT_EQ(map.size(), 0u);
    EXPECT_EQ(map.bytes(), 0u);
    KnnResult res;
    res.neighbors.push_back({1.0f, 7});  // stale contents must be cleared
    res.radius2 = 3;
    map.knn(Vec3(0.5f), 5, kUnbounded, res);
    EXPECT_TRUE(res.neighbors.empty());
    EXPECT_EQ(res.radius2, kUnbounded);
    map.knn(Vec3(0.5f), 2, 0.25f, res);
    EXPECT_TRUE(res.neighbors.empty());
    EXPECT_EQ(res.radius2, 0.25f);
    int visits = 0;
    map.forEachInRadius(Vec3(0.5f), kUnbounded, [&](const Photon&, float) { ++visits; });
    EXPECT_EQ(visits, 0);
  }
  PhotonMap fromEmpty{std::vector<Photon>()};
  fromEmpty.build();
  EXPECT_TRUE(fromEmpty.empty());
}

TEST(PhotonMapEdge, OnePhoton) {
  PhotonMap map(std::vector<Photon>{makePhoton(Vec3(1, 2, 3), 0)});
  map.build();
  ASSERT_EQ(map.size(), 1u);
  EXPECT_EQ(map.bytes(), 32u);
  KnnResult res;
  // k = 2 with one photon: fewer than k, so it is returned with the maximum radius.
  map.knn(Vec3(1, 2, 4), 2, kUnbounded, res);
  ASSERT_EQ(res.neighbors.size(), 1u);
  EXPECT_EQ(res.neighbors[0].index, 0u);
  EXPECT_EQ(res.neighbors[0].d2, 1.0f);
  EXPECT_EQ(res.radius2, kUnbounded);
  map.knn(Vec3(1, 2, 4), 2, 4.0f, res);
  EXPECT_EQ(res.neighbors.size(), 1u);
  EXPECT_EQ(res.radius2, 4.0f);
  // Outside the maximum radius: nothing.
  map.knn(Vec3(1, 2, 4), 2, 0.5f, res);
  EXPECT_TRUE(res.neighbors.empty());
  EXPECT_EQ(res.radius2, 0.5f);
  // The query on the photon itself.
  map.knn(Vec3(1, 2, 3), 5, 0.5f, res);
  ASSERT_EQ(res.neighbors.size(), 1u);
  EXPECT_EQ(res.neighbors[0].d2, 0.0f);
  int visits = 0;
  map.forEachInRadius(Vec3(1, 2, 4), 1.0f, [&](const Photon& p, float d2) {
    ++visits;
    EXPECT_EQ(p.p, Vec3(1, 2, 3));
    EXPECT_EQ(d2, 1.0f);
  });
  EXPECT_EQ(visits, 1);  // at exactly the radius: the ball is closed
  map.forEachInRadius(Vec3(1, 2, 4), 0.99f, [&](const Photon&, float) { ++visits; });
  EXPECT_EQ(visits, 1);
}

// --- the photon record ---

double angleBetween(const Vec3& a, const Vec3& b) {
  double ax = a.x, ay = a.y, az = a.z, bx = b.x, by = b.y, bz = b.z;
  double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
  return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), ax * bx + ay * by + az * bz);
}

TEST(OctDirection, RoundTripAngularErrorBelow1e4) {
  std::vector<Vec3> dirs;
  for (int a = 0; a < 3; ++a)
    for (float s : {1.0f, -1.0f}) {
      Vec3 v(0.0f);
      v[a] = s;
      dirs.push_back(v);
    }
  for (float sx : {1.0f, -1.0f})
    for (float sy : {1.0f, -1.0f})
      for (float sz : {1.0f, -1.0f}) {
        dirs.push_back(normalize(Vec3(sx, sy, sz)));
        dirs.push_back(normalize(Vec3(sx, sy, 0.0f)));
        dirs.push_back(normalize(Vec3(sx, sy, sz * 1e-6f)));          // next to the fold
        dirs.push_back(normalize(Vec3(sx * 1e-6f, sy * 1e-6f, sz)));  // next to a pole
        dirs.push_back(normalize(Vec3(sx, sy * 1e-6f, sz)));
      }
  Rng rng(3);
  for (int i = 0; i < 200000; ++i) {
    float z = 1.0f - 2.0f * rng.next1D(), phi = 2.0f * float(M_PI) * rng.next1D();
    float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    if (i % 10 == 0) z = 0, r = 1;  // the equator, where the two halves meet
    dirs.push_back(normalize(Vec3(r * std::cos(phi), r * std::sin(phi), z)));
  }
  double worst = 0;
  Vec3 worstDir;
  int negZ = 0;
  for (const Vec3& d : dirs) {
    Vec3 back = OctDirection::encode(d).decode();
    ASSERT_TRUE(std::isfinite(back.x) && std::isfinite(back.y) && std::isfinite(back.z));
    EXPECT_NEAR(length(back), 1.0f, 1e-6f);
    double e = angleBetween(d, back);
    if (e > worst) worst = e, worstDir = d;
    negZ += d.z < 0;
  }
  EXPECT_GT(negZ, 50000);
  EXPECT_LT(worst, 1e-4) << "at (" << worstDir.x << ", " << worstDir.y << ", " << worstDir.z << ")";
}

TEST(PhotonRecord, LayoutAndFields) {
  EXPECT_EQ(sizeof(Photon), 32u);
  EXPECT_EQ(alignof(Photon), 4u);
  EXPECT_EQ(sizeof(OctDirection), 4u);
  Vec3 w = normalize(Vec3(0.3f, -0.4f, -0.8f));
  Photon p(Vec3(1, 2, 3), w, Color(0.5f, 0.25f, 0.125f), 300);
  EXPECT_EQ(p.depth, 255);  // clamped
  EXPECT_EQ(Photon(Vec3(0), w, Color(1), 4).depth, 4);
  EXPECT_LT(angleBetween(p.direction(), w), 1e-4);
  EXPECT_EQ(p.p, Vec3(1, 2, 3));
  EXPECT_EQ(p.power.g, 0.25f);
}

TEST(PackedPower, DitheredRoundingIsUnbiasedAndClose) {
  // Over dither values u uniform in [0, 1) the decoded mean is the input to float
  // precision, also in a channel far below the largest; each decode is within 1/127 of
  // the largest channel; tiny, zero, negative and NaN powers decode as black.
  const Color cases[] = {Color(1.0f), Color(1e-5f, 3e-6f, 7e-8f), Color(0.3f, 0.31f, 0.299f),
                         Color(123.4f, 0.0f, 5.6f), Color(255.5f / 256.0f)};
  for (const Color& c : cases) {
    const float mx = std::max({c.r, c.g, c.b});
    const int n = 1 << 16;
    double sum[3] = {0, 0, 0};
    for (int i = 0; i < n; ++i) {
      const Color d = PackedPower::encode(c, (float(i) + 0.5f) / float(n)).decode();
      for (int k = 0; k < 3; ++k) {
        ASSERT_LE(std::abs(d[k] - c[k]), mx / 127.0f) << k;
        sum[k] += d[k];
      }
    }
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(sum[k] / n, c[k], 1e-6 * mx) << k << " of " << c.r;
  }
  EXPECT_EQ(PackedPower::encode(Color(1.0f), 0.0f).decode(), Color(1.0f));  // exact
  for (const Color& c : {Color(0.0f), Color(1e-31f), Color(-1.0f), Color(std::nanf(""))})
    EXPECT_EQ(PackedPower::encode(c, 0.5f).decode(), Color(0.0f));
  EXPECT_EQ(sizeof(PackedPower), 4u);
}

}  // namespace
}  // namespace haze
