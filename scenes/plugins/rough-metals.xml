<?xml version="1.0" encoding="utf-8"?>
<!-- Rough conductors: gold (Beckmann, alpha 0.1), copper (GGX, alpha 0.3) and aluminium
     with anisotropic GGX roughness (alphaU 0.05, alphaV 0.4). -->
<scene version="0.6.0">
  <default name="spp" value="64"/>
  <default name="res" value="240"/>
  <default name="resy" value="160"/>
  <include filename="stage.xml"/>
  <bsdf type="roughconductor" id="gold">
    <string name="material" value="Au"/>
    <float name="alpha" value="0.1"/>
  </bsdf>
  <bsdf type="roughconductor" id="copper">
    <string name="material" value="Cu"/>
    <string name="distribution" value="ggx"/>
    <float name="alpha" value="0.3"/>
  </bsdf>
  <bsdf type="roughconductor" id="aluminium">
    <string name="material" value="Al"/>
    <string name="distribution" value="ggx"/>
    <float name="alphaU" value="0.05"/>
    <float name="alphaV" value="0.4"/>
  </bsdf>
  <shape type="sphere"><point name="center" x="-1.6" y="0.7" z="0"/>
    <float name="radius" value="0.7"/><ref id="gold"/></shape>
  <shape type="sphere"><point name="center" x="0" y="0.7" z="0"/>
    <float name="radius" value="0.7"/><ref id="copper"/></shape>
  <shape type="sphere"><point name="center" x="1.6" y="0.7" z="0"/>
    <float name="radius" value="0.7"/><ref id="aluminium"/></shape>
</scene>
