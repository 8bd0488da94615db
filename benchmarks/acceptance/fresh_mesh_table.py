"""The table of scripts/fresh_mesh_check.sh: per case, the optimizer's own held-out median (named
loads and random:1001..1020, from its report) and, on the fresh loads evaluated by symmat_eval
before and after (NAME.before.json, NAME.after.json), the median and worst l2_rel reduction and
how many loads got worse.
  fresh_mesh_table.py FOLDER NAME..."""
import sys

from reports import held_out_loads, markdown_header, markdown_row, read_report, spread


def fresh_reductions(folder, name):
    """{load: l2_rel before / l2_rel after} over the loads of NAME.before.json."""
    before = read_report(folder, name + ".before")["loads"]
    after = read_report(folder, name + ".after")["loads"]
    return {k: before[k]["l2_rel"] / after[k]["l2_rel"] for k in before}


def main(folder, names):
    print(markdown_header(["case", "tets", "held-out median (report)", "fresh loads",
                           "fresh median", "fresh worst", "fresh worse"]))
    for name in names:
        report = read_report(folder, name)
        own = [v["l2_rel_reduction"] for v in held_out_loads(report).values()]
        fresh = fresh_reductions(folder, name)
        median, worst, worse = spread(list(fresh.values()))
        worst_load = min(fresh, key=fresh.get)
        print(markdown_row([name, report["scene"]["tets"], "%.1fx" % spread(own)[0], len(fresh),
                            "%.1fx" % median, "%.2fx (%s)" % (worst, worst_load), worse]))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
