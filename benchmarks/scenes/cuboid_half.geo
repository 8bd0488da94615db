// Half of the cuboid scene, [0,2]x[-0.5,0.5]x[-0.5,0.5], for an exactly mirror-symmetric
// reference mesh: mesh this half with gmsh, then reflect it about x = 0 and merge the nodes of the
// plane (benchmarks/scripts/mirror_mesh.py). Same size field and options as scenes/cuboid.geo.
//   gmsh -3 -nt 1 -setnumber h 0.196 cuboid_half.geo -o half.msh
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.2; EndIf

Box(1) = {0, -0.5, -0.5, 2, 1, 1};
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

Physical Volume("body", 1) = {1};
