#!/usr/bin/env python3
"""Prints the mass-step table of the README from symmat_optimize --optimize_mass --report files.

usage: summarize_mass.py REPORT_DIR SCENE...
For each scene: the rest-state acceleration l2_rel ratio (stiffness-optimized material without
r / with r) on every load training did not use (the named loads and random:1001..1020): median
and worst, the named loads, and what must not change: max |a| (relative change of the largest
|a| over all loads, and the largest such change of one load), the free-node mass (relative
change) and the five lowest eigenfrequencies (largest relative change).
"""
import sys

from reports import markdown_header, markdown_row, read_report, spread


def main():
    folder, scenes = sys.argv[1], sys.argv[2:]
    print(markdown_header(["scene", "tets", "nodes", "mass s", "median ratio", "worst", "named loads",
                           "max abs(a) change", "per load", "free mass change", "eigenfrequency change"]))
    ratios = []
    for scene in scenes:
        r = read_report(folder, scene)
        m, s = r["mass"], r["mass"]["summary"]
        scene_ratios = [v["ratio"] for v in m["loads"].values()]
        ratios += scene_ratios
        named = " ".join("%s %.2fx" % (k, v["ratio"]) for k, v in m["loads"].items() if not k.startswith("random"))
        median, worst, _ = spread(scene_ratios)
        print(markdown_row([
            scene, r["scene"]["tets"], r["scene"]["nodes"], "%.1f" % m["seconds"], "%.2fx" % median,
            "%.2fx" % worst, named, "%.2g" % s["max_acceleration_change"],
            "%.2g" % s["max_per_load_acceleration_change"], "%.1e" % s["free_mass_change"],
            "%.2g" % s["max_eigenfrequency_change"]]))
    print()
    median, worst, below = spread(ratios, below=0.95)
    print("all scenes: median ratio %.2fx, worst %.2fx, %d of %d loads below 0.95x" % (median, worst, below, len(ratios)))


if __name__ == "__main__":
    main()
