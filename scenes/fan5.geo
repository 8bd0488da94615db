// symmat scene: fan5
// Fan with 5 blades and a central hub: 5-fold rotation symmetry about the
// z axis (symmetry "cyclic:0,0,0:0,0,1:5"), chiral: NO mirror symmetry.
// Hub: cylinder radius 0.4, height 0.4, centered at the origin.
// Blade: thin box (radial extent 0..2.0 along x, visible from the hub radius 0.4,
// width 0.6, thickness 0.12, centered at z = 0), shifted by 'offset' sideways
// (leading-edge offset) and pitched by 'pitch' about its radial (x) axis.
// The pitch alone would leave 2-fold axes in the plane z=0 (dihedral group);
// the sideways offset removes them, so the symmetry group is exactly C5.
// Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> fan5.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.15; EndIf
If(!Exists(pitch)) pitch = 20*Pi/180; EndIf
If(!Exists(offset)) offset = 0.08; EndIf
nblades = 5;

hub = newv;
Cylinder(hub) = {0, 0, -0.2, 0, 0, 0.4, 0.4, 2*Pi};

b0 = newv;
Box(b0) = {0.0, -0.3 + offset, -0.06, 2.0, 0.6, 0.12};
Rotate {{1, 0, 0}, {0, 0, 0}, pitch} { Volume{b0}; }
blades() = {b0};
For k In {1 : nblades - 1}
  c() = Rotate {{0, 0, 1}, {0, 0, 0}, k*2*Pi/5} { Duplicata{ Volume{b0}; } };
  blades() += c();
EndFor
v() = BooleanUnion{ Volume{hub}; Delete; }{ Volume{blades()}; Delete; };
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
