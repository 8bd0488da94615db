// symmat scene: star24_graded
// A hub with 24 thin arms, 24-fold rotation symmetry about the z axis (symmetry
// "cyclic:0,0,0:0,0,1:24"), meshed with a size that varies around the axis,
// h (1 + 0.3 sin(theta + 0.5)) with theta = atan2(y, x): the arms are meshed from about 0.7 h
// to 1.3 h, each differently. Made in session 13 to check a rotation order far above 12, with
// sectors of 15 degrees, before any option was looked at (BUILD_NOTES "Scenes added untuned").
// star12_graded.geo with twice the arms, each 0.12 wide instead of 0.2.
// Hub: cylinder radius 0.5, height 0.3; arm: box 1.6 long (radial, from the axis), 0.12 wide,
// 0.2 thick. Centered at z = 0.
// Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> star24_graded.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.09; EndIf

hub = newv;
Cylinder(hub) = {0, 0, -0.15, 0, 0, 0.3, 0.5, 2*Pi};
b0 = newv;
Box(b0) = {0.0, -0.06, -0.1, 1.6, 0.12, 0.2};
arms() = {b0};
For k In {1 : 23}
  c() = Rotate {{0, 0, 1}, {0, 0, 0}, k*2*Pi/24} { Duplicata{ Volume{b0}; } };
  arms() += c();
EndFor
v() = BooleanUnion{ Volume{hub}; Delete; }{ Volume{arms()}; Delete; };

Field[1] = MathEval;
// sin(theta + 0.5) = (y cos 0.5 + x sin 0.5) / r (r kept off zero on the axis)
Field[1].F = Sprintf("%g*(1 + 0.3*(0.8776*y + 0.4794*x)/Sqrt(x*x + y*y + 1e-6))", h);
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
