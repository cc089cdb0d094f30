<?xml version="1.0" encoding="utf-8"?>
<!-- The stage of the plugin scenes (scenes/plugins/*.xml include it): a camera, a
     rectangular area light above, a dim sky, and a checkerboard-textured floor. -->
<scene version="0.6.0">
  <sensor type="perspective">
    <float name="fov" value="40"/>
    <transform name="toWorld">
      <lookat origin="0, 2.4, 7" target="0, 0.6, 0" up="0, 1, 0"/>
    </transform>
    <sampler type="independent"><integer name="sampleCount" value="$spp"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="$res"/>
      <integer name="height" value="$resy"/>
      <rfilter type="box"/>
    </film>
  </sensor>

  <emitter type="constant"><spectrum name="radiance" value="0.15"/></emitter>
  <shape type="rectangle">
    <transform name="toWorld">
      <scale value="0.8"/>
      <rotate x="1" angle="90"/>
      <translate x="-1" y="4" z="1.5"/>
    </transform>
    <emitter type="area"><spectrum name="radiance" value="12"/></emitter>
  </shape>

  <texture type="checkerboard" id="checks">
    <rgb name="color0" value="0.7, 0.7, 0.65"/>
    <rgb name="color1" value="0.25, 0.25, 0.3"/>
    <float name="uscale" value="6"/>
    <float name="vscale" value="6"/>
  </texture>
  <bsdf type="diffuse" id="floor"><ref name="reflectance" id="checks"/></bsdf>
  <shape type="rectangle">
    <transform name="toWorld">
      <scale value="6"/>
      <rotate x="1" angle="-90"/>
    </transform>
    <ref id="floor"/>
  </shape>
</scene>
