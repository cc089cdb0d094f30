// Photon beams (Jarosz, Nowrouzezahrai, Sadeghi & Jensen 2011): every photon flight in a
// medium stored whole, gathered along each camera segment by Beam x Beam with a 1D
// kernel ("beams") or a 2D one ("beams2d"; photons/beam_estimate.h), the radius
// shrinking over passes as progressive photon beams do (Jarosz, Nowrouzezahrai, Thomas,
// Sloan & Zwicker 2011).
#include <algorithm>
#include <chrono>
#include <cmath>

#include "integrators/photonmapper/volume_estimator.h"
#include "photons/beam_estimate.h"

namespace haze {
namespace {

class PhotonBeamsEstimator final : public VolumeEstimator {
 public:
  PhotonBeamsEstimator(const PhotonMapperSettings& s, int blur)
      : settings_(s), kernel_(beamKernel(s)), blur_(blur) {}
  bool wantsPoints() const override { return false; }
  bool wantsBeams() const override { return true; }
  int blurDimension() const override { return blur_; }

  void prepare(const VolumePass& pass) override {
    auto t0 = std::chrono::steady_clock::now();
    beams_ = &pass.photons.beams;
    media_ = &pass.scene.media;
    // Progressive photon beams' radius sequence, r_(i+1) = r_i (i + alpha) / (i + 1) from
    // r_1 for the 1D blur (Jarosz et al. 2011b), and for a blur of d dimensions the d-th
    // root of that ratio (the kernel's measure r^d shrinks by it), so that the average
    // over passes converges: the product behaves as i^((alpha - 1) / d).
    scale_ = 1.0f;
    for (int i = 1; i <= pass.pass; ++i) {
      const float ratio = (float(i) + settings_.alpha) / float(i + 1);
      scale_ *= blur_ == 1 ? ratio : std::pow(ratio, 1.0f / float(blur_));
    }
    radius_ = settings_.beamRadius * pass.sceneRadius * scale_;
    // Pieces of 16 radii keep the boxes of long beams tight (2 to 4.5 times faster
    // queries than whole beams, bench/photon_beam_bench.cpp), but no more than
    // beamPieces per beam on average, which bounds the structure's memory.
    double total = 0;
    for (const PhotonBeam& b : beams_->beams) total += b.length;
    const double most = double(settings_.beamPieces) * double(std::max<size_t>(beams_->size(), 1));
    const float piece =
        settings_.beamPieces == 1 ? kInfinity : std::max(16.0f * radius_, float(total / most));
    query_ = makeBvhBeamQuery(piece, blur_);
    query_->build(beams_->beams, radius_);
    buildSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  void release() override { query_.reset(); }

  Color inscattered(const Ray& ray, float tMax, const Medium& medium, Rng& rng) const override {
    if (!query_ || !(radius_ > 0)) return Color(0.0f);
    thread_local std::vector<BeamHit> scratch;
    return photonBeamEstimate(*beams_, *media_, *query_, radius_, ray, tMax, medium, kernel_, blur_,
                              scratch, rng);
  }

  double bytesPerPhoton() const override {
    if (!query_ || beams_->empty()) return 0.0;
    return double(sizeof(PhotonBeam) + 2) + double(query_->bytes()) / double(beams_->size());
  }
  // Beams per photon path vary with the scene; 4 flights per path are allowed, each a
  // beam (34 bytes) and its query structure (its 32-byte record, and beamPieces pieces
  // of a 4-byte reference and 16-byte nodes for every 2 pieces at most).
  uint64_t memoryEstimate(uint64_t paths) const override {
    return paths * 4 * (34 + 32 + uint64_t(settings_.beamPieces) * (4 + 8));
  }
  void statistics(std::vector<std::pair<std::string, double>>& out) const override {
    out.emplace_back("beams", beams_ ? double(beams_->size()) : 0.0);
    out.emplace_back("beamRadius", radius_);
    out.emplace_back("beamBuildSeconds", buildSeconds_);
    out.emplace_back("beamBytesPerBeam", bytesPerPhoton());
  }

 private:
  PhotonMapperSettings settings_;
  BeamKernel kernel_;
  int blur_;  // 1: Beam x Beam 1D; 2: Beam x Beam 2D
  const PhotonBeams* beams_ = nullptr;
  const std::vector<std::shared_ptr<Medium>>* media_ = nullptr;
  std::unique_ptr<BeamQuery> query_;
  float radius_ = 0;
  double buildSeconds_ = 0;
};

}  // namespace

std::unique_ptr<VolumeEstimator> makePhotonBeamsEstimator(const PhotonMapperSettings& s) {
  return std::make_unique<PhotonBeamsEstimator>(s, 1);
}

std::unique_ptr<VolumeEstimator> makePhotonBeams2dEstimator(const PhotonMapperSettings& s) {
  return std::make_unique<PhotonBeamsEstimator>(s, 2);
}

}  // namespace haze
