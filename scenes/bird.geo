// symmat scene: bird
// Bird-like body with two wings, mirror symmetry about the plane x = 0
// (symmetry "reflection:0,0,0:1,0,0").
// Body: ellipsoid, semi-axes 0.5 (x), 1.2 (y), 0.45 (z), centered at the origin.
// Head: sphere radius 0.3 at (0, 1.2, 0.25).
// Wings: thin tapered slabs, thickness 0.12 (z in [-0.01, 0.11]), root chord
// 0.8 (starting inside the body at |x| = 0.3), tip chord 0.35 at |x| = 2.2,
// slightly swept back. The left wing is the mirror image of the right one.
// Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> bird.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.15; EndIf

body = newv;
Sphere(body) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {0.5, 1.2, 0.45}} { Volume{body}; }

head = newv;
Sphere(head) = {0, 1.2, 0.25, 0.3};

// right wing: tapered, slightly swept-back slab (planform in the xy plane,
// root chord 0.8 at x = 0.3 inside the body, tip chord 0.35 at x = 2.2),
// extruded over z in [-0.01, 0.11] (thickness 0.12)
p1 = newp; Point(p1) = {0.3, -0.4, -0.01};
p2 = newp; Point(p2) = {2.2, -0.25, -0.01};
p3 = newp; Point(p3) = {2.2, 0.1, -0.01};
p4 = newp; Point(p4) = {0.3, 0.4, -0.01};
l1 = newl; Line(l1) = {p1, p2};
l2 = newl; Line(l2) = {p2, p3};
l3 = newl; Line(l3) = {p3, p4};
l4 = newl; Line(l4) = {p4, p1};
cl = newll; Curve Loop(cl) = {l1, l2, l3, l4};
ws = news; Plane Surface(ws) = {cl};
ex() = Extrude {0, 0, 0.12} { Surface{ws}; };
wr = ex(1);
wl() = Symmetry {1, 0, 0, 0} { Duplicata{ Volume{wr}; } };

v() = BooleanUnion{ Volume{body}; Delete; }{ Volume{head, wr, wl()}; Delete; };
// Mild non-invariant size modulation (+-jitter, default 10%) so that also the
// boundary (surface) meshes of symmetric faces differ; jitter = 0 disables it.
If(!Exists(jitter)) jitter = 0.1; EndIf
Field[1] = MathEval;
Field[1].F = Sprintf("%g*(1 + %g*sin(2.7*x + 1.9*y + 1.3*z + 0.4))", h, jitter);
Background Field = 1;

Mesh.MeshSizeMin = 0;
Mesh.MeshSizeMax = (1 + jitter)*h;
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
