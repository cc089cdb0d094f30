// The assembled scene: everything the integrators read, owned in one place.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/accel.h"
#include "geometry/shape.h"
#include "scene/bsdf.h"
#include "scene/camera.h"
#include "scene/film.h"
#include "scene/light.h"
#include "scene/medium.h"
#include "scene/properties.h"

namespace haze {

// The most samples per pixel a sampler, --spp or the Python module's spp may ask for.
inline constexpr int kMaxSampleCount = 1 << 30;

// What a shadow ray may cross besides null boundaries: surfaces whose BSDF lets light
// straight on (BSDF::passThrough: a thin sheet, a mask's transparency), with that weight,
// and how many such surfaces and null boundaries in all (Mitsuba 0.6 counts them as path
// vertices; -1: any number).
struct Crossings {
  bool passThrough = false;
  int max = -1;
};

class Scene {
 public:
  std::string sourceFile;
  // The files the loader read (the scene file, includes, meshes, grids, images), in order.
  std::vector<std::string> filesRead;
  std::vector<Shape> shapes;
  std::vector<std::shared_ptr<const BSDF>> bsdfs;
  std::vector<std::shared_ptr<Medium>> media;
  std::vector<std::shared_ptr<Light>> lights;
  const Light* environment = nullptr;  // the constant emitter, if any
  std::optional<Camera> camera;
  Film film;
  int sampleCount = 4;  // in [1, kMaxSampleCount]
  Properties integrator{"integrator", "volpath", {}};
  // Whether a path's straight crossings (null boundaries, BSDFs' pass-through parts)
  // count toward maxDepth as vertices: Mitsuba 0.6's rule, for 0.x files; Mitsuba 2 and
  // 3 count scattering vertices only.
  bool crossingsCount = false;
  Bounds3 bounds;
  Accel accel;

  // Builds the ray-casting structure, shape sampling tables, light preprocessing.
  void finalize();

  // Closest surface along the ray, or none.
  // The closest hit, with the shading normal its BSDF gives (a bump map's).
  bool intersect(const Ray& ray, SurfaceHit& hit) const {
    if (!accel.intersect(ray, hit)) return false;
    if (hit.shape->touchesSurface) surfaceAtNullBoundary(ray, hit);
    hit.nsBase = hit.ns;
    const BSDF* b = hit.shape->bsdf;
    if (b && b->perturbsNormal()) hit.ns = b->shadingNormal(hit, -ray.d);
    return true;
  }

  // Transmittance from p toward direction d over distance dist (kInfinity: to
  // infinity), starting in medium m; passes through null (index-matched) boundaries,
  // tracking the medium, and through pass-through BSDFs with their weight where
  // `crossings` allows; zero if any other surface is in the way, or more crossings than
  // crossings.max.
  // passPdf, if given, is multiplied by each crossed medium's passPdf (the channels'
  // probabilities that a path sampled by them would cross the same way). The medium's
  // path runs from `skip` before p (a lift off the surface p was spawned from:
  // spawnSkip) to `tail` past dist (the margin a ray toward a light stops short by).
  Color transmittance(Vec3 p, const Vec3& d, float dist, const Medium* m, Rng& rng,
                      Color* passPdf = nullptr, float skip = 0.0f, float tail = 0.0f,
                      const Crossings& crossings = {}) const;

  // The medium a ray enters when it leaves hit toward direction d.
  static const Medium* mediumAfter(const SurfaceHit& hit, const Vec3& d, const Medium* current);

 private:
  // A surface that a null boundary's crossing point lies on (a fog box resting on a
  // floor) is the one the ray meets: the ray spawned past the boundary would start
  // beyond that surface and slip through it. Replaces hit by the surface's, if any, found
  // by a short query around the crossing that passes the null boundaries.
  void surfaceAtNullBoundary(const Ray& ray, SurfaceHit& hit) const;
};

// The local frame of the BSDF at a hit, around the shading normal. For an anisotropic
// BSDF its tangent is the surface's u direction made orthogonal to the normal, as
// Mitsuba's (a mesh without uvs: the tangent of the basis around its geometric normal);
// an isotropic BSDF does not depend on the tangent, and takes the cheaper basis.
Frame shadingFrame(const SurfaceHit& hit);

// The BSDF query at a hit in its shading frame: its uv, and the normal before a bump or
// normal map in that frame.
inline BSDFContext surfaceContext(const SurfaceHit& hit, const Frame& frame, TransportMode mode,
                                  unsigned lobes = kAllLobes) {
  return {mode, lobes, hit.uv, frame.toLocal(hit.nsBase)};
}

}  // namespace haze
