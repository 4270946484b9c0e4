<?xml version="1.0" ?>
<!-- Proximal link: 70 mm along -x from the link frame (GraspIt!'s link origin is at the next
     joint), 15 mm (y) x 17 mm (z), 20 g; inertia per unit mass (mm^2) of the box. -->
<root>
    <material>wood</material>
    <mass>20</mass>
    <cog>-35 0 0</cog>
    <inertia_matrix>42.833333333333336 0 0 0 432.4166666666667 0 0 0 427.0833333333333</inertia_matrix>
    <geometryFile>proximal.iv</geometryFile>
</root>
