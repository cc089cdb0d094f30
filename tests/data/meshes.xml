<?xml version="1.0" encoding="utf-8"?>
<!-- The shipped quad as OBJ and as PLY (the PLY file name is $mesh). -->
<scene version="0.6.0">
  <default name="mesh" value="quad.ply"/>
  <shape type="obj">
    <string name="filename" value="quad.obj"/>
    <bsdf type="plastic"><string name="intIOR" value="acrylic glass"/></bsdf>
  </shape>
  <shape type="ply">
    <string name="filename" value="$mesh"/>
    <transform name="toWorld"><translate z="-1"/></transform>
    <bsdf type="conductor"><string name="material" value="Ag"/></bsdf>
  </shape>
</scene>
