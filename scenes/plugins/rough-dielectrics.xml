<?xml version="1.0" encoding="utf-8"?>
<!-- Rough glass (GGX, alpha 0.15), a rough blue plastic (Beckmann, alpha 0.2) and an
     Oren-Nayar clay (alpha 0.8) beside a Lambertian one of the same albedo. -->
<scene version="0.6.0">
  <default name="spp" value="64"/>
  <default name="res" value="240"/>
  <default name="resy" value="160"/>
  <include filename="stage.xml"/>
  <bsdf type="roughdielectric" id="glass">
    <string name="distribution" value="ggx"/>
    <float name="alpha" value="0.15"/>
  </bsdf>
  <bsdf type="roughplastic" id="plastic">
    <float name="alpha" value="0.2"/>
    <rgb name="diffuseReflectance" value="0.1, 0.25, 0.7"/>
  </bsdf>
  <bsdf type="roughdiffuse" id="clay">
    <rgb name="reflectance" value="0.75, 0.45, 0.3"/>
    <float name="alpha" value="0.8"/>
  </bsdf>
  <bsdf type="diffuse" id="lambert"><rgb name="reflectance" value="0.75, 0.45, 0.3"/></bsdf>
  <shape type="sphere"><point name="center" x="-1.8" y="0.6" z="0"/>
    <float name="radius" value="0.6"/><ref id="glass"/></shape>
  <shape type="sphere"><point name="center" x="-0.6" y="0.6" z="0"/>
    <float name="radius" value="0.6"/><ref id="plastic"/></shape>
  <shape type="sphere"><point name="center" x="0.6" y="0.6" z="0"/>
    <float name="radius" value="0.6"/><ref id="clay"/></shape>
  <shape type="sphere"><point name="center" x="1.8" y="0.6" z="0"/>
    <float name="radius" value="0.6"/><ref id="lambert"/></shape>
</scene>
