// Heterogeneous media on the shipped smoke grid (scenes/rising-smoke.vol, density scale
// 10 as in the scene): trilinear lookups per second for the dense grid and for the same
// grid as an OpenVDB file looked up through NanoVDB and through OpenVDB; delta tracking
// (free flight) and ratio tracking (transmittance) queries per second with one majorant
// (cells = 1) and the automatic majorant grid (cells = 0), and the density lookups
// ("steps") each query takes.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "core/rng.h"
#include "core/sampling.h"
#include "io/vdb_io.h"
#include "io/vol_io.h"
#include "scene/medium.h"

namespace haze {
namespace {

enum Backend { kDense, kNanoVdb, kOpenVdb };
const char* kBackendNames[] = {"dense", "nanovdb", "openvdb"};

std::shared_ptr<const Volume> smoke(int backend) {
  static const GridData data =
      readVol(std::string(HAZE_SOURCE_DIR) + "/scenes/rising-smoke.vol", {"bench", 0});
  static const std::string vdb = [] {
    auto p = std::filesystem::temp_directory_path() / "haze_bench_smoke.vdb";
    writeVdb(p.string(), data, "density");
    return p.string();
  }();
  static std::shared_ptr<const Volume> v[3];
  if (!v[backend]) {
    if (backend == kDense)
      v[backend] = std::make_shared<GridVolume>(data, Transform(), "smoke");
    else
      v[backend] = readVdbVolume(vdb, "density", Transform(), {"bench", 0},
                                 backend == kNanoVdb ? VdbLookup::NanoVdb : VdbLookup::OpenVdb);
  }
  return v[backend];
}

// Forwards to a volume and counts its density lookups.
class Counting final : public Volume {
 public:
  explicit Counting(std::shared_ptr<const Volume> v) : v_(std::move(v)) {}
  float lookupFloat(const Vec3& p) const override { return ++n, v_->lookupFloat(p); }
  Color lookupColor(const Vec3& p) const override { return ++n, v_->lookupColor(p); }
  float maxFloat() const override { return v_->maxFloat(); }
  std::pair<float, float> valueRange() const override { return v_->valueRange(); }
  Bounds3 bounds() const override { return v_->bounds(); }
  std::vector<float> cellMaxima(const Bounds3& b, int x, int y, int z) const override {
    return v_->cellMaxima(b, x, y, z);
  }
  std::array<int, 3> resolution() const override { return v_->resolution(); }
  std::string describe() const override { return v_->describe(); }
  mutable long long n = 0;

 private:
  std::shared_ptr<const Volume> v_;
};

void BM_VolumeLookup(benchmark::State& state) {
  auto v = smoke(int(state.range(0)));
  state.SetLabel(kBackendNames[state.range(0)]);
  Bounds3 b = v->bounds();
  Rng rng(5);
  double sink = 0;
  for (auto _ : state)
    sink += v->lookupFloat(b.lo + (b.hi - b.lo) * Vec3(rng.next1D(), rng.next1D(), rng.next1D()));
  benchmark::DoNotOptimize(sink);
  state.counters["lookups/s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VolumeLookup)->Arg(kDense)->Arg(kNanoVdb)->Arg(kOpenVdb);

// Rays from a sphere around the grid towards points inside it.
template <bool kTransmittance>
double query(const HeterogeneousMedium& m, const Bounds3& b, Rng& rng) {
  Vec3 c = (b.lo + b.hi) * 0.5f;
  float r = length(b.hi - b.lo);
  Vec3 o = c + sampleUniformSphere(rng.next2D()) * r;
  Vec3 target = b.lo + (b.hi - b.lo) * Vec3(rng.next1D(), rng.next1D(), rng.next1D());
  Ray ray{o, normalize(target - o), kInfinity};
  if constexpr (kTransmittance)
    return m.transmittance(ray, 2 * r, rng).g;
  else
    return m.sampleDistance(ray, 2 * r, rng).t;
}

template <bool kTransmittance>
void BM_Tracking(benchmark::State& state) {
  auto v = smoke(int(state.range(0)));
  int cells = int(state.range(1));
  auto albedo = std::make_shared<ConstVolume>(Color(0.9f));
  state.SetLabel(
      fmt::format("{} majorant {}", kBackendNames[state.range(0)], cells == 1 ? "global" : "grid"));
  HeterogeneousMedium m(v, albedo, 10.0f, cells);
  Rng rng(3);
  double sink = 0;
  for (auto _ : state) sink += query<kTransmittance>(m, v->bounds(), rng);
  benchmark::DoNotOptimize(sink);
  // Lookups per query, counted on a separate run of 20000 queries.
  auto counting = std::make_shared<Counting>(v);
  HeterogeneousMedium mc(counting, albedo, 10.0f, cells);
  Rng rc(3);
  for (int i = 0; i < 20000; ++i) sink += query<kTransmittance>(mc, v->bounds(), rc);
  double perQuery = double(counting->n) / 20000.0;
  state.counters["queries/s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["steps/query"] = perQuery;
  state.counters["steps/s"] =
      benchmark::Counter(double(state.iterations()) * perQuery, benchmark::Counter::kIsRate);
}
BENCHMARK_TEMPLATE(BM_Tracking, false)
    ->Name("BM_DeltaTracking")
    ->ArgsProduct({{kDense, kNanoVdb, kOpenVdb}, {1, 0}});
BENCHMARK_TEMPLATE(BM_Tracking, true)
    ->Name("BM_RatioTracking")
    ->ArgsProduct({{kDense, kNanoVdb, kOpenVdb}, {1, 0}});

}  // namespace
}  // namespace haze
