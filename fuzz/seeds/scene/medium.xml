<scene version="0.6.0"><medium type="heterogeneous" id="m"><volume type="gridvolume" name="density"><string name="filename" value="grid.vol"/></volume><float name="scale" value="3"/><phase type="hg"><float name="g" value="0.3"/></phase></medium>
<medium type="homogeneous" id="h"><rgb name="sigmaS" value="1, 2, 3"/><rgb name="sigmaA" value="0.1"/></medium>
<shape type="cube"><ref name="interior" id="m"/><bsdf type="null"/></shape></scene>
