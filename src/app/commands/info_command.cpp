#include <fmt/format.h>

#include "app/commands/commands.h"
#include "integrators/integrator.h"
#include "io/scene_loader.h"

namespace haze {

int runInfo(const std::string& path, const std::map<std::string, std::string>& defines,
            const std::string& integratorName, const std::vector<std::string>& params,
            bool strict) {
  std::unique_ptr<Scene> scene = loadScene(path, defines, {strict});
  if (!integratorName.empty())
    scene->integrator = Properties("integrator", integratorName, {"haze", 0});
  applyIntegratorParams(scene->integrator, params);
  std::unique_ptr<Integrator> integrator = makeIntegrator(scene->integrator);
  fmt::print("scene: {}\n", path);
  fmt::print("camera: {}\n", scene->camera->describe());
  if (scene->camera->medium) fmt::print("  inside medium '{}'\n", scene->camera->medium->id);
  fmt::print("film: {}x{} filter {}{}\n", scene->film.width, scene->film.height,
             scene->film.filter.describe(), scene->film.ldr ? " (ldrfilm)" : "");
  fmt::print("sampler: {} samples per pixel\n", scene->sampleCount);
  size_t tris = 0;
  for (const auto& s : scene->shapes)
    tris += s.kind == Shape::Kind::Triangles ? s.mesh.triangleCount() : 0;
  fmt::print("shapes: {} ({} triangles)\n", scene->shapes.size(), tris);
  for (const auto& s : scene->shapes) {
    std::string geo = s.kind == Shape::Kind::Sphere
                          ? fmt::format("sphere center=({}, {}, {}) radius={}", s.center.x,
                                        s.center.y, s.center.z, s.radius)
                          : fmt::format("{} triangles", s.mesh.triangleCount());
    fmt::print("  {}{}: {}, bsdf: {}{}{}{}\n", s.type, s.id.empty() ? "" : " '" + s.id + "'", geo,
               s.bsdf ? s.bsdf->describe() : "null",
               s.interior ? fmt::format(", interior '{}'", s.interior->id) : "",
               s.exterior ? fmt::format(", exterior '{}'", s.exterior->id) : "",
               s.areaLight ? ", emitter" : "");
  }
  fmt::print("emitters: {}\n", scene->lights.size());
  for (const auto& l : scene->lights)
    fmt::print("  {}{}\n", l->describe(),
               l->medium ? fmt::format(" in medium '{}'", l->medium->id) : "");
  fmt::print("media: {}\n", scene->media.size());
  for (const auto& m : scene->media) fmt::print("  '{}': {}\n", m->id, m->describe());
  const Bounds3& b = scene->bounds;
  if (b.empty())
    fmt::print("bounds: empty (no geometry)\n");
  else
    fmt::print("bounds: ({}, {}, {}) - ({}, {}, {})\n", b.lo.x, b.lo.y, b.lo.z, b.hi.x, b.hi.y,
               b.hi.z);
  fmt::print("integrator: {}\n", integrator->name());
  for (const auto& [k, v] : integrator->parameters()) fmt::print("  {} = {}\n", k, v);
  return 0;
}

}  // namespace haze
