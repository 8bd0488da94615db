// symmat scene: bracket_oblique
// The U-shaped bracket of bracket_graded.geo (without its mesh-size box), rotated by 30 degrees
// about the z axis and moved by (0.2, 0.1, 0): mirror symmetry about an oblique plane, normal
// (cos 30, sin 30, 0) through (0.2, 0.1, 0) (symmetry "reflection:0.2,0.1,0:0.8660254038,0.5,0").
// Meshed with a size that grows along x (0.65 h (1 + 0.6 (x + 1.3) / 2.6)), across the plane.
// Fixed: the base around the hole (a vertical cylinder of radius 0.32 on the hole's axis).
// Added in session 5 as a scene no option had been tuned on (BUILD_NOTES.md, "Scenes added
// untuned").
// Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> bracket_oblique.geo -o <out>.msh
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
Rotate {{0, 0, 1}, {0, 0, 0}, 30*Pi/180} { Volume{v()}; }
Translate {0.2, 0.1, 0} { Volume{v()}; }
// Graded mesh size (see above).
Field[1] = MathEval;
Field[1].F = Sprintf("%g*(1 + 0.6*(x + 1.3)/2.6)", 0.65*h);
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
