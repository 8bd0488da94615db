// symmat scene: flange6
// A pipe through a flange with six bolt holes, the pipe's axis along x: 6-fold rotation
// symmetry about the x axis (symmetry "cyclic:0,0,0:1,0,0:6"; every other cyclic scene turns
// about z or about a tilted axis), fixed on one end of the pipe, x <= -0.7.
// Pipe: outer radius 0.35, inner radius 0.25, from x = -0.8 to x = 0.8.
// Flange: radius 0.9, from x = -0.06 to x = 0.06, six holes of radius 0.08 at radius 0.7, the
// first at angle 15 degrees from e_y.
// The mesh size grows along z, h (1 + 0.35 z) (1 + 0.15 y), so the six sectors get different
// meshes.
// Added in session 10 as a scene no option had been tuned on; its first results are in
// BUILD_NOTES.md ("Scenes added untuned").
// Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> flange6.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.1; EndIf

outer = newv;
Cylinder(outer) = {-0.8, 0, 0, 1.6, 0, 0, 0.35, 2*Pi};
disc = newv;
Cylinder(disc) = {-0.06, 0, 0, 0.12, 0, 0, 0.9, 2*Pi};
body() = BooleanUnion{ Volume{outer}; Delete; }{ Volume{disc}; Delete; };
cuts() = {};
bore = newv;
Cylinder(bore) = {-1, 0, 0, 2, 0, 0, 0.25, 2*Pi};
cuts() += bore;
For k In {0 : 5}
  a = Pi/12 + k*Pi/3;
  c = newv;
  Cylinder(c) = {-0.2, 0.7*Cos(a), 0.7*Sin(a), 0.4, 0, 0, 0.08, 2*Pi};
  cuts() += c;
EndFor
v() = BooleanDifference{ Volume{body()}; Delete; }{ Volume{cuts()}; Delete; };

Field[1] = MathEval;
Field[1].F = Sprintf("%g*(1 + 0.35*z)*(1 + 0.15*y)", h);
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
