// tests/unit/solid_fe/meshes/square_tri.geo - an unstructured triangle mesh of a 1 x 1 square with a
// physical surface "body" and curve "edge" (all four sides): mesher output for the triangle
// patch test. gmsh -2 square_tri.geo -format msh41 -o square_tri.msh
SetFactory("Built-in");
Point(1) = {0, 0, 0, 0.3};
Point(2) = {1, 0, 0, 0.3};
Point(3) = {1, 1, 0, 0.3};
Point(4) = {0, 1, 0, 0.3};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Physical Surface("body") = {1};
Physical Curve("edge") = {1, 2, 3, 4};
