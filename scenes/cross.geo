// symmat scene: cross
// Union of the boxes [-2,2]x[-0.4,0.4]x[-0.3,0.3] and [-0.4,0.4]x[-2,2]x[-0.3,0.3]
// fused into one volume: four arms, 4-fold rotation symmetry about the z axis
// (symmetry "cyclic:0,0,0:0,0,1:4"; the shape is also mirror-symmetric).
// Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> cross.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.2; EndIf

Box(1) = {-2, -0.4, -0.3, 4, 0.8, 0.6};
Box(2) = {-0.4, -2, -0.3, 0.8, 4, 0.6};
v() = BooleanUnion{ Volume{1}; Delete; }{ Volume{2}; Delete; };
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
Mesh.Algorithm = 6;
Mesh.Algorithm3D = 1;
Mesh.ElementOrder = 1;
Mesh.Smoothing = 5;           // more smoothing passes + tet optimization
Mesh.OptimizeThreshold = 0.5; // of all tets with quality < 0.5
Mesh.MshFileVersion = 4.1;
Mesh.Binary = 0;
Mesh.SaveAll = 0;

Physical Volume("body", 1) = {v()};
