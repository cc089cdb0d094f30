<?xml version="1.0" encoding="utf-8"?>
<!-- Bump maps: the rings bitmap as a displacement on a rough gold sphere, on a rough
     plastic cube (scaled twice as strong) and, through a negative scale, on a diffuse
     disk, the same rings pressed in instead of raised. -->
<scene version="0.6.0">
  <default name="spp" value="64"/>
  <default name="res" value="240"/>
  <default name="resy" value="160"/>
  <include filename="stage.xml"/>
  <texture type="bitmap" id="rings">
    <string name="filename" value="rings.ppm"/>
  </texture>
  <shape type="sphere">
    <point name="center" x="-1.6" y="0.7" z="0"/>
    <float name="radius" value="0.7"/>
    <bsdf type="bumpmap">
      <texture type="scale"><float name="scale" value="0.04"/><ref id="rings"/></texture>
      <bsdf type="roughconductor">
        <string name="material" value="Au"/>
        <float name="alpha" value="0.08"/>
      </bsdf>
    </bsdf>
  </shape>
  <shape type="cube">
    <transform name="toWorld">
      <scale value="0.55"/>
      <rotate y="1" angle="30"/>
      <translate x="0.1" y="0.55" z="0"/>
    </transform>
    <bsdf type="bumpmap">
      <texture type="scale"><float name="scale" value="0.03"/><ref id="rings"/></texture>
      <bsdf type="roughplastic">
        <float name="alpha" value="0.1"/>
        <rgb name="diffuseReflectance" value="0.2, 0.35, 0.6"/>
      </bsdf>
    </bsdf>
  </shape>
  <shape type="disk">
    <transform name="toWorld">
      <scale value="0.7"/>
      <rotate x="1" angle="-20"/>
      <translate x="1.8" y="0.75" z="0"/>
    </transform>
    <bsdf type="twosided">
      <bsdf type="bumpmap">
        <texture type="scale"><float name="scale" value="0.02"/><ref id="rings"/></texture>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.6, 0.5"/></bsdf>
      </bsdf>
    </bsdf>
  </shape>
</scene>
