// Fresnel equations for dielectrics and conductors (unpolarised light).
#pragma once
#include "core/color.h"

namespace haze {

// Reflectance at a dielectric interface; cosThetaI > 0 on the side of the normal,
// eta = n(inside) / n(outside). Writes the refracted cosine (magnitude) to cosThetaT.
float fresnelDielectric(float cosThetaI, float eta, float* cosThetaT = nullptr);
// Reflectance of a conductor with complex index eta + i k relative to the outside.
Color fresnelConductor(float cosThetaI, const Color& eta, const Color& k);
// Hemispherical average 2 * integral F(mu) mu dmu for light arriving from the side of
// relative index eta (numerical quadrature).
float fresnelDiffuseReflectance(float eta);

}  // namespace haze
