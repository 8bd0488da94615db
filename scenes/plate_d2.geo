// symmat scene: plate_d2
// A rectangular plate with a centre hole and a bolt hole near each corner: symmetric under the
// two mirrors x = 0 and y = 0 (and the half turn about z that they make), the dihedral group
// D2 "dihedral:0,0,0:0,0,1:2:0,1,0", the symmetry of most machined flat parts.
// Plate: 2.4 x 1.2 x 0.2, centered at the origin; centre hole radius 0.15; corner holes radius
// 0.1 at (+-0.9, +-0.35).
// Meshed with gmsh's 2D Delaunay on the faces (Mesh.Algorithm = 5; the other gmsh scenes use
// Frontal-Delaunay) and a size that grows with the distance from the off-centre point
// (0.7, 0.3): the four quarters get different meshes, none graded along a symmetry axis.
// Added in session 10 as a scene no option had been tuned on; its first results are in
// BUILD_NOTES.md ("Scenes added untuned").
// Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> plate_d2.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.09; EndIf

plate = newv;
Box(plate) = {-1.2, -0.6, -0.1, 2.4, 1.2, 0.2};
holes() = {};
c = newv;
Cylinder(c) = {0, 0, -0.2, 0, 0, 0.4, 0.15, 2*Pi};
holes() += c;
For i In {0 : 3}
  sx = (i % 2 == 0) ? 1 : -1;
  sy = (i < 2) ? 1 : -1;
  c = newv;
  Cylinder(c) = {0.9*sx, 0.35*sy, -0.2, 0, 0, 0.4, 0.1, 2*Pi};
  holes() += c;
EndFor
v() = BooleanDifference{ Volume{plate}; Delete; }{ Volume{holes()}; Delete; };

// Size 0.7 h at (0.7, 0.3) growing to about 1.4 h at the far corner (-1.2, -0.6).
Field[1] = MathEval;
Field[1].F = Sprintf("%g*(1 + 0.45*Sqrt((x - 0.7)^2 + (y - 0.3)^2))", 0.7*h);
Background Field = 1;

Mesh.MeshSizeMin = 0;
Mesh.MeshSizeMax = 2*h;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.Algorithm = 5;
Mesh.Algorithm3D = 1;
Mesh.ElementOrder = 1;
Mesh.MshFileVersion = 4.1;
Mesh.Binary = 0;
Mesh.SaveAll = 0;

Physical Volume("body", 1) = {v()};
