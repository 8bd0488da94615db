// symmat scene: fan_radial
// fan.geo (a hub with four pitched blades, C4 about z) meshed with a size that grows with the
// distance from the axis and with x: h (0.6 + 0.5 r + 0.15 x), r = sqrt(x^2 + y^2), so the blade
// on +x is meshed about 1.5x coarser at its tip than the blade on -x. Made in session 13 to check
// a radial grading before any option was looked at (BUILD_NOTES "Scenes added untuned").
// Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> fan_radial.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.15; EndIf
If(!Exists(pitch)) pitch = 20*Pi/180; EndIf
If(!Exists(offset)) offset = 0.08; EndIf
nblades = 4;

hub = newv;
Cylinder(hub) = {0, 0, -0.2, 0, 0, 0.4, 0.4, 2*Pi};

b0 = newv;
Box(b0) = {0.0, -0.3 + offset, -0.06, 2.0, 0.6, 0.12};
Rotate {{1, 0, 0}, {0, 0, 0}, pitch} { Volume{b0}; }
blades() = {b0};
For k In {1 : nblades - 1}
  c() = Rotate {{0, 0, 1}, {0, 0, 0}, k*Pi/2} { Duplicata{ Volume{b0}; } };
  blades() += c();
EndFor
v() = BooleanUnion{ Volume{hub}; Delete; }{ Volume{blades()}; Delete; };
// The size field: finer at the hub, coarser towards the tips and on +x (the header).
Field[1] = MathEval;
Field[1].F = Sprintf("%g*(0.6 + 0.5*Sqrt(x*x + y*y) + 0.15*x)", h);
Background Field = 1;

Mesh.MeshSizeMin = 0;
Mesh.MeshSizeMax = 2*h;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.Algorithm = 6;
Mesh.Algorithm3D = 1;
Mesh.ElementOrder = 1;
Mesh.Smoothing = 5;           // more smoothing passes + tet optimization
Mesh.OptimizeThreshold = 0.5; // of all tets with quality < 0.5
Mesh.MshFileVersion = 4.1;
Mesh.Binary = 0;
Mesh.SaveAll = 0;

Physical Volume("body", 1) = {v()};
