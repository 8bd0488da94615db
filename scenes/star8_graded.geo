// symmat scene: star8_graded
// A hub with eight thin arms, 8-fold rotation symmetry about the z axis (symmetry
// "cyclic:0,0,0:0,0,8"), meshed with a size that grows along x + y: elements at
// the end of the part towards +x+y are 1.3-1.5x larger than at the opposite end,
// so the arms get different meshes. Made in session 6 to check rotation orders
// outside 3..7 before any option was looked at (README, BUILD_NOTES "Scenes added untuned").
// Hub: cylinder radius 0.35, height 0.3, centered at the origin.
// Arm: box 1.6 long (radial, from the axis), 0.3 wide, 0.2 thick, centered at z = 0.
// Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> star8_graded.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.1; EndIf

hub = newv;
Cylinder(hub) = {0, 0, -0.15, 0, 0, 0.3, 0.35, 2*Pi};
b0 = newv;
Box(b0) = {0.0, -0.15, -0.1, 1.6, 0.3, 0.2};
arms() = {b0};
For k In {1 : 7}
  c() = Rotate {{0, 0, 1}, {0, 0, 0}, k*2*Pi/8} { Duplicata{ Volume{b0}; } };
  arms() += c();
EndFor
v() = BooleanUnion{ Volume{hub}; Delete; }{ Volume{arms()}; Delete; };

// Size 0.7 h at x + y = -3.2 growing linearly to 1.4 x that at x + y = 3.2.
Field[1] = MathEval;
Field[1].F = Sprintf("%g*(1 + 0.4*(x + y + 3.2)/3.2)", 0.7*h);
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
