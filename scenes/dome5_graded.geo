// symmat scene: dome5_graded
// A thin dome: a hemispherical shell (outer radius 1, 0.1 thick) with five round windows at
// mid-height, 5-fold rotation symmetry about the z axis (symmetry "cyclic:0,0,0:0,0,1:5"),
// standing on its rim (fixed within 0.04 of z = 0). Unlike the other parts it is a curved
// shell, one to two elements thick, carried around its whole circumference. Meshed with a
// size that grows along x + y, which ignores the symmetry: each window and each fifth of the
// shell gets a different mesh.
// Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> dome5_graded.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.08; EndIf

outer = newv;
Sphere(outer) = {0, 0, 0, 1.0};
inner = newv;
Sphere(inner) = {0, 0, 0, 0.9};
shell() = BooleanDifference{ Volume{outer}; Delete; }{ Volume{inner}; Delete; };
// Keep the upper half.
below = newv;
Box(below) = {-2, -2, -2, 4, 4, 2};
shell() = BooleanDifference{ Volume{shell()}; Delete; }{ Volume{below}; Delete; };
// Five windows of radius 0.22 whose axes point from the centre at 35 degrees elevation.
windows() = {};
For k In {0 : 4}
  a = k*2*Pi/5;
  w = newv;
  Cylinder(w) = {0, 0, 0, 1.2*Cos(a)*Cos(35*Pi/180), 1.2*Sin(a)*Cos(35*Pi/180),
                 1.2*Sin(35*Pi/180), 0.22, 2*Pi};
  windows() += {w};
EndFor
v() = BooleanDifference{ Volume{shell()}; Delete; }{ Volume{windows()}; Delete; };

// Size 0.8 h at x + y = -1.5 growing linearly to 1.4 h at x + y = 1.5.
Field[1] = MathEval;
Field[1].F = Sprintf("%g*(1.1 + 0.2*(x + y))", h);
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
