// A small box meshed coarsely, for the reader tests. No physical groups, so Gmsh saves every
// element: points (type 15), lines (1), triangles (2) and tetrahedra (4).
// Regenerate: gmsh -3 box.geo -format msh22 -o box_msh22_ascii.msh (and msh41, and -bin).
SetFactory("Built-in");
Mesh.CharacteristicLengthMax = 0.6;
Point(1) = {0, 0, 0};
Point(2) = {1, 0, 0};
Point(3) = {1, 1, 0};
Point(4) = {0, 1, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Extrude {0, 0, 0.5} { Surface{1}; }
