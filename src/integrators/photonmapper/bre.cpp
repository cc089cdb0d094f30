// The beam radiance estimate (Jarosz, Zwicker & Jensen 2008): one query per camera
// segment gathers every volume photon whose disc the segment crosses (eq. 24 there,
// photons/estimate.h), the photons' radii adaptive or fixed.
#include <chrono>

#include "core/rng.h"
#include "integrators/photonmapper/volume_estimator.h"
#include "photons/estimate.h"

namespace haze {
namespace {

class BeamRadianceEstimator final : public VolumeEstimator {
 public:
  explicit BeamRadianceEstimator(const PhotonMapperSettings& s)
      : settings_(s), kernel_(beamKernel(s)) {}
  bool wantsPoints() const override { return true; }
  bool wantsBeams() const override { return false; }
  int blurDimension() const override { return 2; }

  // The photons it needs are copied into its own arrays (below): the map can go.
  bool keepsPhotonMap() const override { return false; }

  void prepare(const VolumePass& pass) override {
    auto t0 = std::chrono::steady_clock::now();
    const PhotonMap& map = pass.photons.maps[kVolumeMap];
    const float scale = progressiveScale(pass.pass, settings_.alpha, blurDimension());
    release();
    const float maxR = settings_.volumeLookupRadius > 0 ? pass.volumeRadius : kInfinity;
    std::vector<float> radii;
    if (settings_.beamRadii == "fixed") {
      radii.assign(map.size(), maxR * scale);  // as given: radiusScale is the adaptive radii's
    } else {
      radii = adaptiveRadii(map, settings_.volumeK(), maxR, settings_.radiusScale * scale,
                            settings_.radiusGroup);
      if (settings_.mfpRadius > 0) boundByMeanFreePaths(map, settings_.mfpRadius * scale, radii);
    }
    std::vector<Vec3> centers(map.size());
    for (size_t i = 0; i < map.size(); ++i) centers[i] = map[i].p;
    query_ = settings_.beamQuery == "bvh" ? makeBvhDiscQuery() : makeEmbreeDiscQuery();
    query_->build(centers, radii);
    // The radii stay in the structure's leaves; power and direction, packed, here, in
    // the structure's order (a leaf's photons side by side).
    photons_ = inQueryOrder(*query_, packDiscPhotons(map, mixSeed(0xd15c, uint64_t(pass.pass))));
    count_ = map.size();
    buildSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  void release() override {
    query_.reset();
    photons_ = {};
    count_ = 0;
  }

  Color inscattered(const Ray& ray, float tMax, const Medium& medium, Rng& rng) const override {
    if (!query_) return Color(0.0f);
    thread_local std::vector<DiscHit> scratch;
    return beamRadianceEstimate(photons_, *query_, ray, tMax, medium, kernel_, scratch, rng);
  }

  // The photon as kept (8 bytes here, with the structure's 16-byte leaf entry: 24) and
  // the rest of the structure (nodes and the leaves' photon indices).
  double bytesPerPhoton() const override {
    return query_ && count_ > 0
               ? double(query_->bytes() + photons_.size() * sizeof(DiscPhoton)) / double(count_)
               : 0.0;
  }
  // The packed photon (8) and the BVH over the volume photons (about 23 bytes per photon
  // measured; 64 allowed, with the build's scratch) plus the centres and radii it is
  // built from (16 and 4).
  uint64_t memoryEstimate(uint64_t photons) const override { return photons * (8 + 64 + 16 + 4); }
  void statistics(std::vector<std::pair<std::string, double>>& out) const override {
    out.emplace_back("beamBuildSeconds", buildSeconds_);
    out.emplace_back("beamBytesPerPhoton", bytesPerPhoton());
  }

 private:
  PhotonMapperSettings settings_;
  BeamKernel kernel_;
  std::vector<DiscPhoton> photons_;  // in query_'s order
  size_t count_ = 0;                 // the volume photons
  std::unique_ptr<DiscQuery> query_;
  double buildSeconds_ = 0;
};

}  // namespace

std::unique_ptr<VolumeEstimator> makeBeamRadianceEstimator(const PhotonMapperSettings& s) {
  return std::make_unique<BeamRadianceEstimator>(s);
}

}  // namespace haze
