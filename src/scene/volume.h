// Volumes: spatially varying data for heterogeneous media (Mitsuba 0.6's constvolume and
// gridvolume; haze's vdbvolume is in io/vdb_io.h), looked up in world space.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/color.h"
#include "core/transform.h"
#include "core/vec.h"

namespace haze {

class Volume {
 public:
  virtual ~Volume() = default;
  virtual float lookupFloat(const Vec3& p) const = 0;  // the first channel
  virtual Color lookupColor(const Vec3& p) const = 0;  // a 1-channel volume is grey
  virtual float maxFloat() const = 0;                  // an upper bound of every channel's lookups
  // The smallest and largest stored value over all points and channels (for checks).
  virtual std::pair<float, float> valueRange() const = 0;
  // World-space box outside which the volume is zero (constvolume: everywhere).
  virtual Bounds3 bounds() const = 0;
  // Upper bounds of every channel's lookups over the cells of a rx x ry x rz grid over
  // the world box `box` (x fastest): for the majorant grid of a heterogeneous medium.
  virtual std::vector<float> cellMaxima(const Bounds3& box, int rx, int ry, int rz) const = 0;
  // Grid points across bounds() on each axis (1 for a constant): sizes the majorant grid.
  virtual std::array<int, 3> resolution() const { return {1, 1, 1}; }
  virtual int channels() const { return 1; }
  virtual std::string describe() const = 0;
};

// The rx x ry x rz majorant cells over `box` (x fastest), built up by raise(): every
// cell that the world box `wb` overlaps takes at least m.
struct MajorantCells {
  MajorantCells(const Bounds3& box, int rx, int ry, int rz);
  void raise(const Bounds3& wb, float m);
  Bounds3 box;
  int res[3];
  std::vector<float> values;
};

class ConstVolume final : public Volume {
 public:
  explicit ConstVolume(const Color& v) : v_(v) {}
  float lookupFloat(const Vec3&) const override { return v_.r; }
  Color lookupColor(const Vec3&) const override { return v_; }
  float maxFloat() const override { return v_.maxValue(); }
  std::pair<float, float> valueRange() const override { return {v_.minValue(), v_.maxValue()}; }
  Bounds3 bounds() const override;
  std::vector<float> cellMaxima(const Bounds3&, int rx, int ry, int rz) const override {
    return std::vector<float>(size_t(rx) * size_t(ry) * size_t(rz), v_.maxValue());
  }
  int channels() const override { return v_.r == v_.g && v_.g == v_.b ? 1 : 3; }
  std::string describe() const override;

 private:
  Color v_;
};

// Grid data as in Mitsuba's .vol files: values x fastest, then y, then z, `channels`
// per point (1 or 3), over `box` (local space); toWorld maps local space to the world.
struct GridData {
  int nx = 0, ny = 0, nz = 0, channels = 1;
  Bounds3 box;
  std::vector<float> values;
};

// Where a grid's values sit in its box, and what a lookup past the box's faces reads:
//  - Nodes (Mitsuba 0.6): value i at lo + i (hi - lo) / (n - 1), the box's corners on
//    the outermost values; zero outside the box.
//  - Cells (Mitsuba 3): value i at the centre of the i-th of n cells, lo + (i + 0.5)
//    (hi - lo) / n; outside the centres the lookup follows `wrap` (clamp: the outermost
//    values; repeat: the grid tiles space; mirror: it tiles mirrored). A medium's density
//    still ends at the box, as Mitsuba 3's heterogeneous medium ends it.
// Both interpolate trilinearly between the values.
enum class GridLayout { Nodes, Cells };
enum class GridWrap { Clamp, Repeat, Mirror };

class GridVolume final : public Volume {
 public:
  // nearest: the nearest value instead of the trilinear mix (Cells only).
  GridVolume(GridData data, const Transform& toWorld, std::string source,
             GridLayout layout = GridLayout::Nodes, GridWrap wrap = GridWrap::Clamp,
             bool nearest = false);
  float lookupFloat(const Vec3& p) const override;
  Color lookupColor(const Vec3& p) const override;
  float maxFloat() const override { return max_; }
  std::pair<float, float> valueRange() const override;
  int channels() const override { return d_.channels; }
  Bounds3 bounds() const override { return worldBounds_; }
  std::vector<float> cellMaxima(const Bounds3& box, int rx, int ry, int rz) const override;
  std::array<int, 3> resolution() const override { return {d_.nx, d_.ny, d_.nz}; }
  std::string describe() const override;
  const GridData& data() const { return d_; }

 private:
  // Grid coordinates of p, and whether it lies inside the grid.
  bool gridCoords(const Vec3& p, float& x, float& y, float& z) const;
  // The 8 values around p and their trilinear weights (false: zero there).
  struct Corners {
    size_t idx[8];
    float w[8];
  };
  bool corners(const Vec3& p, Corners& c) const;
  bool cellCorners(const Vec3& p, Corners& c) const;
  // Cells: the value index i (any integer) reads by the wrap mode, of n along its axis.
  int wrapped(long i, int n) const;
  GridData d_;
  GridLayout layout_;
  GridWrap wrap_;
  bool nearest_;
  Transform toWorld_, worldToLocal_;
  Bounds3 worldBounds_;
  float max_ = 0;
  std::string source_;
};

}  // namespace haze
