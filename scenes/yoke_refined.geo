// symmat scene: yoke_refined
// A yoke: a handle along -y, a crossbar and two prongs along +y; mirror symmetric about x = 0
// (symmetry "reflection:0,0,0:1,0,0"), fixed at the end of the handle (y <= -0.95). The mesh is
// refined locally around the tip of the prong on +x (gmsh Distance and Threshold fields: 0.4 h
// within 0.15 of the tip's centre, h beyond 0.6), so one prong of two is meshed finer.
// Added in session 12 as a scene no option had been tuned on (BUILD_NOTES.md, "Scenes added
// untuned"). Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> yoke_refined.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.07; EndIf

handle = newv; Box(handle) = {-0.12, -1.0, -0.1, 0.24, 0.85, 0.2};
bar = newv; Box(bar) = {-0.7, -0.2, -0.1, 1.4, 0.25, 0.2};
left = newv; Box(left) = {-0.7, 0.0, -0.1, 0.22, 1.0, 0.2};
right = newv; Box(right) = {0.48, 0.0, -0.1, 0.22, 1.0, 0.2};
v() = BooleanUnion{ Volume{handle}; Delete; }{ Volume{bar, left, right}; Delete; };

tip = newp; Point(tip) = {0.59, 0.95, 0};
Field[1] = Distance;
Field[1].PointsList = {tip};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = 0.4*h;
Field[2].SizeMax = h;
Field[2].DistMin = 0.15;
Field[2].DistMax = 0.6;
Background Field = 2;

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
