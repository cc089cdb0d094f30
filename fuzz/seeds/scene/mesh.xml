<scene version="0.6.0"><shape type="obj"><string name="filename" value="mesh.obj"/><transform name="toWorld"><scale value="2"/><rotate y="1" angle="30"/></transform></shape>
<shape type="ply"><string name="filename" value="mesh.ply"/></shape></scene>
