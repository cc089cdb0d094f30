// Straight crossings: null boundaries and the parts of BSDFs that let light on unchanged
// in direction (a thin sheet's transmission, a mask's transparency). Shadow rays cross
// them with their weight; toward maxDepth they count as path vertices in Mitsuba 0.6
// files (as Mitsuba 0.6's volpath counts them) and not in Mitsuba 2 and 3 files.
// Closed forms: a radiance meter looking down at a diffuse floor through a horizontal
// sheet, lit by a point light above the sheet.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "integrators/volpath.h"
#include "io/scene_loader.h"
#include "render_util.h"
#include "scene/bsdf.h"
#include "scene/mask_bsdf.h"

namespace haze {
namespace {

// Unpolarised Fresnel reflectance of a dielectric of relative index eta at cos theta_i.
double fresnel(double cosI, double eta) {
  const double sin2T = (1 - cosI * cosI) / (eta * eta);
  if (sin2T >= 1) return 1;
  const double cosT = std::sqrt(1 - sin2T);
  const double rs = (cosI - eta * cosT) / (cosI + eta * cosT);
  const double rp = (eta * cosI - cosT) / (eta * cosI + cosT);
  return 0.5 * (rs * rs + rp * rp);
}
// A thin sheet's transmittance, its interreflections summed: 1 - 2F / (1 + F).
double sheetTransmittance(double cosI, double eta) {
  const double F = fresnel(cosI, eta);
  return 1 - 2 * F / (1 + F);
}

TEST(Crossings, ThinSheetAndMaskPassThroughTheirTransmission) {
  const ThinDielectricBSDF sheet(1.5f, SpectrumParam(Color(1.0f)), SpectrumParam(Color(0.5f)));
  for (double c : {1.0, 0.7, 0.2}) {
    const Vec3 wo(float(std::sqrt(1 - c * c)), 0.0f, float(c));
    EXPECT_NEAR(sheet.passThrough(wo, {}).g, 0.5 * sheetTransmittance(c, 1.5), 1e-5) << c;
  }
  auto diffuse = std::make_shared<DiffuseBSDF>(SpectrumParam(Color(0.5f)));
  const MaskBSDF mask(diffuse, SpectrumParam(Color(0.3f)));
  EXPECT_NEAR(mask.passThrough(Vec3(0, 0, 1), {}).r, 0.7, 1e-6);
  EXPECT_TRUE(diffuse->passThrough(Vec3(0, 0, 1), {}).isBlack());
}

// A scene of the file version given, volpath up to maxDepth: the meter at (0, 0, 2) looks
// straight down at the floor z = 0 (albedo 0.5), lit by a point light (intensity 1) at
// (0.5, 0, 2), with `between` (written in that version's names) in the way.
std::string floorScene(const std::string& version, int maxDepth, const std::string& between) {
  const bool m3 = version[0] != '0';
  return fmt::format(R"(<scene version="{0}">
  <integrator type="volpath"><integer name="{1}" value="{2}"/></integrator>
  <sensor type="radiancemeter"><transform name="{3}">
    <lookat origin="0, 0, 2" target="0, 0, 0" up="0, 1, 0"/></transform></sensor>
  <emitter type="point"><point name="position" x="0.5" y="0" z="2"/>
    <rgb name="intensity" value="1, 1, 1"/></emitter>
  <shape type="rectangle"><transform name="{3}"><scale value="10"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf></shape>
  {4}
</scene>)",
                     version, m3 ? "max_depth" : "maxDepth", maxDepth, m3 ? "to_world" : "toWorld",
                     between);
}

// A thin sheet at z = 1.
std::string sheetScene(const std::string& version, int maxDepth) {
  const bool m3 = version[0] != '0';
  return floorScene(version, maxDepth,
                    fmt::format(R"(<shape type="rectangle"><transform name="{0}"><scale value="10"/>
    <translate z="1"/></transform><bsdf type="thindielectric"><float name="{1}" value="1.5"/>
    </bsdf></shape>)",
                                m3 ? "to_world" : "toWorld", m3 ? "int_ior" : "intIOR"));
}

// The floor's direct light through the sheet, seen through it.
double throughTheSheet() {
  const double d2 = 0.25 + 4, cosL = 2 / std::sqrt(d2);
  return sheetTransmittance(1, 1.5) * 0.5 / M_PI * cosL / d2 * sheetTransmittance(cosL, 1.5);
}

void expectMeter(const std::string& xml, double expected) {
  auto scene = loadSceneString(xml);
  auto integ = makeIntegrator(scene->integrator);
  const test::PixelStats p = test::renderStats(*scene, *integ, 40000).at(0, 0);
  EXPECT_NEAR(p.mean.g, expected, 5 * p.stdErr.g + 1e-4 * expected) << xml;
}

TEST(Crossings, AThinSheetIsNoVertexInMitsuba3Files) {
  // Depth 2: the floor's direct light, the sheet crossed on the way in and by the shadow ray.
  expectMeter(sheetScene("3.0.0", 2), throughTheSheet());
}

TEST(Crossings, ThePhotonMappersPhotonsCrossAThinSheetUncountedInMitsuba3Files) {
  // Its shadow rays stop at the sheet: the floor's light through it is the caustic map's,
  // from photons that crossed it, and at depth 2 they may only if the crossing does not
  // count. The density estimate (k 120 photons, one map) has a relative noise of about
  // 1 / sqrt(120) = 9 %: a quarter of the closed form is near 3 of its standard deviations.
  auto scene = loadSceneString(sheetScene("3.0.0", 2));
  Properties props = test::photonMapperProps("beam", 0, 0, 200000);
  props.set("maxDepth", Properties::Kind::Integer, 2LL, {});
  auto integ = makeIntegrator(props);
  const test::PixelStats p = test::renderStats(*scene, *integ, 16).at(0, 0);
  EXPECT_NEAR(p.mean.g, throughTheSheet(), 0.25 * throughTheSheet());
}

TEST(Crossings, AThinSheetIsAVertexInMitsuba06Files) {
  // The sheet, the floor, and the sheet again on the way to the light: depth 4.
  expectMeter(sheetScene("0.6.0", 3), 0.0);
  expectMeter(sheetScene("0.6.0", 4), throughTheSheet());
}

// The same floor and light with a null-bounded slab of empty medium, z in [0.9, 1.1],
// in place of the sheet: two crossings each way.
std::string slabScene(const std::string& version, int maxDepth) {
  const bool m3 = version[0] != '0';
  return floorScene(
      version, maxDepth,
      fmt::format(R"(<medium type="homogeneous" id="m"><rgb name="{1}" value="0, 0, 0"/>
    <rgb name="{2}" value="0, 0, 0"/></medium>
  <shape type="cube"><transform name="{0}"><scale x="10" y="10" z="0.1"/><translate z="1"/>
    </transform>{3}<ref name="interior" id="m"/></shape>)",
                  m3 ? "to_world" : "toWorld", m3 ? "sigma_a" : "sigmaA", m3 ? "sigma_s" : "sigmaS",
                  m3 ? R"(<bsdf type="null"/>)" : ""));
}

TEST(Crossings, NullBoundariesCountAsVerticesInMitsuba06FilesOnly) {
  const double d2 = 0.25 + 4, direct = 0.5 / M_PI * (2 / std::sqrt(d2)) / d2;
  expectMeter(slabScene("3.0.0", 2), direct);
  // Two crossings, the floor, two crossings: depth 6.
  expectMeter(slabScene("0.6.0", 5), 0.0);
  expectMeter(slabScene("0.6.0", 6), direct);
}

}  // namespace
}  // namespace haze
