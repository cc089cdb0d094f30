#include "io/vol_io.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "core/memory.h"

namespace haze {

GridData readVol(const std::string& path, const SourceLoc& at) {
  auto bad = [&](const std::string& what) {
    return InputError(at, fmt::format("volume file '{}': {}", path, what));
  };
  std::ifstream f(path, std::ios::binary);
  if (!f) throw bad("cannot be opened");
  f.seekg(0, std::ios::end);
  const std::streamoff size = f.tellg();
  f.seekg(0);
  const std::streamoff header = 48;
  if (size < header) throw bad(fmt::format("is {} bytes, shorter than the 48-byte header", size));
  unsigned char head[48];
  f.read(reinterpret_cast<char*>(head), header);
  if (std::memcmp(head, "VOL", 3) != 0) throw bad("does not start with \"VOL\"");
  if (head[3] != 3) throw bad(fmt::format("has version {}; haze reads version 3", int(head[3])));
  auto i32 = [&](int off) {
    int32_t v;
    std::memcpy(&v, head + off, 4);
    return v;
  };
  auto f32 = [&](int off) {
    float v;
    std::memcpy(&v, head + off, 4);
    return v;
  };
  if (i32(4) != 1)
    throw bad(fmt::format("has encoding {}; haze reads encoding 1 (float32)", i32(4)));
  GridData d;
  d.nx = i32(8), d.ny = i32(12), d.nz = i32(16), d.channels = i32(20);
  if (d.nx <= 0 || d.ny <= 0 || d.nz <= 0 || d.nx > 4096 || d.ny > 4096 || d.nz > 4096)
    throw bad(fmt::format("has resolution {}x{}x{}: each must be in 1..4096", d.nx, d.ny, d.nz));
  if (d.channels != 1 && d.channels != 3)
    throw bad(fmt::format("has {} channels: 1 or 3 are supported", d.channels));
  d.box.lo = Vec3(f32(24), f32(28), f32(32));
  d.box.hi = Vec3(f32(36), f32(40), f32(44));
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(d.box.lo[a]) || !std::isfinite(d.box.hi[a]) || !(d.box.lo[a] < d.box.hi[a]))
      throw bad("has a bounding box that is not finite with min < max on every axis");
  const uint64_t count = uint64_t(d.nx) * uint64_t(d.ny) * uint64_t(d.nz) * uint64_t(d.channels);
  const uint64_t expect = uint64_t(header) + 4 * count;
  if (uint64_t(size) != expect)
    throw bad(fmt::format("is {} bytes, but its header ({}x{}x{}, {} channel(s)) needs {}", size,
                          d.nx, d.ny, d.nz, d.channels, expect));
  // Refuse a grid that could not fit before allocating it (a sparse file can claim 256 GiB).
  std::string shortfall = memoryShortfall(4 * count);
  if (!shortfall.empty())
    throw bad(fmt::format("holds {}x{}x{}x{} values; loading it needs {}", d.nx, d.ny, d.nz,
                          d.channels, shortfall));
  d.values.resize(count);
  f.read(reinterpret_cast<char*>(d.values.data()), std::streamsize(4 * count));
  if (!f) throw bad("could not be read to the end");
  for (uint64_t i = 0; i < count; ++i)
    if (!std::isfinite(d.values[i]))
      throw bad(fmt::format("value {} (of {}) is not finite", i, count));
  return d;
}

void writeVol(const std::string& path, const GridData& d) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  f.write("VOL", 3);
  f.put(3);
  int32_t ints[5] = {1, d.nx, d.ny, d.nz, d.channels};
  f.write(reinterpret_cast<const char*>(ints), sizeof(ints));
  float box[6] = {d.box.lo.x, d.box.lo.y, d.box.lo.z, d.box.hi.x, d.box.hi.y, d.box.hi.z};
  f.write(reinterpret_cast<const char*>(box), sizeof(box));
  f.write(reinterpret_cast<const char*>(d.values.data()), std::streamsize(4 * d.values.size()));
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace haze
