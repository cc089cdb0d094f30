// Four floats at a time for the BVH beam query: SSE where available, otherwise a scalar
// fallback of the same semantics.
#pragma once
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace haze::float4 {

// ---- Four floats at a time --------------------------------------------------------
// min/max follow SSE's minps/maxps: min(a, b) = a < b ? a : b, so a NaN in the first
// operand yields the second. The traversal relies on that to ignore the 0 * inf = NaN
// slab of an axis the ray is parallel to and lies on a face of.
#if defined(__SSE2__)
struct F4 {
  __m128 v;
};
inline F4 load4(const float* p) { return {_mm_load_ps(p)}; }
inline F4 loadu4(const float* p) { return {_mm_loadu_ps(p)}; }
inline void store4(float* p, F4 a) { _mm_store_ps(p, a.v); }
inline F4 splat(float a) { return {_mm_set1_ps(a)}; }
inline F4 operator+(F4 a, F4 b) { return {_mm_add_ps(a.v, b.v)}; }
inline F4 operator-(F4 a, F4 b) { return {_mm_sub_ps(a.v, b.v)}; }
inline F4 operator*(F4 a, F4 b) { return {_mm_mul_ps(a.v, b.v)}; }
inline F4 min4(F4 a, F4 b) { return {_mm_min_ps(a.v, b.v)}; }
inline F4 max4(F4 a, F4 b) { return {_mm_max_ps(a.v, b.v)}; }
// Four bytes as floats.
inline F4 bytes4(const uint8_t* p) {
  int32_t w;
  std::memcpy(&w, p, 4);
  const __m128i z = _mm_setzero_si128();
  const __m128i b = _mm_unpacklo_epi16(_mm_unpacklo_epi8(_mm_cvtsi32_si128(w), z), z);
  return {_mm_cvtepi32_ps(b)};
}
// Four 16-bit unsigned integers as floats.
inline F4 shorts4(const uint16_t* p) {
  const __m128i s = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(p));
  return {_mm_cvtepi32_ps(_mm_unpacklo_epi16(s, _mm_setzero_si128()))};
}
// Bit i set where a[i] <= b[i].
inline unsigned maskLe(F4 a, F4 b) { return unsigned(_mm_movemask_ps(_mm_cmple_ps(a.v, b.v))); }
// Bit i set where lo[i] <= t[i] < hi[i] and d2[i] < r2[i].
inline unsigned maskHit(F4 t, F4 lo, F4 hi, F4 d2, F4 r2) {
  __m128 m = _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(t.v, lo.v), _mm_cmplt_ps(t.v, hi.v)),
                        _mm_cmplt_ps(d2.v, r2.v));
  return unsigned(_mm_movemask_ps(m));
}
// Bit i set where a sphere of centre projection t[i] and radius R[i] at squared distance
// d2[i] from the ray's line may reach the segment: d2 < R^2, t + R >= lo, t - R < hi.
inline unsigned maskBound(F4 t, F4 R, F4 lo, F4 hi, F4 d2) {
  __m128 m = _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(_mm_add_ps(t.v, R.v), lo.v),
                                   _mm_cmplt_ps(_mm_sub_ps(t.v, R.v), hi.v)),
                        _mm_cmplt_ps(d2.v, _mm_mul_ps(R.v, R.v)));
  return unsigned(_mm_movemask_ps(m));
}
#else
struct F4 {
  float v[4];
};
inline F4 load4(const float* p) { return {{p[0], p[1], p[2], p[3]}}; }
inline F4 loadu4(const float* p) { return load4(p); }
inline void store4(float* p, F4 a) { std::memcpy(p, a.v, sizeof a.v); }
inline F4 splat(float a) { return {{a, a, a, a}}; }
#define HAZE_F4_OP(NAME, EXPR)                   \
  inline F4 NAME(F4 a, F4 b) {                   \
    F4 r;                                        \
    for (int i = 0; i < 4; ++i) r.v[i] = (EXPR); \
    return r;                                    \
  }
HAZE_F4_OP(operator+, a.v[i] + b.v[i])
HAZE_F4_OP(operator-, a.v[i] - b.v[i])
HAZE_F4_OP(operator*, a.v[i] * b.v[i])
HAZE_F4_OP(min4, a.v[i] < b.v[i] ? a.v[i] : b.v[i])
HAZE_F4_OP(max4, a.v[i] > b.v[i] ? a.v[i] : b.v[i])
#undef HAZE_F4_OP
inline F4 bytes4(const uint8_t* p) {
  return {{float(p[0]), float(p[1]), float(p[2]), float(p[3])}};
}
inline F4 shorts4(const uint16_t* p) {
  return {{float(p[0]), float(p[1]), float(p[2]), float(p[3])}};
}
inline unsigned maskLe(F4 a, F4 b) {
  unsigned m = 0;
  for (int i = 0; i < 4; ++i) m |= unsigned(a.v[i] <= b.v[i]) << i;
  return m;
}
inline unsigned maskBound(F4 t, F4 R, F4 lo, F4 hi, F4 d2) {
  unsigned m = 0;
  for (int i = 0; i < 4; ++i)
    m |= unsigned(t.v[i] + R.v[i] >= lo.v[i] && t.v[i] - R.v[i] < hi.v[i] &&
                  d2.v[i] < R.v[i] * R.v[i])
         << i;
  return m;
}
inline unsigned maskHit(F4 t, F4 lo, F4 hi, F4 d2, F4 r2) {
  unsigned m = 0;
  for (int i = 0; i < 4; ++i)
    m |= unsigned(t.v[i] >= lo.v[i] && t.v[i] < hi.v[i] && d2.v[i] < r2.v[i]) << i;
  return m;
}
#endif

inline void prefetch(const void* p) {
#if defined(__GNUC__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}

}  // namespace haze::float4
