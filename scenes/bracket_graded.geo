// symmat scene: bracket_graded
// A U-shaped bracket with a hole in its base: mirror symmetry about the plane x = 0 (symmetry
// "reflection:0,0,0:1,0,0"), meshed finer on one side: elements are 0.6x the size inside the box
// x in [0.2, 1.3] (with a 0.3 transition), so the two flanges get different meshes.
// Base: box 2.4 (x) by 0.6 (y) by 0.15 (z), bottom at z = 0; flanges: boxes 0.15 by 0.6 by 0.8
// at both ends of the base; hole: cylinder of radius 0.15 through the base at the origin.
// Added in session 4 as a scene no option had been tuned on; its first results are in
// BUILD_NOTES.md ("Scenes added untuned").
// Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> bracket_graded.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.12; EndIf

base = newv;
Box(base) = {-1.2, -0.3, 0, 2.4, 0.6, 0.15};
f1 = newv;
Box(f1) = {-1.2, -0.3, 0, 0.15, 0.6, 0.8};
f2 = newv;
Box(f2) = {1.05, -0.3, 0, 0.15, 0.6, 0.8};
hole = newv;
Cylinder(hole) = {0, 0, -0.1, 0, 0, 0.4, 0.15, 2*Pi};
u() = BooleanUnion{ Volume{base}; Delete; }{ Volume{f1, f2}; Delete; };
v() = BooleanDifference{ Volume{u()}; Delete; }{ Volume{hole}; Delete; };

// Size 0.6 h inside x in [0.2, 1.3], h outside, with a transition of 0.3.
Field[1] = Box;
Field[1].VIn = 0.6*h;
Field[1].VOut = h;
Field[1].XMin = 0.2;
Field[1].XMax = 1.3;
Field[1].YMin = -1;
Field[1].YMax = 1;
Field[1].ZMin = -1;
Field[1].ZMax = 1;
Field[1].Thickness = 0.3;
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
