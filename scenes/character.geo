// symmat scene: character
// A figure in a T-pose: torso, neck, head, two arms with hands, two legs with feet; mirror
// symmetric about x = 0 (symmetry "reflection:0,0,0:1,0,0"), fixed on the soles of the feet
// (z <= -0.96). Arms reach to x = +-1.19 at height z = 0.7; the feet stand at z = -1.
// The mesh size grows with x and z, h (1 + 0.25 x) (1 + 0.15 z), so the two halves get different
// meshes.
// Added in session 11 as a scene no option had been tuned on; its first results are in
// BUILD_NOTES.md ("Scenes added untuned").
// Unstructured linear tetrahedra, the mesh itself is NOT symmetric.
// Regenerate: gmsh -3 -nt 1 -setnumber h <h> character.geo -o <out>.msh
//             (see scripts/generate_scenes.sh for the committed h)
SetFactory("OpenCASCADE");
If(!Exists(h)) h = 0.07; EndIf

parts() = {};
torso = newv; Box(torso) = {-0.3, -0.15, 0, 0.6, 0.3, 0.8}; parts() += torso;
neck = newv; Cylinder(neck) = {0, 0, 0.75, 0, 0, 0.15, 0.08, 2*Pi}; parts() += neck;
head = newv; Sphere(head) = {0, 0, 1.05, 0.18}; parts() += head;
For side In {-1 : 1 : 2}
  arm = newv; Cylinder(arm) = {0.25*side, 0, 0.7, 0.8*side, 0, 0, 0.1, 2*Pi}; parts() += arm;
  hand = newv; Sphere(hand) = {1.07*side, 0, 0.7, 0.12}; parts() += hand;
  leg = newv; Cylinder(leg) = {0.15*side, 0, 0.05, 0, 0, -1.0, 0.11, 2*Pi}; parts() += leg;
  foot = newv; Box(foot) = {0.15*side - 0.1, -0.12, -1.0, 0.2, 0.32, 0.1}; parts() += foot;
EndFor
v() = BooleanUnion{ Volume{parts(0)}; Delete; }{ Volume{parts({1 : #parts() - 1})}; Delete; };

Field[1] = MathEval;
Field[1].F = Sprintf("%g*(1 + 0.25*x)*(1 + 0.15*z)", h);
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
