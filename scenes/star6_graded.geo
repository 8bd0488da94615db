// symmat scene: star6_graded
// A hub with six thin arms, 6-fold rotation symmetry about the z axis (symmetry
// "cyclic:0,0,0:0,0,1:6"), meshed with a size that grows along y: elements are
// about 1.3x larger at the tip of the arm nearest +y than near y = -1.6, so the
// six arms get different meshes (a rotation order above the fan's and another
// grading direction than star3_graded).
// Hub: cylinder radius 0.35, height 0.3, centered at the origin.
// Arm: box 1.6 long (radial, from the axis), 0.3 wide, 0.2 thick, centered at z = 0.
// Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> star6_graded.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.1; EndIf

hub = newv;
Cylinder(hub) = {0, 0, -0.15, 0, 0, 0.3, 0.35, 2*Pi};
b0 = newv;
Box(b0) = {0.0, -0.15, -0.1, 1.6, 0.3, 0.2};
arms() = {b0};
For k In {1 : 5}
  c() = Rotate {{0, 0, 1}, {0, 0, 0}, k*2*Pi/6} { Duplicata{ Volume{b0}; } };
  arms() += c();
EndFor
v() = BooleanUnion{ Volume{hub}; Delete; }{ Volume{arms()}; Delete; };

// Size 0.75 h at y = -1.6 growing linearly to h at y = +1.6.
Field[1] = MathEval;
Field[1].F = Sprintf("%g*(1 + 0.33*(y + 1.6)/1.6)", 0.75*h);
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
