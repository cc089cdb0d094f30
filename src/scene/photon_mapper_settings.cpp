#include "scene/photon_mapper_settings.h"

namespace haze {

const std::vector<SettingRow<PhotonMapperSettings>>& PhotonMapperSettings::table() {
  using S = PhotonMapperSettings;
  constexpr double kCount = 1 << 30, kSamples = 1 << 16, kDepth = 1 << 20;
  static const std::vector<SettingRow<S>> rows = {
      numberRow("globalPhotons", &S::globalPhotons,
                "photons wanted in the global map (surfaces, indirect, not caustic); 0: no map", 0,
                kCount),
      numberRow(
          "causticPhotons", &S::causticPhotons,
          "photons wanted in the caustic map (light, specular bounces, then a diffuse surface)", 0,
          kCount),
      numberRow("volumePhotons", &S::volumePhotons,
                "photons wanted in the volume map (every medium collision); none without media", 0,
                kCount),
      numberRow("directSamples", &S::directSamples,
                "light samples for direct light at each surface with a non-delta lobe", 0,
                kSamples),
      numberRow("glossySamples", &S::glossySamples,
                "directions integrating the first glossy surface a camera path meets", 0, kSamples),
      numberRow("maxDepth", &S::maxDepth,
                "longest path, Mitsuba's counting (-1: no limit; 2: single scattering): a photon "
                "is stored only if its path plus the gather vertex and the camera fit",
                -1, kDepth),
      numberRow("rrDepth", &S::rrDepth,
                "events after which photon paths and camera chains play Russian roulette (only "
                "below full power)",
                1, kDepth),
      numberRow("globalLookupRadius", &S::globalLookupRadius,
                "largest global-map lookup radius, a fraction of the bounding-sphere radius", 0,
                1e6, true),
      numberRow("causticLookupRadius", &S::causticLookupRadius,
                "largest caustic-map lookup radius, the same units", 0, 1e6, true),
      numberRow("lookupSize", &S::lookupSize,
                "k of the k-nearest surface lookups (global and caustic)", 2, kSamples),
      flagRow("hideEmitters", &S::hideEmitters,
              "emitters seen directly by the camera render black"),
      choiceRow("volumeEstimate", &S::volumeEstimate,
                "haze: the volume radiance estimate: march, ray-marched k-nearest point queries "
                "(Jensen & Christensen 1998); beam, the beam radiance estimate, one query per "
                "camera segment (Jarosz, Zwicker & Jensen 2008); beams, photon beams, every "
                "photon flight in a medium stored whole and gathered by Beam x Beam 1D (Jarosz "
                "et al. 2011); beams2d, the same beams gathered by Beam x Beam 2D, whose "
                "weight stays bounded where a beam is seen end-on",
                {"march", "beam", "beams", "beams2d"}),
      numberRow("stepSize", &S::stepSize,
                "haze: the march's step in scene units (automatic: below)", 0, 1e30, false,
                "automatic"),
      numberRow("volumeLookupSize", &S::volumeLookupSize,
                "k of the k-nearest volume lookups (march; the adaptive beam radii); automatic: "
                "120 for the beam estimate (Mitsuba's default), 10 for the march, whose error at "
                "60 s was within 4 % of the lowest of k 7 to 120 on five shipped scenes, and "
                "up to 5 times lower than with 120 (docs/results.md); 1 is refused (the k-th "
                "photon only sets the radius)",
                0, kSamples, false, "automatic"),
      numberRow("volumeLookupRadius", &S::volumeLookupRadius,
                "haze: largest volume lookup radius, a fraction of the bounding-sphere radius", 0,
                1e6, false, "unbounded"),
      choiceRow("volumeDirect", &S::volumeDirect,
                "haze: photons, all in-scattered light from the volume map; sampled, single "
                "scattering by one light sample per march step and photons for the rest "
                "(unscattered photons are then not stored)",
                {"photons", "sampled"}),
      choiceRow("beamRadii", &S::beamRadii,
                "haze: the beam estimate's photon radii: adaptive, each photon's distance to its "
                "volumeLookupSize-th nearest (clamped by volumeLookupRadius if > 0); fixed, "
                "volumeLookupRadius (which must then be > 0)",
                {"adaptive", "fixed"}),
      numberRow("mfpRadius", &S::mfpRadius,
                "haze: the beam estimate's adaptive radii at most this many mean free paths "
                "at the photon (1 / the largest channel of the extinction where it "
                "scattered), shrinking with the passes as the radii do: a disc much wider "
                "than a dense medium's mean free path spreads light where it never goes "
                "(darker beside a lit surface); 0: no bound",
                0, 1e6),
      numberRow("radiusGroup", &S::radiusGroup,
                "haze: the adaptive beam radii: one k-nearest search for each run of this many "
                "photons, neighbours in the kd-tree's order, whose radius they all take (off by "
                "at most a photon's distance to the run's middle one); 1: a search each; 16 had "
                "a lower error than 8 at 60 s on three shipped scenes (docs/results.md)",
                1, 64),
      numberRow("radiusScale", &S::radiusScale,
                "haze: factor on the beam estimate's adaptive radii (fixed ones are "
                "volumeLookupRadius as given): 0.7 had the lowest error at 60 s, or within 2 % "
                "of it, on five shipped scenes (docs/results.md)",
                0, 1e6, true),
      numberRow("beamPhotons", &S::beamPhotons,
                "haze: photon paths per pass whose flights are stored as beams (beams, beams2d)", 1,
                kCount),
      numberRow("beamRadius", &S::beamRadius,
                "haze: the photon beams' radius in the first pass, a fraction of the "
                "bounding-sphere radius (beams, beams2d)",
                0, 1e6, true),
      numberRow("beamPieces", &S::beamPieces,
                "haze: the most pieces of 16 radii, on average, the beams' query structure cuts "
                "a beam into (beams, beams2d): more make faster queries and take more memory, "
                "about 13 bytes each; 1: whole beams, about 47 bytes a beam beside the beam's 34",
                1, 32),
      choiceRow("volumeKernel", &S::volumeKernel,
                "haze: the kernel of the beam estimate, over the disc: 1/(pi r^2), or 3/(pi r^2) "
                "(1 - d^2/r^2)^2 (beams2d: the same, across the beam); of photon beams, over the "
                "distance u in [-r, r]: 1/(2 r), or 15/(16 r) (1 - u^2/r^2)^2",
                {"constant", "biweight"}),
      numberRow("alpha", &S::alpha,
                "haze: progressive radius reduction: pass i (from 1) scales the radii by i^((alpha "
                "- 1)/d), d 2 for the beam estimate, 3 for the march; photon beams take "
                "r_(i+1) = r_i (i + alpha)/(i + 1) (Jarosz et al. 2011b), beams2d its square root; "
                "1: none",
                0, 1, true),
      choiceRow("beamQuery", &S::beamQuery,
                "haze: the beam query's structure: haze's 4-wide BVH over the photon spheres, or "
                "Embree's ray-facing discs",
                {"bvh", "embree"}),
      numberRow("passSamples", &S::passSamples,
                "haze: samples per pixel a pass renders, each pass with photons traced anew (the "
                "largest divisor of the samples asked for, --spp or the sampleCount, up to this, "
                "so that the passes render exactly those); automatic: 4 in a timed render "
                "(--time), whose error at 60 s was 1.06 to 2.0 times lower than with the "
                "shipped scenes' own 64 a pass (docs/results.md), else all the samples asked for "
                "in one pass, as Mitsuba's photonmapper",
                0, kSamples, false, "automatic"),
  };
  return rows;
}

std::pair<std::string, std::string> PhotonMapperSettings::inconsistency() const {
  if (volumeLookupSize == 1) return {"volumeLookupSize", "must be 0 (automatic) or at least 2"};
  if (beamRadii == "fixed" && !(volumeLookupRadius > 0))
    return {"beamRadii", "is \"fixed\": volumeLookupRadius must then be > 0"};
  return {};
}

PhotonMapperSettings PhotonMapperSettings::parse(const Properties& props) {
  PhotonMapperSettings s = parseSettings(table(), props);
  if (auto [name, why] = s.inconsistency(); !why.empty()) props.fail(name, why);
  return s;
}

}  // namespace haze
