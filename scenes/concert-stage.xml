<?xml version="1.0" encoding="utf-8"?>
<!-- The Concert Stage: four coloured spot lights on a truss above a stage in haze, their
     beams crossing; a drum riser, two speaker stacks, a microphone stand and three
     figures cut shadows out of the beams. The lights hang in clear air just above the
     haze (as in spotlight-fog.xml), so that the reference path tracer's light sampling
     stays of finite variance; everything below the truss is in haze. -->
<scene version="0.6.0">
  <default name="spp" value="64"/>
  <default name="res" value="320"/>
  <default name="integrator" value="volpath"/>
  <integrator type="$integrator"/>

  <medium type="homogeneous" id="haze">
    <rgb name="sigmaS" value="0.09, 0.09, 0.09"/>
    <rgb name="sigmaA" value="0.01, 0.01, 0.01"/>
    <phase type="hg"><float name="g" value="0.35"/></phase>
  </medium>

  <sensor type="perspective">
    <float name="fov" value="55"/>
    <transform name="toWorld">
      <lookat origin="0, 1.9, 6.8" target="0, 2.1, 0" up="0, 1, 0"/>
    </transform>
    <ref id="haze"/>
    <sampler type="independent"><integer name="sampleCount" value="$spp"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="$res"/>
      <integer name="height" value="$res"/>
      <rfilter type="box"/>
    </film>
  </sensor>

  <!-- The spots: red and blue from the left, green and amber from the right, aimed
       across the stage so that the beams cross. -->
  <emitter type="spot">
    <transform name="toWorld"><lookat origin="-3, 5.3, -0.6" target="1.2, 0.6, 0.2" up="0, 1, 0"/></transform>
    <rgb name="intensity" value="420, 36, 30"/>
    <float name="cutoffAngle" value="13"/>
    <float name="beamWidth" value="10"/>
  </emitter>
  <emitter type="spot">
    <transform name="toWorld"><lookat origin="-1, 5.3, -0.9" target="0.6, 0.6, 1.2" up="0, 1, 0"/></transform>
    <rgb name="intensity" value="30, 90, 480"/>
    <float name="cutoffAngle" value="12"/>
    <float name="beamWidth" value="9"/>
  </emitter>
  <emitter type="spot">
    <transform name="toWorld"><lookat origin="1, 5.3, -0.9" target="-0.8, 0.6, 1.0" up="0, 1, 0"/></transform>
    <rgb name="intensity" value="36, 390, 75"/>
    <float name="cutoffAngle" value="12"/>
    <float name="beamWidth" value="9"/>
  </emitter>
  <emitter type="spot">
    <transform name="toWorld"><lookat origin="3, 5.3, -0.6" target="-1.3, 0.6, 0.0" up="0, 1, 0"/></transform>
    <rgb name="intensity" value="450, 270, 60"/>
    <float name="cutoffAngle" value="13"/>
    <float name="beamWidth" value="10"/>
  </emitter>

  <bsdf type="diffuse" id="stage"><rgb name="reflectance" value="0.35, 0.3, 0.25"/></bsdf>
  <bsdf type="diffuse" id="black"><rgb name="reflectance" value="0.04, 0.04, 0.04"/></bsdf>
  <bsdf type="diffuse" id="grey"><rgb name="reflectance" value="0.3, 0.3, 0.3"/></bsdf>
  <bsdf type="diffuse" id="skin"><rgb name="reflectance" value="0.55, 0.42, 0.35"/></bsdf>
  <bsdf type="diffuse" id="metal"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>

  <!-- Hall floor, stage, back wall. -->
  <shape type="rectangle">
    <transform name="toWorld"><scale value="12"/><rotate x="1" angle="-90"/></transform>
    <ref id="black"/>
    <ref name="exterior" id="haze"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="4.5" y="0.3" z="2.2"/><translate y="0.3" z="-0.6"/></transform>
    <ref id="stage"/>
    <ref name="exterior" id="haze"/>
  </shape>
  <!-- The back wall in two parts: in the haze up to the haze's top (y = 5), in clear air
       above it. -->
  <shape type="rectangle">
    <transform name="toWorld"><scale x="6" y="2.5"/><translate y="2.5" z="-2.8"/></transform>
    <ref id="black"/>
    <ref name="exterior" id="haze"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="6" y="0.5"/><translate y="5.5" z="-2.8"/></transform>
    <ref id="black"/>
  </shape>

  <!-- Drum riser and two speaker stacks. -->
  <shape type="cube">
    <transform name="toWorld"><scale x="0.9" y="0.25" z="0.6"/><translate y="0.85" z="-1.8"/></transform>
    <ref id="grey"/>
    <ref name="exterior" id="haze"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.4" y="0.9" z="0.4"/><translate x="-3.6" y="1.5" z="-0.3"/></transform>
    <ref id="black"/>
    <ref name="exterior" id="haze"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.4" y="0.9" z="0.4"/><translate x="3.6" y="1.5" z="-0.3"/></transform>
    <ref id="black"/>
    <ref name="exterior" id="haze"/>
  </shape>

  <!-- Three figures (body, head) and a microphone stand. -->
  <shape type="cube">
    <transform name="toWorld"><scale x="0.22" y="0.55" z="0.13"/><translate x="0" y="1.15" z="0.2"/></transform>
    <ref id="grey"/>
    <ref name="exterior" id="haze"/>
  </shape>
  <shape type="sphere">
    <point name="center" x="0" y="1.86" z="0.2"/>
    <float name="radius" value="0.14"/>
    <ref id="skin"/>
    <ref name="exterior" id="haze"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.22" y="0.5" z="0.13"/><rotate y="1" angle="25"/><translate x="-1.6" y="1.1" z="-0.5"/></transform>
    <ref id="grey"/>
    <ref name="exterior" id="haze"/>
  </shape>
  <shape type="sphere">
    <point name="center" x="-1.6" y="1.76" z="-0.5"/>
    <float name="radius" value="0.13"/>
    <ref id="skin"/>
    <ref name="exterior" id="haze"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.22" y="0.5" z="0.13"/><rotate y="1" angle="-25"/><translate x="1.7" y="1.1" z="-0.6"/></transform>
    <ref id="grey"/>
    <ref name="exterior" id="haze"/>
  </shape>
  <shape type="sphere">
    <point name="center" x="1.7" y="1.76" z="-0.6"/>
    <float name="radius" value="0.13"/>
    <ref id="skin"/>
    <ref name="exterior" id="haze"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.015" y="0.5" z="0.015"/><translate x="0" y="1.1" z="0.75"/></transform>
    <ref id="metal"/>
    <ref name="exterior" id="haze"/>
  </shape>

  <!-- The haze fills the hall up to just below the truss. -->
  <shape type="cube">
    <transform name="toWorld"><scale x="12" y="2.505" z="12"/><translate y="2.495"/></transform>
    <ref name="interior" id="haze"/>
  </shape>
</scene>
