// symmat scene: gear5_graded
// A hub with five arms, each with a bolt hole near its tip: 5-fold rotation symmetry about the
// z axis (symmetry "cyclic:0,0,0:0,0,1:5"), meshed with a size that grows along y: elements are
// about 1.5x larger at y = +1.5 than at y = -1.5, so the five arms get different meshes (an odd
// rotation order, holes, and a grading across the arms).
// Hub: cylinder radius 0.45, height 0.3, centered at the origin.
// Arm: box from 0.2 to 1.5 along the radius, 0.4 wide, 0.2 thick, centered at z = 0; the hole
// is a cylinder of radius 0.09 through the arm at radius 1.15.
// Added in session 4 as a scene no option had been tuned on; its first results are in
// BUILD_NOTES.md ("Scenes added untuned"). The part is also mirror-symmetric about y = 0:
// gear5_dihedral_5k.json uses the same mesh with the dihedral group
// "dihedral:0,0,0:0,0,1:5:0,1,0" (spin is not symmetric under it).
// Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> gear5_graded.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.11; EndIf

hub = newv;
Cylinder(hub) = {0, 0, -0.15, 0, 0, 0.3, 0.45, 2*Pi};
b0 = newv;
Box(b0) = {0.2, -0.2, -0.1, 1.3, 0.4, 0.2};
hole = newv;
Cylinder(hole) = {1.15, 0, -0.2, 0, 0, 0.4, 0.09, 2*Pi};
a0() = BooleanDifference{ Volume{b0}; Delete; }{ Volume{hole}; Delete; };
arms() = {a0()};
For k In {1 : 4}
  c() = Rotate {{0, 0, 1}, {0, 0, 0}, k*2*Pi/5} { Duplicata{ Volume{a0()}; } };
  arms() += c();
EndFor
v() = BooleanUnion{ Volume{hub}; Delete; }{ Volume{arms()}; Delete; };

// Size 0.7 h at y = -1.5 growing linearly to 1.05 h at y = +1.5.
Field[1] = MathEval;
Field[1].F = Sprintf("%g*(1 + 0.5*(y + 1.5)/3.0)", 0.7*h);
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
