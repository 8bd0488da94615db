#!/usr/bin/env python3
"""Prints the ablation table from scripts/ablation.sh reports: per configuration and scene, the
median l2_rel reduction over the held-out loads and the worst one.

usage: ablation_table.py REPORT_DIR SCENE...
"""
import glob
import os
import sys

from reports import held_out_loads, markdown_header, markdown_row, read_report, spread


def main():
    folder, scenes = sys.argv[1], sys.argv[2:]
    configs = sorted({os.path.basename(p).split("__")[0] for p in glob.glob(os.path.join(folder, "*__*.json"))})
    print(markdown_header(["configuration"] + scenes + ["loads worse"]))
    for c in configs:
        cells, worse = [], 0
        for s in scenes:
            name = "%s__%s" % (c, s)
            if not os.path.exists(os.path.join(folder, name + ".json")):
                cells.append("n/a")
                continue
            median, worst, scene_worse = spread([v["l2_rel_reduction"] for v in held_out_loads(read_report(folder, name)).values()])
            worse += scene_worse
            cells.append("%.1fx (worst %.2fx)" % (median, worst))
        print(markdown_row([c] + cells + [worse]))


if __name__ == "__main__":
    main()
