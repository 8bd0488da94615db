#!/usr/bin/env python3
"""Prints the held-out table of the README from symmat_optimize --report files.

usage: summarize.py REPORT_DIR SCENE...
For each scene: tets, training and optimization seconds, iterations, the median over all
held-out loads (named and random) of l2_rel before / after, the median and the worst reduction,
and the reduction of each named load. "all domains": the same reductions measured on every
boundary node of the mesh (l2_rel_all), which do not depend on where Omega_1 falls.
"""
import json
import os
import statistics
import sys


def main():
    folder, scenes = sys.argv[1], sys.argv[2:]
    print("| scene | tets | train s | opt s | iters | median l2_rel before | after | median reduction | worst "
          "| named loads | all domains: median | worst |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    all_ratios, all_domain_ratios = [], []
    for scene in scenes:
        with open(os.path.join(folder, scene + ".json")) as f:
            r = json.load(f)
        loads = r["loads"]
        held = {k: v for k, v in loads.items() if v["held_out"]}
        before = [v["before"]["l2_rel"] for v in held.values()]
        after = [v["after"]["l2_rel"] for v in held.values()]
        ratios = [v["l2_rel_reduction"] for v in held.values()]
        all_ratios += ratios
        domain_ratios = [v["l2_rel_all_reduction"] for v in held.values()]
        all_domain_ratios += domain_ratios
        named = " ".join("%s %.1fx" % (k, v["l2_rel_reduction"]) for k, v in held.items()
                         if not k.startswith("random"))
        print("| %s | %d | %.2f | %.2f | %d | %.2e | %.2e | %.1fx | %.2fx | %s | %.1fx | %.2fx |" % (
            scene, r["scene"]["tets"], r["training_seconds"], r["optimization_seconds"],
            r["iterations"], statistics.median(before), statistics.median(after),
            statistics.median(ratios), min(ratios), named, statistics.median(domain_ratios),
            min(domain_ratios)))
    print()
    print("all scenes: median reduction %.1fx, worst %.2fx, %d of %d loads worse than before" % (
        statistics.median(all_ratios), min(all_ratios), sum(1 for x in all_ratios if x < 1),
        len(all_ratios)))
    print("on every boundary node (all domains): median reduction %.1fx, worst %.2fx, %d of %d loads "
          "worse than before" % (
              statistics.median(all_domain_ratios), min(all_domain_ratios),
              sum(1 for x in all_domain_ratios if x < 1), len(all_domain_ratios)))


if __name__ == "__main__":
    main()
