// Small scenes built in code for the closed-form tests (no scene file involved).
#pragma once
#include <memory>

#include "scene/scene.h"

namespace haze::test {

inline FilmFilter boxFilter() {
  FilmFilter f;
  f.kind = FilmFilter::Kind::Box;
  f.radius = 0.5f;
  return f;
}

inline std::unique_ptr<Scene> emptyScene(int w, int h) {
  auto s = std::make_unique<Scene>();
  s->film.width = w;
  s->film.height = h;
  s->film.filter = boxFilter();
  return s;
}

inline std::shared_ptr<Medium> addMedium(Scene& s, const Color& sigmaA, const Color& sigmaS,
                                         float g = 0.0f) {
  auto m = std::make_shared<HomogeneousMedium>(sigmaA, sigmaS);
  if (g != 0.0f) m->setPhase(std::make_shared<HenyeyGreenstein>(g));
  m->id = "medium" + std::to_string(s.media.size());
  s.media.push_back(m);
  return m;
}

// A null-bounded (index-matched) triangle shape holding medium m inside.
inline Shape& addMediumBox(Scene& s, TriangleMesh mesh, const Medium* m) {
  Shape sh;
  sh.type = "cube";
  sh.mesh = std::move(mesh);
  sh.interior = m;
  s.shapes.push_back(std::move(sh));
  return s.shapes.back();
}

}  // namespace haze::test
