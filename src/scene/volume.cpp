#include "scene/volume.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace haze {

MajorantCells::MajorantCells(const Bounds3& b, int rx, int ry, int rz)
    : box(b), res{rx, ry, rz}, values(size_t(rx) * size_t(ry) * size_t(rz), 0.0f) {}

void MajorantCells::raise(const Bounds3& wb, float m) {
  const Vec3 ext = box.hi - box.lo;
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    float f0 = ext[a] > 0 ? (wb.lo[a] - box.lo[a]) / ext[a] * float(res[a]) : 0.0f;
    float f1 = ext[a] > 0 ? (wb.hi[a] - box.lo[a]) / ext[a] * float(res[a]) : 0.0f;
    // A little slack against rounding at cell faces.
    lo[a] = std::clamp(int(std::floor(f0 - 1e-3f)), 0, res[a] - 1);
    hi[a] = std::clamp(int(std::floor(f1 + 1e-3f)), 0, res[a] - 1);
  }
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) {
        float& o = values[(size_t(k) * size_t(res[1]) + size_t(j)) * size_t(res[0]) + size_t(i)];
        o = std::max(o, m);
      }
}

Bounds3 ConstVolume::bounds() const {
  Bounds3 b;
  b.expand(Vec3(-kInfinity));
  b.expand(Vec3(kInfinity));
  return b;
}

std::string ConstVolume::describe() const {
  return fmt::format("constvolume ({}, {}, {})", v_.r, v_.g, v_.b);
}

GridVolume::GridVolume(GridData data, const Transform& toWorld, std::string source)
    : d_(std::move(data)),
      toWorld_(toWorld),
      worldToLocal_(toWorld.inverse()),
      source_(std::move(source)) {
  for (float v : d_.values) max_ = std::max(max_, v);
  for (int i = 0; i < 8; ++i) {
    Vec3 c((i & 1) ? d_.box.hi.x : d_.box.lo.x, (i & 2) ? d_.box.hi.y : d_.box.lo.y,
           (i & 4) ? d_.box.hi.z : d_.box.lo.z);
    worldBounds_.expand(toWorld.point(c));
  }
}

bool GridVolume::gridCoords(const Vec3& p, float& x, float& y, float& z) const {
  Vec3 q = worldToLocal_.point(p);
  const Vec3 &lo = d_.box.lo, &hi = d_.box.hi;
  if (!(q.x >= lo.x && q.y >= lo.y && q.z >= lo.z && q.x <= hi.x && q.y <= hi.y && q.z <= hi.z))
    return false;
  auto coord = [](float v, float a, float b, int n) {
    return n > 1 && b > a ? (v - a) / (b - a) * float(n - 1) : 0.0f;
  };
  x = coord(q.x, lo.x, hi.x, d_.nx);
  y = coord(q.y, lo.y, hi.y, d_.ny);
  z = coord(q.z, lo.z, hi.z, d_.nz);
  return true;
}

namespace {
// Trilinear weights and the 8 corner indices of grid point (x, y, z).
struct Corners {
  size_t idx[8];
  float w[8];
};
Corners corners(const GridData& d, float x, float y, float z) {
  auto split = [](float v, int n, int& i0, int& i1, float& f) {
    i0 = std::min(int(v), std::max(n - 2, 0));
    i1 = std::min(i0 + 1, n - 1);
    f = v - float(i0);
  };
  int x0, x1, y0, y1, z0, z1;
  float fx, fy, fz;
  split(x, d.nx, x0, x1, fx);
  split(y, d.ny, y0, y1, fy);
  split(z, d.nz, z0, z1, fz);
  Corners c;
  for (int i = 0; i < 8; ++i) {
    int xi = (i & 1) ? x1 : x0, yi = (i & 2) ? y1 : y0, zi = (i & 4) ? z1 : z0;
    c.idx[i] = (size_t(zi) * size_t(d.ny) + size_t(yi)) * size_t(d.nx) + size_t(xi);
    c.w[i] = ((i & 1) ? fx : 1 - fx) * ((i & 2) ? fy : 1 - fy) * ((i & 4) ? fz : 1 - fz);
  }
  return c;
}
}  // namespace

float GridVolume::lookupFloat(const Vec3& p) const {
  float x, y, z;
  if (!gridCoords(p, x, y, z)) return 0.0f;
  Corners c = corners(d_, x, y, z);
  float v = 0;
  for (int i = 0; i < 8; ++i) v += c.w[i] * d_.values[c.idx[i] * size_t(d_.channels)];
  return v;
}

Color GridVolume::lookupColor(const Vec3& p) const {
  float x, y, z;
  if (!gridCoords(p, x, y, z)) return Color(0.0f);
  Corners c = corners(d_, x, y, z);
  Color v(0.0f);
  for (int i = 0; i < 8; ++i) {
    const float* px = &d_.values[c.idx[i] * size_t(d_.channels)];
    v += (d_.channels >= 3 ? Color(px[0], px[1], px[2]) : Color(px[0])) * c.w[i];
  }
  return v;
}

std::pair<float, float> GridVolume::valueRange() const {
  if (d_.values.empty()) return {0.0f, 0.0f};
  auto [lo, hi] = std::minmax_element(d_.values.begin(), d_.values.end());
  return {*lo, *hi};
}

std::vector<float> GridVolume::cellMaxima(const Bounds3& box, int rx, int ry, int rz) const {
  // Each grid cell's trilinear values are bounded by its 8 corner values; the cell's
  // world box (its transformed corners) overlaps some majorant cells, each of which
  // takes that bound. Conservative for any toWorld.
  MajorantCells cells(box, rx, ry, rz);
  const int n[3] = {d_.nx, d_.ny, d_.nz};
  Vec3 step;
  for (int a = 0; a < 3; ++a)
    step[a] = n[a] > 1 ? (d_.box.hi[a] - d_.box.lo[a]) / float(n[a] - 1) : 0.0f;
  auto value = [&](int x, int y, int z) {
    const float* v =
        &d_.values[((size_t(z) * size_t(d_.ny) + size_t(y)) * size_t(d_.nx) + size_t(x)) *
                   size_t(d_.channels)];
    return *std::max_element(v, v + d_.channels);
  };
  for (int z = 0; z < std::max(d_.nz - 1, 1); ++z)
    for (int y = 0; y < std::max(d_.ny - 1, 1); ++y)
      for (int x = 0; x < std::max(d_.nx - 1, 1); ++x) {
        int x1 = std::min(x + 1, d_.nx - 1), y1 = std::min(y + 1, d_.ny - 1),
            z1 = std::min(z + 1, d_.nz - 1);
        float m = 0;
        Bounds3 wb;
        for (int i = 0; i < 8; ++i) {
          int xi = (i & 1) ? x1 : x, yi = (i & 2) ? y1 : y, zi = (i & 4) ? z1 : z;
          m = std::max(m, value(xi, yi, zi));
          Vec3 local = d_.box.lo + Vec3(float(xi) * step.x, float(yi) * step.y, float(zi) * step.z);
          wb.expand(toWorld_.point(local));
        }
        if (m > 0) cells.raise(wb, m);
      }
  return std::move(cells.values);
}

std::string GridVolume::describe() const {
  return fmt::format("gridvolume '{}' {}x{}x{}, {} channel(s), max {}", source_, d_.nx, d_.ny,
                     d_.nz, d_.channels, max_);
}

}  // namespace haze
