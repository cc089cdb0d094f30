<scene version="0.6.0"><shape type="sphere"><float name="radius" value="-1"/></shape><bsdf type="dielectric"><float name="intIOR" value="nan"/></bsdf></scene>
