// tests/unit/solid_fe/meshes/plate.geo - a 2 x 1 plate in 4 x 2 quadrangles, the interior nodes
// pulled off the grid by a progression so that the elements are not rectangles; physical
// groups: the surface "plate", the curves "clamp" (x = 0) and "load" (x = 2), the point "tip".
// gmsh -2 plate.geo -format msh41 -o plate_ascii.msh; the same with -bin -o plate_bin.msh
Point(1) = {0, 0, 0, 1};
Point(2) = {2, 0, 0, 1};
Point(3) = {2, 1, 0, 1};
Point(4) = {0, 1, 0, 1};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1} = 5 Using Progression 1.3;
Transfinite Curve{3} = 5 Using Progression 1.1;
Transfinite Curve{2, 4} = 3;
Transfinite Surface{1};
Recombine Surface{1};
Physical Surface("plate") = {1};
Physical Curve("clamp") = {4};
Physical Curve("load") = {2};
Physical Point("tip") = {3};
