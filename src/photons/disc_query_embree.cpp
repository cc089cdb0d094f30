// The beam query on Embree 3's ray-facing discs: a disc point of radius r centred at c
// facing the ray is hit at t = dot(c - o, d) exactly when the ray passes within r of c,
// which is the beam radiance estimate's test (DESIGN.md, checked on Debian's Embree
// 3.13). An intersection filter records each hit and rejects it, so the traversal
// reports every disc along the segment.
//
// Embree 3.13 misses the disc of a sphere that contains the ray's origin (seen in
// tests/disc_query_test.cpp: a ray starting inside a photon's sphere never reports it,
// which biased the estimate low by the photons near each segment's start). So the
// Embree ray starts a largest radius before the segment; discs whose sphere holds that
// origin project before the segment and are not wanted anyway.
#include <embree3/rtcore.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "photons/disc_query.h"

namespace haze {
namespace {

struct QueryContext {
  RTCIntersectContext ctx;  // first, so Embree's context pointer is ours
  const float* spheres;     // x, y, z, r per photon
  Vec3 o, d;
  float tMin, tMax;
  std::vector<DiscHit>* out;
};

void recordHit(const RTCFilterFunctionNArguments* args) {
  auto* c = reinterpret_cast<QueryContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    args->valid[i] = 0;  // reject: keep traversing
    unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    const float* s = c->spheres + 4 * size_t(prim);
    Vec3 oc = Vec3(s[0], s[1], s[2]) - c->o;
    float t = dot(oc, c->d);
    float d2 = lengthSquared(oc - c->d * t);
    float r2 = s[3] * s[3];
    if (t >= c->tMin && t < c->tMax && d2 < r2) c->out->push_back({prim, t, d2, r2});
  }
}

class EmbreeDiscQuery final : public DiscQuery {
 public:
  ~EmbreeDiscQuery() override { release(); }

  void build(const std::vector<Vec3>& centers, const std::vector<float>& radii) override {
    release();
    count_ = centers.size();
    if (count_ == 0) return;
    device_ = rtcNewDevice(nullptr);
    if (!device_) throw std::runtime_error("could not create the Embree device");
    scene_ = rtcNewScene(device_);
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_DISC_POINT);
    auto* v = static_cast<float*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 16, count_));
    maxRadius_ = 0;
    for (size_t i = 0; i < count_; ++i) {
      maxRadius_ = std::max(maxRadius_, radii[i]);
      v[4 * i] = centers[i].x;
      v[4 * i + 1] = centers[i].y;
      v[4 * i + 2] = centers[i].z;
      v[4 * i + 3] = radii[i];
    }
    spheres_ = v;
    order_.resize(count_);
    for (size_t i = 0; i < count_; ++i) order_[i] = uint32_t(i);
    rtcSetGeometryIntersectFilterFunction(g, recordHit);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene_);
  }

  void query(const Ray& ray, float tMin, float tMax, std::vector<DiscHit>& out) const override {
    out.clear();
    if (!scene_) return;
    QueryContext c;
    rtcInitIntersectContext(&c.ctx);
    c.spheres = spheres_;
    c.o = ray.o;
    c.d = ray.d;
    c.tMin = tMin;
    c.tMax = tMax;
    c.out = &out;
    RTCRayHit rh;
    const float back = maxRadius_ * 1.001f + 1e-6f;
    const Vec3 start = ray.o - ray.d * back;
    rh.ray.org_x = start.x;
    rh.ray.org_y = start.y;
    rh.ray.org_z = start.z;
    rh.ray.dir_x = ray.d.x;
    rh.ray.dir_y = ray.d.y;
    rh.ray.dir_z = ray.d.z;
    rh.ray.tnear = std::max(0.0f, tMin + back - maxRadius_ * 0.001f);
    rh.ray.tfar = tMax < kInfinity ? tMax + back * 1.001f : std::numeric_limits<float>::infinity();
    rh.ray.mask = ~0u;
    rh.ray.flags = 0;
    rh.ray.time = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &c.ctx, &rh);
  }

  // Hits name the photons by their index (Embree's primitive IDs).
  std::span<const uint32_t> order() const override { return order_; }

  // Embree does not report its BVH's size; the vertex buffer is 16 bytes per photon and
  // its BVH over points is of the same order.
  size_t bytes() const override { return count_ * 16; }
  std::string name() const override { return "embree"; }

 private:
  void release() {
    if (scene_) rtcReleaseScene(scene_);
    if (device_) rtcReleaseDevice(device_);
    scene_ = nullptr;
    device_ = nullptr;
    spheres_ = nullptr;
    order_ = {};
  }
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  const float* spheres_ = nullptr;
  size_t count_ = 0;
  std::vector<uint32_t> order_;
  float maxRadius_ = 0;
};

}  // namespace

std::unique_ptr<DiscQuery> makeEmbreeDiscQuery() { return std::make_unique<EmbreeDiscQuery>(); }

}  // namespace haze
