#!/usr/bin/env python3
"""Reflect a piece of a tet mesh into an exactly symmetric whole mesh.

Reads a gmsh MSH 4.1 ASCII file of linear tetrahedra (e.g. the half cuboid of
benchmarks/scenes/cuboid_half.geo), reflects it about each plane of --planes in turn, keeping the
piece and adding its image: "x" maps x -> -x (the piece in x >= 0), "y" maps y -> -y (y >= 0),
"xy" swaps x and y (the piece in y <= x). Nodes on a plane (within tol * bounding-box diagonal)
are snapped onto it and shared by both sides; the reflected tets get their orientation flipped.
Writes a Medit .mesh (ASCII) that symmat reads.

"x" alone gives a mirror-symmetric mesh; "xy,x,y" on the eighth 0 <= y <= x of a part with the
symmetries of a square (benchmarks/scenes/cross_eighth.geo) gives a mesh invariant under all of
them, so under the 4-fold rotation about z too.

Usage: mirror_mesh.py PIECE.msh OUT.mesh [--planes x] [--tol 1e-9]
"""
import sys


def read_msh41(path):
    with open(path) as f:
        lines = f.read().split("\n")
    i = 0
    nodes = {}
    tets = []
    while i < len(lines):
        line = lines[i].strip()
        if line == "$MeshFormat":
            version = lines[i + 1].split()[0]
            if not version.startswith("4"):
                sys.exit("%s: need MSH 4.x ASCII, got version %s" % (path, version))
            if lines[i + 1].split()[1] != "0":
                sys.exit("%s: binary MSH is not supported" % path)
        elif line == "$Nodes":
            num_blocks = int(lines[i + 1].split()[0])
            i += 2
            for _ in range(num_blocks):
                dim, tag, parametric, count = map(int, lines[i].split())
                if parametric:
                    sys.exit("%s: parametric nodes are not supported" % path)
                tags = [int(lines[i + 1 + k]) for k in range(count)]
                for k in range(count):
                    x, y, z = map(float, lines[i + 1 + count + k].split()[:3])
                    nodes[tags[k]] = (x, y, z)
                i += 1 + 2 * count
            continue
        elif line == "$Elements":
            num_blocks = int(lines[i + 1].split()[0])
            i += 2
            for _ in range(num_blocks):
                dim, tag, etype, count = map(int, lines[i].split())
                for k in range(count):
                    fields = list(map(int, lines[i + 1 + k].split()))
                    if etype == 4:
                        tets.append(fields[1:5])
                i += 1 + count
            continue
        i += 1
    return nodes, tets


# plane -> (reflection, signed distance of a point from the plane, positive on the piece's side,
# the projection onto the plane)
PLANES = {
    "x": (lambda p: (-p[0], p[1], p[2]), lambda p: p[0], lambda p: (0.0, p[1], p[2])),
    "y": (lambda p: (p[0], -p[1], p[2]), lambda p: p[1], lambda p: (p[0], 0.0, p[2])),
    "xy": (lambda p: (p[1], p[0], p[2]), lambda p: (p[0] - p[1]) / 2 ** 0.5,
           lambda p: ((p[0] + p[1]) / 2, (p[0] + p[1]) / 2, p[2])),
}


def reflect(V, T, plane, tol, source):
    """The piece (V, T) and its image about `plane`, sharing the nodes on the plane."""
    image, distance, project = PLANES[plane]
    lo = [min(p[c] for p in V) for c in range(3)]
    hi = [max(p[c] for p in V) for c in range(3)]
    diag = sum((hi[c] - lo[c]) ** 2 for c in range(3)) ** 0.5
    if min(distance(p) for p in V) < -tol * diag:
        sys.exit("%s: the piece must lie on one side of the plane %s" % (source, plane))
    V = [project(p) if abs(distance(p)) <= tol * diag else p for p in V]
    mirror = []
    W = list(V)
    for p in V:
        if abs(distance(p)) <= tol * diag:
            mirror.append(len(mirror))
        else:
            mirror.append(len(W))
            W.append(image(p))
    # Reflection reverses orientation: swap the last two nodes of each image tet.
    return W, T + [[mirror[t[0]], mirror[t[1]], mirror[t[3]], mirror[t[2]]] for t in T]


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    tol = float(argv[argv.index("--tol") + 1]) if "--tol" in argv else 1e-9
    planes = argv[argv.index("--planes") + 1].split(",") if "--planes" in argv else ["x"]
    for plane in planes:
        if plane not in PLANES:
            sys.exit("--planes: unknown plane '%s' (x, y or xy)" % plane)
    nodes, tets = read_msh41(argv[1])
    used = sorted({n for t in tets for n in t})
    index = {n: k for k, n in enumerate(used)}
    V = [nodes[n] for n in used]
    T = [[index[n] for n in t] for t in tets]
    for plane in planes:
        V, T = reflect(V, T, plane, tol, argv[1])
    with open(argv[2], "w") as f:
        f.write("MeshVersionFormatted 2\nDimension 3\nVertices\n%d\n" % len(V))
        for x, y, z in V:
            f.write("%.17g %.17g %.17g 0\n" % (x, y, z))
        f.write("Tetrahedra\n%d\n" % len(T))
        for t in T:
            f.write("%d %d %d %d 1\n" % tuple(k + 1 for k in t))
        f.write("End\n")
    print("%s: %d nodes, %d tets (planes %s)" % (argv[2], len(V), len(T), ",".join(planes)))


if __name__ == "__main__":
    main(sys.argv)
