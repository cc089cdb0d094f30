<scene version="0.6.0"><include filename="inc.xml"/><default name="r" value="0.5"/>
<shape type="sphere"><float name="radius" value="$r"/><ref id="inc"/></shape></scene>
