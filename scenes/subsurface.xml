<?xml version="1.0" encoding="utf-8"?>
<!-- Subsurface scattering: a torus of jade-like material (a dense, high-albedo,
     greenish medium inside a smooth dielectric boundary) standing on a dark floor, lit
     from behind by a large warm area light, with a small cool fill from the front and a
     dim sky. Light
     that enters the glossy skin scatters hundreds of times inside, so the thin inner
     rim and the edges glow, and the thick parts facing away stay dark. No fog outside:
     the photon estimates here are all inside the object. -->
<scene version="0.6.0">
  <default name="spp" value="64"/>
  <default name="res" value="320"/>
  <default name="integrator" value="volpath"/>
  <integrator type="$integrator"/>

  <medium type="homogeneous" id="jade">
    <rgb name="sigmaS" value="14, 16, 13"/>
    <rgb name="sigmaA" value="0.9, 0.12, 0.6"/>
    <phase type="hg"><float name="g" value="0.2"/></phase>
  </medium>

  <sensor type="perspective">
    <float name="fov" value="36"/>
    <transform name="toWorld">
      <lookat origin="0, 1.35, 4.2" target="0, 0.62, 0" up="0, 1, 0"/>
    </transform>
    <sampler type="independent"><integer name="sampleCount" value="$spp"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="$res"/>
      <integer name="height" value="$res"/>
      <rfilter type="box"/>
    </film>
  </sensor>

  <!-- The torus stands upright, turned a little towards the camera. -->
  <shape type="obj">
    <string name="filename" value="meshes/torus.obj"/>
    <transform name="toWorld">
      <scale value="0.62"/>
      <rotate x="1" angle="90"/>
      <rotate y="1" angle="-28"/>
      <translate y="0.82"/>
    </transform>
    <bsdf type="dielectric"><float name="intIOR" value="1.5"/></bsdf>
    <ref name="interior" id="jade"/>
  </shape>

  <!-- Back light, facing the torus and the camera. -->
  <shape type="rectangle">
    <transform name="toWorld">
      <scale x="1.6" y="0.9"/>
      <rotate x="1" angle="-10"/>
      <translate y="0.9" z="-1.6"/>
    </transform>
    <emitter type="area"><rgb name="radiance" value="6, 5, 3.6"/></emitter>
  </shape>
  <!-- Fill from the front left. -->
  <shape type="rectangle">
    <transform name="toWorld">
      <scale value="0.5"/>
      <rotate y="1" angle="150"/>
      <translate x="-2.2" y="1.2" z="2.2"/>
    </transform>
    <emitter type="area"><rgb name="radiance" value="0.8, 0.9, 1.1"/></emitter>
  </shape>

  <!-- Dim cool sky: every path that leaves the torus finds some light. -->
  <emitter type="constant"><rgb name="radiance" value="0.05, 0.06, 0.08"/></emitter>

  <shape type="rectangle">
    <transform name="toWorld"><scale value="4"/><rotate x="1" angle="-90"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.18, 0.17, 0.16"/></bsdf>
  </shape>
</scene>
