<?xml version="1.0" encoding="utf-8"?>
<!-- Rising smoke (the seed's "Rising Smoke"): a plume simulated by haze itself
     (rising-smoke.vol, made by `haze smoke scenes/rising-smoke.vol`: stable fluids with
     buoyancy and vorticity confinement, 48x72x48) as a heterogeneous medium, lit by a
     spot light from the side above a dark floor. -->
<scene version="0.6.0">
  <default name="spp" value="64"/>
  <default name="res" value="320"/>
  <default name="integrator" value="volpath"/>
  <default name="density" value="10"/>

  <integrator type="$integrator"/>

  <medium type="heterogeneous" id="smoke">
    <volume type="gridvolume" name="density">
      <string name="filename" value="rising-smoke.vol"/>
    </volume>
    <volume type="constvolume" name="albedo">
      <rgb name="value" value="0.92, 0.92, 0.9"/>
    </volume>
    <float name="scale" value="$density"/>
    <phase type="hg">
      <float name="g" value="0.2"/>
    </phase>
  </medium>

  <sensor type="perspective">
    <float name="fov" value="40"/>
    <transform name="toWorld">
      <lookat origin="0, 1.6, 6" target="0, 1.4, 0" up="0, 1, 0"/>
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

  <emitter type="spot">
    <transform name="toWorld">
      <lookat origin="-4, 2.5, 1.5" target="0, 1.3, 0" up="0, 1, 0"/>
    </transform>
    <rgb name="intensity" value="60, 55, 45"/>
    <float name="cutoffAngle" value="30"/>
  </emitter>
  <emitter type="constant">
    <rgb name="radiance" value="0.03, 0.035, 0.05"/>
  </emitter>

  <shape type="rectangle">
    <transform name="toWorld">
      <scale value="5"/>
      <rotate x="1" angle="-90"/>
    </transform>
    <bsdf type="diffuse">
      <rgb name="reflectance" value="0.25, 0.25, 0.25"/>
    </bsdf>
  </shape>

  <!-- The plume's box, index-matched, holding the smoke. -->
  <shape type="cube">
    <transform name="toWorld">
      <scale x="1" y="1.505" z="1"/>
      <translate y="1.495"/>
    </transform>
    <ref name="interior" id="smoke"/>
  </shape>
</scene>
