#!/usr/bin/env python3
"""Prints the load-family table of the README from scripts/load_families.sh reports: per scene
and family (band:, bump:, tip:, surface:, field:), the median and worst l2_rel reduction and how many loads got
worse.

usage: families_table.py REPORT_DIR SCENE...
"""
import sys

from reports import markdown_header, markdown_row, read_report, spread

FAMILIES = ["band", "bump", "tip", "surface", "field"]


def main():
    folder, scenes = sys.argv[1], sys.argv[2:]
    print(markdown_header(["scene"] + ["%s: median, worst, worse" % f for f in FAMILIES]))
    for scene in scenes:
        loads = read_report(folder, scene)["loads"]
        cells = []
        for family in FAMILIES:
            ratios = [v["l2_rel_reduction"] for k, v in loads.items() if k.split(":")[0] == family]
            median, worst, worse = spread(ratios)
            cells.append("%.1fx, %.2fx, %d of %d" % (median, worst, worse, len(ratios)))
        print(markdown_row([scene] + cells))


if __name__ == "__main__":
    main()
