// symmat scene: impeller7_graded
// An impeller: a hub on a back disk with seven pitched blades, 7-fold rotation
// symmetry about the z axis (symmetry "cyclic:0,0,0:0,0,1:7"; the pitch makes the
// group cyclic only, no mirror), meshed with a size that grows along x + y: elements
// are about 1.4x larger near the corner x = y = 1.2 than near x = y = -1.2, so the
// seven blades get different meshes (a prime rotation order no other scene has).
// Hub: cylinder radius 0.3 from z = -0.2 to z = 0.25. Back disk: radius 1.05,
// z from -0.2 to -0.12. Blade: box radial 0.25..1.05, 0.14 thick, z from -0.12 to
// 0.2, turned 25 degrees about its radial axis (the x axis for the first blade).
// Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> impeller7_graded.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.1; EndIf

hub = newv;
Cylinder(hub) = {0, 0, -0.2, 0, 0, 0.45, 0.3, 2*Pi};
disk = newv;
Cylinder(disk) = {0, 0, -0.2, 0, 0, 0.08, 1.05, 2*Pi};
b0 = newv;
Box(b0) = {0.25, -0.07, -0.12, 0.8, 0.14, 0.32};
Rotate {{1, 0, 0}, {0, 0, 0.04}, 25*Pi/180} { Volume{b0}; }
blades() = {b0};
For k In {1 : 6}
  c() = Rotate {{0, 0, 1}, {0, 0, 0}, k*2*Pi/7} { Duplicata{ Volume{b0}; } };
  blades() += c();
EndFor
v() = BooleanUnion{ Volume{hub}; Delete; }{ Volume{disk}; Volume{blades()}; Delete; };

// Size 0.75 h at x + y = -2.4 growing linearly to 1.05 h at x + y = +2.4.
Field[1] = MathEval;
Field[1].F = Sprintf("%g*(1 + 0.4*(x + y + 2.4)/4.8)", 0.75*h);
Background Field = 1;

Mesh.MeshSizeMin = 0;
Mesh.MeshSizeMax = 2*h;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.Algorithm = 6;
Mesh.Algorithm3D = 1;
Mesh.ElementOrder = 1;
Mesh.MshFileVersion = 4.1;
Mesh.Binary = 0;
Mesh.SaveAll = 0;

Physical Volume("body", 1) = {v()};
