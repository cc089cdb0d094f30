// The ray-marched volume radiance estimate (Jensen & Christensen 1998; the seed's ray
// marching): k-nearest point queries in the volume photon map at fixed steps along the
// camera ray.
#include "integrators/photonmapper/volume_estimator.h"
#include "photons/estimate.h"

namespace haze {
namespace {

class MarchEstimator final : public VolumeEstimator {
 public:
  explicit MarchEstimator(const PhotonMapperSettings& s) : settings_(s), k_(s.volumeK()) {}
  bool wantsPoints() const override { return true; }
  bool wantsBeams() const override { return false; }
  int blurDimension() const override { return 3; }

  void prepare(const VolumePass& pass) override {
    map_ = &pass.photons.maps[kVolumeMap];
    maxRadius2_ = pass.volumeRadius < kInfinity ? pass.volumeRadius * pass.volumeRadius : kInfinity;
    step_ = pass.step;
    scale_ = progressiveScale(pass.pass, settings_.alpha, blurDimension());
  }

  void release() override { map_ = nullptr; }

  Color inscattered(const Ray& ray, float tMax, const Medium& medium, Rng& rng) const override {
    // [sigma_s L_i] at each step from the k nearest volume photons (JC98's estimate of
    // the in-scattered radiance, photons/estimate.h).
    const Vec3 wo = -ray.d;
    thread_local KnnResult scratch;
    float last2 = kInfinity;  // the last step's search radius: the next one's hint
    return marchSegment(ray, tMax, medium, step_, rng, [&](const Vec3& x) {
      Color e = volumeRadianceEstimate(*map_, medium.phase(), x, wo, k_, maxRadius2_, scratch,
                                       scale_, last2);
      last2 = scratch.radius2;
      return e;
    });
  }

  double bytesPerPhoton() const override { return sizeof(Photon) + 16.0; }
  uint64_t memoryEstimate(uint64_t) const override { return 0; }  // the map's, counted apart

 private:
  PhotonMapperSettings settings_;
  int k_;  // volumeLookupSize or its automatic value, resolved once (not at every step)
  const PhotonMap* map_ = nullptr;
  float maxRadius2_ = kInfinity, step_ = 0;
};

}  // namespace

std::unique_ptr<VolumeEstimator> makeMarchEstimator(const PhotonMapperSettings& s) {
  return std::make_unique<MarchEstimator>(s);
}

}  // namespace haze
