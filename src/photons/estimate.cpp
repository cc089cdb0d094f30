#include "photons/estimate.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/rng.h"

namespace haze {

Color volumeRadianceEstimate(const PhotonMap& map, const PhaseFunction& phase, const Vec3& x,
                             const Vec3& wo, int k, float maxRadius2, KnnResult& scratch,
                             float shrink, float hint2) {
  if (map.empty()) return Color(0.0f);
  map.knnNear(x, k, maxRadius2, hint2, scratch);
  if (scratch.neighbors.empty() || !(scratch.radius2 < kInfinity)) return Color(0.0f);
  const float r2 = scratch.radius2 * shrink * shrink;
  Color sum(0.0f);
  for (const Neighbor& n : scratch.neighbors) {
    if (shrink < 1.0f && !(n.d2 < r2)) continue;
    const Photon& ph = map[n.index];
    sum += ph.power * phase.eval(wo, ph.direction());
  }
  // Constant kernel over the sphere: K3 = 1 / (4/3 pi r^3).
  float r3 = r2 * std::sqrt(r2);
  return sum * (3.0f / (4.0f * kPi * r3));
}

Color surfaceRadianceEstimate(const PhotonMap& map, const BSDF& bsdf, const BSDFContext& ctx,
                              const SurfaceHit& hit, const Frame& frame, const Vec3& wo, int k,
                              float maxRadius2, KnnResult& scratch) {
  if (map.empty()) return Color(0.0f);
  map.knn(hit.p, k, maxRadius2, scratch);
  if (scratch.neighbors.empty() || !(scratch.radius2 < kInfinity)) return Color(0.0f);
  Vec3 woL = frame.toLocal(wo);
  float woSide = dot(wo, hit.ng);
  Color sum(0.0f);
  for (const Neighbor& n : scratch.neighbors) {
    const Photon& ph = map[n.index];
    Vec3 wi = ph.direction();
    if (dot(wi, hit.ng) * woSide <= 0) continue;
    Vec3 wiL = frame.toLocal(wi);
    if (std::abs(wiL.z) < 1e-4f) continue;
    // eval() includes |cos theta_i|; the flux density already accounts for it.
    sum += ph.power * bsdf.eval(woL, wiL, ctx) / std::abs(wiL.z);
  }
  // Constant kernel over the disc: K2 = 1 / (pi r^2) (Jensen 1996).
  return sum / (kPi * scratch.radius2);
}

std::vector<float> adaptiveRadii(const PhotonMap& map, int k, float maxRadius, float scale,
                                 int group) {
  std::vector<float> radii(map.size(), 0.0f);
  const float maxR2 = maxRadius < kInfinity ? maxRadius * maxRadius : kInfinity;
  const size_t g = size_t(std::max(group, 1)), runs = (map.size() + g - 1) / g;
  // Runs [r.begin(), r.end()), each of g photons (the last one shorter) sharing the search
  // at its middle photon.
  auto searchRuns = [&](const tbb::blocked_range<size_t>& r) {
    KnnResult res;
    float last2 = kInfinity;  // the previous search's squared radius
    for (size_t run = r.begin(); run < r.end(); ++run) {
      const size_t lo = run * g, hi = std::min(lo + g, map.size());
      // The map is in kd-tree order, so consecutive photons are near each other and so
      // are their radii: the last one is the search's hint (the same radii; 1.94 times
      // faster on the default scene's volume map, k 120, bench BM_AdaptiveRadii).
      map.knnNear(map[lo + (hi - lo - 1) / 2].p, k, maxR2, last2, res);
      last2 = res.radius2;
      const float radius = std::sqrt(res.radius2);
      std::fill(radii.begin() + ptrdiff_t(lo), radii.begin() + ptrdiff_t(hi),
                radius < kInfinity ? radius * scale : 0.0f);
    }
  };
  tbb::parallel_for(tbb::blocked_range<size_t>(0, runs, std::max<size_t>(1, 1024 / g)), searchRuns);
  return radii;
}

void boundByMeanFreePaths(const PhotonMap& map, float mfps, std::vector<float>& radii) {
  for (size_t i = 0; i < map.size(); ++i) {
    const float sigmaT = map[i].extinction();
    if (sigmaT > 0) radii[i] = std::min(radii[i], mfps / sigmaT);
  }
}

std::vector<DiscPhoton> packDiscPhotons(const PhotonMap& map, uint64_t seed) {
  std::vector<DiscPhoton> out(map.size());
  tbb::parallel_for(size_t(0), map.size(), [&](size_t i) {
    const float u = float(mixSeed(seed, i) >> 40) * 0x1p-24f;
    out[i] = {PackedPower::encode(map[i].power, u), map[i].wi};
  });
  return out;
}

#if defined(__SSE2__)
namespace {

// e^x, four at a time: x = n ln 2 + f with |f| <= ln 2 / 2 (ln 2 split in two for the
// reduction, Cody & Waite 1980), e^f by its Taylor polynomial to degree 7 (truncation
// below 5e-9 relative there), 2^n by the exponent's bits. x below -87 gives 0 (expf's
// result there is at most 1.6e-38; a transmittance so small is nothing next to the
// others, and no denormals reach the sums).
inline __m128 exp4(__m128 x) {
  const __m128 zero = _mm_cmplt_ps(x, _mm_set1_ps(-87.0f));
  x = _mm_min_ps(_mm_max_ps(x, _mm_set1_ps(-87.0f)), _mm_set1_ps(88.0f));
  const __m128i n = _mm_cvtps_epi32(_mm_mul_ps(x, _mm_set1_ps(1.44269504f)));
  const __m128 nf = _mm_cvtepi32_ps(n);
  __m128 f = _mm_sub_ps(x, _mm_mul_ps(nf, _mm_set1_ps(0.693359375f)));
  f = _mm_sub_ps(f, _mm_mul_ps(nf, _mm_set1_ps(-2.12194440e-4f)));
  __m128 p = _mm_set1_ps(1.0f / 5040.0f);
  for (float c : {1.0f / 720.0f, 1.0f / 120.0f, 1.0f / 24.0f, 1.0f / 6.0f, 0.5f, 1.0f, 1.0f})
    p = _mm_add_ps(_mm_mul_ps(p, f), _mm_set1_ps(c));
  const __m128 scale = _mm_castsi128_ps(_mm_slli_epi32(_mm_add_epi32(n, _mm_set1_epi32(127)), 23));
  return _mm_andnot_ps(zero, _mm_mul_ps(p, scale));
}

inline float sum4(__m128 v) {
  alignas(16) float a[4];
  _mm_store_ps(a, v);
  return (a[0] + a[1]) + (a[2] + a[3]);
}

// The estimate's sum in a homogeneous medium (transmittance in closed form, the photons
// in any order), four photons at a time: the same terms as the loop below, computed in
// another order and with exp4, so equal to about 1e-7 relative. g: the Henyey-Greenstein
// parameter (0 for the isotropic phase).
Color homogeneousSum(const std::vector<DiscPhoton>& photons, const std::vector<DiscHit>& hits,
                     const Color& sigmaT, float g, const Vec3& wo, BeamKernel kernel) {
  const __m128 sr = _mm_set1_ps(-sigmaT.r), sg = _mm_set1_ps(-sigmaT.g),
               sb = _mm_set1_ps(-sigmaT.b);
  const __m128 wox = _mm_set1_ps(wo.x), woy = _mm_set1_ps(wo.y), woz = _mm_set1_ps(wo.z);
  const __m128 one = _mm_set1_ps(1.0f), zero = _mm_setzero_ps();
  const __m128 g2 = _mm_set1_ps(1.0f + g * g), g2x = _mm_set1_ps(2.0f * g);
  const __m128 hgNorm = _mm_set1_ps(kInv4Pi * (1.0f - g * g));
  const __m128 unit = _mm_set1_ps(2.0f / 65535.0f), invPi = _mm_set1_ps(1.0f / kPi);
  const __m128i low8 = _mm_set1_epi32(0xff), low16 = _mm_set1_epi32(0xffff);
  __m128 accR = zero, accG = zero, accB = zero;
  const size_t n = hits.size();
  const DiscPhoton* ph = photons.data();
  for (size_t i = 0; i < n; i += 4) {
    // Four hits (a short last group repeats its first hit with weight 0).
    const size_t k = std::min<size_t>(4, n - i);
    const DiscHit* h = hits.data() + i;
    __m128 a = _mm_loadu_ps(reinterpret_cast<const float*>(h));
    __m128 b = _mm_loadu_ps(reinterpret_cast<const float*>(h + (k > 1 ? 1 : 0)));
    __m128 c = _mm_loadu_ps(reinterpret_cast<const float*>(h + (k > 2 ? 2 : 0)));
    __m128 d = _mm_loadu_ps(reinterpret_cast<const float*>(h + (k > 3 ? 3 : 0)));
    _MM_TRANSPOSE4_PS(a, b, c, d);  // a: indices, b: t, c: d2, d: r2
    alignas(16) uint32_t idx[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(idx), _mm_castps_si128(a));
    uint32_t pw[4], dir[4];
    for (int j = 0; j < 4; ++j) {
      std::memcpy(&pw[j], &ph[idx[j]].power, 4);
      std::memcpy(&dir[j], &ph[idx[j]].wi, 4);
    }
    const __m128i P = _mm_setr_epi32(int(pw[0]), int(pw[1]), int(pw[2]), int(pw[3]));
    const __m128i D = _mm_setr_epi32(int(dir[0]), int(dir[1]), int(dir[2]), int(dir[3]));
    // The power: m[c] 2^(e - 136), black where e = 0 (PackedPower::decode).
    const __m128i e = _mm_srli_epi32(P, 24);
    const __m128 s =
        _mm_andnot_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(e, _mm_setzero_si128())),
                      _mm_castsi128_ps(_mm_slli_epi32(_mm_sub_epi32(e, _mm_set1_epi32(9)), 23)));
    const __m128 pr = _mm_cvtepi32_ps(_mm_and_si128(P, low8));
    const __m128 pg = _mm_cvtepi32_ps(_mm_and_si128(_mm_srli_epi32(P, 8), low8));
    const __m128 pb = _mm_cvtepi32_ps(_mm_and_si128(_mm_srli_epi32(P, 16), low8));
    // The direction (OctDirection::decode), and the phase function's cosine.
    __m128 x = _mm_sub_ps(_mm_mul_ps(_mm_cvtepi32_ps(_mm_and_si128(D, low16)), unit), one);
    __m128 y = _mm_sub_ps(_mm_mul_ps(_mm_cvtepi32_ps(_mm_srli_epi32(D, 16)), unit), one);
    const __m128 absMask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
    const __m128 z = _mm_sub_ps(_mm_sub_ps(one, _mm_and_ps(x, absMask)), _mm_and_ps(y, absMask));
    const __m128 f = _mm_max_ps(_mm_sub_ps(zero, z), zero);
    const __m128 fx = _mm_cmpge_ps(x, zero), fy = _mm_cmpge_ps(y, zero);
    const __m128 nf = _mm_sub_ps(zero, f);
    x = _mm_add_ps(x, _mm_or_ps(_mm_and_ps(fx, nf), _mm_andnot_ps(fx, f)));
    y = _mm_add_ps(y, _mm_or_ps(_mm_and_ps(fy, nf), _mm_andnot_ps(fy, f)));
    const __m128 len2 =
        _mm_add_ps(_mm_add_ps(_mm_mul_ps(x, x), _mm_mul_ps(y, y)), _mm_mul_ps(z, z));
    // cos theta = -dot(wo, wi) with wi = (x, y, z) / |(x, y, z)|.
    const __m128 cosT =
        _mm_div_ps(_mm_sub_ps(zero, _mm_add_ps(_mm_add_ps(_mm_mul_ps(wox, x), _mm_mul_ps(woy, y)),
                                               _mm_mul_ps(woz, z))),
                   _mm_sqrt_ps(len2));
    const __m128 den = _mm_sub_ps(g2, _mm_mul_ps(g2x, cosT));
    const __m128 phase =
        _mm_div_ps(hgNorm, _mm_mul_ps(den, _mm_sqrt_ps(_mm_max_ps(den, _mm_set1_ps(1e-12f)))));
    // The kernel: 1 / (pi r^2), or 3 (1 - d^2 / r^2)^2 / (pi r^2).
    __m128 w = _mm_div_ps(invPi, d);
    if (kernel == BeamKernel::Biweight) {
      const __m128 u = _mm_sub_ps(one, _mm_div_ps(c, d));
      w = _mm_mul_ps(w, _mm_mul_ps(_mm_set1_ps(3.0f), _mm_mul_ps(u, u)));
    }
    const __m128 lanes =
        _mm_castsi128_ps(_mm_cmplt_epi32(_mm_setr_epi32(0, 1, 2, 3), _mm_set1_epi32(int(k))));
    const __m128 pw4 = _mm_and_ps(lanes, _mm_mul_ps(_mm_mul_ps(s, phase), w));
    accR = _mm_add_ps(accR, _mm_mul_ps(_mm_mul_ps(exp4(_mm_mul_ps(sr, b)), pr), pw4));
    accG = _mm_add_ps(accG, _mm_mul_ps(_mm_mul_ps(exp4(_mm_mul_ps(sg, b)), pg), pw4));
    accB = _mm_add_ps(accB, _mm_mul_ps(_mm_mul_ps(exp4(_mm_mul_ps(sb, b)), pb), pw4));
  }
  return Color(sum4(accR), sum4(accG), sum4(accB));
}

}  // namespace
#endif

Color beamRadianceEstimate(const std::vector<DiscPhoton>& photons, const DiscQuery& query,
                           const Ray& ray, float tMax, const Medium& medium, BeamKernel kernel,
                           std::vector<DiscHit>& scratch, Rng& rng) {
  scratch.clear();
  query.query(ray, 0.0f, tMax, scratch);
  if (scratch.empty()) return Color(0.0f);
#if defined(__SSE2__)
  if (const auto* hom = dynamic_cast<const HomogeneousMedium*>(&medium)) {
    const PhaseFunction& p = medium.phase();
    const auto* hg = dynamic_cast<const HenyeyGreenstein*>(&p);
    if (hg || dynamic_cast<const IsotropicPhase*>(&p))
      return homogeneousSum(photons, scratch, hom->sigmaT(ray.o), hg ? hg->g() : 0.0f, -ray.d,
                            kernel);
  }
#endif
  const PhaseLookup phase(medium.phase());
  const Vec3 wo = -ray.d;
  // Outside homogeneous media one transmittance estimate advances along the ray
  // through the photons in order of t_p (TransmittanceWalk).
  TransmittanceWalk tr(medium, ray, rng);
  if (!tr.anyOrder())
    std::sort(scratch.begin(), scratch.end(),
              [](const DiscHit& a, const DiscHit& b) { return a.t < b.t; });
  Color sum(0.0f);
  for (const DiscHit& h : scratch) {
    Color t = tr.to(h.t);
    if (t.isBlack() && !tr.anyOrder()) break;  // and so is every later photon
    const DiscPhoton& ph = photons[h.index];
    float w = 1.0f / (kPi * h.r2);
    if (kernel == BeamKernel::Biweight) {
      float u = 1.0f - h.d2 / h.r2;
      w *= 3.0f * u * u;
    }
    const float p = phase.eval(wo, ph.wi.decode());
    sum += t * ph.power.decode() * (p * w);
  }
  return sum;
}

}  // namespace haze
