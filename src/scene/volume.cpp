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

GridVolume::GridVolume(GridData data, const Transform& toWorld, std::string source,
                       GridLayout layout, GridWrap wrap, bool nearest)
    : d_(std::move(data)),
      layout_(layout),
      wrap_(wrap),
      nearest_(nearest && layout == GridLayout::Cells),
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

bool GridVolume::corners(const Vec3& p, Corners& c) const {
  if (layout_ == GridLayout::Cells) return cellCorners(p, c);
  float x, y, z;
  if (!gridCoords(p, x, y, z)) return false;
  auto split = [](float v, int n, int& i0, int& i1, float& f) {
    i0 = std::min(int(v), std::max(n - 2, 0));
    i1 = std::min(i0 + 1, n - 1);
    f = v - float(i0);
  };
  int x0, x1, y0, y1, z0, z1;
  float fx, fy, fz;
  split(x, d_.nx, x0, x1, fx);
  split(y, d_.ny, y0, y1, fy);
  split(z, d_.nz, z0, z1, fz);
  for (int i = 0; i < 8; ++i) {
    int xi = (i & 1) ? x1 : x0, yi = (i & 2) ? y1 : y0, zi = (i & 4) ? z1 : z0;
    c.idx[i] = (size_t(zi) * size_t(d_.ny) + size_t(yi)) * size_t(d_.nx) + size_t(xi);
    c.w[i] = ((i & 1) ? fx : 1 - fx) * ((i & 2) ? fy : 1 - fy) * ((i & 4) ? fz : 1 - fz);
  }
  return true;
}

int GridVolume::wrapped(long i, int n) const {
  const long m = n;
  switch (wrap_) {
    case GridWrap::Repeat:
      return int(((i % m) + m) % m);
    case GridWrap::Mirror: {
      long k = ((i % (2 * m)) + 2 * m) % (2 * m);
      return int(k < m ? k : 2 * m - 1 - k);
    }
    case GridWrap::Clamp:
      break;
  }
  return int(std::clamp<long>(i, 0, m - 1));
}

bool GridVolume::cellCorners(const Vec3& p, Corners& c) const {
  const Vec3 q = worldToLocal_.point(p);
  const int n[3] = {d_.nx, d_.ny, d_.nz};
  int i0[3], i1[3];
  float f[3];
  for (int a = 0; a < 3; ++a) {
    const float ext = d_.box.hi[a] - d_.box.lo[a];
    const float u = ext > 0 ? (q[a] - d_.box.lo[a]) / ext * float(n[a]) - 0.5f : 0.0f;
    if (!std::isfinite(u)) return false;
    const float fl = std::floor(u);
    f[a] = u - fl;
    if (nearest_) f[a] = f[a] < 0.5f ? 0.0f : 1.0f;
    const long base = long(std::clamp(fl, -4e9f, 4e9f));
    i0[a] = wrapped(base, n[a]);
    i1[a] = wrapped(base + 1, n[a]);
  }
  for (int i = 0; i < 8; ++i) {
    int xi = (i & 1) ? i1[0] : i0[0], yi = (i & 2) ? i1[1] : i0[1], zi = (i & 4) ? i1[2] : i0[2];
    c.idx[i] = (size_t(zi) * size_t(d_.ny) + size_t(yi)) * size_t(d_.nx) + size_t(xi);
    c.w[i] =
        ((i & 1) ? f[0] : 1 - f[0]) * ((i & 2) ? f[1] : 1 - f[1]) * ((i & 4) ? f[2] : 1 - f[2]);
  }
  return true;
}

float GridVolume::lookupFloat(const Vec3& p) const {
  Corners c;
  if (!corners(p, c)) return 0.0f;
  float v = 0;
  for (int i = 0; i < 8; ++i) v += c.w[i] * d_.values[c.idx[i] * size_t(d_.channels)];
  return v;
}

Color GridVolume::lookupColor(const Vec3& p) const {
  Corners c;
  if (!corners(p, c)) return Color(0.0f);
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
  // Between neighbouring values (a cell of the grid's lattice) the trilinear values are
  // bounded by the 8 values at its corners; the cell's world box (its transformed
  // corners, within the grid's box) overlaps some majorant cells, each of which takes
  // that bound. Conservative for any toWorld. With values at cell centres, the lattice
  // starts half a cell outside the box, its outer values wrapped.
  MajorantCells cells(box, rx, ry, rz);
  const int n[3] = {d_.nx, d_.ny, d_.nz};
  const bool centred = layout_ == GridLayout::Cells;
  auto position = [&](int a, int i) {
    const float lo = d_.box.lo[a], ext = d_.box.hi[a] - d_.box.lo[a];
    if (!centred) return n[a] > 1 ? lo + float(i) * ext / float(n[a] - 1) : lo;
    return std::clamp(lo + (float(i) + 0.5f) * ext / float(n[a]), lo, lo + ext);
  };
  auto index = [&](int a, int i) { return centred ? wrapped(i, n[a]) : std::min(i, n[a] - 1); };
  auto value = [&](int x, int y, int z) {
    const float* v =
        &d_.values[((size_t(z) * size_t(d_.ny) + size_t(y)) * size_t(d_.nx) + size_t(x)) *
                   size_t(d_.channels)];
    return *std::max_element(v, v + d_.channels);
  };
  int first[3], last[3];
  for (int a = 0; a < 3; ++a) {
    first[a] = centred ? -1 : 0;
    last[a] = centred ? n[a] - 1 : std::max(n[a] - 2, 0);
  }
  for (int z = first[2]; z <= last[2]; ++z)
    for (int y = first[1]; y <= last[1]; ++y)
      for (int x = first[0]; x <= last[0]; ++x) {
        float m = 0;
        Bounds3 wb;
        for (int i = 0; i < 8; ++i) {
          const int c[3] = {x + (i & 1), y + ((i >> 1) & 1), z + ((i >> 2) & 1)};
          m = std::max(m, value(index(0, c[0]), index(1, c[1]), index(2, c[2])));
          wb.expand(toWorld_.point(Vec3(position(0, c[0]), position(1, c[1]), position(2, c[2]))));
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
