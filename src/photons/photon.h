// The stored photon: position, power and incident direction in 32 bytes.
//
// Power convention (DESIGN.md, fixed here once): a photon stored at a medium collision
// carries the path throughput before the collision times the collision's albedo
// weight (MediumSample::weight: sigma_s Tr / pdf), so that
//     sigma_s(x) L_i(x, w) ~= sum_p p(w, w_p) Phi_p K3(x - x_p);
// a photon stored at a surface carries the flux arriving there, so that
//     L_r(x, w) ~= sum_p f_r(w, w_p) Phi_p K2(x - x_p).
// Phi is already divided by the number of emitted photon paths.
#pragma once
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "core/color.h"
#include "core/vec.h"

namespace haze {

// Octahedral encoding of a unit vector in two 16-bit integers (Meyer et al. 2010,
// "On floating-point normal vectors"); the angular error is below 1e-4 rad.
struct OctDirection {
  uint16_t u = 0, v = 0;

  static OctDirection encode(const Vec3& d) {
    float l1 = std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
    float x = d.x / l1, y = d.y / l1;
    if (d.z < 0) {
      float ox = (1.0f - std::abs(y)) * (x >= 0 ? 1.0f : -1.0f);
      float oy = (1.0f - std::abs(x)) * (y >= 0 ? 1.0f : -1.0f);
      x = ox, y = oy;
    }
    auto q = [](float f) {
      float s = std::fmin(std::fmax(f, -1.0f), 1.0f) * 0.5f + 0.5f;
      return uint16_t(std::lround(s * 65535.0f));
    };
    return {q(x), q(y)};
  }
  Vec3 decode() const {
    float x = float(u) * (2.0f / 65535.0f) - 1.0f;
    float y = float(v) * (2.0f / 65535.0f) - 1.0f;
    const float z = 1.0f - std::abs(x) - std::abs(y);
    // The lower hemisphere's fold undone without a branch (its sign is as good as random
    // over a density estimate's photons): for z < 0, x - sign(x) (-z) = sign(x) (1 - |y|),
    // and likewise y (Cigolle et al. 2014, "A Survey of Efficient Representations for
    // Independent Unit Vectors").
    const float f = std::max(-z, 0.0f);
    x += x >= 0 ? -f : f;
    y += y >= 0 ? -f : f;
    return normalize(Vec3(x, y, z));
  }
};

// Shared-exponent RGB in 4 bytes (Ward's RGBE, Graphics Gems II, "Real pixels"): three
// 8-bit mantissas and one exponent, c_i = m_i 2^(e - 136), e = 0 for black. encode()
// rounds by dithering with u in [0, 1): floor(c_i s + u), so that over u uniform the
// decoded power is the input's exactly in expectation (no rounding bias however many
// photons share a power), its relative error below 1/128 of the largest channel.
// Channels are clamped at 0; the largest finite channel must lie below 2^100, and those
// below 2^-100 decode as black.
struct PackedPower {
  uint8_t m[3] = {0, 0, 0}, e = 0;

  static PackedPower encode(const Color& c, float u) {
    const float mx = std::fmax(c.r, std::fmax(c.g, c.b));
    if (!(mx >= 0x1p-100f)) return {};
    int ex = 0;
    std::frexp(std::fmin(mx, 0x1p100f), &ex);  // mx = f 2^ex, f in [0.5, 1)
    float s = std::ldexp(1.0f, 8 - ex);        // mx s in [128, 256)
    if (mx * s >= 255.0f) {                    // then floor(mx s + u) <= 255
      s *= 0.5f;
      ++ex;
    }
    PackedPower p;
    for (int i = 0; i < 3; ++i)
      p.m[i] = uint8_t(std::fmin(255.0f, std::floor(std::fmax(c[i], 0.0f) * s + u)));
    p.e = uint8_t(ex + 128);
    return p;
  }
  Color decode() const {
    if (e == 0) return Color(0.0f);
    // 2^(e - 136) built from its bits: e >= 28 here, so the float is normal.
    const float s = std::bit_cast<float>((uint32_t(e) - 9u) << 23);
    return Color(float(m[0]) * s, float(m[1]) * s, float(m[2]) * s);
  }
};
static_assert(sizeof(PackedPower) == 4);

struct Photon {
  Vec3 p;             // position
  Color power;        // flux (see the convention above)
  OctDirection wi;    // unit direction toward where the photon came from
  uint8_t axis = 0;   // kd-tree split axis of the node this photon is (set by build)
  uint8_t depth = 0;  // scattering events on the light path before this one
  // A volume photon's extinction where it scattered (the largest channel), as the upper
  // 16 bits of the float, rounded (bfloat16: a relative error of at most 1/256); 0 for a
  // surface photon. It bounds the photon's radius in mean free paths.
  uint16_t extinctionBits = 0;

  Photon() = default;
  Photon(const Vec3& pos, const Vec3& dirToLight, const Color& phi, int pathDepth,
         float extinction = 0.0f)
      : p(pos),
        power(phi),
        wi(OctDirection::encode(dirToLight)),
        depth(uint8_t(pathDepth > 255 ? 255 : pathDepth)),
        extinctionBits(encodeExtinction(extinction)) {}
  Vec3 direction() const { return wi.decode(); }
  float extinction() const { return std::bit_cast<float>(uint32_t(extinctionBits) << 16); }

  // Finite positive values only; anything else is 0 (unknown).
  static uint16_t encodeExtinction(float sigmaT) {
    if (!(sigmaT > 0) || !(sigmaT < kInfinity)) return 0;
    return uint16_t((std::bit_cast<uint32_t>(sigmaT) + 0x8000u) >> 16);
  }
};
static_assert(sizeof(Photon) == 32, "a photon is stored in 32 bytes");

}  // namespace haze
