// Unbiased volumetric path tracing with next-event estimation and multiple importance
// sampling (power heuristic) at surface and medium vertices: the reference every
// photon-density estimate in haze is measured against.
#pragma once
#include <atomic>

#include "integrators/integrator.h"

namespace haze {

class VolPathIntegrator final : public Integrator {
 public:
  explicit VolPathIntegrator(const Properties& props);
  Color Li(const Scene& scene, const Ray& ray, Rng& rng, uint64_t sampleIndex) const override;
  std::string name() const override { return "volpath"; }
  // Warns, once, of lights no path of volpath's reaches (collimated beams).
  void beginPass(const Scene& scene, int pass, uint64_t seed) override;
  std::vector<std::pair<std::string, std::string>> parameters() const override;
  // pathsCut: paths stopped at the 100000-vertex cap (never, with roulette).
  std::vector<std::pair<std::string, double>> statistics() const override;

 private:
  // Direct light at a medium or surface vertex by light sampling, MIS-weighted against
  // phase/BSDF sampling and over the hero channels (ratios: the path's channel density
  // ratios). hit and its shading frame are null at medium vertices. The caller
  // multiplies by the path throughput. depth: the vertex's, which bounds the shadow
  // ray's crossings where they count (Scene::crossingsCount).
  Color sampleDirect(const Scene& scene, const Vec3& p, const Vec3& wo, const Medium* medium,
                     const SurfaceHit* hit, const Frame* frame, const Color& ratios, int depth,
                     Rng& rng) const;
  int maxDepth_, rrDepth_;
  bool hideEmitters_;
  mutable std::atomic<uint64_t> pathsCut_{0};
};

}  // namespace haze
