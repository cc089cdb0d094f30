<?xml version="1.0" encoding="utf-8"?>
<!-- Mitsuba 3's principled BSDF in fog: a metallic, clearcoated, sheened sphere on a
     rough principled floor under a spot light; the photon mapper's diffuse and glossy
     lobes against volpath (tests/photonmapper_test.cpp). -->
<scene version="3.0.0">
  <default name="res" value="32"/>
  <default name="spp" value="16"/>
  <medium type="homogeneous" id="fog">
    <rgb name="sigma_t" value="0.09, 0.09, 0.09"/>
    <rgb name="albedo" value="0.9, 0.9, 0.9"/>
    <phase type="hg"><float name="g" value="0.3"/></phase>
  </medium>

  <sensor type="perspective">
    <float name="fov" value="45"/>
    <transform name="to_world">
      <lookat origin="0, 1.6, 5" target="0, 0.6, 0" up="0, 1, 0"/>
    </transform>
    <ref id="fog"/>
    <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="$res"/>
      <integer name="height" value="$res"/>
      <rfilter type="box"/>
    </film>
  </sensor>

  <emitter type="spot">
    <transform name="to_world">
      <lookat origin="1, 4, 1" target="0, 0, 0" up="0, 0, 1"/>
    </transform>
    <rgb name="intensity" value="60"/>
    <float name="cutoff_angle" value="30"/>
    <ref id="fog"/>
  </emitter>

  <bsdf type="principled" id="ball">
    <rgb name="base_color" value="0.8, 0.5, 0.3"/>
    <float name="metallic" value="0.4"/>
    <float name="roughness" value="0.3"/>
    <float name="clearcoat" value="0.5"/>
    <float name="sheen" value="0.5"/>
  </bsdf>
  <bsdf type="principled" id="floor">
    <rgb name="base_color" value="0.5, 0.55, 0.6"/>
    <float name="roughness" value="0.8"/>
    <float name="spec_tint" value="0.2"/>
  </bsdf>

  <shape type="sphere">
    <point name="center" x="0" y="0.7" z="0"/>
    <float name="radius" value="0.7"/>
    <ref id="ball"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="to_world">
      <scale value="4"/>
      <rotate x="1" angle="-90"/>
    </transform>
    <ref id="floor"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="to_world"><scale value="8"/></transform>
    <bsdf type="null"/>
    <ref name="interior" id="fog"/>
  </shape>
</scene>
