// PCG32 random number generator (O'Neill 2014), seeded per sample for determinism.
#pragma once
#include <cstdint>

#include "core/vec.h"

namespace haze {

class Rng {
 public:
  Rng(uint64_t seed = 0x853c49e6748fea9bULL, uint64_t stream = 0xda3e39cb94b95bdbULL) {
    state_ = 0;
    inc_ = (stream << 1u) | 1u;
    nextU32();
    state_ += seed;
    nextU32();
  }
  uint32_t nextU32() {
    uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + inc_;
    uint32_t xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
    uint32_t rot = uint32_t(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((~rot + 1u) & 31));
  }
  // Uniform in [0, 1).
  float next1D() { return float(nextU32() >> 8) * 0x1p-24f; }
  Vec2 next2D() {
    float a = next1D();
    return {a, next1D()};
  }

 private:
  uint64_t state_, inc_;
};

// Mixes several integers into one well-distributed 64-bit seed (splitmix64 finaliser).
inline uint64_t mixSeed(uint64_t a, uint64_t b = 0, uint64_t c = 0) {
  auto mix = [](uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  return mix(mix(mix(a) ^ b) ^ c);
}

}  // namespace haze
