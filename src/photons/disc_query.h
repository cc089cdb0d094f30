// The beam radiance estimate's query (Jarosz, Zwicker & Jensen 2008): every photon
// sphere a ray segment passes through, with the photon's distance from the ray and its
// projection on the ray. (Named for the photon discs the estimate gathers: in haze a
// "beam" is a photon beam, a photon's flight segment; Jarosz et al. 2011.)
#pragma once
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/vec.h"

namespace haze {

struct DiscHit {
  uint32_t index;  // the photon's position in the structure's order (DiscQuery::order)
  float t;         // the photon's projection on the ray: dot(c - o, d)
  float d2;        // its squared distance from the ray's line: |c - o - t d|^2
  float r2;        // its radius squared
};

// A set of spheres (photon position, radius) queried by ray segments. query() returns
// every sphere with d2 < r^2 whose projection t lies in [tMin, tMax), in no particular
// order, in `out` (cleared first); ray.d must be unit length.
//
// A structure may keep the photons in an order of its own (the BVH: leaf order). Hits
// name a photon by its position in that order, order()[position] being its index in the
// arrays build() was given, so that whoever keeps more of each photon (the beam radiance
// estimate: power and direction) stores it in the same order (inQueryOrder) and reads
// it without an indirection: the photons of a leaf are then neighbours in memory too.
// order() may be longer than the photons (padding positions, which no hit names).
class DiscQuery {
 public:
  virtual ~DiscQuery() = default;
  virtual void build(const std::vector<Vec3>& centers, const std::vector<float>& radii) = 0;
  virtual void query(const Ray& ray, float tMin, float tMax, std::vector<DiscHit>& out) const = 0;
  virtual std::span<const uint32_t> order() const = 0;
  virtual size_t bytes() const = 0;  // memory of the structure beside the photons
  virtual std::string name() const = 0;
};

// Embree 3 ray-facing discs (RTC_GEOMETRY_TYPE_DISC_POINT, per-point radius) with an
// intersection filter that records every hit and rejects it, so the traversal goes on.
std::unique_ptr<DiscQuery> makeEmbreeDiscQuery();
// haze's own bounding-volume hierarchy over the spheres.
std::unique_ptr<DiscQuery> makeBvhDiscQuery();

// values (one per photon, in the order build() was given them) in q's order.
template <class T>
std::vector<T> inQueryOrder(const DiscQuery& q, const std::vector<T>& values) {
  const std::span<const uint32_t> order = q.order();
  std::vector<T> out(order.size());
  for (size_t i = 0; i < order.size(); ++i) out[i] = values[order[i]];
  return out;
}

}  // namespace haze
