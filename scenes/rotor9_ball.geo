// symmat scene: rotor9_ball
// A rotor with nine flat blades on a hub, 9-fold rotation about z (symmetry
// "cyclic:0,0,0:0,0,1:9"), fixed on a core of radius 0.15 around the axis. The mesh is refined
// locally, not graded: a ball of radius 0.35 around the tip of the blade on +x gets elements of
// half the size (gmsh Ball field), so one blade of nine is meshed finer.
// Added in session 12 as a scene no option had been tuned on (BUILD_NOTES.md, "Scenes added
// untuned"). Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> rotor9_ball.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.06; EndIf

hub = newv; Cylinder(hub) = {0, 0, -0.08, 0, 0, 0.16, 0.3, 2*Pi};
blades() = {};
For k In {0 : 8}
  b = newv; Box(b) = {0.2, -0.07, -0.03, 0.8, 0.14, 0.06};
  Rotate {{0, 0, 1}, {0, 0, 0}, 2*Pi*k/9} { Volume{b}; }
  blades() += b;
EndFor
v() = BooleanUnion{ Volume{hub}; Delete; }{ Volume{blades()}; Delete; };

Field[1] = Ball;
Field[1].Radius = 0.35;
Field[1].Thickness = 0.15;
Field[1].VIn = 0.5*h;
Field[1].VOut = h;
Field[1].XCenter = 0.9;
Field[1].YCenter = 0;
Field[1].ZCenter = 0;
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
