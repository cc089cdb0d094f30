// The image's running sums, kept exactly: every sample's radiance is added in 64.64
// fixed point, so a total does not depend on the order of the additions nor on how the
// samples were grouped into rounds, passes, processes or machines. A resumed render,
// merged partial renders and any number of MPI ranks give the same bits as one
// uninterrupted process.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace haze {

__extension__ typedef __int128 Int128;

class FilmSum {
 public:
  // Resolution 2^-64 (5.4e-20), range +-2^63 (9.2e18). One value added at a time is
  // clamped to +-2^52 (4.5e15; the render loop drops samples beyond it as it drops
  // non-finite ones), so 2^11 such values are needed to overflow a total.
  static constexpr int kFractionBits = 64;
  static constexpr double kMaxAdd = 4503599627370496.0;  // 2^52

  FilmSum() = default;
  explicit FilmSum(size_t values) : v_(values, 0) {}
  size_t size() const { return v_.size(); }
  bool empty() const { return v_.empty(); }

  static Int128 toFixed(double x);
  static double toDouble(Int128 v);

  // Adds values[i] to value i (values.size() == size()); returns how many were clamped.
  size_t add(const std::vector<double>& values);
  void add(const FilmSum& other);
  double value(size_t i) const { return toDouble(v_[i]); }
  void clear() { v_.assign(v_.size(), 0); }

  Int128* data() { return v_.data(); }
  const Int128* data() const { return v_.data(); }

 private:
  std::vector<Int128> v_;
};

}  // namespace haze
