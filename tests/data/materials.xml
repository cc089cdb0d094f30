<?xml version="1.0" encoding="utf-8"?>
<!-- Included by fog_spot.xml. -->
<scene version="0.6.0">
  <bsdf type="diffuse" id="floor">
    <rgb name="reflectance" value="0.6, 0.6, 0.55"/>
  </bsdf>
</scene>
