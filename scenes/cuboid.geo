// symmat scene: cuboid
// Box [-2,2]x[-0.5,0.5]x[-0.5,0.5], mirror symmetry about the plane x = 0
// (symmetry "reflection:0,0,0:1,0,0"). Unstructured linear tetrahedra, the
// mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h 0.25 cuboid.geo -o cuboid_1k.msh
//             (or scripts/generate_scenes.sh)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.2; EndIf

Box(1) = {-2, -0.5, -0.5, 4, 1, 1};
// Mild non-invariant size modulation (+-jitter, default 10%) so that also the
// boundary (surface) meshes of symmetric faces differ; jitter = 0 disables it.
If(!Exists(jitter)) jitter = 0.1; EndIf
Field[1] = MathEval;
Field[1].F = Sprintf("%g*(1 + %g*sin(2.7*x + 1.9*y + 1.3*z + 0.4))", h, jitter);
Background Field = 1;

Mesh.MeshSizeMin = 0;
Mesh.MeshSizeMax = (1 + jitter)*h;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.Algorithm = 6;     // Frontal-Delaunay (2D)
Mesh.Algorithm3D = 1;   // Delaunay (3D)
Mesh.ElementOrder = 1;
Mesh.Smoothing = 5;           // more smoothing passes + tet optimization
Mesh.OptimizeThreshold = 0.5; // of all tets with quality < 0.5
Mesh.MshFileVersion = 4.1;
Mesh.Binary = 0;
Mesh.SaveAll = 0;

Physical Volume("body", 1) = {1};
