#include "io/vdb_io.h"

#include <fmt/format.h>
#include <nanovdb/util/OpenToNanoVDB.h>
#include <nanovdb/util/SampleFromVoxels.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Interpolation.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <mutex>

#include "core/memory.h"

namespace haze {

namespace {

void initOpenVdb() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

// A float grid in index space: values sit at integer coordinates (i, j, k) and are
// interpolated trilinearly between them; indexToWorld places index space in the world.
class VdbVolume final : public Volume {
 public:
  // range: the smallest and largest stored value, active or not (the sampler reads them
  // all), as readVdbVolume found them while checking the grid.
  VdbVolume(openvdb::FloatGrid::Ptr grid, const Transform& indexToWorld, VdbLookup lookup,
            std::pair<float, float> range, std::string source)
      : grid_(std::move(grid)),
        indexToWorld_(indexToWorld),
        worldToIndex_(indexToWorld.inverse()),
        lo_(range.first),
        hi_(range.second),
        source_(std::move(source)) {
    openvdb::CoordBBox b = grid_->evalActiveVoxelBoundingBox();
    if (b.empty()) b = openvdb::CoordBBox(openvdb::Coord(0), openvdb::Coord(0));
    // A value reaches one voxel past its own position.
    for (int a = 0; a < 3; ++a) {
      indexLo_[a] = float(b.min()[a] - 1);
      indexHi_[a] = float(b.max()[a] + 1);
    }
    for (int i = 0; i < 8; ++i)
      worldBounds_.expand(indexToWorld_.point(Vec3((i & 1) ? indexHi_.x : indexLo_.x,
                                                   (i & 2) ? indexHi_.y : indexLo_.y,
                                                   (i & 4) ? indexHi_.z : indexLo_.z)));
    if (lookup == VdbLookup::NanoVdb) {
      nano_ = nanovdb::openToNanoVDB(*grid_);
      nanoGrid_ = nano_.grid<float>();
    }
  }

  float lookupFloat(const Vec3& p) const override {
    Vec3 q = worldToIndex_.point(p);
    if (!(q.x > indexLo_.x && q.y > indexLo_.y && q.z > indexLo_.z && q.x < indexHi_.x &&
          q.y < indexHi_.y && q.z < indexHi_.z))
      return 0.0f;
    if (nanoGrid_) {
      auto acc = nanoGrid_->getAccessor();
      return nanovdb::createSampler<1>(acc)(nanovdb::Vec3f(q.x, q.y, q.z));
    }
    // An unregistered accessor: cheap to make, and private to this call.
    openvdb::tree::ValueAccessor<const openvdb::FloatTree, false> acc(grid_->tree());
    return openvdb::tools::BoxSampler::sample(acc, openvdb::Vec3R(q.x, q.y, q.z));
  }
  Color lookupColor(const Vec3& p) const override { return Color(lookupFloat(p)); }
  float maxFloat() const override { return hi_; }
  std::pair<float, float> valueRange() const override { return {lo_, hi_}; }
  Bounds3 bounds() const override { return worldBounds_; }

  std::vector<float> cellMaxima(const Bounds3& box, int rx, int ry, int rz) const override {
    // A value at index i bounds the lookups within one voxel of i; each stored value
    // (voxel or tile) marks the majorant cells that its reach overlaps in the world.
    MajorantCells cells(box, rx, ry, rz);
    openvdb::CoordBBox cb;
    for (auto it = grid_->tree().cbeginValueAll(); it; ++it) {
      float v = *it;
      if (v <= 0 || !it.getBoundingBox(cb)) continue;
      Bounds3 wb;
      for (int i = 0; i < 8; ++i) {
        Vec3 c(float((i & 1) ? cb.max().x() + 1 : cb.min().x() - 1),
               float((i & 2) ? cb.max().y() + 1 : cb.min().y() - 1),
               float((i & 4) ? cb.max().z() + 1 : cb.min().z() - 1));
        wb.expand(indexToWorld_.point(c));
      }
      cells.raise(wb, v);
    }
    return std::move(cells.values);
  }

  std::array<int, 3> resolution() const override {
    return {int(indexHi_.x - indexLo_.x) + 1, int(indexHi_.y - indexLo_.y) + 1,
            int(indexHi_.z - indexLo_.z) + 1};
  }
  std::string describe() const override {
    return fmt::format("vdbvolume '{}' grid '{}', {} active voxels, max {}", source_,
                       grid_->getName(), grid_->activeVoxelCount(), hi_);
  }

 private:
  openvdb::FloatGrid::Ptr grid_;
  Transform indexToWorld_, worldToIndex_;
  nanovdb::GridHandle<nanovdb::HostBuffer> nano_;
  const nanovdb::NanoGrid<float>* nanoGrid_ = nullptr;
  Vec3 indexLo_, indexHi_;
  Bounds3 worldBounds_;
  float lo_ = 0, hi_ = 0;
  std::string source_;
};

// OpenVDB's affine maps use row vectors (world = index * M); haze's matrices act on
// column vectors.
Transform fromVdb(const openvdb::math::Mat4d& m) {
  Matrix4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r.m[i][j] = m(j, i);
  return Transform(r);
}

// Reads the fields of an OpenVDB file's header and grid descriptors (OpenVDB's file
// format: io/Archive.cc's header, io/GridDescriptor.cc's descriptors), bounds-checked
// against the file's size.
class VdbLayoutReader {
 public:
  explicit VdbLayoutReader(const std::string& path) : in_(path, std::ios::binary | std::ios::ate) {
    if (in_) size_ = int64_t(in_.tellg());
    in_.seekg(0);
  }
  int64_t size() const { return size_; }
  bool ok() const { return ok_; }
  template <class T>
  T read() {
    T v{};
    skipOrRead(reinterpret_cast<char*>(&v), sizeof(T));
    return v;
  }
  void skip(int64_t n) { skipOrRead(nullptr, n); }
  void skipString() { skip(read<uint32_t>()); }
  void seek(int64_t pos) {
    if (pos < 0 || pos > size_) ok_ = false;
    if (ok_) in_.seekg(pos);
    pos_ = pos;
  }

 private:
  void skipOrRead(char* out, int64_t n) {
    if (!ok_ || n < 0 || pos_ + n > size_) {
      ok_ = false;
      return;
    }
    if (out) {
      in_.read(out, n);
    } else {
      in_.seekg(n, std::ios::cur);
    }
    pos_ += n;
    if (!in_) ok_ = false;
  }
  std::ifstream in_;
  int64_t size_ = 0, pos_ = 0;
  bool ok_ = true;
};

}  // namespace

std::string vdbLayoutProblem(const std::string& path) {
  VdbLayoutReader r(path);
  if (r.size() == 0) return "is empty";
  if (r.read<int64_t>() != 0x56444220) return r.ok() ? "is not an OpenVDB file" : "is truncated";
  const uint32_t version = r.read<uint32_t>();
  if (version >= 211) r.skip(8);  // the library's version
  bool offsets = true;
  if (version >= 212) offsets = r.read<char>() != 0;
  if (version >= 220 && version < 222) r.skip(1);  // the file-wide compression flag
  r.skip(version >= 218 ? 36 : 16);                // the UUID
  const int32_t metadata = r.read<int32_t>();
  for (int32_t i = 0; r.ok() && i < metadata; ++i) {
    r.skipString();  // name
    r.skipString();  // type
    r.skipString();  // value
  }
  if (!r.ok() || metadata < 0) return fmt::format("is truncated ({} bytes)", r.size());
  if (!offsets) return "";  // a stream without grid offsets: OpenVDB reads it in order
  const int32_t grids = r.read<int32_t>();
  for (int32_t i = 0; r.ok() && i < grids; ++i) {
    r.skipString();                      // the grid's unique name
    r.skipString();                      // its type
    if (version >= 216) r.skipString();  // the grid it instances
    const int64_t grid = r.read<int64_t>(), block = r.read<int64_t>(), end = r.read<int64_t>();
    if (!r.ok()) break;
    if (grid < 0 || block < 0 || end < grid || block > end || end > r.size())
      return fmt::format("is truncated or damaged: grid {} of {} ends at byte {}, the file has {}",
                         i + 1, grids, end, r.size());
    r.seek(end);
  }
  if (!r.ok() || grids < 0) return fmt::format("is truncated ({} bytes)", r.size());
  return "";
}

std::shared_ptr<const Volume> readVdbVolume(const std::string& path, const std::string& gridName,
                                            const Transform& toWorld, const SourceLoc& at,
                                            VdbLookup lookup) {
  initOpenVdb();
  // The grid in memory is at least as large as the file (more if it is compressed).
  std::string shortfall = fileMemoryShortfall(path, 1);
  if (!shortfall.empty()) throwInput(at, "OpenVDB file '{}' {}", path, shortfall);
  // OpenVDB trusts a file's offsets (and leaks what it read of a truncated one): check them.
  std::string layout = vdbLayoutProblem(path);
  if (!layout.empty()) throwInput(at, "OpenVDB file '{}' {}", path, layout);
  openvdb::GridBase::Ptr base;
  std::vector<std::string> names;
  try {
    openvdb::io::File file(path);
    file.open(false);  // no delayed loading: the file is read now, errors and all
    for (auto it = file.beginName(); it != file.endName(); ++it) names.push_back(it.gridName());
    if (std::find(names.begin(), names.end(), gridName) != names.end())
      base = file.readGrid(gridName);
    file.close();
  } catch (const std::exception& e) {
    throwInput(at, "cannot read OpenVDB file '{}': {}", path, e.what());
  }
  if (!base) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "'" : ", '") + n + "'";
    throwInput(at, "OpenVDB file '{}' has no grid named '{}' (its grids: {})", path, gridName,
               list.empty() ? "none" : list);
  }
  auto grid = openvdb::gridPtrCast<openvdb::FloatGrid>(base);
  if (!grid)
    throwInput(at, "grid '{}' of OpenVDB file '{}' holds {} values; haze reads float grids",
               gridName, path, base->valueType());
  const auto& map = *grid->transform().baseMap();
  if (!map.isLinear())
    throwInput(at, "grid '{}' of OpenVDB file '{}' has a non-affine transform ({})", gridName, path,
               map.type());
  Transform indexToWorld = toWorld * fromVdb(map.getAffineMap()->getMat4());
  if (!indexToWorld.isValid())
    throwInput(at, "grid '{}' of OpenVDB file '{}' has a singular transform", gridName, path);
  float bg = grid->background();
  if (bg != 0.0f)
    throwInput(at,
               "grid '{}' of OpenVDB file '{}' has background {}; haze needs 0 (the volume is "
               "zero outside the grid)",
               gridName, path, bg);
  // One pass over every stored value: checked, and its range kept for the volume.
  bool any = false;
  float lo = 0, hi = 0;
  for (auto it = grid->tree().cbeginValueAll(); it; ++it) {
    const float v = *it;
    if (!std::isfinite(v) || v < 0) {
      openvdb::CoordBBox cb;
      it.getBoundingBox(cb);
      throwInput(at, "grid '{}' of OpenVDB file '{}' has the value {} at voxel ({}, {}, {})",
                 gridName, path, v, cb.min().x(), cb.min().y(), cb.min().z());
    }
    lo = any ? std::min(lo, v) : v;
    hi = any ? std::max(hi, v) : v;
    any = true;
  }
  return std::make_shared<VdbVolume>(grid, indexToWorld, lookup, std::make_pair(lo, hi), path);
}

void writeVdb(const std::string& path, const GridData& d, const std::string& gridName) {
  if (d.channels != 1) throw std::runtime_error("writeVdb: only one-channel grids");
  initOpenVdb();
  auto grid = openvdb::FloatGrid::create(0.0f);
  {
    auto acc = grid->getAccessor();
    for (int z = 0; z < d.nz; ++z)
      for (int y = 0; y < d.ny; ++y)
        for (int x = 0; x < d.nx; ++x) {
          float v = d.values[(size_t(z) * size_t(d.ny) + size_t(y)) * size_t(d.nx) + size_t(x)];
          if (v != 0.0f) acc.setValue(openvdb::Coord(x, y, z), v);
        }
  }
  openvdb::math::Mat4d m = openvdb::math::Mat4d::identity();
  const int n[3] = {d.nx, d.ny, d.nz};
  for (int a = 0; a < 3; ++a) {
    double step = n[a] > 1 ? double(d.box.hi[a] - d.box.lo[a]) / double(n[a] - 1) : 1.0;
    m(a, a) = step;
    m(3, a) = d.box.lo[a];
  }
  grid->setTransform(openvdb::math::Transform::createLinearTransform(m));
  grid->setName(gridName);
  grid->setGridClass(openvdb::GRID_FOG_VOLUME);
  try {
    openvdb::io::File file(path);
    file.write({grid});
    file.close();
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("cannot write OpenVDB file '{}': {}", path, e.what()));
  }
}

}  // namespace haze
