<?xml version="1.0" encoding="utf-8"?>
<!-- Spotlight in fog: a spot light shining down through homogeneous fog onto a diffuse
     floor, with a floating box and a sphere inside its cone, so that the light cone,
     the shafts of shadow the occluders cut out of it, and the lit floor dominate. The
     camera stands in the fog; the light hangs just above its view, in clear air above
     the fog. The scene of the beam radiance estimate's equal-time comparison
     (issue 4). -->
<scene version="0.6.0">
  <default name="spp" value="64"/>
  <default name="res" value="320"/>
  <default name="integrator" value="volpath"/>

  <integrator type="$integrator"/>

  <medium type="homogeneous" id="fog">
    <rgb name="sigmaS" value="0.12, 0.12, 0.12"/>
    <rgb name="sigmaA" value="0.015, 0.015, 0.015"/>
    <phase type="hg">
      <float name="g" value="0.25"/>
    </phase>
  </medium>

  <sensor type="perspective">
    <float name="fov" value="45"/>
    <transform name="toWorld">
      <lookat origin="0, 1.8, 7" target="0, 1.6, 0" up="0, 1, 0"/>
    </transform>
    <ref id="fog"/>
    <sampler type="independent">
      <integer name="sampleCount" value="$spp"/>
    </sampler>
    <film type="hdrfilm">
      <integer name="width" value="$res"/>
      <integer name="height" value="$res"/>
      <rfilter type="box"/>
    </film>
  </sensor>

  <emitter type="spot">
    <transform name="toWorld">
      <lookat origin="-0.6, 5.6, -0.4" target="0.2, 0, 0.2" up="0, 0, 1"/>
    </transform>
    <rgb name="intensity" value="180, 160, 120"/>
    <float name="cutoffAngle" value="28"/>
    <float name="beamWidth" value="22"/>
  </emitter>

  <bsdf type="diffuse" id="floor">
    <rgb name="reflectance" value="0.6, 0.6, 0.58"/>
  </bsdf>
  <bsdf type="diffuse" id="grey">
    <rgb name="reflectance" value="0.35, 0.33, 0.3"/>
  </bsdf>

  <shape type="rectangle">
    <transform name="toWorld">
      <scale value="6"/>
      <rotate x="1" angle="-90"/>
    </transform>
    <ref id="floor"/>
    <ref name="exterior" id="fog"/>
  </shape>

  <!-- The occluders inside the cone. -->
  <shape type="cube">
    <transform name="toWorld">
      <scale x="0.22" y="0.05" z="0.3"/>
      <rotate y="1" angle="25"/>
      <translate x="-0.35" y="3.5" z="-0.25"/>
    </transform>
    <ref id="grey"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="sphere">
    <point name="center" x="0.45" y="1.7" z="0.35"/>
    <float name="radius" value="0.3"/>
    <ref id="grey"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld">
      <scale x="0.3" y="0.5" z="0.3"/>
      <translate x="1.6" y="0.5" z="-0.8"/>
    </transform>
    <ref id="grey"/>
    <ref name="exterior" id="fog"/>
  </shape>

  <!-- The fog fills an index-matched box around everything but the light, which hangs
       in clear air above it: no scattering vertex of the reference path tracer comes
       closer than 0.6 to the point light, which keeps its light sampling of finite
       variance. -->
  <shape type="cube">
    <transform name="toWorld">
      <scale x="8" y="2.505" z="10"/>
      <translate y="2.495"/>
    </transform>
    <ref name="interior" id="fog"/>
  </shape>
</scene>
