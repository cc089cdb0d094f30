<scene version="0.3.0">
  <camera type="perspective">
    <boolean name="mapSmallerSide" value="false"/>
    <transform name="toWorld"><lookAt origin="0, 0, 4" target="0, 0, 0" up="0, 0, 0"/></transform>
    <film type="exrfilm"><integer name="width" value="8"/><integer name="height" value="8"/></film>
  </camera>
  <shape type="rectangle"><luminaire type="area"><spectrum name="intensity" value="2"/></luminaire></shape>
  <integer name="sceneLevel" value="1"/>
</scene>
