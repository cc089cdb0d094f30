// The beam radiance estimate (issue 4): kernel normalisation, agreement with the march
// estimate on a uniform photon density, convergence to volpath as photons grow and as
// progressive passes grow.
#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <cmath>

#include "integrators/photonmapper/photonmapper.h"
#include "integrators/render.h"
#include "integrators/volpath.h"
#include "io/image_compare.h"
#include "io/scene_loader.h"
#include "photons/estimate.h"
#include "render_util.h"

namespace haze {
namespace {

struct Beams {
  PhotonMap map;
  std::vector<DiscPhoton> packed;  // the map's photons as the estimate keeps them, in
                                   // the map's order until build() puts them in the query's
  std::vector<float> radii;
  std::unique_ptr<DiscQuery> query;
  void build(const std::vector<Vec3>& centers) {
    query->build(centers, radii);
    packed = inQueryOrder(*query, packed);
  }
};

Beams makeBeams(std::vector<Photon> photons, std::vector<float> radii, bool bvh) {
  Beams b;
  b.map = PhotonMap(std::move(photons));
  b.map.build();
  b.packed = packDiscPhotons(b.map, 1);
  b.radii = std::move(radii);
  std::vector<Vec3> centers;
  for (const Photon& p : b.map.photons()) centers.push_back(p.p);
  b.query = bvh ? makeBvhDiscQuery() : makeEmbreeDiscQuery();
  return b;
}

class BeamKernels : public ::testing::TestWithParam<BeamKernel> {};

TEST_P(BeamKernels, KernelIntegratesToOneOverTheDisc) {
  // One photon of power 1 and radius r at the origin; rays along z at offsets (x, y):
  // with no attenuation and the isotropic phase the estimate is K2(d, r) / (4 pi).
  // Summed over a fine grid of offsets it must integrate to 1 / (4 pi).
  const float r = 0.3f;
  Beams b = makeBeams({Photon(Vec3(0.0f), Vec3(0, 0, 1), Color(1.0f), 0)}, {}, false);
  b.radii = {r};
  b.build({Vec3(0.0f)});
  HomogeneousMedium clear(Color(0.0f), Color(0.0f));
  std::vector<DiscHit> scratch;
  Rng rng(1);
  const int n = 400;
  const double h = 2.0 * r / n;
  double sum = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      Vec3 o(float(-r + (i + 0.5) * h), float(-r + (j + 0.5) * h), -1.0f);
      Color L = beamRadianceEstimate(b.packed, *b.query, {o, Vec3(0, 0, 1)}, 2.0f, clear,
                                     GetParam(), scratch, rng);
      sum += L.g * h * h;
    }
  EXPECT_NEAR(sum * 4.0 * M_PI, 1.0, 3e-3);
}
INSTANTIATE_TEST_SUITE_P(Kernels, BeamKernels,
                         ::testing::Values(BeamKernel::Constant, BeamKernel::Biweight));

// In a homogeneous medium the estimate's sum runs four photons at a time (SSE, with its
// own exp): against the sum over the same hits in double precision, from the photons as
// packed (power, direction), with std::exp and the phase function's own eval.
TEST_P(BeamKernels, HomogeneousSumMatchesTheTermsInDouble) {
  Rng rng(41);
  std::vector<Photon> ph;
  for (int i = 0; i < 20000; ++i) {
    Vec3 p(rng.next1D(), rng.next1D(), rng.next1D());
    Vec3 d = normalize(Vec3(rng.next1D() - 0.5f, rng.next1D() - 0.5f, rng.next1D() - 0.5f));
    Color c(0.2f + rng.next1D(), 0.1f + 0.5f * rng.next1D(), 0.7f * rng.next1D());
    ph.emplace_back(p, d, c * 1e-4f, 0);
  }
  std::vector<float> radii(ph.size());
  for (float& r : radii) r = 0.02f + 0.05f * rng.next1D();
  Beams b = makeBeams(ph, radii, true);
  std::vector<Vec3> centers;
  for (const Photon& p : b.map.photons()) centers.push_back(p.p);
  b.build(centers);
  for (float g : {0.0f, 0.6f, -0.3f}) {
    HomogeneousMedium fog(Color(0.3f, 0.5f, 0.1f), Color(0.9f, 0.4f, 1.2f));
    fog.setPhase(std::make_shared<HenyeyGreenstein>(g));
    std::vector<DiscHit> scratch, hits;
    int checked = 0;
    for (int i = 0; i < 40; ++i) {
      Vec3 o(rng.next1D(), rng.next1D(), -0.2f);
      Vec3 d = normalize(Vec3(rng.next1D() - 0.5f, rng.next1D() - 0.5f, 1.0f));
      const float tMax = 0.3f + rng.next1D();
      Color L =
          beamRadianceEstimate(b.packed, *b.query, {o, d}, tMax, fog, GetParam(), scratch, rng);
      b.query->query({o, d}, 0.0f, tMax, hits);
      double want[3] = {0, 0, 0};
      const Color sigmaT = fog.sigmaT(o);
      for (const DiscHit& h : hits) {
        const DiscPhoton& q = b.packed[h.index];
        double w = 1.0 / (M_PI * double(h.r2));
        if (GetParam() == BeamKernel::Biweight) w *= 3.0 * std::pow(1.0 - double(h.d2) / h.r2, 2);
        const double p = fog.phase().eval(-d, q.wi.decode());
        const Color phi = q.power.decode();
        for (int c = 0; c < 3; ++c) want[c] += std::exp(-double(sigmaT[c]) * h.t) * phi[c] * p * w;
      }
      if (hits.empty()) continue;
      ++checked;
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(L[c], want[c], 2e-5 * want[c] + 1e-12) << "g " << g << ", ray " << i;
    }
    EXPECT_GT(checked, 30);
  }
}

TEST(BeamEstimate, AdaptiveRadiiAreEachPhotonsKthDistance) {
  // Photons in dense clusters and sparse between them (the radii jump from photon to
  // photon): adaptiveRadii, which starts each search bounded by its neighbour's radius,
  // gives every photon's k-th distance from an unbounded search bit for bit, and with a
  // bound on the radius the bounded search's.
  Rng rng(5);
  std::vector<Photon> ph;
  for (int i = 0; i < 40000; ++i) {
    Vec3 p(rng.next1D(), rng.next1D(), rng.next1D());
    if (i % 4 != 0) {  // three in four in one of 5 tight clusters
      const float c = float(i % 5) * 0.2f + 0.1f;
      p = Vec3(c, c, c) + (p - Vec3(0.5f)) * 0.01f;
    }
    ph.emplace_back(p, Vec3(0, 0, 1), Color(1.0f), 0);
  }
  PhotonMap map(ph);
  map.build();
  const int k = 50;
  for (float maxRadius : {kInfinity, 0.02f}) {
    const float maxR2 = maxRadius < kInfinity ? maxRadius * maxRadius : kInfinity;
    std::vector<float> radii = adaptiveRadii(map, k, maxRadius, 2.0f);
    KnnResult res;
    size_t bounded = 0;
    for (size_t i = 0; i < map.size(); ++i) {
      map.knn(map[i].p, k, maxR2, res);
      const float r = std::sqrt(res.radius2);
      ASSERT_EQ(radii[i], r < kInfinity ? r * 2.0f : 0.0f) << "photon " << i;
      bounded += res.radius2 == maxR2;
    }
    if (maxRadius < kInfinity) {
      EXPECT_GT(bounded, 100u);  // the bound does apply
    }
  }
}

TEST(BeamEstimate, RadiiAreBoundedByTheirPhotonsMeanFreePaths) {
  // Photons in a dense medium (sigma_t 100), a thin one (0.01) and at a surface (none):
  // the bound takes mfps / sigma_t where that is smaller, and leaves the others.
  std::vector<Photon> ph;
  ph.emplace_back(Vec3(0.0f), Vec3(0, 0, 1), Color(1.0f), 0, 100.0f);
  ph.emplace_back(Vec3(1.0f), Vec3(0, 0, 1), Color(1.0f), 0, 0.01f);
  ph.emplace_back(Vec3(2.0f), Vec3(0, 0, 1), Color(1.0f), 0);
  PhotonMap map(ph);
  std::vector<float> radii(3, 0.5f);
  boundByMeanFreePaths(map, 0.25f, radii);
  EXPECT_NEAR(radii[0], 0.25f / 100.0f, 0.25f / 100.0f / 256);
  EXPECT_EQ(radii[1], 0.5f);
  EXPECT_EQ(radii[2], 0.5f);
}

TEST(BeamEstimate, GroupedRadiiAreTheRunsMiddlePhotonsKthDistance) {
  // radiusGroup g: runs of g consecutive photons (kd-tree order) share one search at the
  // run's middle photon. Each radius is that photon's k-th distance exactly, and, the
  // k-th distance being 1-Lipschitz, within the photon's distance to it of its own.
  Rng rng(9);
  std::vector<Photon> ph;
  for (int i = 0; i < 20003; ++i) {  // not a multiple of the group: a short last run
    Vec3 p(rng.next1D(), rng.next1D(), rng.next1D());
    p = Vec3(p.x * p.x, p.y, p.z * 0.1f);  // a density gradient and a flat slab
    ph.emplace_back(p, Vec3(0, 0, 1), Color(1.0f), 0);
  }
  PhotonMap map(ph);
  map.build();
  const int k = 40;
  for (int g : {3, 8}) {
    std::vector<float> radii = adaptiveRadii(map, k, kInfinity, 1.0f, g);
    KnnResult res;
    double offSum = 0;
    for (size_t lo = 0; lo < map.size(); lo += size_t(g)) {
      const size_t hi = std::min(lo + size_t(g), map.size()), mid = lo + (hi - lo - 1) / 2;
      map.knn(map[mid].p, k, kInfinity, res);
      for (size_t i = lo; i < hi; ++i) {
        ASSERT_EQ(radii[i], std::sqrt(res.radius2)) << "photon " << i << ", group " << g;
        KnnResult own;
        map.knn(map[i].p, k, kInfinity, own);
        const float off = std::abs(radii[i] - std::sqrt(own.radius2));
        ASSERT_LE(off, length(map[i].p - map[mid].p) * (1 + 1e-5f) + 1e-7f) << "photon " << i;
        offSum += off / std::sqrt(own.radius2);
      }
    }
    // And it is small on average: the run spans a small part of a k-neighbourhood.
    EXPECT_LT(offSum / double(map.size()), 0.1) << "group " << g;
  }
}

TEST(BeamEstimate, AgreesWithMarchOnAUniformPhotonDensity) {
  // 100000 photons uniform in the unit cube, total power 1, isotropic phase, no
  // attenuation: sigma_s L_i = N Phi / V / (4 pi) = 1 / (4 pi) everywhere, so a
  // segment of length l inside the cube carries l / (4 pi).
  const int N = 100000;
  Rng rng(31);
  std::vector<Photon> ph;
  for (int i = 0; i < N; ++i) {
    Vec3 p(rng.next1D(), rng.next1D(), rng.next1D());
    Vec3 d = normalize(Vec3(rng.next1D() - 0.5f, rng.next1D() - 0.5f, rng.next1D() - 0.5f));
    ph.emplace_back(p, d, Color(1.0f / N), 0);
  }
  Beams b = makeBeams(ph, {}, false);
  const int k = 60;
  b.radii = adaptiveRadii(b.map, k, kInfinity, 1.0f);
  std::vector<Vec3> centers;
  for (const Photon& p : b.map.photons()) centers.push_back(p.p);
  b.build(centers);
  HomogeneousMedium clear(Color(0.0f), Color(0.0f));
  IsotropicPhase iso;
  const float len = 0.5f;
  const double expected = len / (4.0 * M_PI);
  const int rays = 200;
  double beamSum = 0, beamSum2 = 0, marchSum = 0, marchSum2 = 0;
  std::vector<DiscHit> scratch;
  KnnResult knn;
  for (int i = 0; i < rays; ++i) {
    Vec3 o(0.25f + 0.5f * rng.next1D(), 0.25f + 0.5f * rng.next1D(), 0.25f);
    Vec3 d = normalize(Vec3(0.2f * (rng.next1D() - 0.5f), 0.2f * (rng.next1D() - 0.5f), 1.0f));
    double beam = beamRadianceEstimate(b.packed, *b.query, {o, d}, len, clear, BeamKernel::Constant,
                                       scratch, rng)
                      .g;
    const float dt = 0.02f;
    double march = 0;
    for (float t = rng.next1D() * dt; t < len; t += dt)
      march += volumeRadianceEstimate(b.map, iso, o + d * t, -d, k, kInfinity, knn).g * dt;
    beamSum += beam;
    beamSum2 += beam * beam;
    marchSum += march;
    marchSum2 += march * march;
  }
  auto stats = [&](double s, double s2) {
    double m = s / rays;
    return std::make_pair(m, std::sqrt(std::max(0.0, s2 / rays - m * m) / rays));
  };
  auto [beam, beamSe] = stats(beamSum, beamSum2);
  auto [march, marchSe] = stats(marchSum, marchSum2);
  // The rays sweep about an eighth of the cube: the photon set's own Poisson noise there
  // is shared by both estimates and adds ~1/sqrt(N/8) relative.
  double setNoise = expected / std::sqrt(N / 8.0);
  std::printf("[ figures  ] uniform density: beam %.5f +- %.5f, march %.5f +- %.5f, exact %.5f\n",
              beam, beamSe, march, marchSe, expected);
  EXPECT_NEAR(beam, expected, 4 * std::hypot(beamSe, setNoise));
  EXPECT_NEAR(march, expected, 4 * std::hypot(marchSe, setNoise));
  EXPECT_NEAR(beam, march, 4 * std::hypot(beamSe, marchSe) + 2 * setNoise);
}

// --- convergence to volpath on the Smoky Cornell Box ---
std::unique_ptr<PhotonMapperIntegrator> beamMapper(long long photons, float alpha = 0.5f) {
  PhotonMapperSettings s;
  s.volumeEstimate = "beam";
  s.volumePhotons = s.globalPhotons = uint64_t(photons);
  s.alpha = alpha;
  return std::make_unique<PhotonMapperIntegrator>(s);
}

class BeamConvergence : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = loadScene(std::string(HAZE_SOURCE_DIR) + "/scenes/smoky-cornell.xml", {{"res", "24"}})
                 .release();
    VolPathIntegrator volpath(Properties("integrator", "volpath", {}));
    ref_ = new Image(render(*scene_, volpath, 4096, 1));
  }
  static void TearDownTestSuite() {
    delete scene_;
    delete ref_;
  }
  static Scene* scene_;
  static Image* ref_;
};
Scene* BeamConvergence::scene_ = nullptr;
Image* BeamConvergence::ref_ = nullptr;

TEST_F(BeamConvergence, ErrorFallsAsPhotonsGrow) {
  double prev = 1e30, prevBias = 1e30;
  for (long long n : {16000, 64000, 256000}) {
    auto pm = beamMapper(n);
    Image img = test::renderPasses(*scene_, *pm, 1, 64, 2);
    ImageDiff d = compareImages(img, *ref_, nullptr);
    std::printf("[ figures  ] beam, %6lld photons per map: relMSE %.5f, mean bias %+.5f\n", n,
                d.relMse, d.meanBias);
    EXPECT_LT(d.relMse, prev);
    EXPECT_LT(std::abs(d.meanBias), prevBias);
    prev = d.relMse;
    prevBias = std::abs(d.meanBias);
  }
}

TEST_F(BeamConvergence, ProgressivePassesConverge) {
  // 16000 photons per pass, radii shrinking as i^((alpha - 1) / 2): the mean of 1, 4, 16
  // passes (each 4 samples per pixel) approaches the reference.
  double prev = 1e30;
  for (int passes : {1, 4, 16}) {
    auto pm = beamMapper(16000);
    Image img = test::renderPasses(*scene_, *pm, passes, 4, 3);
    ImageDiff d = compareImages(img, *ref_, nullptr);
    std::printf(
        "[ figures  ] progressive beam, %2d passes of 16000 photons: relMSE %.5f, mean "
        "bias %+.5f, last radius scale %.3f\n",
        passes, d.relMse, d.meanBias, pm->progressiveScale());
    EXPECT_LT(d.relMse, prev);
    prev = d.relMse;
  }
}

}  // namespace
}  // namespace haze
