<?xml version="1.0" encoding="utf-8"?>
<!-- A camera and a spot light standing in fog above a floor; the fog fills a large
     index-matched cube. Used by tests/loader_test.cpp. -->
<scene version="0.6.0">
  <default name="density" value="0.1"/>
  <include filename="materials.xml"/>

  <medium type="homogeneous" id="fog">
    <rgb name="sigmaT" value="$density, $density, $density"/>
    <spectrum name="albedo" value="0.9"/>
    <phase type="hg"><float name="g" value="0.4"/></phase>
  </medium>

  <sensor type="perspective">
    <float name="fov" value="40"/>
    <transform name="toWorld">
      <lookat origin="0, 1, 6" target="0, 0.5, 0" up="0, 1, 0"/>
    </transform>
    <ref id="fog"/>
    <sampler type="independent"><integer name="sampleCount" value="8"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="64"/>
      <integer name="height" value="48"/>
      <rfilter type="tent"/>
    </film>
  </sensor>

  <emitter type="spot">
    <transform name="toWorld">
      <lookat origin="0, 4, 0" target="0, 0, 0" up="0, 0, 1"/>
    </transform>
    <spectrum name="intensity" value="50"/>
    <float name="cutoffAngle" value="25"/>
    <ref id="fog"/>
  </emitter>
  <emitter type="directional">
    <vector name="direction" x="0" y="-1" z="-1"/>
    <spectrum name="irradiance" value="0.5"/>
  </emitter>

  <shape type="rectangle">
    <transform name="toWorld">
      <scale value="5"/>
      <rotate x="1" angle="-90"/>
    </transform>
    <ref id="floor"/>
    <ref name="exterior" id="fog"/>
  </shape>

  <shape type="cube">
    <transform name="toWorld"><scale value="10"/></transform>
    <ref name="interior" id="fog"/>
  </shape>
</scene>
