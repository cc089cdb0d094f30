<scene version="3.0.0">
  <default name="spp" value="4"/>
  <integrator type="aov"><integrator type="path"><integer name="max_depth" value="$spp"/></integrator></integrator>
  <null id="off"/>
  <shape type="sphere"><ref id="lamp"/><ref id="off"/></shape>
  <emitter type="area" id="lamp"><spectrum name="radiance" value="400:1, 500:2.5, 600:0.5"/></emitter>
  <medium type="homogeneous" id="fog"><rgb name="sigma_t" value="0.5"/><phase type="hg"/></medium>
  <alias id="fog" as="mist"/>
  <shape type="cube"><ref name="interior" id="mist"/><bsdf type="null"/></shape>
  <emitter type="point"><blackbody name="intensity" temperature="3200K" scale="1e-4"/></emitter>
</scene>
