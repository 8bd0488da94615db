// symmat scene: tripod_graded
// A stool: a round seat on three splayed legs, 3-fold rotation symmetry about the z axis
// (symmetry "cyclic:0,0,0:0,0,1:3"), standing on its feet (fixed within 0.04 of z = 0). Unlike
// the flat stars and wheels, the part is three-dimensional: the legs lean outwards, so a load
// on the seat bends and twists them at once. Meshed with a size that grows along x + z, which
// ignores the symmetry: each leg and each third of the seat gets a different mesh.
// Seat: cylinder of radius 0.6, 0.1 thick, top at z = 1; legs: cylinders of radius 0.07 from
// radius 0.4 under the seat to radius 0.8 on the floor (z = 0).
// Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> tripod_graded.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.06; EndIf

seat = newv;
Cylinder(seat) = {0, 0, 0.9, 0, 0, 0.1, 0.6, 2*Pi};
l0 = newv;
Cylinder(l0) = {0.4, 0, 0.95, 0.4, 0, -0.95, 0.07, 2*Pi};
legs() = {l0};
For k In {1 : 2}
  c() = Rotate {{0, 0, 1}, {0, 0, 0}, k*2*Pi/3} { Duplicata{ Volume{l0}; } };
  legs() += c();
EndFor
v() = BooleanUnion{ Volume{seat}; Delete; }{ Volume{legs()}; Delete; };
// Cut the feet flat at z = 0.
floor = newv;
Box(floor) = {-2, -2, -1, 4, 4, 1};
v() = BooleanDifference{ Volume{v()}; Delete; }{ Volume{floor}; Delete; };

// Size 0.8 h at x + z = -1 growing linearly to 1.25 h at x + z = 2.
Field[1] = MathEval;
Field[1].F = Sprintf("%g*(0.8 + 0.15*(x + z + 1))", h);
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
