// symmat scene: star7_tilted
// A hub with seven arms, 7-fold rotation symmetry about a tilted axis that does not pass through
// the origin: the shape is built about the z axis, rotated by 40 degrees about the x axis and
// moved by (0.3, -0.2, 0.5), so its axis is (0, -sin 40, cos 40) through (0.3, -0.2, 0.5)
// (symmetry "cyclic:0.3,-0.2,0.5:0,-0.6427876097,0.7660444431:7"). Meshed with a size that grows
// along x + y (0.8 h (1 + 0.4 (x + y + 3) / 6)), so the seven arms get different meshes.
// Hub: cylinder radius 0.4, height 0.3; arms: boxes 1.5 long (radial), 0.3 wide, 0.15 thick.
// Added in session 5 as a scene no option had been tuned on (BUILD_NOTES.md, "Scenes added
// untuned"). gravity and down_ends (-z) are not symmetric under a tilted axis: the scene names
// spin and outward.
// Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> star7_tilted.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.1; EndIf
hub = newv;
Cylinder(hub) = {0, 0, -0.15, 0, 0, 0.3, 0.4, 2*Pi};
b0 = newv;
Box(b0) = {0.0, -0.15, -0.075, 1.5, 0.3, 0.15};
arms() = {b0};
For k In {1 : 6}
  c() = Rotate {{0, 0, 1}, {0, 0, 0}, k*2*Pi/7} { Duplicata{ Volume{b0}; } };
  arms() += c();
EndFor
v() = BooleanUnion{ Volume{hub}; Delete; }{ Volume{arms()}; Delete; };
Rotate {{1, 0, 0}, {0, 0, 0}, 40*Pi/180} { Volume{v()}; }
Translate {0.3, -0.2, 0.5} { Volume{v()}; }
// Graded mesh size (see above).
Field[1] = MathEval;
Field[1].F = Sprintf("%g*(1 + 0.4*(x + y + 3)/6)", 0.8*h);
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
