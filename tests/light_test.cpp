// Statistical and physical tests of the emitters (scene/light.h): the directions that
// sampleLi produces against pdfLi (chi-square), the normalisation of pdfLi, solid
// angles and irradiance; the rays that sampleEmission produces (origins, directions,
// weights) against their densities, and the emitted flux against power().
#include "scene/light.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "chi2.h"
#include "core/rng.h"
#include "core/sampling.h"
#include "core/transform.h"
#include "geometry/mesh.h"
#include "geometry/shape.h"

namespace haze {
namespace {

constexpr int kSamples = 1000000;

// --- double-precision geometry, independent of the code under test ---

struct D3 {
  double x = 0, y = 0, z = 0;
  D3() = default;
  D3(double x_, double y_, double z_) : x(x_), y(y_), z(z_) {}
  explicit D3(const Vec3& v) : x(v.x), y(v.y), z(v.z) {}
  D3 operator+(const D3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  D3 operator-(const D3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  D3 operator*(double s) const { return {x * s, y * s, z * s}; }
  Vec3 f() const { return Vec3(float(x), float(y), float(z)); }
};
double dot(const D3& a, const D3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 cross(const D3& a, const D3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double length(const D3& a) { return std::sqrt(dot(a, a)); }
D3 normalize(const D3& a) { return a * (1.0 / length(a)); }

struct Hit {
  double t;
  D3 p, n;
};

// Nearest hit of the ray o + t d (t > 0) with a triangle mesh (Moller-Trumbore); the
// normal is the geometric one, cross(b - a, c - a), as Shape uses.
std::optional<Hit> intersectMesh(const TriangleMesh& m, const D3& o, const D3& d) {
  std::optional<Hit> best;
  for (size_t i = 0; i < m.triangleCount(); ++i) {
    D3 a(m.positions[m.indices[3 * i]]), b(m.positions[m.indices[3 * i + 1]]),
        c(m.positions[m.indices[3 * i + 2]]);
    D3 e1 = b - a, e2 = c - a, p = cross(d, e2);
    double det = dot(e1, p);
    if (std::abs(det) < 1e-14) continue;
    D3 s = o - a;
    double u = dot(s, p) / det;
    if (u < 0 || u > 1) continue;
    D3 q = cross(s, e1);
    double v = dot(d, q) / det;
    if (v < 0 || u + v > 1) continue;
    double t = dot(e2, q) / det;
    if (t <= 1e-9 || (best && t >= best->t)) continue;
    best = Hit{t, o + d * t, normalize(cross(e1, e2))};
  }
  return best;
}

std::optional<Hit> intersectSphere(const D3& center, double r, const D3& o, const D3& d) {
  D3 oc = o - center;
  double b = dot(oc, d), c = dot(oc, oc) - r * r, disc = b * b - c;
  if (disc < 0) return std::nullopt;
  double s = std::sqrt(disc), t = -b - s;
  if (t <= 1e-9) t = -b + s;
  if (t <= 1e-9) return std::nullopt;
  D3 p = o + d * t;
  return Hit{t, p, (p - center) * (1.0 / r)};
}

// Normal of the mesh triangle that p lies on (the nearest plane within tol), if any.
std::optional<D3> meshNormalAt(const TriangleMesh& m, const D3& p, double tol = 1e-4) {
  std::optional<D3> best;
  double bestDist = tol;
  for (size_t i = 0; i < m.triangleCount(); ++i) {
    D3 a(m.positions[m.indices[3 * i]]), b(m.positions[m.indices[3 * i + 1]]),
        c(m.positions[m.indices[3 * i + 2]]);
    D3 n = cross(b - a, c - a);
    double area2 = length(n);
    n = n * (1.0 / area2);
    double dist = std::abs(dot(p - a, n));
    if (dist > bestDist) continue;
    // Barycentrics from the sub-triangle areas (signed along n).
    double u = dot(cross(c - b, p - b), n) / area2, v = dot(cross(a - c, p - c), n) / area2;
    double w = 1.0 - u - v, e = tol / std::sqrt(area2);
    if (u >= -e && v >= -e && w >= -e) {
      best = n;
      bestDist = dist;
    }
  }
  return best;
}

// Solid angle of the triangle (a, b, c) seen from the origin (Van Oosterom & Strackee).
double triangleSolidAngle(const D3& a, const D3& b, const D3& c) {
  double la = length(a), lb = length(b), lc = length(c);
  double num = std::abs(dot(a, cross(b, c)));
  double den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
  double w = 2.0 * std::atan2(num, den);
  return w < 0 ? w + 2.0 * M_PI : w;
}

// Solid angle and area of the mesh's triangles that face ref.
struct Visible {
  double solidAngle = 0, area = 0;
};
Visible visibleFromPoint(const TriangleMesh& m, const D3& ref) {
  Visible v;
  for (size_t i = 0; i < m.triangleCount(); ++i) {
    D3 a(m.positions[m.indices[3 * i]]), b(m.positions[m.indices[3 * i + 1]]),
        c(m.positions[m.indices[3 * i + 2]]);
    D3 n = cross(b - a, c - a);
    if (dot(n, ref - a) <= 0) continue;
    v.area += 0.5 * length(n);
    v.solidAngle += triangleSolidAngle(a - ref, b - ref, c - ref);
  }
  return v;
}

// Irradiance at ref (normal nRef) from a Lambertian polygon of radiance L, by Lambert's
// formula: E = L / 2 sum_i theta_i (nRef . unit(v_i x v_{i+1})).
double polygonIrradiance(const std::vector<D3>& poly, const D3& ref, const D3& nRef, double L) {
  double sum = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    D3 a = normalize(poly[i] - ref), b = normalize(poly[(i + 1) % poly.size()] - ref);
    D3 g = cross(a, b);
    double theta = std::atan2(length(g), dot(a, b));
    sum += theta * dot(nRef, normalize(g));
  }
  return 0.5 * L * std::abs(sum);
}

// Smallest cos(angle) between axis and the direction from ref to any of the points.
double coneCos(const std::vector<D3>& pts, const D3& ref, const D3& axis) {
  double c = 1;
  for (const D3& p : pts) c = std::min(c, dot(normalize(p - ref), axis));
  return c;
}

// --- area lights: sampleLi against pdfLi ---

struct AreaLightCase {
  std::string name;
  const AreaLight* light;
  std::function<std::optional<Hit>(const D3&, const D3&)> intersect;
  std::function<std::optional<D3>(const D3&)> normalAt;  // of a point on the shape
  D3 ref;
  Frame frame;  // about the direction toward the shape
  std::vector<double> tEdges;
  chi2::CosWarp warp;
  double visibleFraction;  // of the area: integral of pdfLi over the sphere
  double solidAngle;       // subtended by the visible part
};

void testSampleLi(const AreaLightCase& c, uint64_t seed) {
  SCOPED_TRACE(c.name);
  Rng rng(seed);
  chi2::SphereTest t(c.frame, c.tEdges, 24, c.warp);
  chi2::MeanEstimate inverse;  // 1/pdf, 0 for void samples: estimates the solid angle
  int valid = 0, badPdf = 0, badPoint = 0, badLi = 0, grazing = 0;
  const Color L(1.0f, 2.0f, 0.5f);
  for (int i = 0; i < kSamples; ++i) {
    LightSample s = c.light->sampleLi(c.ref.f(), rng.next2D(), rng.next1D());
    if (s.pdf == 0) {
      t.addOther();
      inverse.add(0);
      continue;
    }
    ++valid;
    t.add(s.wi);
    inverse.add(1.0 / s.pdf);
    if (!(s.Li == L) || s.delta) ++badLi;
    // The sample lies on the shape, at dist along wi, and pdfLi agrees with its pdf
    // (to 1e-4, or 1e-2 where the float cosine at the light is ill-conditioned).
    Vec3 pL = c.ref.f() + s.wi * s.dist;
    std::optional<D3> nL = c.normalAt(D3(pL));
    if (!nL) {
      ++badPoint;
      continue;
    }
    double cosL = -dot(*nL, normalize(D3(s.wi)));
    if (cosL < 1e-3) {
      ++grazing;
      continue;
    }
    float pdf = c.light->pdfLi(c.ref.f(), s.wi, pL, nL->f());
    if (chi2::relDiff(pdf, s.pdf) > (cosL > 0.01 ? 1e-4 : 1e-2)) ++badPdf;
  }
  EXPECT_EQ(badLi, 0) << "Li is not the emitted radiance";
  EXPECT_EQ(badPoint, 0) << "sampled point is not on the shape at dist";
  EXPECT_EQ(badPdf, 0) << "sampleLi's pdf disagrees with pdfLi";
  EXPECT_LT(grazing, kSamples / 1000);
  // pdfLi of the first surface point along each direction (0 where none is hit).
  auto pdfOf = [&](const D3& w) -> double {
    std::optional<Hit> h = c.intersect(c.ref, w);
    return h ? c.light->pdfLi(c.ref.f(), w.f(), h->p.f(), h->n.f()) : 0.0;
  };
  Frame fr = c.frame;
  D3 s(fr.s), tt(fr.t), n(fr.n);
  t.computeExpectedLocal([&](double cosT, double phi) {
    double sinT = std::sqrt(std::max(0.0, 1.0 - cosT * cosT));
    return pdfOf(normalize(s * (sinT * std::cos(phi)) + tt * (sinT * std::sin(phi)) + n * cosT));
  });
  chi2::expectPassed(t.run(), "area light sampleLi: " + c.name);
  // pdfLi integrates to the fraction of the area that faces ref (the rest gives void
  // samples), and that is the fraction of valid samples.
  EXPECT_NEAR(t.integral(), c.visibleFraction, 1e-3);
  double f = c.visibleFraction;
  EXPECT_NEAR(double(valid) / kSamples, f, 4 * std::sqrt(f * (1 - f) / kSamples) + 1e-6);
  // E[1/pdf] over all samples, void ones counting 0, is the solid angle of the light.
  EXPECT_NEAR(inverse.mean(), c.solidAngle, 4 * inverse.standardError());
}

Transform rectToWorld() {
  // A 1 x 1.6 rectangle at height 2, facing down, turned 30 degrees about z.
  return Transform::translate({0.2f, -0.1f, 2.0f}) * Transform::rotate({0, 0, 1}, 30.0f) *
         Transform::rotate({1, 0, 0}, 180.0f) * Transform::scale({0.5f, 0.8f, 1.0f});
}

Shape makeRectShape() {
  Shape s;
  s.mesh = makeRectangle();
  s.mesh.applyTransform(rectToWorld());
  s.finalize();
  return s;
}

TEST(AreaLight, RectangleSampleLiMatchesPdfLi) {
  Shape shape = makeRectShape();
  AreaLight light(&shape, Color(1.0f, 2.0f, 0.5f));
  EXPECT_NEAR(shape.area(), 0.5 * 0.8 * 4, 1e-5);
  AreaLightCase c;
  c.name = "rectangle";
  c.light = &light;
  c.intersect = [&](const D3& o, const D3& d) { return intersectMesh(shape.mesh, o, d); };
  c.normalAt = [&](const D3& p) { return meshNormalAt(shape.mesh, p); };
  c.ref = D3(0.1, 0.3, 0.0);
  D3 center(rectToWorld().point({0, 0, 0}));
  c.frame = Frame(normalize(center - c.ref).f());
  std::vector<D3> corners;
  for (const Vec3& p : shape.mesh.positions) corners.push_back(D3(p));
  double cosMax = coneCos(corners, c.ref, D3(c.frame.n));
  c.tEdges = chi2::uniformEdges(std::cos(std::acos(cosMax) * 1.02 + 1e-3), 1.0, 16);
  Visible v = visibleFromPoint(shape.mesh, c.ref);
  EXPECT_NEAR(v.area, shape.area(), 1e-5);
  c.visibleFraction = 1.0;
  c.solidAngle = v.solidAngle;
  testSampleLi(c, 81);

  // Irradiance at ref from next-event estimation, against Lambert's polygon formula.
  Rng rng(82);
  D3 nRef = normalize(D3(0.2, -0.1, 1.0));
  chi2::MeanEstimate E;
  for (int i = 0; i < 200000; ++i) {
    LightSample s = light.sampleLi(c.ref.f(), rng.next2D(), rng.next1D());
    E.add(s.pdf > 0 ? s.Li.g * std::max(0.0, dot(D3(s.wi), nRef)) / s.pdf : 0.0);
  }
  EXPECT_NEAR(E.mean(), polygonIrradiance(corners, c.ref, nRef, 2.0), 4 * E.standardError());

  // From behind the light every sample is void, and Le is one-sided.
  for (int i = 0; i < 1000; ++i) {
    LightSample s = light.sampleLi({0.0f, 0.0f, 3.0f}, rng.next2D(), rng.next1D());
    ASSERT_EQ(s.pdf, 0.0f);
  }
  Vec3 n(0, 0, -1);
  EXPECT_TRUE(light.Le(n, Vec3(0, 0.6f, -0.8f)) == Color(1.0f, 2.0f, 0.5f));
  EXPECT_TRUE(light.Le(n, Vec3(0, 0.6f, 0.8f)).isBlack());
  EXPECT_EQ(light.pdfLi(c.ref.f(), Vec3(0, 0, -1), Vec3(0, 0, -2), Vec3(0, 0, -1)), 0.0f);
}

TEST(AreaLight, CubeSampleLiMatchesPdfLi) {
  Shape shape;
  shape.mesh = makeCube();
  Transform toWorld = Transform::translate({0.5f, 0.2f, 3.0f}) *
                      Transform::rotate({1, 1, 0}, 25.0f) * Transform::scale({0.6f, 0.4f, 0.5f});
  shape.mesh.applyTransform(toWorld);
  shape.finalize();
  AreaLight light(&shape, Color(1.0f, 2.0f, 0.5f));
  AreaLightCase c;
  c.name = "cube";
  c.light = &light;
  c.intersect = [&](const D3& o, const D3& d) { return intersectMesh(shape.mesh, o, d); };
  c.normalAt = [&](const D3& p) { return meshNormalAt(shape.mesh, p); };
  c.ref = D3(-0.4, 0.1, 0.2);
  D3 center(toWorld.point({0, 0, 0}));
  c.frame = Frame(normalize(center - c.ref).f());
  std::vector<D3> corners;
  for (const Vec3& p : shape.mesh.positions) corners.push_back(D3(p));
  double cosMax = coneCos(corners, c.ref, D3(c.frame.n));
  c.tEdges = chi2::uniformEdges(std::cos(std::acos(cosMax) * 1.02 + 1e-3), 1.0, 16);
  Visible v = visibleFromPoint(shape.mesh, c.ref);
  c.visibleFraction = v.area / shape.area();
  EXPECT_GT(c.visibleFraction, 0.2);  // sees more than one face
  c.solidAngle = v.solidAngle;
  testSampleLi(c, 83);
}

TEST(AreaLight, SphereSampleLiMatchesPdfLi) {
  // The sphere's axis from ref is +z, so the silhouette is exact in double precision.
  const D3 ref(0.3, -0.2, -1.0), center(0.3, -0.2, 2.0);
  const double r = 0.8, D = length(center - ref);
  Shape shape;
  shape.kind = Shape::Kind::Sphere;
  shape.center = center.f();
  shape.radius = float(r);
  shape.finalize();
  AreaLight light(&shape, Color(1.0f, 2.0f, 0.5f));
  EXPECT_NEAR(shape.area(), 4 * M_PI * r * r, 1e-5);
  AreaLightCase c;
  c.name = "sphere";
  c.light = &light;
  c.intersect = [&](const D3& o, const D3& d) { return intersectSphere(center, r, o, d); };
  c.normalAt = [&](const D3& p) -> std::optional<D3> {
    if (std::abs(length(p - center) - r) > 1e-4) return std::nullopt;
    return normalize(p - center);
  };
  c.ref = ref;
  c.frame = Frame();
  // Bins in t = cos(beta), beta the angle at the centre between ref and the point: the
  // density is uniform in t, where in cos(theta) it has a singularity at the silhouette.
  c.warp.cosOf = [=](double t) {
    double x = D - r * t, y = r * std::sqrt(std::max(0.0, 1.0 - t * t));
    return x / std::sqrt(x * x + y * y);
  };
  c.warp.tOf = [=](double ct) {
    ct = std::clamp(ct, -1.0, 1.0);
    double s = D * ct - std::sqrt(std::max(0.0, r * r - D * D * (1.0 - ct * ct)));
    return std::clamp((D - s * ct) / r, r / D, 1.0);
  };
  c.tEdges = chi2::uniformEdges(r / D, 1.0, 16);
  c.visibleFraction = 0.5 * (1.0 - r / D);
  c.solidAngle = 2.0 * M_PI * (1.0 - std::sqrt(1.0 - r * r / (D * D)));
  testSampleLi(c, 84);
}

// --- area lights: emission ---

TEST(AreaLight, RectangleEmission) {
  Shape shape = makeRectShape();
  const Color L(1.0f, 2.0f, 0.5f);
  AreaLight light(&shape, L);
  Transform toLocal = rectToWorld().inverse();
  Vec3 n = normalize(rectToWorld().normal({0, 0, 1}));
  ASSERT_NEAR(n.z, -1.0f, 1e-5f);
  Rng rng(91);
  chi2::Grid positions(chi2::uniformEdges(-1, 1, 16), chi2::uniformEdges(-1, 1, 16));
  // Over the hemisphere (a direction a rounding error below it counts as on it).
  chi2::SphereTest directions(Frame(n), chi2::uniformEdges(0, 1, 10), 40);
  chi2::MeanEstimate flux[3];
  int badWeight = 0, offShape = 0;
  for (int i = 0; i < kSamples; ++i) {
    EmissionSample e = light.sampleEmission(rng.next2D(), rng.next2D(), rng.next1D());
    Vec3 q = toLocal.point(e.ray.o);
    if (std::abs(q.z) > 1e-5f) ++offShape;
    positions.add(q.x, q.y);
    directions.add(e.ray.d);
    for (int c = 0; c < 3; ++c) {
      flux[c].add(e.weight[c]);
      if (chi2::relDiff(e.weight[c], L[c] * M_PI * shape.area()) > 1e-5) ++badWeight;
    }
  }
  EXPECT_EQ(offShape, 0);
  EXPECT_EQ(badWeight, 0) << "weight is not L pi area";
  positions.computeExpected([](double, double) { return 0.25; });
  chi2::expectPassed(positions.run(), "rectangle emission positions");
  // Lambertian emission: cosine-distributed about the normal.
  directions.computeExpected([&](const Vec3& w) { return std::max(0.0f, dot(w, n)) / M_PI; });
  chi2::expectPassed(directions.run(), "rectangle emission directions");
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(flux[c].mean(), light.power()[c],
                4 * flux[c].standardError() + 1e-5 * light.power()[c]);
    EXPECT_NEAR(light.power()[c], L[c] * M_PI * 1.6, 1e-4);
  }
}

TEST(AreaLight, SphereEmission) {
  Shape shape;
  shape.kind = Shape::Kind::Sphere;
  shape.center = Vec3(1, -2, 0.5f);
  shape.radius = 0.7f;
  shape.finalize();
  AreaLight light(&shape, Color(3.0f));
  Rng rng(92);
  chi2::SphereTest positions;                                         // the point's normal
  chi2::SphereTest local(Frame(), chi2::uniformEdges(0, 1, 10), 40);  // direction about it
  for (int i = 0; i < kSamples; ++i) {
    EmissionSample e = light.sampleEmission(rng.next2D(), rng.next2D(), rng.next1D());
    Vec3 nrm = (e.ray.o - shape.center) / shape.radius;
    ASSERT_NEAR(length(nrm), 1.0f, 1e-5f);
    positions.add(nrm);
    local.add(Frame(normalize(nrm)).toLocal(e.ray.d));
    ASSERT_NEAR(e.weight.r, 3.0 * M_PI * shape.area(), 1e-3);
  }
  positions.computeExpected([](const Vec3&) { return 1.0 / (4.0 * M_PI); });
  chi2::expectPassed(positions.run(), "sphere emission positions");
  local.computeExpected([](const Vec3& w) { return std::max(0.0f, w.z) / M_PI; });
  chi2::expectPassed(local.run(), "sphere emission directions (about the normal)");
  EXPECT_NEAR(light.power().r, 3.0 * M_PI * 4 * M_PI * 0.49, 1e-3);
}

// --- spot light ---

TEST(SpotLight, FalloffIsLinearInAngle) {
  SpotLight spot(Transform(), Color(1.0f), 30.0f, 20.0f);
  auto fall = [&](double deg) { return spot.falloff(float(std::cos(deg * M_PI / 180.0))); };
  EXPECT_EQ(fall(0), 1.0f);
  EXPECT_EQ(fall(10), 1.0f);
  EXPECT_EQ(fall(19.9), 1.0f);
  EXPECT_NEAR(fall(22), 0.8, 1e-4);
  EXPECT_NEAR(fall(25), 0.5, 1e-4);
  EXPECT_NEAR(fall(29), 0.1, 1e-4);
  EXPECT_EQ(fall(30.1), 0.0f);
  EXPECT_EQ(fall(90), 0.0f);
  EXPECT_EQ(fall(180), 0.0f);
  EXPECT_NEAR(spot.cosCutoff(), std::cos(M_PI / 6), 1e-6);
}

TEST(SpotLight, EmissionMatchesConeAndPower) {
  const Color I(1.0f, 2.0f, 0.5f);
  const float cutoffDeg = 30, beamDeg = 20;
  Transform toWorld = Transform::translate({1, 2, 3}) * Transform::rotate({1, 1, 0}, 40.0f);
  SpotLight spot(toWorld, I, cutoffDeg, beamDeg);
  Vec3 p = toWorld.point({0, 0, 0}), axis = normalize(toWorld.vector({0, 0, 1}));
  double cosCut = spot.cosCutoff();
  // Closed form: 2 pi I [1 - (sin c - sin b) / (c - b)] for the linear falloff.
  double c = cutoffDeg * M_PI / 180, b = beamDeg * M_PI / 180;
  double closed = 2 * M_PI * (1 - (std::sin(c) - std::sin(b)) / (c - b));
  for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(spot.power()[ch], I[ch] * closed, 1e-4 * closed);

  Rng rng(101);
  chi2::SphereTest t(Frame(axis), chi2::uniformEdges(cosCut, 1.0, 12), 30);
  chi2::MeanEstimate flux[3];
  int badOrigin = 0;
  for (int i = 0; i < kSamples; ++i) {
    EmissionSample e = spot.sampleEmission(rng.next2D(), rng.next2D(), rng.next1D());
    if (length(e.ray.o - p) > 1e-5f) ++badOrigin;
    t.add(e.ray.d);
    for (int ch = 0; ch < 3; ++ch) flux[ch].add(e.weight[ch]);
  }
  EXPECT_EQ(badOrigin, 0);
  double pdf = 1.0 / (2 * M_PI * (1 - cosCut));
  t.computeExpectedLocal([&](double cosT, double) { return cosT >= cosCut ? pdf : 0.0; });
  chi2::expectPassed(t.run(), "spot emission directions");
  for (int ch = 0; ch < 3; ++ch)
    EXPECT_NEAR(flux[ch].mean(), spot.power()[ch], 4 * flux[ch].standardError());

  // sampleLi: intensity times falloff over distance squared, toward the light.
  for (double deg : {0.0, 15.0, 25.0, 35.0}) {
    Frame f(axis);
    double th = deg * M_PI / 180;
    Vec3 dir = f.toWorld(Vec3(float(std::sin(th)), 0.0f, float(std::cos(th))));
    Vec3 ref = p + dir * 2.5f;
    LightSample s = spot.sampleLi(ref, rng.next2D(), rng.next1D());
    EXPECT_TRUE(s.delta);
    EXPECT_NEAR(s.dist, 2.5, 1e-5);
    EXPECT_LT(length(s.wi + dir), 1e-5f);
    double expected = I.g * spot.falloff(float(std::cos(th))) / (2.5 * 2.5);
    EXPECT_NEAR(s.Li.g, expected, 1e-5);
  }
}

// --- point light ---

TEST(PointLight, EmissionIsUniformAndCarriesThePower) {
  const Color I(2.0f, 1.0f, 0.5f);
  const Vec3 p(0.5f, -1, 2);
  PointLight light(p, I);
  Rng rng(111);
  chi2::SphereTest t;
  chi2::MeanEstimate flux;
  for (int i = 0; i < kSamples; ++i) {
    EmissionSample e = light.sampleEmission(rng.next2D(), rng.next2D(), rng.next1D());
    ASSERT_TRUE(e.ray.o == p);
    t.add(e.ray.d);
    flux.add(e.weight.r);
  }
  t.computeExpected([](const Vec3&) { return 1.0 / (4.0 * M_PI); });
  chi2::expectPassed(t.run(), "point emission directions");
  // N photons carry the power between them.
  EXPECT_NEAR(flux.mean() * kSamples, light.power().r * kSamples,
              1e-4 * light.power().r * kSamples);
  EXPECT_NEAR(light.power().r, 4 * M_PI * 2.0, 1e-5);
  Vec3 ref(1.5f, 1, 2);
  LightSample s = light.sampleLi(ref, {0.3f, 0.4f}, 0.5f);
  EXPECT_TRUE(s.delta);
  EXPECT_NEAR(s.dist, std::sqrt(5.0), 1e-5);
  EXPECT_NEAR(s.Li.r, 2.0 / 5.0, 1e-6);
  EXPECT_LT(length(s.wi - normalize(p - ref)), 1e-6f);
}

// --- infinite lights ---

Bounds3 testBounds() {
  Bounds3 b;
  b.expand(Vec3(-1, -2, 0));
  b.expand(Vec3(3, 1, 2));
  return b;
}

// Fraction of rays that hit a sphere (inside the scene bounds), in double precision.
bool hitsSphere(const Ray& ray, const D3& c, double rho) {
  return intersectSphere(c, rho, D3(ray.o), normalize(D3(ray.d))).has_value();
}

TEST(ConstantEnvironment, SampleLiIsUniform) {
  ConstantEnvironment env(Color(0.5f, 1.0f, 2.0f));
  env.preprocess(testBounds());
  Rng rng(121);
  chi2::SphereTest t;
  Vec3 ref(0.2f, 0.1f, 0.3f);
  for (int i = 0; i < kSamples; ++i) {
    LightSample s = env.sampleLi(ref, rng.next2D(), rng.next1D());
    ASSERT_NEAR(s.pdf, 1.0 / (4 * M_PI), 1e-7);
    ASSERT_NEAR(env.pdfLi(ref, s.wi, Vec3(), Vec3()), s.pdf, 1e-7);
    ASSERT_TRUE(s.Li == Color(0.5f, 1.0f, 2.0f));
    ASSERT_FALSE(s.delta);
    ASSERT_GE(s.dist, 1e20f);
    t.add(s.wi);
  }
  t.computeExpected([&](const Vec3& w) { return env.pdfLi(ref, w, Vec3(), Vec3()); });
  chi2::expectPassed(t.run(), "environment sampleLi");
  EXPECT_NEAR(t.integral(), 1.0, 1e-5);
}

TEST(ConstantEnvironment, EmissionCoversTheSceneWithThePower) {
  const Color L(0.5f, 1.0f, 2.0f);
  ConstantEnvironment env(L);
  Bounds3 b = testBounds();
  env.preprocess(b);
  D3 center(b.center());
  double R = b.boundingRadius();
  Rng rng(122);
  chi2::SphereTest t;
  chi2::MeanEstimate flux, hit;
  const D3 probe(0.5, -0.5, 1.2);
  const double rho = 0.4;
  double radius = 0;
  int badOrigin = 0;
  for (int i = 0; i < kSamples; ++i) {
    EmissionSample e = env.sampleEmission(rng.next2D(), rng.next2D(), rng.next1D());
    t.add(e.ray.d);
    flux.add(e.weight.g);
    // Origins on a disk of the bounding sphere's radius, behind the scene, facing it.
    D3 o(e.ray.o), d = normalize(D3(e.ray.d));
    double along = dot(o - center, d);
    D3 lateral = (o - center) - d * along;
    if (i == 0) radius = -along;
    if (std::abs(along + radius) > 1e-4 * radius || length(lateral) > radius * (1 + 1e-5))
      ++badOrigin;
    hit.add(hitsSphere(e.ray, probe, rho) ? 1.0 : 0.0);
  }
  EXPECT_EQ(badOrigin, 0);
  EXPECT_GE(radius, R);
  t.computeExpected([](const Vec3&) { return 1.0 / (4 * M_PI); });
  chi2::expectPassed(t.run(), "environment emission directions");
  EXPECT_NEAR(flux.mean(), env.power().g, 1e-5 * env.power().g);
  EXPECT_NEAR(env.power().g, L.g * 4 * M_PI * M_PI * radius * radius, 1e-4 * env.power().g);
  // Flux into a sphere in uniform radiance L is pi L times its area.
  double expected = M_PI * L.g * 4 * M_PI * rho * rho;
  EXPECT_NEAR(hit.mean() * env.power().g, expected, 4 * hit.standardError() * env.power().g);
}

TEST(DirectionalLight, EmissionIsAParallelBeamOverTheScene) {
  const Vec3 dir = normalize(Vec3(1, -1, -2));
  const Color E(2.0f, 1.0f, 3.0f);
  DirectionalLight light(dir, E);
  Bounds3 b = testBounds();
  light.preprocess(b);
  D3 center(b.center()), d(dir);
  Frame f(dir);
  Rng rng(131);
  chi2::Grid disk(chi2::uniformEdges(-1, 1, 16), chi2::uniformEdges(-1, 1, 16));
  chi2::MeanEstimate hit;
  const D3 probe(2.0, -1.0, 0.5);
  const double rho = 0.5;
  double radius = 0;
  int bad = 0;
  for (int i = 0; i < kSamples; ++i) {
    EmissionSample e = light.sampleEmission(rng.next2D(), rng.next2D(), rng.next1D());
    if (length(e.ray.d - dir) > 1e-6f) ++bad;
    D3 o(e.ray.o);
    double along = dot(o - center, d);
    if (i == 0) radius = -along;
    if (std::abs(along + radius) > 1e-4 * radius) ++bad;
    D3 lateral = (o - center) - d * along;
    disk.add(dot(lateral, D3(f.s)) / radius, dot(lateral, D3(f.t)) / radius);
    if (chi2::relDiff(e.weight.b, E.b * M_PI * radius * radius) > 1e-5) ++bad;
    hit.add(hitsSphere(e.ray, probe, rho) ? 1.0 : 0.0);
  }
  EXPECT_EQ(bad, 0) << "direction, origin plane or weight wrong";
  // The disk covers the bounds: every corner projects into it.
  EXPECT_GE(radius, b.boundingRadius());
  for (int k = 0; k < 8; ++k) {
    D3 corner(k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z);
    D3 rel = corner - center;
    EXPECT_LE(length(rel - d * dot(rel, d)), radius);
  }
  disk.computeExpected([](double x, double y) { return x * x + y * y <= 1 ? 1 / M_PI : 0.0; });
  chi2::expectPassed(disk.run(), "directional emission origins");
  EXPECT_NEAR(light.power().b, E.b * M_PI * radius * radius, 1e-4 * light.power().b);
  // Flux through a sphere in a parallel beam of irradiance E is E times its cross-section.
  double expected = E.g * M_PI * rho * rho;
  EXPECT_NEAR(hit.mean() * light.power().g, expected, 4 * hit.standardError() * light.power().g);
  LightSample s = light.sampleLi(Vec3(0.1f), {0.5f, 0.5f}, 0.5f);
  EXPECT_TRUE(s.delta);
  EXPECT_LT(length(s.wi + dir), 1e-6f);
  EXPECT_TRUE(s.Li == E);
}

}  // namespace
}  // namespace haze
