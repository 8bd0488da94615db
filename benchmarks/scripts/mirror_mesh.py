#!/usr/bin/env python3
"""Reflect a half tet mesh about the plane x = 0 into an exactly mirror-symmetric whole mesh.

Reads a gmsh MSH 4.1 ASCII file of linear tetrahedra lying in x >= 0 (e.g. the half cuboid of
benchmarks/scenes/cuboid_half.geo), reflects every node x -> -x, merges the nodes on the plane
(|x| <= tol * bounding-box diagonal, snapped to x = 0 exactly), flips the orientation of the
reflected tets, and writes a Medit .mesh (ASCII) that symmat reads.

Usage: mirror_mesh.py HALF.msh OUT.mesh [--tol 1e-9]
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


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    tol = 1e-9
    if "--tol" in argv:
        tol = float(argv[argv.index("--tol") + 1])
    nodes, tets = read_msh41(argv[1])
    used = sorted({n for t in tets for n in t})
    xs = [nodes[n] for n in used]
    lo = [min(p[c] for p in xs) for c in range(3)]
    hi = [max(p[c] for p in xs) for c in range(3)]
    diag = sum((hi[c] - lo[c]) ** 2 for c in range(3)) ** 0.5
    if lo[0] < -tol * diag:
        sys.exit("%s: the half mesh must lie in x >= 0 (min x = %g)" % (argv[1], lo[0]))
    index = {}
    V = []
    for n in used:
        x, y, z = nodes[n]
        if abs(x) <= tol * diag:
            x = 0.0
        index[n] = len(V)
        V.append((x, y, z))
    mirror = {}
    for n in used:
        k = index[n]
        x, y, z = V[k]
        if x == 0.0:
            mirror[n] = k
        else:
            mirror[n] = len(V)
            V.append((-x, y, z))
    T = [[index[n] for n in t] for t in tets]
    # Reflection reverses orientation: swap the last two nodes of each image tet.
    T += [[mirror[t[0]], mirror[t[1]], mirror[t[3]], mirror[t[2]]] for t in tets]
    with open(argv[2], "w") as f:
        f.write("MeshVersionFormatted 2\nDimension 3\nVertices\n%d\n" % len(V))
        for x, y, z in V:
            f.write("%.17g %.17g %.17g 0\n" % (x, y, z))
        f.write("Tetrahedra\n%d\n" % len(T))
        for t in T:
            f.write("%d %d %d %d 1\n" % tuple(k + 1 for k in t))
        f.write("End\n")
    plane = sum(1 for n in used if V[index[n]][0] == 0.0)
    print("%s: %d nodes (%d on the plane), %d tets" % (argv[2], len(V), plane, len(T)))


if __name__ == "__main__":
    main(sys.argv)
