<?xml version="1.0" ?>
<!-- Distal link: 50 mm along -x, 15 x 17 mm, 20 g, geometry as OFF (read through assimp);
     no <cog> or <inertia_matrix>: both are computed from the geometry. -->
<root>
    <material>rubber</material>
    <mass>20</mass>
    <geometryFile type="off">distal.off</geometryFile>
</root>
