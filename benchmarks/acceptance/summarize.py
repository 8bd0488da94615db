#!/usr/bin/env python3
"""Prints the held-out table of the README from symmat_optimize --report files.

usage: summarize.py REPORT_DIR SCENE...
For each scene: tets, training and optimization seconds, iterations, the median over all
held-out loads (named and random) of l2_rel before / after, the median and the worst reduction,
and the reduction of each named load. "all domains": the same reductions measured on every
boundary node of the mesh (l2_rel_all), which do not depend on where Omega_1 falls. "balanced":
the median reduction of the same loads with their resultants made symmetric (l2_rel_balanced,
symmat/symmetry/load_resultant.h) and how many of those got worse: a material that makes them
worse answers the lumping of the loads it was measured on, not only the mesh.
"""
import statistics
import sys

from reports import held_out_loads, markdown_header, markdown_row, read_report, spread


def main():
    folder, scenes = sys.argv[1], sys.argv[2:]
    print(markdown_header(["scene", "tets", "train s", "opt s", "iters", "median l2_rel before", "after",
                           "median reduction", "worst", "named loads", "all domains: median", "worst",
                           "balanced: median", "worse"]))
    ratios, domain_ratios, balanced_ratios = [], [], []
    for scene in scenes:
        r = read_report(folder, scene)
        held = held_out_loads(r)
        scene_ratios = [v["l2_rel_reduction"] for v in held.values()]
        scene_domain_ratios = [v["l2_rel_all_reduction"] for v in held.values()]
        scene_balanced = [v["l2_rel_balanced_before"] / v["l2_rel_balanced_after"] for v in held.values()]
        ratios += scene_ratios
        domain_ratios += scene_domain_ratios
        balanced_ratios += scene_balanced
        named = " ".join("%s %.1fx" % (k, v["l2_rel_reduction"]) for k, v in held.items()
                         if not k.startswith("random"))
        median, worst, _ = spread(scene_ratios)
        domain_median, domain_worst, _ = spread(scene_domain_ratios)
        balanced_median, _, balanced_worse = spread(scene_balanced)
        print(markdown_row([
            scene, r["scene"]["tets"], "%.2f" % r["training_seconds"], "%.2f" % r["optimization_seconds"],
            r["iterations"], "%.2e" % statistics.median(v["before"]["l2_rel"] for v in held.values()),
            "%.2e" % statistics.median(v["after"]["l2_rel"] for v in held.values()), "%.1fx" % median,
            "%.2fx" % worst, named, "%.1fx" % domain_median, "%.2fx" % domain_worst,
            "%.1fx" % balanced_median, balanced_worse]))
    print()
    for label, values in [("all scenes", ratios), ("on every boundary node (all domains)", domain_ratios),
                          ("with the resultants made symmetric (balanced)", balanced_ratios)]:
        median, worst, worse = spread(values)
        print("%s: median reduction %.1fx, worst %.2fx, %d of %d loads worse than before" % (
            label, median, worst, worse, len(values)))


if __name__ == "__main__":
    main()
