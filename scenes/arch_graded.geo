// symmat scene: arch_graded
// A semicircular arch standing on its two feet, mirror symmetry across the plane x = 0 (symmetry
// "reflection:0,0,0:1,0,0"), fixed within 0.04 of z = 0. Like cuboid_bridge_5k it is held at
// both ends, but curved: a load at the crown both bends and compresses it. Meshed with a size that
// grows along x, across the mirror: the +x leg's elements are about 1.4x the -x leg's.
// Arch: half of an annulus of radii 0.8 and 1.0 about the y axis, 0.3 deep (y in [-0.15, 0.15]),
// z >= 0.
// Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> arch_graded.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.06; EndIf

outer = newv;
Cylinder(outer) = {0, -0.15, 0, 0, 0.3, 0, 1.0, 2*Pi};
inner = newv;
Cylinder(inner) = {0, -0.15, 0, 0, 0.3, 0, 0.8, 2*Pi};
ring() = BooleanDifference{ Volume{outer}; Delete; }{ Volume{inner}; Delete; };
below = newv;
Box(below) = {-2, -1, -2, 4, 2, 2};
v() = BooleanDifference{ Volume{ring()}; Delete; }{ Volume{below}; Delete; };

// Size 0.85 h at x = -1 growing linearly to 1.2 h at x = +1.
Field[1] = MathEval;
Field[1].F = Sprintf("%g*(0.85 + 0.175*(x + 1))", h);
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
