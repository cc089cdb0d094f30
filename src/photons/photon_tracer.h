// Photon tracing (the seed's tracePhoton, with media): paths from the lights through
// surfaces and media, stored into the global (surface), caustic and volume maps.
#pragma once
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "photons/photon_beam.h"
#include "photons/photon_exchange.h"
#include "photons/photon_map.h"
#include "scene/scene.h"

namespace haze {

enum MapKind { kGlobalMap = 0, kCausticMap = 1, kVolumeMap = 2, kMapKinds = 3 };
const char* mapName(int kind);

struct PhotonTracerSettings {
  // Photons wanted in each map (0: the map is not built).
  std::array<uint64_t, kMapKinds> wanted{0, 0, 0};
  int maxDepth = -1;  // longest light path stored, in Mitsuba's path length; -1: no limit
  int rrDepth = 5;    // Russian roulette on the throughput from this many events on
  // Leave out volume photons whose light path scattered nowhere before (the
  // single-scattered light the renderer samples directly); photons that reached the
  // medium through a specular surface are kept.
  bool skipDirectVolume = false;
  // Photon paths whose free flights in media are stored as beams (photon_beam.h): paths
  // 0 .. beamPaths - 1 store every flight the depth allows (but the unscattered light's
  // with skipDirectVolume), beside the points they store in the maps.
  uint64_t beamPaths = 0;
  uint64_t seed = 0;
  // Tracing gives up on maps that are not full after this many paths (0: a default of
  // 16 paths per wanted photon, at least 2^20).
  uint64_t maxPaths = 0;
  // Set (by SIGINT): tracing stops after the current batch of paths and the result is
  // marked interrupted (its maps are incomplete: the caller drops the pass).
  const std::atomic<bool>* interrupt = nullptr;
  // --time: past this moment tracing stops after the paths in progress (but not before
  // its first round) and keeps whole paths, divided by the number traced: the maps are
  // complete for that many paths, only smaller than asked.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  // Members tracing these paths together (photon_exchange.h); none: this process alone.
  PhotonExchange* exchange = nullptr;
  // End a path once nothing it could still store is wanted (the maps are the same either
  // way; tests compare with false, which traces every path to its end).
  bool endUselessPaths = true;
};

struct PhotonTracingResult {
  std::array<PhotonMap, kMapKinds> maps;
  // The number of emitted paths each map's photons were traced from: the photons'
  // power is divided by it.
  std::array<uint64_t, kMapKinds> paths{0, 0, 0};
  std::array<bool, kMapKinds> full{false, false, false};
  // The beams, their power divided by beamPaths, the paths they were traced from (fewer
  // than asked when --time cut the tracing).
  PhotonBeams beams;
  uint64_t beamPaths = 0;
  uint64_t emittedPaths = 0;  // paths traced in all
  double traceSeconds = 0, buildSeconds = 0;
  bool capped = false;       // stopped at maxPaths with some map not full
  bool interrupted = false;  // settings.interrupt was set: the maps are incomplete
  bool cut = false;          // stopped at settings.deadline with some map not full
  uint64_t guardHits = 0;    // paths cut at the 2^16-event cap (never, in sane scenes)
};

// Traces until every wanted map holds at least its count, or settings.maxPaths paths
// (a map projected not to fill within them stops at a fiftieth of its count), in
// parallel; the maps are the same for any thread count. Each photon path i uses the
// random stream mixSeed(seed, i). The maps are built (kd-tree) before returning.
PhotonTracingResult tracePhotons(const Scene& scene, const PhotonTracerSettings& settings);

// One photon path; appends to the three per-map lists. Exposed for tests.
struct PhotonPathOutput {
  std::array<std::vector<Photon>, kMapKinds> photons;
  PhotonBeams beams;
  bool guardHit = false;  // the path was cut at the event cap
};
class PhotonEmitter {
 public:
  explicit PhotonEmitter(const Scene& scene);
  // Traces path `index`; stored powers are the full path flux (not yet divided by the
  // number of paths).
  void tracePath(const PhotonTracerSettings& settings, uint64_t index, PhotonPathOutput& out) const;
  bool hasLights() const { return totalPower_ > 0; }

 private:
  const Scene& scene_;
  uint16_t mediumIndex(const Medium* m) const;
  std::vector<float> cdf_;  // light selection by power (average over channels)
  float totalPower_ = 0;
};

}  // namespace haze
