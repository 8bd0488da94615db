// symmat scene: prop4_pitched
// A propeller: four blades pitched 25 degrees about their own radial axis on a hub, 4-fold
// rotation symmetry about the z axis (symmetry "cyclic:0,0,0:0,0,1:4"). The pitch makes the part
// chiral: unlike the other stars it has no mirror plane, its group is C4 alone. The mesh size
// varies along a wave that ignores the symmetry (between about 0.75 h and 1.25 h), so each blade
// gets a differently graded mesh, not a mesh graded along one axis.
// Hub: cylinder radius 0.25, 0.3 tall; blades: boxes 0.3 wide, 0.08 thick, from the axis to
// r = 1.0, each turned 25 degrees about its radial axis. Centered at z = 0.
// Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> prop4_pitched.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.07; EndIf

hub = newv;
Cylinder(hub) = {0, 0, -0.15, 0, 0, 0.3, 0.25, 2*Pi};
b0 = newv;
Box(b0) = {0.0, -0.15, -0.04, 1.0, 0.3, 0.08};
Rotate {{1, 0, 0}, {0, 0, 0}, 25*Pi/180} { Volume{b0}; }
blades() = {b0};
For k In {1 : 3}
  c() = Rotate {{0, 0, 1}, {0, 0, 0}, k*Pi/2} { Duplicata{ Volume{b0}; } };
  blades() += c();
EndFor
v() = BooleanUnion{ Volume{hub}; Delete; }{ Volume{blades()}; Delete; };

// Size h (1 + 0.25 sin(2.3 x + 0.7) cos(1.7 y - 0.4)): a wave with no relation to the group.
Field[1] = MathEval;
Field[1].F = Sprintf("%g*(1 + 0.25*Sin(2.3*x + 0.7)*Cos(1.7*y - 0.4))", h);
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
