// Next-event estimation shared by the integrators: one light sample at a medium or
// surface vertex, unweighted, with the densities a caller needs for MIS.
#pragma once
#include "core/sampling.h"
#include "scene/scene.h"

namespace haze {

struct DirectSample {
  Color value{0.0f};     // f * Tr * Li / (light pdf * selection pdf); f = phase or BSDF
  float lightPdf = 0;    // solid-angle pdf of the light sample, selection included
  float scatterPdf = 0;  // pdf the phase function / BSDF would sample wi with
  bool delta = false;    // a delta light: no MIS
  Color passPdf{1.0f};   // each channel's probability of a free flight along the shadow ray
};

// Picks a light uniformly and samples it from p. hit and frame are null at medium
// vertices (the phase function of `medium` scatters); at surfaces the BSDF of hit's
// shape evaluates, light that would leak through the geometric surface is rejected, and
// the shadow ray leaves on the light's side. wo points away from p, toward the viewer.
// The shadow ray crosses what `crossings` lets it (Scene::transmittance).
DirectSample sampleDirectLight(const Scene& scene, const Vec3& p, const Vec3& wo,
                               const Medium* medium, const SurfaceHit* hit, const Frame* frame,
                               Rng& rng, const Crossings& crossings = {});

// Russian roulette on a path throughput by survivalProbability (core/sampling.h).
inline bool survivesRoulette(Color& beta, int depth, Rng& rng) {
  float q = survivalProbability(beta.maxValue(), depth);
  if (q >= 1.0f) return true;
  if (rng.next1D() >= q) return false;
  beta = beta / q;
  return true;
}

}  // namespace haze
