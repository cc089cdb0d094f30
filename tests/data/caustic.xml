<?xml version="1.0" encoding="utf-8"?>
<!-- A glass sphere focusing an area light onto a diffuse floor, in a thin fog: a surface
     caustic on the floor and a volume caustic below the sphere. Used by
     tests/photonmapper_test.cpp to check the caustic map and caustic volume photons
     against volpath. -->
<scene version="0.6.0">
  <default name="res" value="32"/>
  <default name="spp" value="16"/>
  <default name="fog" value="0.15"/>
  <default name="integrator" value="volpath"/>
  <integrator type="$integrator"/>

  <medium type="homogeneous" id="fog">
    <rgb name="sigmaS" value="$fog"/>
    <rgb name="sigmaA" value="0.02"/>
  </medium>

  <sensor type="perspective">
    <float name="fov" value="50"/>
    <transform name="toWorld">
      <lookat origin="0, 2.2, 3.2" target="0, 0.4, 0" up="0, 1, 0"/>
    </transform>
    <sampler type="independent"><integer name="sampleCount" value="$spp"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="$res"/>
      <integer name="height" value="$res"/>
      <rfilter type="box"/>
    </film>
  </sensor>

  <shape type="rectangle">
    <transform name="toWorld">
      <scale value="0.35"/>
      <rotate x="1" angle="90"/>
      <translate y="2.5"/>
    </transform>
    <emitter type="area"><spectrum name="radiance" value="40"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>

  <shape type="sphere">
    <point name="center" x="0" y="1" z="0"/>
    <float name="radius" value="0.5"/>
    <bsdf type="dielectric"><float name="intIOR" value="1.5"/></bsdf>
    <ref name="exterior" id="fog"/>
  </shape>

  <shape type="rectangle">
    <transform name="toWorld">
      <scale value="2"/>
      <rotate x="1" angle="-90"/>
    </transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.7"/></bsdf>
    <ref name="exterior" id="fog"/>
  </shape>

  <shape type="cube">
    <transform name="toWorld"><scale x="2.5" y="2" z="2.5"/><translate y="1.5"/></transform>
    <ref name="interior" id="fog"/>
  </shape>
</scene>
