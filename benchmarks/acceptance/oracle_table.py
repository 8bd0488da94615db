#!/usr/bin/env python3
"""Prints the bound of scripts/oracle_bound.sh beside the default's held-out median.

usage: oracle_table.py ORACLE_DIR DEFAULT_DIR SCENE...
ORACLE_DIR holds symmat_optimize reports trained on the very loads they measure; DEFAULT_DIR the
reports of scripts/acceptance_table.sh (a scene without one gets "-"). Both medians are over the
same loads: the scene's named loads and random:1001..1020.
"""
import os
import sys

from reports import held_out_loads, markdown_header, markdown_row, read_report, spread


def main():
    oracle_dir, default_dir, scenes = sys.argv[1], sys.argv[2], sys.argv[3:]
    print(markdown_header(["scene", "tets", "iters", "bound: median", "worst", "loads worse",
                           "default: median", "default / bound"]))
    for scene in scenes:
        r = read_report(oracle_dir, scene)
        median, worst, worse = spread([v["l2_rel_reduction"] for v in r["loads"].values()])
        cells = [scene, r["scene"]["tets"], r["iterations"], "%.1fx" % median, "%.2fx" % worst,
                 "%d of %d" % (worse, len(r["loads"]))]
        if os.path.exists(os.path.join(default_dir, scene + ".json")):
            held = held_out_loads(read_report(default_dir, scene))
            default_median = spread([v["l2_rel_reduction"] for v in held.values()])[0]
            cells += ["%.1fx" % default_median, "%.2f" % (default_median / median)]
        else:
            cells += ["-", "-"]
        print(markdown_row(cells))


if __name__ == "__main__":
    main()
