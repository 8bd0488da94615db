#!/usr/bin/env python3
"""Prints the mass-step table of the README from symmat_optimize --optimize_mass --report files.

usage: summarize_mass.py REPORT_DIR SCENE...
For each scene: the rest-state acceleration l2_rel ratio (stiffness-optimized material without
r / with r) on every load training did not use (the named loads and random:1001..1020): median
and worst, the named loads, and what must not change: max |a| (relative change of the largest |a| over all loads, and the
largest such change of one load), the free-node
mass (relative change) and the five lowest eigenfrequencies (largest relative change).
"""
import json
import os
import statistics
import sys


def main():
    folder, scenes = sys.argv[1], sys.argv[2:]
    print("| scene | tets | nodes | mass s | median ratio | worst | named loads | max abs(a) change | per load | free mass change | eigenfrequency change |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    all_ratios = []
    for scene in scenes:
        with open(os.path.join(folder, scene + ".json")) as f:
            r = json.load(f)
        m = r["mass"]
        ratios = [v["ratio"] for v in m["loads"].values()]
        all_ratios += ratios
        named = " ".join("%s %.2fx" % (k, v["ratio"]) for k, v in m["loads"].items() if not k.startswith("random"))
        s = m["summary"]
        print("| %s | %d | %d | %.1f | %.2fx | %.2fx | %s | %.2g | %.2g | %.1e | %.2g |" % (
            scene, r["scene"]["tets"], r["scene"]["nodes"], m["seconds"], statistics.median(ratios), min(ratios),
            named, s["max_acceleration_change"], s["max_per_load_acceleration_change"], s["free_mass_change"], s["max_eigenfrequency_change"]))
    print()
    print("all scenes: median ratio %.2fx, worst %.2fx, %d of %d loads below 0.95x" % (
        statistics.median(all_ratios), min(all_ratios), sum(1 for x in all_ratios if x < 0.95), len(all_ratios)))


if __name__ == "__main__":
    main()
