#include "scene/smoke_sim.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace haze {
namespace {

struct Grid {
  int nx, ny, nz;
  std::vector<float> v;
  Grid(int x, int y, int z) : nx(x), ny(y), nz(z), v(size_t(x) * size_t(y) * size_t(z), 0.0f) {}
  size_t idx(int x, int y, int z) const {
    return (size_t(z) * size_t(ny) + size_t(y)) * size_t(nx) + size_t(x);
  }
  float at(int x, int y, int z) const {
    x = std::clamp(x, 0, nx - 1), y = std::clamp(y, 0, ny - 1), z = std::clamp(z, 0, nz - 1);
    return v[idx(x, y, z)];
  }
  float& operator()(int x, int y, int z) { return v[idx(x, y, z)]; }
  // Trilinear at continuous cell coordinates (cell centres at integers), clamped.
  float sample(float x, float y, float z) const {
    x = std::clamp(x, 0.0f, float(nx - 1)), y = std::clamp(y, 0.0f, float(ny - 1)),
    z = std::clamp(z, 0.0f, float(nz - 1));
    int x0 = std::min(int(x), nx - 2 < 0 ? 0 : nx - 2), y0 = std::min(int(y), std::max(ny - 2, 0)),
        z0 = std::min(int(z), std::max(nz - 2, 0));
    float fx = x - float(x0), fy = y - float(y0), fz = z - float(z0);
    float r = 0;
    for (int i = 0; i < 8; ++i) {
      int xi = x0 + (i & 1), yi = y0 + ((i >> 1) & 1), zi = z0 + ((i >> 2) & 1);
      float w = ((i & 1) ? fx : 1 - fx) * ((i & 2) ? fy : 1 - fy) * ((i & 4) ? fz : 1 - fz);
      r += w * at(xi, yi, zi);
    }
    return r;
  }
};

// Runs f(x, y, z) over every cell, z slices in parallel.
template <class F>
void forCells(const Grid& g, F&& f) {
  tbb::parallel_for(0, g.nz, [&](int z) {
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) f(x, y, z);
  });
}

}  // namespace

GridData simulateSmoke(const SmokeSettings& s) {
  const int nx = s.nx, ny = s.ny, nz = s.nz;
  const float h = 2.0f / float(nx);  // cell size: the box is 2 wide
  Grid u(nx, ny, nz), v(nx, ny, nz), w(nx, ny, nz), d(nx, ny, nz), T(nx, ny, nz);
  Grid u2 = u, v2 = v, w2 = w, d2 = d, T2 = T, p(nx, ny, nz), p2 = p, div = p;
  Grid wx = p, wy = p, wz = p, wmag = p;
  const float cx = 0.5f * float(nx - 1), cz = 0.5f * float(nz - 1), cy = 0.08f * float(ny);
  const float radius = 0.09f * float(nx);
  for (int step = 0; step < s.steps; ++step) {
    const float time = float(step) * s.dt;
    // Source: a hot, dense ball near the floor with a slowly turning horizontal push,
    // so the plume curls (the phase comes from the seed).
    const float phase = float(s.seed) * 2.39996f + 1.7f * time;
    forCells(d, [&](int x, int y, int z) {
      float dx = float(x) - cx, dy = float(y) - cy, dz = float(z) - cz;
      if (dx * dx + dy * dy + dz * dz > radius * radius) return;
      d(x, y, z) = std::max(d(x, y, z), 1.0f);
      T(x, y, z) = std::max(T(x, y, z), 1.0f);
      v(x, y, z) = std::max(v(x, y, z), 1.0f);
      u(x, y, z) += 0.15f * std::sin(phase);
      w(x, y, z) += 0.15f * std::cos(phase * 0.7f);
    });
    // Vorticity confinement (Fedkiw et al. 2001): f = eps h (N x omega),
    // N = grad|omega| / |grad|omega||.
    const float inv2h = 0.5f / h;
    forCells(d, [&](int x, int y, int z) {
      float ox =
          (w.at(x, y + 1, z) - w.at(x, y - 1, z) - v.at(x, y, z + 1) + v.at(x, y, z - 1)) * inv2h;
      float oy =
          (u.at(x, y, z + 1) - u.at(x, y, z - 1) - w.at(x + 1, y, z) + w.at(x - 1, y, z)) * inv2h;
      float oz =
          (v.at(x + 1, y, z) - v.at(x - 1, y, z) - u.at(x, y + 1, z) + u.at(x, y - 1, z)) * inv2h;
      wx(x, y, z) = ox, wy(x, y, z) = oy, wz(x, y, z) = oz;
      wmag(x, y, z) = std::sqrt(ox * ox + oy * oy + oz * oz);
    });
    forCells(d, [&](int x, int y, int z) {
      float gx = (wmag.at(x + 1, y, z) - wmag.at(x - 1, y, z)) * inv2h;
      float gy = (wmag.at(x, y + 1, z) - wmag.at(x, y - 1, z)) * inv2h;
      float gz = (wmag.at(x, y, z + 1) - wmag.at(x, y, z - 1)) * inv2h;
      float len = std::sqrt(gx * gx + gy * gy + gz * gz) + 1e-6f;
      gx /= len, gy /= len, gz /= len;
      float ox = wx(x, y, z), oy = wy(x, y, z), oz = wz(x, y, z);
      float e = s.vorticity * h * s.dt;
      u2(x, y, z) = u(x, y, z) + e * (gy * oz - gz * oy);
      v2(x, y, z) = v(x, y, z) + e * (gz * ox - gx * oz) +
                    s.dt * (s.buoyancy * T(x, y, z) - s.weight * d(x, y, z));
      w2(x, y, z) = w(x, y, z) + e * (gx * oy - gy * ox);
    });
    std::swap(u, u2), std::swap(v, v2), std::swap(w, w2);
    // Semi-Lagrangian advection of velocity, density and temperature (Stam 1999).
    const float k = s.dt / h;
    const float cool = std::exp(-s.cooling * s.dt);
    forCells(d, [&](int x, int y, int z) {
      float bx = float(x) - k * u(x, y, z), by = float(y) - k * v(x, y, z),
            bz = float(z) - k * w(x, y, z);
      u2(x, y, z) = u.sample(bx, by, bz);
      v2(x, y, z) = v.sample(bx, by, bz);
      w2(x, y, z) = w.sample(bx, by, bz);
      d2(x, y, z) = d.sample(bx, by, bz);
      T2(x, y, z) = T.sample(bx, by, bz) * cool;
    });
    std::swap(u, u2), std::swap(v, v2), std::swap(w, w2), std::swap(d, d2), std::swap(T, T2);
    // Pressure projection: solve lap p = div u by Jacobi iterations (walls: zero normal
    // gradient), then subtract grad p; velocities at the walls are zero.
    forCells(d, [&](int x, int y, int z) {
      div(x, y, z) = (u.at(x + 1, y, z) - u.at(x - 1, y, z) + v.at(x, y + 1, z) -
                      v.at(x, y - 1, z) + w.at(x, y, z + 1) - w.at(x, y, z - 1)) *
                     inv2h;
      p(x, y, z) = 0;
    });
    for (int it = 0; it < s.pressureIterations; ++it) {
      forCells(d, [&](int x, int y, int z) {
        p2(x, y, z) =
            (p.at(x + 1, y, z) + p.at(x - 1, y, z) + p.at(x, y + 1, z) + p.at(x, y - 1, z) +
             p.at(x, y, z + 1) + p.at(x, y, z - 1) - h * h * div(x, y, z)) /
            6.0f;
      });
      std::swap(p, p2);
    }
    forCells(d, [&](int x, int y, int z) {
      bool wall = x == 0 || y == 0 || z == 0 || x == nx - 1 || y == ny - 1 || z == nz - 1;
      if (wall) {
        u(x, y, z) = v(x, y, z) = w(x, y, z) = 0;
        return;
      }
      u(x, y, z) -= (p.at(x + 1, y, z) - p.at(x - 1, y, z)) * inv2h;
      v(x, y, z) -= (p.at(x, y + 1, z) - p.at(x, y - 1, z)) * inv2h;
      w(x, y, z) -= (p.at(x, y, z + 1) - p.at(x, y, z - 1)) * inv2h;
    });
  }
  GridData out;
  out.nx = nx, out.ny = ny, out.nz = nz, out.channels = 1;
  out.box.expand(Vec3(-1.0f, 0.0f, -1.0f));
  out.box.expand(Vec3(1.0f, 2.0f * float(ny) / float(nx), 1.0f));
  out.values.resize(d.v.size());
  for (size_t i = 0; i < d.v.size(); ++i)
    out.values[i] = std::isfinite(d.v[i]) ? std::max(d.v[i], 0.0f) : 0.0f;
  return out;
}

}  // namespace haze
