<?xml version="1.0" ?>
<!-- Palm: an 80 x 40 x 20 mm box under z = 0, 200 g; inertia per unit mass (mm^2): (b^2 + c^2) / 12. -->
<root>
    <material>rubber</material>
    <mass>200</mass>
    <cog>0 0 -10</cog>
    <inertia_matrix>166.66666666666666 0 0 0 566.6666666666666 0 0 0 666.6666666666666</inertia_matrix>
    <geometryFile>palm.iv</geometryFile>
</root>
