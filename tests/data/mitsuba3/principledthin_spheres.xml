<?xml version="1.0" encoding="utf-8"?>
<!-- Mitsuba 3's thin principled BSDF on a sphere over a grey floor, under an area light and a
     dim constant sky: every parameter is a $default, so that one file serves every
     lobe in tools/compare-mitsuba.py runs (-D metallic=1 ...). principled_spheres.xml is the
     same scene for the principled BSDF. -->
<scene version="3.0.0">
  <default name="base" value="0.8, 0.45, 0.25"/>
  <default name="roughness" value="0.5"/>
  <default name="spec_trans" value="0"/>
  <default name="spec_tint" value="0"/>
  <default name="sheen" value="0"/>
  <default name="sheen_tint" value="0"/>
  <default name="anisotropic" value="0"/>
  <default name="flatness" value="0"/>
  <default name="diff_trans" value="0"/>
  <default name="eta" value="1.5"/>
  <default name="spp" value="64"/>

  <integrator type="path"><integer name="max_depth" value="12"/></integrator>

  <sensor type="perspective">
    <float name="fov" value="35"/>
    <transform name="to_world"><lookat origin="0, 1.2, 4" target="0, 0.6, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="96"/><integer name="height" value="96"/>
      <rfilter type="box"/>
    </film>
  </sensor>

  <emitter type="constant"><rgb name="radiance" value="0.3, 0.35, 0.45"/></emitter>
  <shape type="rectangle">
    <transform name="to_world">
      <scale value="0.6"/><rotate x="1" angle="90"/><translate x="1" y="3" z="1.5"/>
    </transform>
    <emitter type="area"><rgb name="radiance" value="12, 11, 10"/></emitter>
  </shape>

  <shape type="sphere">
    <point name="center" x="0" y="0.6" z="0"/>
    <float name="radius" value="0.6"/>
    <bsdf type="principledthin">
      <rgb name="base_color" value="$base"/>
      <float name="roughness" value="$roughness"/>
      <float name="spec_trans" value="$spec_trans"/>
      <float name="spec_tint" value="$spec_tint"/>
      <float name="sheen" value="$sheen"/>
      <float name="sheen_tint" value="$sheen_tint"/>
      <float name="anisotropic" value="$anisotropic"/>
      <float name="flatness" value="$flatness"/>
      <float name="diff_trans" value="$diff_trans"/>
      <float name="eta" value="$eta"/>
    </bsdf>
  </shape>
  <shape type="rectangle">
    <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
  </shape>
</scene>
