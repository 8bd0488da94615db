#!/usr/bin/env python3
"""Prints the ablation table from scripts/ablation.sh reports: per configuration and scene, the
median l2_rel reduction over the held-out loads and the worst one.

usage: ablation_table.py REPORT_DIR SCENE...
"""
import glob
import json
import os
import statistics
import sys


def main():
    folder, scenes = sys.argv[1], sys.argv[2:]
    configs = sorted({os.path.basename(p).split("__")[0] for p in glob.glob(os.path.join(folder, "*__*.json"))})
    print("| configuration | " + " | ".join(scenes) + " | loads worse |")
    print("|---" * (len(scenes) + 2) + "|")
    for c in configs:
        cells, worse = [], 0
        for s in scenes:
            path = os.path.join(folder, "%s__%s.json" % (c, s))
            if not os.path.exists(path):
                cells.append("n/a")
                continue
            with open(path) as f:
                loads = json.load(f)["loads"]
            ratios = [v["l2_rel_reduction"] for v in loads.values() if v["held_out"]]
            worse += sum(1 for r in ratios if r < 1)
            cells.append("%.1fx (worst %.2fx)" % (statistics.median(ratios), min(ratios)))
        print("| %s | %s | %d |" % (c, " | ".join(cells), worse))


if __name__ == "__main__":
    main()
