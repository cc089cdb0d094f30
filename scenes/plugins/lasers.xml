<?xml version="1.0" encoding="utf-8"?>
<!-- Collimated beams: three coloured lasers cross a box of thin fog and end on a
     bump-mapped floor. A collimated beam is a delta in position and direction: no
     light sample reaches it and no camera ray hits it, so only photons carry its light
     (volpath renders this scene black, as Mitsuba's path tracers would). -->
<scene version="0.6.0">
  <default name="spp" value="64"/>
  <default name="res" value="240"/>
  <default name="resy" value="160"/>
  <medium type="homogeneous" id="fog">
    <rgb name="sigmaS" value="0.08"/>
    <rgb name="sigmaA" value="0.01"/>
    <phase type="hg"><float name="g" value="0.3"/></phase>
  </medium>
  <sensor type="perspective">
    <float name="fov" value="45"/>
    <transform name="toWorld">
      <lookat origin="0, 1.6, 6.5" target="0, 0.8, 0" up="0, 1, 0"/>
    </transform>
    <ref id="fog"/>
    <sampler type="independent"><integer name="sampleCount" value="$spp"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="$res"/>
      <integer name="height" value="$resy"/>
      <rfilter type="box"/>
    </film>
  </sensor>
  <!-- The fog fills a box around the camera and the beams; the floor is inside it. -->
  <shape type="cube">
    <transform name="toWorld"><scale x="4" y="3" z="8"/><translate y="2"/></transform>
    <ref name="interior" id="fog"/>
  </shape>
  <emitter type="collimated">
    <rgb name="power" value="4, 0.2, 0.2"/>
    <transform name="toWorld"><lookat origin="-3, 3, -2" target="-0.5, 0, 0.5" up="0, 1, 0"/></transform>
    <ref id="fog"/>
  </emitter>
  <emitter type="collimated">
    <rgb name="power" value="0.2, 3, 0.3"/>
    <transform name="toWorld"><lookat origin="3, 3.5, -2.5" target="0.4, 0, 0" up="0, 1, 0"/></transform>
    <ref id="fog"/>
  </emitter>
  <emitter type="collimated">
    <rgb name="power" value="0.3, 0.5, 5"/>
    <transform name="toWorld"><lookat origin="0, 3.8, -3" target="0, 0, 1.2" up="0, 1, 0"/></transform>
    <ref id="fog"/>
  </emitter>
  <shape type="rectangle">
    <transform name="toWorld"><scale value="4"/><rotate x="1" angle="-90"/></transform>
    <bsdf type="bumpmap">
      <texture type="scale"><float name="scale" value="0.004"/>
        <texture type="bitmap"><string name="filename" value="rings.ppm"/>
          <float name="uscale" value="4"/><float name="vscale" value="4"/></texture>
      </texture>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf>
    </bsdf>
  </shape>
</scene>
