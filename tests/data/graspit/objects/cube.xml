<?xml version="1.0" ?>
<!-- The box of cube.iv, 500 g; no <cog> or <inertia_matrix>: both are computed from the geometry. -->
<root>
    <material>wood</material>
    <mass>500</mass>
    <geometryFile type="Inventor">cube.iv</geometryFile>
</root>
