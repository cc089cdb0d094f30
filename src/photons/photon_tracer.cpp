#include "photons/photon_tracer.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace haze {

const char* mapName(int kind) {
  switch (kind) {
    case kGlobalMap:
      return "global";
    case kCausticMap:
      return "caustic";
    default:
      return "volume";
  }
}

PhotonEmitter::PhotonEmitter(const Scene& scene) : scene_(scene) {
  float sum = 0;
  for (const auto& light : scene.lights) {
    float p = std::max(0.0f, light->power().average());
    sum += std::isfinite(p) ? p : 0.0f;
    cdf_.push_back(sum);
  }
  totalPower_ = sum;
}

uint16_t PhotonEmitter::mediumIndex(const Medium* m) const {
  for (size_t i = 0; i < scene_.media.size(); ++i)
    if (scene_.media[i].get() == m) return uint16_t(i);
  return 0;
}

namespace {
// Whether a photon stored after `depth` earlier events can still contribute to a path
// of at most maxDepth segments: the eye path adds the gather vertex and the eye, so the
// light path to this vertex may have at most maxDepth - 1 vertices after the light.
bool depthAllows(int depth, int maxDepth) { return maxDepth < 0 || depth + 2 <= maxDepth; }
}  // namespace

void PhotonEmitter::tracePath(const PhotonTracerSettings& settings, uint64_t index,
                              PhotonPathOutput& out) const {
  if (totalPower_ <= 0) return;
  Rng rng(mixSeed(settings.seed, index, 0x70686f746f6e73ULL));
  // Pick a light in proportion to its power.
  float u = rng.next1D() * totalPower_;
  size_t li = size_t(std::upper_bound(cdf_.begin(), cdf_.end(), u) - cdf_.begin());
  li = std::min(li, cdf_.size() - 1);
  while (li > 0 && cdf_[li] == cdf_[li - 1]) --li;  // never a zero-power light
  float pLight = (cdf_[li] - (li > 0 ? cdf_[li - 1] : 0.0f)) / totalPower_;
  if (pLight <= 0) return;
  const Light& light = *scene_.lights[li];
  Vec2 uPos = rng.next2D(), uDir = rng.next2D();
  EmissionSample es = light.sampleEmission(uPos, uDir, rng.next1D());
  Color beta = es.weight / pLight;
  if (beta.isBlack() || !beta.isFinite()) return;
  Ray ray = es.ray;
  float skip = 0.0f;  // the path before ray.o that a lift off a surface left out (spawnSkip)
  if (lengthSquared(es.n) > 0) {
    float side = dot(ray.d, es.n) > 0 ? 1.0f : -1.0f;
    skip = spawnSkip(ray.o, es.n, ray.d);
    ray.o += es.n * (side * rayEpsilon(ray.o));
  }
  const Medium* medium = light.medium;
  const bool direct = light.sampledDirectly();  // unscattered light comes from sampleLi
  const bool wantGlobal = settings.wanted[kGlobalMap] > 0;
  const bool wantCaustic = settings.wanted[kCausticMap] > 0;
  const bool wantVolume = settings.wanted[kVolumeMap] > 0;
  const bool wantBeams = index < settings.beamPaths;
  const float beta0 = beta.maxValue();
  // Spectral MIS over the whole path (as volpath's): a hero channel samples every free
  // flight, ru carries each channel's path density over the hero's, and the power a
  // photon carries is beta / mean(ru), at most 3 times its albedo product per channel.
  // The hero is stratified over consecutive photons: each run of three takes every channel.
  const int hero = int(index % 3);
  Color ru(1.0f);
  auto power = [&](const Color& b, const Color& r) { return b / r.average(); };
  int depth = 0;  // scattering events so far (null boundaries do not count)
  // The path's depth by the file's rule, which maxDepth bounds: the events, less the
  // straight crossings of Mitsuba 2/3 files, plus the null boundaries of 0.x files
  // (Scene::crossingsCount).
  int length = 0;
  const bool crossingsCount = scene_.crossingsCount;
  bool allSpecular = true;  // every event so far was a specular one

  constexpr int kMaxEvents = 1 << 16;  // a cap against endless paths, counted if reached
  out.guardHit = false;
  int guard = 0;
  // A path ends once no map still filling could take another of its photons: with only
  // the caustic map filling (the others full, no beams), once it scattered anywhere but
  // off a specular surface. Storing draws no random numbers, so what it stored is the same.
  auto canStoreMore = [&] {
    return !settings.endUselessPaths || wantGlobal || wantVolume || wantBeams ||
           (wantCaustic && allSpecular);
  };
  for (; guard < kMaxEvents && canStoreMore(); ++guard) {
    SurfaceHit hit;
    bool found = scene_.intersect(ray, hit);
    float tMax = found ? hit.t : kInfinity;
    const Ray flight = extendedBack(ray, skip);  // the medium's segment, from the surface
    Color eventWeight;       // the factor this event's scattering multiplies beta by
    Color eventRatio(1.0f);  // and ru by
    bool mediumEvent = false;
    if (medium) {
      if (wantBeams && depthAllows(length, settings.maxDepth) &&
          !(settings.skipDirectVolume && depth == 0 && direct)) {
        // The whole flight, to the surface or where the medium ends, whatever distance
        // is sampled below (a long beam: its transmittance is applied at query time).
        float length = std::min(tMax + skip, medium->extent(flight));
        if (length > 0 && length < kInfinity) {
          PhotonBeam b;
          b.o = flight.o;
          b.length = length;
          b.power = power(beta, ru);
          b.d = OctDirection::encode(ray.d);
          out.beams.beams.push_back(b);
          out.beams.medium.push_back(mediumIndex(medium));
        }
      }
      FlightSample fs = medium->sampleFlight(flight, tMax + skip, hero, rng);
      if (!(fs.heroPdf > 0)) break;
      if (fs.scattered) {
        Vec3 p = flight.at(fs.t);
        eventWeight = fs.f / fs.heroPdf;
        eventRatio = fs.pdf / fs.heroPdf;
        // Stored power: the path's power through the collision.
        Color stored = power(beta * eventWeight, ru * eventRatio);
        if (wantVolume && depthAllows(length, settings.maxDepth) &&
            !(settings.skipDirectVolume && depth == 0 && direct))
          out.photons[kVolumeMap].emplace_back(p, -ray.d, stored, depth,
                                               medium->sigmaT(p).maxValue());
        ++depth;
        ++length;
        allSpecular = false;
        if (!depthAllows(length, settings.maxDepth)) break;
        PhaseSample ps = medium->phase().sample(-ray.d, rng.next2D());
        if (ps.pdf <= 0) break;  // (sampled exactly: weight 1)
        ray = {p, ps.wi, kInfinity};
        skip = 0.0f;
        mediumEvent = true;
      } else {
        beta *= fs.f / fs.heroPdf;
        ru *= fs.pdf / fs.heroPdf;
        if (beta.isBlack()) break;
      }
    }
    if (!mediumEvent) {
      if (!found) break;
      const BSDF* bsdf = hit.shape->bsdf;
      if (!bsdf) {  // index-matched boundary
        if (crossingsCount && !depthAllows(++length, settings.maxDepth)) break;
        medium = Scene::mediumAfter(hit, ray.d, medium);
        skip = spawnSkip(hit, ray.d);
        ray = spawnRay(hit, ray.d);
        continue;
      }
      Vec3 wo = -ray.d;  // toward where the photon came from
      if (bsdf->hasDiffuse() && (depth > 0 || !direct) && depthAllows(length, settings.maxDepth)) {
        // Direct photons are left out where the renderer samples direct light.
        if (allSpecular) {
          if (wantCaustic) out.photons[kCausticMap].emplace_back(hit.p, wo, power(beta, ru), depth);
        } else if (wantGlobal) {
          out.photons[kGlobalMap].emplace_back(hit.p, wo, power(beta, ru), depth);
        }
      }
      const Frame frame = shadingFrame(hit);
      const Vec3 woL = frame.toLocal(wo);
      const BSDFContext ctx = surfaceContext(hit, frame, TransportMode::Importance);
      // At the last vertex only a straight crossing that does not count goes on.
      const bool last = !depthAllows(length + 1, settings.maxDepth);
      if (last && (crossingsCount || bsdf->passThrough(woL, ctx).isBlack())) break;
      BSDFSample bs;
      float uLobe = rng.next1D();
      if (!bsdf->sample(woL, rng.next2D(), uLobe, ctx, bs)) break;
      ++depth;
      if (crossingsCount || !bs.passedThrough) {
        if (last) break;
        ++length;
      }
      Vec3 wi = frame.toWorld(bs.wi);
      bool reflect = dot(wi, hit.ng) * dot(wo, hit.ng) > 0;
      if (reflect == bs.transmitted) break;  // shading normal disagrees with geometry
      allSpecular = allSpecular && bs.delta;
      eventWeight = bs.weight;
      medium = Scene::mediumAfter(hit, wi, medium);
      skip = spawnSkip(hit, wi);
      ray = spawnRay(hit, wi);
    }
    // The event's albedo decides survival (Jensen 1996), so photons keep their power
    // in grey media and on grey surfaces: P(survive) = min(1, |power after| / |emitted|).
    // Against the emitted power, not the power before, so that the ups and downs of the
    // channel ratios cannot ratchet the power up (each survival puts it back to the
    // emitted power).
    {
      Color next = beta * eventWeight, nextRu = ru * eventRatio;
      float q = std::min(1.0f, power(next, nextRu).maxValue() / beta0);
      if (!(q > 0) || rng.next1D() >= q) break;
      beta = next / q;
      ru = nextRu;
    }
    // Russian roulette on the throughput after rrDepth events.
    if (depth >= settings.rrDepth) {
      // Only once the power fell below the emitted one, and by its ratio to it, so that a
      // survivor is back at full power (no compounding over the events of a dense
      // albedo-1 medium).
      // (No cut of long paths at full power, unlike survivalProbability's: the albedo's
      // survival already ends them wherever the albedo is below 1, and the event cap
      // where nothing is ever absorbed.)
      float q = std::min(power(beta, ru).maxValue() / beta0, 1.0f);
      if (!(q > 0)) break;
      if (q < 1.0f) {
        if (rng.next1D() >= q) break;
        beta = beta / q;
      }
    }
  }
  if (guard == kMaxEvents) out.guardHit = true;
}

namespace {
// What one chunk of paths stored, in path order.
struct ChunkOut {
  std::array<std::vector<Photon>, kMapKinds> photons;
  std::array<std::vector<uint32_t>, kMapKinds> pathEnd;  // photons after each path
  PhotonBeams beams;
  uint64_t guardHits = 0;
  bool traced = false;  // false: skipped at an interrupt or the deadline
};

// A chunk as bytes, for the members of a PhotonExchange (who run the same binary).
template <typename T>
void putVector(std::string& out, const std::vector<T>& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  const uint64_t n = v.size();
  out.append(reinterpret_cast<const char*>(&n), sizeof(n));
  out.append(reinterpret_cast<const char*>(v.data()), n * sizeof(T));
}
template <typename T>
void getVector(const std::string& in, size_t& at, std::vector<T>& v) {
  uint64_t n = 0;
  if (in.size() - at < sizeof(n)) throw std::runtime_error("photon exchange: a short chunk");
  std::memcpy(&n, in.data() + at, sizeof(n));
  at += sizeof(n);
  if ((in.size() - at) / sizeof(T) < n) throw std::runtime_error("photon exchange: a short chunk");
  v.resize(n);
  std::memcpy(static_cast<void*>(v.data()), in.data() + at, n * sizeof(T));
  at += n * sizeof(T);
}
std::string toBytes(const ChunkOut& o) {
  std::string out;
  out.push_back(o.traced ? 1 : 0);
  out.append(reinterpret_cast<const char*>(&o.guardHits), sizeof(o.guardHits));
  for (int m = 0; m < kMapKinds; ++m) {
    putVector(out, o.photons[m]);
    putVector(out, o.pathEnd[m]);
  }
  putVector(out, o.beams.beams);
  putVector(out, o.beams.medium);
  return out;
}
ChunkOut fromBytes(const std::string& in) {
  ChunkOut o;
  if (in.size() < 1 + sizeof(o.guardHits))
    throw std::runtime_error("photon exchange: a short chunk");
  o.traced = in[0] != 0;
  std::memcpy(&o.guardHits, in.data() + 1, sizeof(o.guardHits));
  size_t at = 1 + sizeof(o.guardHits);
  for (int m = 0; m < kMapKinds; ++m) {
    getVector(in, at, o.photons[m]);
    getVector(in, at, o.pathEnd[m]);
  }
  getVector(in, at, o.beams.beams);
  getVector(in, at, o.beams.medium);
  return o;
}
}  // namespace

PhotonTracingResult tracePhotons(const Scene& scene, const PhotonTracerSettings& settings) {
  using Clock = std::chrono::steady_clock;
  auto t0 = Clock::now();
  PhotonTracingResult result;
  PhotonEmitter emitter(scene);
  uint64_t totalWanted = 0;
  for (uint64_t w : settings.wanted) totalWanted += w;
  std::array<std::vector<Photon>, kMapKinds> collected;
  std::array<bool, kMapKinds> done{};
  // What each map takes: its count, or the floor of a map that cannot fill (below).
  std::array<uint64_t, kMapKinds> target = settings.wanted;
  for (int m = 0; m < kMapKinds; ++m) {
    done[m] = settings.wanted[m] == 0;
    collected[m].reserve(settings.wanted[m]);  // what the memory estimate counts on
  }
  uint64_t maxPaths = settings.maxPaths ? settings.maxPaths
                                        : std::max<uint64_t>(uint64_t(1) << 20, 16 * totalWanted);
  const uint64_t chunk = 4096;
  uint64_t next = 0;  // paths traced so far

  PhotonBeams beams;
  maxPaths = std::max(maxPaths, settings.beamPaths);
  // The beams come from the first beamPaths paths, whatever the maps need.
  auto beamsDone = [&] { return next >= settings.beamPaths; };
  auto allDone = [&] {
    return beamsDone() && std::all_of(done.begin(), done.end(), [](bool d) { return d; });
  };
  auto interrupted = [&] { return settings.interrupt && settings.interrupt->load(); };
  auto pastDeadline = [&] { return settings.deadline && Clock::now() >= *settings.deadline; };
  while (emitter.hasLights() && !allDone() && next < maxPaths && !result.cut) {
    // The round is sized from the fill rates so far, for the map that will fill first, so that no
    // map collects much more than it still needs (the batch's photons are held until merged): the
    // peak memory stays near one copy of the maps. Which paths a map takes does not
    // depend on the rounds, so neither do the maps.
    uint64_t nPaths = 16384;
    if (next > 0) {
      nPaths = ~uint64_t(0);
      for (int m = 0; m < kMapKinds; ++m) {
        if (done[m]) continue;
        uint64_t have = collected[m].size();
        uint64_t need =
            have == 0 ? next
                      : uint64_t(double(target[m] - have) * double(next) / double(have) * 1.05);
        nPaths = std::min(nPaths, need + chunk);
      }
      if (!beamsDone()) nPaths = std::min(nPaths, settings.beamPaths - next);
      nPaths = std::min<uint64_t>(nPaths, uint64_t(1) << 22);
    }
    nPaths = std::min(nPaths, maxPaths - next);
    uint64_t nChunks = (nPaths + chunk - 1) / chunk;
    std::vector<ChunkOut> outs(nChunks);
    const uint64_t base = next;
    // Paths store photons only for the maps still filling: the others would drop them.
    // (Storing draws no random numbers, so the paths, and the maps, are unchanged.)
    PhotonTracerSettings round = settings;
    for (int m = 0; m < kMapKinds; ++m)
      if (done[m]) round.wanted[m] = 0;
    const bool mayCut = base > 0;  // the first round always runs whole
    PhotonExchange* ex =
        settings.exchange && settings.exchange->size() > 1 ? settings.exchange : nullptr;
    auto mine = [&](uint64_t c) { return !ex || int(c % uint64_t(ex->size())) == ex->rank(); };
    tbb::parallel_for(uint64_t(0), nChunks, [&](uint64_t c) {
      if (!mine(c) || interrupted() || (mayCut && pastDeadline())) return;
      ChunkOut& o = outs[c];
      uint64_t first = base + c * chunk, last = std::min(base + nPaths, first + chunk);
      PhotonPathOutput path;
      for (int m = 0; m < kMapKinds; ++m) o.pathEnd[m].reserve(last - first);
      for (uint64_t i = first; i < last; ++i) {
        for (auto& v : path.photons) v.clear();
        path.beams.beams.clear();
        path.beams.medium.clear();
        emitter.tracePath(round, i, path);
        auto& ob = o.beams;
        ob.beams.insert(ob.beams.end(), path.beams.beams.begin(), path.beams.beams.end());
        ob.medium.insert(ob.medium.end(), path.beams.medium.begin(), path.beams.medium.end());
        o.guardHits += path.guardHit;
        for (int m = 0; m < kMapKinds; ++m) {
          o.photons[m].insert(o.photons[m].end(), path.photons[m].begin(), path.photons[m].end());
          o.pathEnd[m].push_back(uint32_t(o.photons[m].size()));
        }
      }
      o.traced = true;
    });
    bool anyInterrupted = interrupted();
    if (ex) {  // every member gets every chunk, and all merge them alike
      std::vector<std::string> bytes(nChunks);
      for (uint64_t c = 0; c < nChunks; ++c)
        if (mine(c)) bytes[c] = toBytes(outs[c]);
      anyInterrupted = ex->allGather(bytes, anyInterrupted);
      for (uint64_t c = 0; c < nChunks; ++c)
        if (!mine(c)) outs[c] = fromBytes(bytes[c]);
    }
    // Merge in path order: a map takes whole paths until it holds its count. At the
    // deadline, the paths end before the first chunk that was skipped.
    next = base + nPaths;
    for (uint64_t c = 0; c < nChunks; ++c) {
      uint64_t first = base + c * chunk;
      if (!outs[c].traced) {
        next = first;
        result.cut = !anyInterrupted && !allDone();
        break;
      }
      for (int m = 0; m < kMapKinds; ++m) {
        if (done[m]) continue;
        const auto& ph = outs[c].photons[m];
        const auto& ends = outs[c].pathEnd[m];
        uint64_t have = collected[m].size(), wanted = target[m];
        size_t take = ph.size(), paths = ends.size();
        if (have + ph.size() >= wanted) {
          size_t j = size_t(std::lower_bound(ends.begin(), ends.end(), uint32_t(wanted - have)) -
                            ends.begin());
          take = ends[j];
          paths = j + 1;
          done[m] = true;
          result.full[m] = wanted == settings.wanted[m];
        }
        collected[m].insert(collected[m].end(), ph.begin(), ph.begin() + ptrdiff_t(take));
        result.paths[m] = first + paths;
      }
      const PhotonBeams& cb = outs[c].beams;
      beams.beams.insert(beams.beams.end(), cb.beams.begin(), cb.beams.end());
      beams.medium.insert(beams.medium.end(), cb.medium.begin(), cb.medium.end());
      result.guardHits += outs[c].guardHits;
      outs[c] = ChunkOut();
    }
    if (anyInterrupted) {
      result.interrupted = true;
      break;
    }
    // Maps that cannot fill within the cap: one empty after 2^16 paths while the others
    // are full gives up. One projected to need more paths than the cap fills to a floor
    // of a fiftieth of its count instead, or gives up where the cap would not reach even
    // that: stopping it as soon as the others are full could leave it a few hundred
    // photons, whose lookups then span much of the scene (a bias no number of passes
    // removes; docs/results.md, issue 19).
    for (int m = 0; m < kMapKinds; ++m) {
      if (done[m]) continue;
      uint64_t have = collected[m].size();
      bool othersDone = true;
      for (int o = 0; o < kMapKinds; ++o) othersDone = othersDone && (o == m || done[o]);
      if (have == 0) {
        if (othersDone && next >= (uint64_t(1) << 16)) done[m] = true;
        continue;
      }
      const double rate = double(have) / double(next);  // photons a path so far
      if (double(target[m]) > 1.5 * double(maxPaths) * rate) {
        const uint64_t floor = std::max<uint64_t>(settings.wanted[m] / 50, 1);
        if (have >= floor || double(floor) > 1.5 * double(maxPaths) * rate)
          done[m] = true;
        else
          target[m] = floor;
      }
    }
  }
  result.emittedPaths = next;
  // (A map that stopped short keeps its paths: those whose photons it took. Dividing by
  // every path traced would darken it where the others went on filling after it stopped.)
  for (int m = 0; m < kMapKinds; ++m)
    if (settings.wanted[m] > 0 && !result.full[m]) result.capped = !result.cut;
  // Divide by the number of paths each map was traced from.
  for (int m = 0; m < kMapKinds; ++m) {
    auto& ph = collected[m];
    if (ph.empty()) continue;
    float inv = 1.0f / float(result.paths[m]);
    tbb::parallel_for(size_t(0), ph.size(), [&](size_t i) { ph[i].power *= inv; });
  }
  result.beamPaths = std::min(next, settings.beamPaths);
  if (!beams.empty()) {
    float inv = 1.0f / float(result.beamPaths);
    tbb::parallel_for(size_t(0), beams.size(), [&](size_t i) { beams.beams[i].power *= inv; });
  }
  result.beams = std::move(beams);
  auto t1 = Clock::now();
  for (int m = 0; m < kMapKinds; ++m) result.maps[m] = PhotonMap(std::move(collected[m]));
  tbb::parallel_invoke([&] { result.maps[0].build(); }, [&] { result.maps[1].build(); },
                       [&] { result.maps[2].build(); });
  auto t2 = Clock::now();
  result.traceSeconds = std::chrono::duration<double>(t1 - t0).count();
  result.buildSeconds = std::chrono::duration<double>(t2 - t1).count();
  return result;
}

}  // namespace haze
