<?xml version="1.0" encoding="utf-8"?>
<!-- The Smoky Cornell Box (the seed's "Smoky Cornell Box"): a Cornell box filled with a
     homogeneous, slightly chromatic smoke, lit by its ceiling light. The box spans
     [-1, 1]^3; optical depth across it is about 1 (sigma_t ~ 0.5), albedo about 0.8. -->
<scene version="0.6.0">
  <default name="spp" value="64"/>
  <default name="res" value="320"/>
  <default name="integrator" value="volpath"/>

  <integrator type="$integrator"/>

  <medium type="homogeneous" id="smoke">
    <rgb name="sigmaS" value="0.42, 0.40, 0.37"/>
    <rgb name="sigmaA" value="0.08, 0.10, 0.12"/>
    <phase type="hg">
      <float name="g" value="0.3"/>
    </phase>
  </medium>

  <sensor type="perspective">
    <float name="fov" value="39.3"/>
    <transform name="toWorld">
      <lookat origin="0, 0, 3.9" target="0, 0, 0" up="0, 1, 0"/>
    </transform>
    <sampler type="independent">
      <integer name="sampleCount" value="$spp"/>
    </sampler>
    <film type="hdrfilm">
      <integer name="width" value="$res"/>
      <integer name="height" value="$res"/>
      <rfilter type="box"/>
    </film>
  </sensor>

  <bsdf type="diffuse" id="white">
    <rgb name="reflectance" value="0.725, 0.71, 0.68"/>
  </bsdf>
  <bsdf type="diffuse" id="red">
    <rgb name="reflectance" value="0.63, 0.065, 0.05"/>
  </bsdf>
  <bsdf type="diffuse" id="green">
    <rgb name="reflectance" value="0.14, 0.45, 0.091"/>
  </bsdf>

  <!-- Walls: Mitsuba rectangles ([-1,1]^2, normal +z) turned to face into the box. -->
  <shape type="rectangle" id="floor">
    <transform name="toWorld">
      <rotate x="1" angle="-90"/>
      <translate y="-1"/>
    </transform>
    <ref id="white"/>
  </shape>
  <shape type="rectangle" id="ceiling">
    <transform name="toWorld">
      <rotate x="1" angle="90"/>
      <translate y="1"/>
    </transform>
    <ref id="white"/>
  </shape>
  <shape type="rectangle" id="back">
    <transform name="toWorld">
      <translate z="-1"/>
    </transform>
    <ref id="white"/>
  </shape>
  <shape type="rectangle" id="left">
    <transform name="toWorld">
      <rotate y="1" angle="90"/>
      <translate x="-1"/>
    </transform>
    <ref id="red"/>
  </shape>
  <shape type="rectangle" id="right">
    <transform name="toWorld">
      <rotate y="1" angle="-90"/>
      <translate x="1"/>
    </transform>
    <ref id="green"/>
  </shape>

  <shape type="cube" id="tallbox">
    <transform name="toWorld">
      <scale x="0.3" y="0.6" z="0.3"/>
      <rotate y="1" angle="18"/>
      <translate x="-0.36" y="-0.4" z="-0.3"/>
    </transform>
    <ref id="white"/>
  </shape>
  <shape type="cube" id="shortbox">
    <transform name="toWorld">
      <scale value="0.3"/>
      <rotate y="1" angle="-17"/>
      <translate x="0.35" y="-0.7" z="0.32"/>
    </transform>
    <ref id="white"/>
  </shape>

  <shape type="rectangle" id="light">
    <transform name="toWorld">
      <scale x="0.25" y="0.2"/>
      <rotate x="1" angle="90"/>
      <translate y="0.999"/>
    </transform>
    <bsdf type="diffuse">
      <rgb name="reflectance" value="0.78, 0.78, 0.78"/>
    </bsdf>
    <emitter type="area">
      <rgb name="radiance" value="17, 12, 4"/>
    </emitter>
  </shape>

  <!-- The smoke: an index-matched (null) cube just inside the walls. -->
  <shape type="cube" id="smokevolume">
    <transform name="toWorld">
      <scale value="0.998"/>
    </transform>
    <ref name="interior" id="smoke"/>
  </shape>
</scene>
