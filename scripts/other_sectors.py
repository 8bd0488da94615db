#!/usr/bin/env python3
"""Held-out reductions of one optimized material measured on every sector of the mesh.

usage: scripts/other_sectors.py OUT_DIR SCENE... [-- extra symmat_optimize flags]

The reported l2_rel samples the boundary nodes of one fundamental domain Omega_1. To see what
another choice of Omega_1 gives, the script optimizes the scene once (defaults), then moves the
mesh by each symmetry of the part (x -> -x for a mirror x = 0; the rotations by 2 pi k / n about
z for C_n), so that Omega_1, which stays put, covers another piece of the mesh, and evaluates
the same material there with symmat_eval (the named loads and random:1001..1020). Only scenes
whose group has the plane x = 0 or the z axis through the origin, and gmsh 4.1 ASCII meshes.
Prints, per scene and sector, the median and worst reduction and the named loads' reductions.
"""
import json
import math
import os
import re
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "build", "bin")


def move_msh(source, target, motion):
    """Writes the gmsh 4.1 ASCII mesh `source` with every node position x replaced by motion(x)."""
    lines = open(source).read().split("\n")
    out, i = [], 0
    while i < len(lines):
        out.append(lines[i])
        if lines[i] == "$Nodes":
            i += 1
            out.append(lines[i])
            num_blocks = int(lines[i].split()[0])
            i += 1
            for _ in range(num_blocks):
                out.append(lines[i])
                count = int(lines[i].split()[3])
                i += 1
                out.extend(lines[i:i + count])  # node tags
                i += count
                for _ in range(count):
                    x = tuple(map(float, lines[i].split()))
                    out.append("%.17g %.17g %.17g" % motion(x))
                    i += 1
            continue
        i += 1
    with open(target, "w") as f:
        f.write("\n".join(out))


def sector_motions(symmetry):
    if symmetry == "reflection:0,0,0:1,0,0":
        return {"mirrored": lambda x: (-x[0], x[1], x[2])}
    match = re.fullmatch(r"cyclic:0,0,0:0,0,1:(\d+)", symmetry)
    if not match:
        sys.exit("other_sectors.py: only the mirror x = 0 and C_n about the z axis, not " + symmetry)
    n = int(match.group(1))

    def rotation(a):
        c, s = math.cos(a), math.sin(a)
        return lambda x: (c * x[0] - s * x[1], s * x[0] + c * x[1], x[2])
    return {"rotated %d/%d" % (k, n): rotation(2 * math.pi * k / n) for k in range(1, n)}


def evaluate(scene_json, loads, report, material=None):
    """l2_rel of each load, from symmat_eval's report."""
    cmd = [os.path.join(BIN, "symmat_eval"), "--scene=" + scene_json, "--load=" + loads, "--report=" + report]
    if material:
        cmd.append("--material=" + material)
    subprocess.run(cmd, capture_output=True, text=True, check=True)
    with open(report) as f:
        return {name: entry["l2_rel"] for name, entry in json.load(f)["loads"].items()}


def main():
    args = sys.argv[1:]
    extra = args[args.index("--") + 1:] if "--" in args else []
    args = args[:args.index("--")] if "--" in args else args
    if len(args) < 2:
        sys.exit(__doc__)
    out, scenes = os.path.abspath(args[0]), args[1:]
    os.makedirs(out, exist_ok=True)
    print("| scene | sector | median reduction | worst | named loads |")
    print("|---|---|---|---|---|")
    for name in scenes:
        scene_path = os.path.join(ROOT, "scenes", name + ".json")
        scene = json.load(open(scene_path))
        loads = ",".join(scene["loads"] + ["random:%d" % k for k in range(1001, 1021)])
        material = os.path.join(out, name + "_material.vtu")
        subprocess.run([os.path.join(BIN, "symmat_optimize"), "--scene=" + scene_path, "--progress=false",
                        "--num_held_out=0", "--output=" + material] + extra, check=True, capture_output=True)
        sectors = {"Omega_1 (as shipped)": None}
        sectors.update(sector_motions(scene["symmetry"]))
        for sector, motion in sectors.items():
            moved = dict(scene)
            if motion is not None:
                moved["mesh"] = os.path.join(out, "%s_%s.msh" % (name, sector.replace(" ", "_").replace("/", "of")))
                move_msh(os.path.join(ROOT, "scenes", scene["mesh"]), moved["mesh"], motion)
            else:
                moved["mesh"] = os.path.join(ROOT, "scenes", scene["mesh"])
            moved_json = os.path.join(out, name + "_moved.json")
            with open(moved_json, "w") as f:
                json.dump(moved, f)
            report = os.path.join(out, name + "_moved_report.json")
            before = evaluate(moved_json, loads, report)
            after = evaluate(moved_json, loads, report, material)
            reduction = {k: before[k] / after[k] for k in before}
            named = " ".join("%s %.2fx" % (k, reduction[k]) for k in scene["loads"])
            print("| %s | %s | %.2fx | %.2fx | %s |" % (name, sector, statistics.median(reduction.values()),
                                                    min(reduction.values()), named), flush=True)


if __name__ == "__main__":
    main()
