<?xml version="1.0" ?>
<!-- cube.iv with the mass properties given: <cog> in mm, <inertia_matrix> per unit mass in mm^2
     (GraspIt!'s convention), deliberately not those of the geometry. -->
<root>
    <mass>500</mass>
    <cog>12 18 25</cog>
    <inertia_matrix>100 0 0 0 200 0 0 0 250</inertia_matrix>
    <geometryFile type="Inventor">cube.iv</geometryFile>
</root>
