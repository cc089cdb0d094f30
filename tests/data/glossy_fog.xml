<?xml version="1.0" encoding="utf-8"?>
<!-- A rough gold sphere on a rough plastic floor under a spot light, in fog: the
     photon mapper's glossy paths against volpath (tests/photonmapper_test.cpp). -->
<scene version="0.6.0">
  <default name="res" value="32"/>
  <default name="spp" value="16"/>
  <medium type="homogeneous" id="fog">
    <rgb name="sigmaS" value="0.08, 0.08, 0.08"/>
    <rgb name="sigmaA" value="0.01, 0.01, 0.01"/>
    <phase type="hg"><float name="g" value="0.3"/></phase>
  </medium>

  <sensor type="perspective">
    <float name="fov" value="45"/>
    <transform name="toWorld">
      <lookat origin="0, 1.6, 5" target="0, 0.6, 0" up="0, 1, 0"/>
    </transform>
    <ref id="fog"/>
    <sampler type="independent"><integer name="sampleCount" value="$spp"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="$res"/>
      <integer name="height" value="$res"/>
      <rfilter type="box"/>
    </film>
  </sensor>

  <emitter type="spot">
    <transform name="toWorld">
      <lookat origin="1, 4, 1" target="0, 0, 0" up="0, 0, 1"/>
    </transform>
    <spectrum name="intensity" value="60"/>
    <float name="cutoffAngle" value="30"/>
    <ref id="fog"/>
  </emitter>

  <bsdf type="roughconductor" id="gold">
    <string name="material" value="Au"/>
    <string name="distribution" value="ggx"/>
    <float name="alpha" value="0.2"/>
  </bsdf>
  <bsdf type="roughplastic" id="floor">
    <string name="distribution" value="beckmann"/>
    <float name="alpha" value="0.15"/>
    <rgb name="diffuseReflectance" value="0.5, 0.55, 0.6"/>
  </bsdf>

  <shape type="sphere">
    <point name="center" x="0" y="0.7" z="0"/>
    <float name="radius" value="0.7"/>
    <ref id="gold"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld">
      <scale value="4"/>
      <rotate x="1" angle="-90"/>
    </transform>
    <ref id="floor"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale value="8"/></transform>
    <ref name="interior" id="fog"/>
  </shape>
</scene>
