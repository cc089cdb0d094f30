// `haze smoke OUT.vol|OUT.vdb`: simulates a rising smoke plume and writes its density
// grid, as a Mitsuba .vol file or an OpenVDB float grid named "density".
#include <fmt/format.h>

#include <chrono>
#include <filesystem>

#include "app/commands/commands.h"
#include "core/error.h"
#include "io/vdb_io.h"
#include "io/vol_io.h"
#include "scene/smoke_sim.h"

namespace haze {

int runSmoke(const SmokeArgs& args) {
  namespace fs = std::filesystem;
  fs::path out(args.output);
  const bool vdb = out.extension() == ".vdb";
  if (out.extension() != ".vol" && !vdb)
    throw InputError(fmt::format("smoke: output '{}' must end in .vol or .vdb", args.output));
  if (!out.parent_path().empty() && !fs::is_directory(out.parent_path()))
    throw InputError(
        fmt::format("smoke: directory '{}' does not exist", out.parent_path().string()));
  if (args.resolution < 8 || args.resolution > 256)
    throw InputError("smoke: --res must be in 8..256");
  if (args.steps < 1 || args.steps > 10000) throw InputError("smoke: --steps must be in 1..10000");
  SmokeSettings s;
  s.nx = s.nz = args.resolution;
  s.ny = args.resolution * 3 / 2;
  s.steps = args.steps;
  s.seed = args.seed;
  auto t0 = std::chrono::steady_clock::now();
  GridData d = simulateSmoke(s);
  fs::path tmp = out.parent_path() / fmt::format(".{}.tmp", out.filename().string());
  try {
    if (vdb)
      writeVdb(tmp.string(), d, "density");
    else
      writeVol(tmp.string(), d);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);  // no partial file is left behind
    throw;
  }
  fs::rename(tmp, out);
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  float mx = 0;
  for (float v : d.values) mx = std::max(mx, v);
  fmt::print(stderr, "haze: {} ({}x{}x{} density, max {:.3g}), {} steps in {:.2f}s\n", args.output,
             d.nx, d.ny, d.nz, mx, s.steps, secs);
  return 0;
}

}  // namespace haze
