<?xml version="1.0" encoding="utf-8"?>
<!-- Cars on a Foggy Street: a street at night in fog, lined by dark buildings with a
     few lit windows; street lamps shine down and three cars' headlights shine along the
     road (spot lights), drawing light cones and glows in the fog; the red tail lights
     of the car driving away glow too. Each lamp and headlight sits in a small pocket of
     clear air (an index-matched box with no medium), as a real lamp sits in its
     housing: the reference path tracer then never scatters right next to a point
     light, which keeps its light sampling of finite variance.
     Written by a short script (the repeated cars and lamps); edit freely. -->
<scene version="0.6.0">
  <default name="spp" value="64"/>
  <default name="res" value="320"/>
  <default name="integrator" value="volpath"/>
  <integrator type="$integrator"/>

  <medium type="homogeneous" id="fog">
    <rgb name="sigmaS" value="0.07, 0.07, 0.075"/>
    <rgb name="sigmaA" value="0.008, 0.008, 0.008"/>
    <phase type="hg"><float name="g" value="0.55"/></phase>
  </medium>

  <sensor type="perspective">
    <float name="fov" value="50"/>
    <transform name="toWorld">
      <lookat origin="0.4, 1.6, 8" target="0, 1.3, -4" up="0, 1, 0"/>
    </transform>
    <ref id="fog"/>
    <sampler type="independent"><integer name="sampleCount" value="$spp"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="$res"/>
      <integer name="height" value="$res"/>
      <rfilter type="box"/>
    </film>
  </sensor>

  <bsdf type="diffuse" id="road"><rgb name="reflectance" value="0.09, 0.09, 0.1"/></bsdf>
  <bsdf type="diffuse" id="walk"><rgb name="reflectance" value="0.22, 0.21, 0.2"/></bsdf>
  <bsdf type="diffuse" id="wall"><rgb name="reflectance" value="0.16, 0.14, 0.13"/></bsdf>
  <bsdf type="diffuse" id="pole"><rgb name="reflectance" value="0.1, 0.1, 0.1"/></bsdf>
  <bsdf type="diffuse" id="paint"><rgb name="reflectance" value="0.3, 0.05, 0.05"/></bsdf>
  <bsdf type="diffuse" id="paint2"><rgb name="reflectance" value="0.06, 0.12, 0.3"/></bsdf>
  <bsdf type="diffuse" id="tyre"><rgb name="reflectance" value="0.03, 0.03, 0.03"/></bsdf>

  <!-- Road and sidewalks. -->
  <shape type="rectangle">
    <transform name="toWorld"><scale x="3" y="30"/><rotate x="1" angle="-90"/><translate z="-8"/></transform>
    <ref id="road"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="1" y="0.08" z="30"/><translate x="-3.5" y="0.08" z="-8"/></transform>
    <ref id="walk"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="1" y="0.08" z="30"/><translate x="3.5" y="0.08" z="-8"/></transform>
    <ref id="walk"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <!-- Buildings, with a few lit windows on the faces towards the street. -->
  <shape type="cube">
    <transform name="toWorld"><scale x="1.90" y="2.25" z="2.75"/><translate x="-5.40" y="2.25" z="2"/></transform>
    <ref id="wall"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.28" y="0.36"/><rotate y="1" angle="90"/><translate x="-3.49" y="1.57" z="0.62"/></transform>
    <emitter type="area"><rgb name="radiance" value="3.2, 2.2, 1.1"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.28" y="0.36"/><rotate y="1" angle="90"/><translate x="-3.49" y="2.79" z="3.10"/></transform>
    <emitter type="area"><rgb name="radiance" value="1.6, 1.9, 2.4"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="1.70" y="2.75" z="1.90"/><translate x="-5.40" y="2.75" z="-5.5"/></transform>
    <ref id="wall"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.28" y="0.36"/><rotate y="1" angle="90"/><translate x="-3.69" y="1.92" z="-6.45"/></transform>
    <emitter type="area"><rgb name="radiance" value="1.6, 1.9, 2.4"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.28" y="0.36"/><rotate y="1" angle="90"/><translate x="-3.69" y="3.41" z="-4.74"/></transform>
    <emitter type="area"><rgb name="radiance" value="3.2, 2.2, 1.1"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.28" y="0.36"/><rotate y="1" angle="90"/><translate x="-3.69" y="4.40" z="-5.97"/></transform>
    <emitter type="area"><rgb name="radiance" value="1.6, 1.9, 2.4"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="1.60" y="3.25" z="1.75"/><translate x="-5.10" y="3.25" z="-11"/></transform>
    <ref id="wall"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.28" y="0.36"/><rotate y="1" angle="90"/><translate x="-3.49" y="2.27" z="-11.88"/></transform>
    <emitter type="area"><rgb name="radiance" value="3.2, 2.2, 1.1"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.28" y="0.36"/><rotate y="1" angle="90"/><translate x="-3.49" y="4.03" z="-10.30"/></transform>
    <emitter type="area"><rgb name="radiance" value="1.6, 1.9, 2.4"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="1.70" y="2.5" z="2.25"/><translate x="5.20" y="2.5" z="1"/></transform>
    <ref id="wall"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.28" y="0.36"/><rotate y="1" angle="-90"/><translate x="3.49" y="1.75" z="-0.12"/></transform>
    <emitter type="area"><rgb name="radiance" value="1.6, 1.9, 2.4"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.28" y="0.36"/><rotate y="1" angle="-90"/><translate x="3.49" y="3.10" z="1.90"/></transform>
    <emitter type="area"><rgb name="radiance" value="3.2, 2.2, 1.1"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.28" y="0.36"/><rotate y="1" angle="-90"/><translate x="3.49" y="4.00" z="0.44"/></transform>
    <emitter type="area"><rgb name="radiance" value="1.6, 1.9, 2.4"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="1.60" y="1.9" z="2.00"/><translate x="5.20" y="1.9" z="-5"/></transform>
    <ref id="wall"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.28" y="0.36"/><rotate y="1" angle="-90"/><translate x="3.59" y="1.33" z="-6.00"/></transform>
    <emitter type="area"><rgb name="radiance" value="3.2, 2.2, 1.1"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.28" y="0.36"/><rotate y="1" angle="-90"/><translate x="3.59" y="2.36" z="-4.20"/></transform>
    <emitter type="area"><rgb name="radiance" value="1.6, 1.9, 2.4"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="1.55" y="3.5" z="2.10"/><translate x="5.05" y="3.5" z="-10.5"/></transform>
    <ref id="wall"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.28" y="0.36"/><rotate y="1" angle="-90"/><translate x="3.49" y="2.45" z="-11.55"/></transform>
    <emitter type="area"><rgb name="radiance" value="1.6, 1.9, 2.4"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.28" y="0.36"/><rotate y="1" angle="-90"/><translate x="3.49" y="4.34" z="-9.66"/></transform>
    <emitter type="area"><rgb name="radiance" value="3.2, 2.2, 1.1"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.28" y="0.36"/><rotate y="1" angle="-90"/><translate x="3.49" y="5.60" z="-11.03"/></transform>
    <emitter type="area"><rgb name="radiance" value="1.6, 1.9, 2.4"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <!-- Street lamps: a pole, a hood, and a spot light under the hood in its pocket. -->
  <shape type="cube">
    <transform name="toWorld"><scale x="0.05" y="2.1" z="0.05"/><translate x="-2.6" y="2.1" z="0.5"/></transform>
    <ref id="pole"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.4" y="0.04" z="0.16"/><translate x="-2.10" y="4.2" z="0.5"/></transform>
    <ref id="pole"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <emitter type="spot">
    <transform name="toWorld"><lookat origin="-1.90, 4.02, 0.5" target="-1.90, 0, 0.5" up="0, 0, 1"/></transform>
    <rgb name="intensity" value="26, 19, 10"/>
    <float name="cutoffAngle" value="55"/>
    <float name="beamWidth" value="40"/>
  </emitter>
  <shape type="cube">
    <transform name="toWorld"><scale value="0.135"/><translate x="-1.90" y="4.02" z="0.50"/></transform>
    <bsdf type="null"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.05" y="2.1" z="0.05"/><translate x="2.6" y="2.1" z="-2.5"/></transform>
    <ref id="pole"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.4" y="0.04" z="0.16"/><translate x="2.10" y="4.2" z="-2.5"/></transform>
    <ref id="pole"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <emitter type="spot">
    <transform name="toWorld"><lookat origin="1.90, 4.02, -2.5" target="1.90, 0, -2.5" up="0, 0, 1"/></transform>
    <rgb name="intensity" value="26, 19, 10"/>
    <float name="cutoffAngle" value="55"/>
    <float name="beamWidth" value="40"/>
  </emitter>
  <shape type="cube">
    <transform name="toWorld"><scale value="0.135"/><translate x="1.90" y="4.02" z="-2.50"/></transform>
    <bsdf type="null"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.05" y="2.1" z="0.05"/><translate x="-2.6" y="2.1" z="-5.5"/></transform>
    <ref id="pole"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.4" y="0.04" z="0.16"/><translate x="-2.10" y="4.2" z="-5.5"/></transform>
    <ref id="pole"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <emitter type="spot">
    <transform name="toWorld"><lookat origin="-1.90, 4.02, -5.5" target="-1.90, 0, -5.5" up="0, 0, 1"/></transform>
    <rgb name="intensity" value="26, 19, 10"/>
    <float name="cutoffAngle" value="55"/>
    <float name="beamWidth" value="40"/>
  </emitter>
  <shape type="cube">
    <transform name="toWorld"><scale value="0.135"/><translate x="-1.90" y="4.02" z="-5.50"/></transform>
    <bsdf type="null"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.05" y="2.1" z="0.05"/><translate x="2.6" y="2.1" z="-8.5"/></transform>
    <ref id="pole"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.4" y="0.04" z="0.16"/><translate x="2.10" y="4.2" z="-8.5"/></transform>
    <ref id="pole"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <emitter type="spot">
    <transform name="toWorld"><lookat origin="1.90, 4.02, -8.5" target="1.90, 0, -8.5" up="0, 0, 1"/></transform>
    <rgb name="intensity" value="26, 19, 10"/>
    <float name="cutoffAngle" value="55"/>
    <float name="beamWidth" value="40"/>
  </emitter>
  <shape type="cube">
    <transform name="toWorld"><scale value="0.135"/><translate x="1.90" y="4.02" z="-8.50"/></transform>
    <bsdf type="null"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <!-- Cars: body, cabin, four wheels, two headlights (spot lights in pockets) and two
       tail lights (small red emitters). -->
  <shape type="cube">
    <transform name="toWorld"><scale x="0.75" y="0.3" z="1.9"/><translate x="-0.9" y="0.55" z="2.0"/></transform>
    <ref id="paint"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.68" y="0.26" z="0.95"/><translate x="-0.9" y="1.1" z="1.75"/></transform>
    <ref id="paint"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.13" y="0.3" z="0.3"/><translate x="-1.52" y="0.3" z="0.75"/></transform>
    <ref id="tyre"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.13" y="0.3" z="0.3"/><translate x="-1.52" y="0.3" z="3.25"/></transform>
    <ref id="tyre"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.13" y="0.3" z="0.3"/><translate x="-0.28" y="0.3" z="0.75"/></transform>
    <ref id="tyre"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.13" y="0.3" z="0.3"/><translate x="-0.28" y="0.3" z="3.25"/></transform>
    <ref id="tyre"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <emitter type="spot">
    <transform name="toWorld"><lookat origin="-1.40, 0.62, 4.05" target="-1.55, 0.1, 16.05" up="0, 1, 0"/></transform>
    <rgb name="intensity" value="30, 28, 24"/>
    <float name="cutoffAngle" value="24"/>
    <float name="beamWidth" value="15"/>
  </emitter>
  <shape type="cube">
    <transform name="toWorld"><scale value="0.12"/><translate x="-1.40" y="0.62" z="4.05"/></transform>
    <bsdf type="null"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.12" y="0.06"/><rotate y="1" angle="180"/><translate x="-1.40" y="0.72" z="0.09"/></transform>
    <emitter type="area"><rgb name="radiance" value="5, 0.3, 0.2"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <emitter type="spot">
    <transform name="toWorld"><lookat origin="-0.40, 0.62, 4.05" target="-0.25, 0.1, 16.05" up="0, 1, 0"/></transform>
    <rgb name="intensity" value="30, 28, 24"/>
    <float name="cutoffAngle" value="24"/>
    <float name="beamWidth" value="15"/>
  </emitter>
  <shape type="cube">
    <transform name="toWorld"><scale value="0.12"/><translate x="-0.40" y="0.62" z="4.05"/></transform>
    <bsdf type="null"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.12" y="0.06"/><rotate y="1" angle="180"/><translate x="-0.40" y="0.72" z="0.09"/></transform>
    <emitter type="area"><rgb name="radiance" value="5, 0.3, 0.2"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.75" y="0.3" z="1.9"/><translate x="0.95" y="0.55" z="-3.0"/></transform>
    <ref id="paint2"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.68" y="0.26" z="0.95"/><translate x="0.95" y="1.1" z="-2.75"/></transform>
    <ref id="paint2"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.13" y="0.3" z="0.3"/><translate x="0.33" y="0.3" z="-4.25"/></transform>
    <ref id="tyre"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.13" y="0.3" z="0.3"/><translate x="0.33" y="0.3" z="-1.75"/></transform>
    <ref id="tyre"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.13" y="0.3" z="0.3"/><translate x="1.57" y="0.3" z="-4.25"/></transform>
    <ref id="tyre"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.13" y="0.3" z="0.3"/><translate x="1.57" y="0.3" z="-1.75"/></transform>
    <ref id="tyre"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <emitter type="spot">
    <transform name="toWorld"><lookat origin="0.45, 0.62, -5.05" target="0.30, 0.1, -17.05" up="0, 1, 0"/></transform>
    <rgb name="intensity" value="30, 28, 24"/>
    <float name="cutoffAngle" value="24"/>
    <float name="beamWidth" value="15"/>
  </emitter>
  <shape type="cube">
    <transform name="toWorld"><scale value="0.12"/><translate x="0.45" y="0.62" z="-5.05"/></transform>
    <bsdf type="null"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.12" y="0.06"/><translate x="0.45" y="0.72" z="-1.09"/></transform>
    <emitter type="area"><rgb name="radiance" value="5, 0.3, 0.2"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <emitter type="spot">
    <transform name="toWorld"><lookat origin="1.45, 0.62, -5.05" target="1.60, 0.1, -17.05" up="0, 1, 0"/></transform>
    <rgb name="intensity" value="30, 28, 24"/>
    <float name="cutoffAngle" value="24"/>
    <float name="beamWidth" value="15"/>
  </emitter>
  <shape type="cube">
    <transform name="toWorld"><scale value="0.12"/><translate x="1.45" y="0.62" z="-5.05"/></transform>
    <bsdf type="null"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.12" y="0.06"/><translate x="1.45" y="0.72" z="-1.09"/></transform>
    <emitter type="area"><rgb name="radiance" value="5, 0.3, 0.2"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.75" y="0.3" z="1.9"/><translate x="-0.9" y="0.55" z="-6.5"/></transform>
    <ref id="paint"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.68" y="0.26" z="0.95"/><translate x="-0.9" y="1.1" z="-6.75"/></transform>
    <ref id="paint"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.13" y="0.3" z="0.3"/><translate x="-1.52" y="0.3" z="-7.75"/></transform>
    <ref id="tyre"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.13" y="0.3" z="0.3"/><translate x="-1.52" y="0.3" z="-5.25"/></transform>
    <ref id="tyre"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.13" y="0.3" z="0.3"/><translate x="-0.28" y="0.3" z="-7.75"/></transform>
    <ref id="tyre"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="cube">
    <transform name="toWorld"><scale x="0.13" y="0.3" z="0.3"/><translate x="-0.28" y="0.3" z="-5.25"/></transform>
    <ref id="tyre"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <emitter type="spot">
    <transform name="toWorld"><lookat origin="-1.40, 0.62, -4.45" target="-1.55, 0.1, 7.55" up="0, 1, 0"/></transform>
    <rgb name="intensity" value="30, 28, 24"/>
    <float name="cutoffAngle" value="24"/>
    <float name="beamWidth" value="15"/>
  </emitter>
  <shape type="cube">
    <transform name="toWorld"><scale value="0.12"/><translate x="-1.40" y="0.62" z="-4.45"/></transform>
    <bsdf type="null"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.12" y="0.06"/><rotate y="1" angle="180"/><translate x="-1.40" y="0.72" z="-8.41"/></transform>
    <emitter type="area"><rgb name="radiance" value="5, 0.3, 0.2"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <emitter type="spot">
    <transform name="toWorld"><lookat origin="-0.40, 0.62, -4.45" target="-0.25, 0.1, 7.55" up="0, 1, 0"/></transform>
    <rgb name="intensity" value="30, 28, 24"/>
    <float name="cutoffAngle" value="24"/>
    <float name="beamWidth" value="15"/>
  </emitter>
  <shape type="cube">
    <transform name="toWorld"><scale value="0.12"/><translate x="-0.40" y="0.62" z="-4.45"/></transform>
    <bsdf type="null"/>
    <ref name="exterior" id="fog"/>
  </shape>
  <shape type="rectangle">
    <transform name="toWorld"><scale x="0.12" y="0.06"/><rotate y="1" angle="180"/><translate x="-0.40" y="0.72" z="-8.41"/></transform>
    <emitter type="area"><rgb name="radiance" value="5, 0.3, 0.2"/></emitter>
    <ref name="exterior" id="fog"/>
  </shape>
  <!-- The fog fills the street. -->
  <shape type="cube">
    <transform name="toWorld"><scale x="9" y="6.005" z="24"/><translate y="5.995" z="-8"/></transform>
    <ref name="interior" id="fog"/>
  </shape>
</scene>
