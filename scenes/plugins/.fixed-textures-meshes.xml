<?xml version="1.0" encoding="utf-8"?>
<!-- Textures and Mitsuba's serialized meshes: a torus read from a .serialized file
     (written by tools/write-serialized.py) with a bitmap on its uvs, a rough plastic
     cube with the same bitmap repeated twice, a sphere with a scaled checkerboard. -->
<scene version="0.6.0">
  <default name="spp" value="64"/>
  <default name="res" value="240"/>
  <default name="resy" value="160"/>
  <include filename="stage.xml"/>
  <texture type="bitmap" id="rings">
    <string name="filename" value="rings.ppm"/>
  </texture>
  <shape type="serialized">
    <string name="filename" value="torus.serialized"/>
    <transform name="toWorld">
      <rotate x="1" angle="-60"/>
      <translate x="-1.7" y="0.9" z="0"/>
    </transform>
    <bsdf type="diffuse"><ref name="reflectance" id="rings"/></bsdf>
  </shape>
  <shape type="cube">
    <transform name="toWorld">
      <scale value="0.55"/>
      <rotate y="1" angle="30"/>
      <translate x="0.1" y="0.55" z="0"/>
    </transform>
    <bsdf type="roughplastic">
      <float name="alpha" value="0.15"/>
      <texture type="bitmap" name="diffuseReflectance">
        <string name="filename" value="rings.ppm"/>
        <float name="uscale" value="2"/>
        <float name="vscale" value="2"/>
      </texture>
    </bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="1.8" y="0.7" z="0"/>
    <float name="radius" value="0.7"/>
    <bsdf type="diffuse">
      <texture type="scale" name="reflectance">
        <rgb name="scale" value="1, 0.6, 0.4"/>
        <texture type="checkerboard">
          <spectrum name="color0" value="0.9"/>
          <spectrum name="color1" value="0.1"/>
          <float name="uscale" value="8"/>
          <float name="vscale" value="4"/>
        </texture>
      </texture>
    </bsdf>
  </shape>
</scene>
