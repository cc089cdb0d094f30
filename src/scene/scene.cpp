#include "scene/scene.h"

#include <cmath>

#include "geometry/coplanar.h"

namespace haze {

void Scene::finalize() {
  bounds = Bounds3();
  for (auto& s : shapes) {
    s.finalize();
    if (s.kind == Shape::Kind::Sphere) {
      bounds.expand(s.center - Vec3(s.radius));
      bounds.expand(s.center + Vec3(s.radius));
    } else {
      for (const auto& p : s.mesh.positions) bounds.expand(p);
    }
  }
  for (auto& l : lights) l->preprocess(bounds);
  const float eps = coplanarEpsilon(bounds);
  for (auto& b : shapes) b.touchesSurface = !surfacesTouching(b, shapes, eps).empty();
  accel.build(shapes);
}

Frame shadingFrame(const SurfaceHit& hit) {
  const BSDF* bsdf = hit.shape->bsdf;
  return bsdf && bsdf->anisotropic() ? tangentFrame(hit, hit.ns) : Frame(hit.ns);
}

void Scene::surfaceAtNullBoundary(const Ray& ray, SurfaceHit& hit) const {
  // Twice the distance a spawned ray starts off the surface, on both sides of the hit.
  const float e = 2.0f * rayEpsilon(hit.p);
  SurfaceHit s;
  if (!accel.intersect(Ray{hit.p - ray.d * e, ray.d, 2.0f * e}, s, true)) return;
  s.t = hit.t + (s.t - e);
  if (!(s.t > 0) || s.t > ray.tMax) return;  // not behind the ray's origin, nor past its end
  hit = s;
}

const Medium* Scene::mediumAfter(const SurfaceHit& hit, const Vec3& d, const Medium* current) {
  if (!hit.shape->isMediumTransition()) return current;
  return dot(d, hit.ng) > 0 ? hit.shape->exterior : hit.shape->interior;
}

Color Scene::transmittance(Vec3 p, const Vec3& d, float dist, const Medium* m, Rng& rng,
                           Color* passPdf, float skip, float tail,
                           const Crossings& crossings) const {
  Color tr(1.0f);
  float remaining = dist;
  for (int n = 0; n < 256; ++n) {  // n: the surfaces crossed so far
    Ray ray{p, d, remaining};
    SurfaceHit hit;
    bool found = intersect(ray, hit);
    // The medium's part of this leg: from the surface it started at (skip before p) to
    // the next one, or to the light (tail past the ray's end).
    float seg = (found ? hit.t : remaining) + skip + (found || remaining == kInfinity ? 0 : tail);
    if (m) {
      Color t = m->transmittance(Ray{p - d * skip, d, seg}, seg, rng);
      tr *= t;
      if (passPdf) *passPdf *= t;
    }
    if (!found) return tr;
    if (crossings.max >= 0 && n >= crossings.max) return Color(0.0f);
    if (const BSDF* bsdf = hit.shape->bsdf) {
      if (!crossings.passThrough) return Color(0.0f);
      const Frame frame = shadingFrame(hit);
      tr *=
          bsdf->passThrough(frame.toLocal(-d), surfaceContext(hit, frame, TransportMode::Radiance));
    }
    if (tr.isBlack()) return tr;
    m = mediumAfter(hit, d, m);
    skip = rayEpsilon(hit.p);  // the next leg starts this far past the boundary
    p = hit.p + d * skip;
    if (remaining < kInfinity) remaining -= hit.t + skip;
    if (remaining <= 0) return tr;
  }
  return tr;
}

}  // namespace haze
