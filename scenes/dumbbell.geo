// symmat scene: dumbbell (volume meshed by TetGen, not by gmsh)
// A square bar (x in -1..1, cross-section 0.3 x 0.3) with a disc head (radius 0.45, thickness
// 0.25, axis x) at each end: mirror symmetry about the plane x = 0 (symmetry
// "reflection:0,0,0:1,0,0"). Fixed: the slab |x| <= 0.15 in the middle of the bar.
// gmsh meshes only the surface, with the jittered size field of the other scenes so that
// symmetric faces get different triangles; TetGen 1.5 (Debian package tetgen) fills the volume
// with a quality bound (-q1.4) and a largest volume (-a0.0012), adding Steiner points of its own
// inside and on the surface. Added in session 7 as a scene no option had been tuned on, and as
// the one mesh of another mesher (BUILD_NOTES.md, "Scenes added untuned").
// Regenerate: scripts/generate_scenes.sh (the TETGEN list)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.12; EndIf
bar = newv;
Box(bar) = {-1.0, -0.15, -0.15, 2.0, 0.3, 0.3};
d1 = newv;
Cylinder(d1) = {0.8, 0, 0, 0.25, 0, 0, 0.45, 2*Pi};
d2 = newv;
Cylinder(d2) = {-1.05, 0, 0, 0.25, 0, 0, 0.45, 2*Pi};
v() = BooleanUnion{ Volume{bar}; Delete; }{ Volume{d1, d2}; Delete; };
If(!Exists(jitter)) jitter = 0.1; EndIf
Field[1] = MathEval;
Field[1].F = Sprintf("%g*(1 + %g*sin(2.7*x + 1.9*y + 1.3*z + 0.4))", h, jitter);
Background Field = 1;
Mesh.MeshSizeMin = 0;
Mesh.MeshSizeMax = (1 + jitter)*h;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
