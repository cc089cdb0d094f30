<?xml version="1.0" encoding="utf-8"?>
<!-- Volume caustic: a glass sphere focuses a small, bright area light into fog; the
     converging cone of light below the sphere, its focus and the caustic on the diffuse
     floor are what the photon maps must resolve. The light hangs in clear air above
     the fog, so the reference path tracer never scatters right next to it; it finds
     the caustic only by hitting the light through the glass, which is why its
     reference is costly and why photon mapping exists. -->
<scene version="0.6.0">
  <default name="spp" value="64"/>
  <default name="res" value="320"/>
  <default name="integrator" value="volpath"/>
  <integrator type="$integrator"/>

  <medium type="homogeneous" id="fog">
    <rgb name="sigmaS" value="0.22, 0.22, 0.22"/>
    <rgb name="sigmaA" value="0.01, 0.01, 0.01"/>
    <phase type="hg"><float name="g" value="0.3"/></phase>
  </medium>

  <sensor type="perspective">
    <float name="fov" value="42"/>
    <transform name="toWorld">
      <lookat origin="0, 1.5, 4.6" target="0, 1.05, 0" up="0, 1, 0"/>
    </transform>
    <ref id="fog"/>
    <sampler type="independent"><integer name="sampleCount" value="$spp"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="$res"/>
      <integer name="height" value="$res"/>
      <rfilter type="box"/>
    </film>
  </sensor>

  <!-- The light: a small warm square facing down, above the fog. -->
  <shape type="rectangle">
    <transform name="toWorld">
      <scale value="0.3"/>
      <rotate x="1" angle="90"/>
      <translate y="3.2"/>
    </transform>
    <emitter type="area"><rgb name="radiance" value="300, 272, 230"/></emitter>
  </shape>

  <!-- A black chimney around the light lets only a narrow beam out, so the fog beside
       it stays dark and the focused cone shows. -->
  <bsdf type="diffuse" id="soot"><rgb name="reflectance" value="0.02, 0.02, 0.02"/></bsdf>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.32" y="0.55"/><rotate y="1" angle="90"/><translate x="-0.32" y="2.7"/></transform>
    <ref id="soot"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.32" y="0.55"/><rotate y="1" angle="-90"/><translate x="0.32" y="2.7"/></transform>
    <ref id="soot"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.32" y="0.55"/><translate y="2.7" z="-0.32"/></transform>
    <ref id="soot"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.32" y="0.55"/><rotate y="1" angle="180"/><translate y="2.7" z="0.32"/></transform>
    <ref id="soot"/>
  </shape>

  <!-- The lens: a glass sphere in the fog. -->
  <shape type="sphere">
    <point name="center" x="0" y="1.95" z="0"/>
    <float name="radius" value="0.45"/>
    <bsdf type="dielectric"><float name="intIOR" value="1.5"/></bsdf>
    <ref name="exterior" id="fog"/>
  </shape>

  <!-- Floor and a dark back wall. -->
  <shape type="rectangle">
    <transform name="toWorld"><scale value="3"/><rotate x="1" angle="-90"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.65, 0.65, 0.62"/></bsdf>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale value="3"/><translate z="-2.2"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.2, 0.22"/></bsdf>
    <ref name="exterior" id="fog"/>
  </shape>

  <!-- The fog: an index-matched box below the light, holding the camera. Its bottom lies
       below the floor: a medium boundary in the plane of another surface makes rays that
       cross it first skip that surface (the floor lost a third of its light that way). -->
  <shape type="cube">
    <transform name="toWorld"><scale x="3" y="1.475" z="5"/><translate y="1.425"/></transform>
    <ref name="interior" id="fog"/>
  </shape>
</scene>
