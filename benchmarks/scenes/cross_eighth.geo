// An eighth of the cross scene (scenes/cross.geo), the part of it in 0 <= y <= x, for an exactly
// symmetric reference mesh: mesh this piece with gmsh, then reflect it about y = x, x = 0 and
// y = 0 (benchmarks/scripts/mirror_mesh.py --planes xy,x,y). The result is invariant under the
// symmetries of the square, so under the 4-fold rotation about z. Same size field and options as
// scenes/cross.geo.
//   gmsh -3 -nt 1 -setnumber h 0.06 cross_eighth.geo -o eighth.msh
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.2; EndIf

Box(1) = {-2, -0.4, -0.3, 4, 0.8, 0.6};
Box(2) = {-0.4, -2, -0.3, 0.8, 4, 0.6};
cross() = BooleanUnion{ Volume{1}; Delete; }{ Volume{2}; Delete; };
// The wedge 0 <= y <= x over the cross's thickness.
Point(1001) = {0, 0, -0.3};
Point(1002) = {2.5, 0, -0.3};
Point(1003) = {2.5, 2.5, -0.3};
Line(1001) = {1001, 1002};
Line(1002) = {1002, 1003};
Line(1003) = {1003, 1001};
Curve Loop(1001) = {1001, 1002, 1003};
Plane Surface(1001) = {1001};
wedge() = Extrude {0, 0, 0.6} { Surface{1001}; };
v() = BooleanIntersection{ Volume{cross()}; Delete; }{ Volume{wedge(1)}; Delete; };
If(!Exists(jitter)) jitter = 0.1; EndIf
Field[1] = MathEval;
Field[1].F = Sprintf("%g*(1 + %g*sin(2.7*x + 1.9*y + 1.3*z + 0.4))", h, jitter);
Background Field = 1;

Mesh.MeshSizeMin = 0;
Mesh.MeshSizeMax = (1 + jitter)*h;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.Algorithm = 6;
Mesh.Algorithm3D = 1;
Mesh.ElementOrder = 1;
Mesh.Smoothing = 5;
Mesh.OptimizeThreshold = 0.5;
Mesh.MshFileVersion = 4.1;
Mesh.Binary = 0;
Mesh.SaveAll = 0;

Physical Volume("body", 1) = {v()};
