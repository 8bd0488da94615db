// symmat scene: wheel3_graded
// A rim joined to a hub by three spokes, 3-fold rotation symmetry about the z axis (symmetry
// "cyclic:0,0,0:0,0,1:3"), meshed with a size that grows along y: elements are about 1.4x
// larger at y = +1 than at y = -1, so the three spokes and the three arcs of the rim between
// them get different meshes. Unlike the stars, the parts form a closed loop (the rim), so a
// load on one spoke reaches the others through it as well as through the hub.
// Rim: annulus of radii 0.85 and 1.0, 0.2 thick; hub: cylinder radius 0.25; spokes: boxes
// 0.12 wide from the axis to the rim. Centered at z = 0.
// Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> wheel3_graded.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.09; EndIf

outer = newv;
Cylinder(outer) = {0, 0, -0.1, 0, 0, 0.2, 1.0, 2*Pi};
inner = newv;
Cylinder(inner) = {0, 0, -0.1, 0, 0, 0.2, 0.85, 2*Pi};
rim() = BooleanDifference{ Volume{outer}; Delete; }{ Volume{inner}; Delete; };
hub = newv;
Cylinder(hub) = {0, 0, -0.1, 0, 0, 0.2, 0.25, 2*Pi};
s0 = newv;
Box(s0) = {0.0, -0.06, -0.1, 0.9, 0.12, 0.2};
spokes() = {s0};
For k In {1 : 2}
  c() = Rotate {{0, 0, 1}, {0, 0, 0}, k*2*Pi/3} { Duplicata{ Volume{s0}; } };
  spokes() += c();
EndFor
v() = BooleanUnion{ Volume{rim()}; Delete; }{ Volume{hub}; Volume{spokes()}; Delete; };

// Size 0.8 h at y = -1 growing linearly to 1.1 h at y = +1.
Field[1] = MathEval;
Field[1].F = Sprintf("%g*(0.8 + 0.15*(y + 1))", h);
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
