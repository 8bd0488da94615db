// symmat scene: cuboid_graded10
// Box [-2,2]x[-0.5,0.5]x[-0.5,0.5], mirror symmetry about the plane x = 0
// (symmetry "reflection:0,0,0:1,0,0"). The mesh is deliberately graded:
// 10x contrast in element size across x = 0 (hard case).
// Size field: h for x < 0, 10*h for x > 0, with a smooth tanh transition of
// half-width w around x = 0. Unstructured linear tetrahedra.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> cuboid_graded10.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.12; EndIf
If(!Exists(ratio)) ratio = 10; EndIf
If(!Exists(w)) w = 0.1; EndIf
// Mild non-invariant size modulation (+-jitter, default 10%) so that also the
// boundary (surface) meshes of symmetric faces differ; jitter = 0 disables it.
If(!Exists(jitter)) jitter = 0.1; EndIf

Box(1) = {-2, -0.5, -0.5, 4, 1, 1};

Field[1] = MathEval;
Field[1].F = Sprintf("%g*(1 + (%g - 1)*0.5*(1 + tanh(x/%g)))*(1 + %g*sin(2.7*x + 1.9*y + 1.3*z + 0.4))", h, ratio, w, jitter);
Background Field = 1;

Mesh.MeshSizeMin = 0;
Mesh.MeshSizeMax = (1 + jitter)*ratio*h;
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
