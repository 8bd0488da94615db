#!/usr/bin/env python3
"""Turns the raw outputs of scripts/run_benchmarks.sh into benchmarks/results/: CSV tables, the
log-log growth exponents, the speed-error answer, gnuplot PNGs and summary.md.

Usage: analyze.py --work /tmp/symmat_bench --out benchmarks/results --mode full|quick
Standard library only (no numpy); plots need gnuplot on PATH.
"""
import argparse
import csv
import json
import math
import os
import platform
import re
import statistics
import subprocess
import sys


def read_kv(path):
    out = {}
    if not os.path.exists(path):
        return out
    for line in open(path):
        if "=" in line and not line.startswith("target"):
            k, v = line.strip().split("=", 1)
            try:
                out[k] = float(v)
            except ValueError:
                out[k] = v
    return out


def read_time_v(path):
    out = {}
    if not os.path.exists(path):
        return out
    for line in open(path):
        line = line.strip()
        if line.startswith("Maximum resident set size"):
            out["peak_rss_mb"] = int(line.split(":")[1]) / 1024.0
        elif line.startswith("Elapsed (wall clock)"):
            t = line.split("):", 1)[1].strip() if "):" in line else line.rsplit(" ", 1)[1]
            parts = [float(p) for p in t.split(":")]
            sec = 0.0
            for p in parts:
                sec = sec * 60 + p
            out["wall_s"] = sec
        elif line.startswith("Exit status"):
            out["exit_status"] = int(line.split(":")[1])
    return out


def fit_loglog(xs, ys):
    """Least squares of log y = a + b log x; returns (a, b)."""
    pts = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if x > 0 and y > 0]
    if len(pts) < 2:
        return None
    n = len(pts)
    mx = sum(p[0] for p in pts) / n
    my = sum(p[1] for p in pts) / n
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    if sxx == 0:
        return None
    b = sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx
    return my - b * mx, b


def median(v):
    v = [x for x in v if x is not None]
    return statistics.median(v) if v else float("nan")


def geomean(v):
    v = [x for x in v if x and x > 0]
    return math.exp(sum(math.log(x) for x in v) / len(v)) if v else float("nan")


def write_csv(path, rows, fields):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore", lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: (("%.6g" % v) if isinstance(v, float) else v) for k, v in r.items()})


def load_metrics(loads, which):
    """Named and held-out random l2_rel from a report's loads (which: before/after/None)."""
    named, random_ = {}, []
    for name, entry in loads.items():
        m = entry[which] if which else entry
        if name.startswith("random:"):
            random_.append(m["l2_rel"])
        else:
            named[name] = m["l2_rel"]
    return named, random_


def read_benchmark_csv(path):
    rows = []
    if not os.path.exists(path):
        return rows
    lines = open(path).read().splitlines()
    start = next((i for i, l in enumerate(lines) if l.startswith("name,")), None)
    if start is None:
        return rows
    for r in csv.DictReader(lines[start:]):
        m = re.match(r'(BM_\w+)/([^_]+(?:_[^_]+)*)_(mean|median|stddev|cv)$', r["name"])
        if not m:
            continue
        rows.append({"kernel": m.group(1), "scene": m.group(2), "stat": m.group(3),
                     "real_time_ms": float(r["real_time"]), "cpu_time_ms": float(r["cpu_time"]), "tets": float(r.get("tets") or 0),
                     "free_dofs": float(r.get("free_dofs") or 0),
                     "extra": {k: r[k] for k in ("nnz_L", "forces", "rhs", "points", "kernel_dofs", "inside_fraction")
                               if r.get(k)}})
    return rows


def gnuplot(png, size, script):
    """Runs a gnuplot script that draws one PNG of the given size ("W,H")."""
    preamble = "set terminal pngcairo size %s\nset output '%s'\nset termoption noenhanced\n" % (size, png)
    try:
        subprocess.run(["gnuplot"], input=(preamble + script).encode(), check=True)
    except (OSError, subprocess.CalledProcessError) as e:
        print("gnuplot failed: %s" % e, file=sys.stderr)


def read_budget(rep):
    """The --time_limit runs of the budget step (empty if that step did not run)."""
    budget_runs = os.path.join(rep, "budget_runs.txt")
    budget = []
    if not os.path.exists(budget_runs):
        return budget
    for line in open(budget_runs):
        name, limit = line.split()
        path = os.path.join(rep, "%s.budget%s.opt.json" % (name, limit))
        if not os.path.exists(path):
            print("no report for %s budget %s" % (name, limit), file=sys.stderr)
            continue
        r = json.load(open(path))
        named_b, rand_b = load_metrics(r["loads"], "before")
        named_a, rand_a = load_metrics(r["loads"], "after")
        ratios = [b / a for b, a in zip(rand_b, rand_a) if a > 0]
        budget.append({"scene": name, "tets": r["scene"]["tets"], "time_limit_s": float(limit),
                       "training_s": r["training_seconds"], "optimization_s": r["optimization_seconds"],
                       "iterations": r["iterations"], "median_reduction_random": median(ratios),
                       "worst_reduction_random": min(ratios),
                       "named": " ".join("%s %.2fx" % (k, named_b[k] / named_a[k]) for k in sorted(named_b)),
                       "solver_message": r["solver"]["message"]})
    return budget


# The families of the speed-error study: those with an exactly symmetric reference mesh (a
# mirrored half cuboid, a cross eighth reflected about three planes).
SPEED_ERROR_FAMILIES = ("cuboid", "cross")


def speed_error_section(fam, se, answers):
    """The summary's speed-error table of one family and its answers (appended to answers)."""
    md = ["\n## Speed against error (%s; asymmetry l2_rel on the boundary samples of Omega_1)\n" % fam]
    md.append("Static solve = one numeric factorization + one 1-RHS solve (bm_iteration_ratio --solve_only, "
              "median of 9); static loads: the scene's named loads (geometric mean) and random:1001..1020 "
              "(median). 1 s dynamics = wall time of `symmat_simulate --model=linear --duration=1 "
              "--scenario=impulse` (implicit Euler, h = 0.01, one factorization, 100 steps; mesh reading and "
              "setup included), and its run l2_rel = sqrt(sum_t A(u_t) / sum_t |u_t|^2) over the run. "
              "Error (cuboid only) = `symmat_eval --reference_mesh` against the mirrored mesh of 426k tets "
              "(meshes with h at least twice the reference's): the volume-weighted nodal error of the random "
              "loads' displacements, and the floor of the measurement (the l2_rel of the reference answer "
              "interpolated at the mesh's nodes), medians over the random loads.\n")
    md.append("| kind | scene | tets | static solve s | 1 s dynamics s | median l2_rel random | geomean l2_rel named | dynamics run l2_rel | error vs reference | floor of l2_rel |")
    md.append("|---|---|---|---|---|---|---|---|---|---|")
    for r in se:
        md.append("| %s | %s | %d | %.4f | %.2f | %.3e | %.3e | %.3e | %s | %s |" % (
            r["kind"], r["scene"], r["tets"], r["static_solve_s"], r["dynamic_1s_s"], r["median_l2_rel_random"],
            r["geomean_l2_rel_named"], r["dynamic_run_l2_rel"],
            "" if math.isnan(r["median_relative_error_random"]) else "%.1f%%" % (100 * r["median_relative_error_random"]),
            "" if math.isnan(r["median_l2_rel_floor_random"]) else "%.2e" % r["median_l2_rel_floor_random"]))
    refined = [r for r in se if r["kind"].startswith("refined")]
    md.append("")
    fit_static = fit_loglog([r["tets"] for r in refined], [r["static_solve_s"] for r in refined])
    dyn_refined = [r for r in refined if not math.isnan(r["dynamic_1s_s"])]
    fit_dynamic = fit_loglog([r["tets"] for r in dyn_refined], [r["dynamic_1s_s"] for r in dyn_refined]) if len(dyn_refined) >= 2 else None
    for metric, label, time_key, fit_t in (
            ("median_l2_rel_random", "held-out random loads", "static_solve_s", fit_static),
            ("geomean_l2_rel_named", "named loads", "static_solve_s", fit_static),
            ("dynamic_run_l2_rel", "1 s dynamic run", "dynamic_1s_s", fit_dynamic)):
        rows = [r for r in refined if not math.isnan(r[metric])]
        fit_e = fit_loglog([r["tets"] for r in rows], [r[metric] for r in rows]) if len(rows) >= 2 else None
        if not fit_e or not fit_t:
            continue
        kind = "dynamic run time" if time_key == "dynamic_1s_s" else "static solve time"
        md.append("- Refinement, %s: l2_rel ~ tets^%.3f (%s ~ tets^%.2f), fitted on %d..%d tets." % (
            label, fit_e[1], kind, fit_t[1], min(r["tets"] for r in rows), max(r["tets"] for r in rows)))
        for o in [r for r in se if r["kind"] == "optimized"]:
            target = o[metric]
            if math.isnan(target):
                continue
            if fit_e[1] >= 0:
                md.append("  - refinement does not reduce this asymmetry at all in the measured range")
                continue
            need = math.exp((math.log(target) - fit_e[0]) / fit_e[1])
            solve_need = math.exp(fit_t[0] + fit_t[1] * math.log(need))
            # Both ends from the fit: a single solve-time sample on a loaded machine is noisy.
            solve_coarse_fit = math.exp(fit_t[0] + fit_t[1] * math.log(o["tets"]))
            maxt = max(r["tets"] for r in refined)
            answers.append({"family": fam, "metric": metric, "optimized_scene": o["scene"],
                            "optimized_tets": o["tets"], "optimized_l2_rel": target,
                            "refined_tets_needed": need, "element_ratio": need / o["tets"],
                            "solve_s_optimized": o[time_key], "solve_s_optimized_fit": solve_coarse_fit,
                            "solve_s_needed": solve_need, "solve_time_ratio": solve_need / solve_coarse_fit,
                            "extrapolated": "yes" if need > maxt else "no"})
            md.append("  - to match the optimized %s (%d tets, l2_rel %.3e), plain refinement needs about %.3g tets = "
                      "**%.3gx the elements** and **%.3gx the %s** (fitted: %.3g s vs %.3g s; "
                      "measured on the coarse mesh %.3g s)%s." % (
                          o["scene"], o["tets"], target, need, need / o["tets"], solve_need / solve_coarse_fit, kind,
                          solve_need, solve_coarse_fit, o[time_key],
                          ", extrapolated beyond the largest mesh measured (%d tets)" % maxt if need > maxt else ""))
    return md


def plot_speed_error(fam, se, dat, out):
    """speed_error_FAM.png (static) and speed_error_dynamic_FAM.png from one family's rows."""
    os.makedirs(dat, exist_ok=True)
    kinds = [("refined (s = 1)", "refined"), ("optimized", "optimized"), ("mirrored (exactly symmetric)", "mirrored")]
    for kind, short in kinds:
        with open(os.path.join(dat, "se_%s_%s.dat" % (fam, short)), "w") as f:
            for r in sorted((r for r in se if r["kind"] == kind), key=lambda r: r["tets"]):
                # A mirrored mesh's asymmetry is round-off (~1e-14): draw it at the bottom of the axis.
                f.write("%d %g %g %g %g %g\n" % (r["tets"], r["static_solve_s"], max(r["median_l2_rel_random"], 1.2e-3),
                                                 max(r["geomean_l2_rel_named"], 1.2e-3), r["dynamic_1s_s"],
                                                 max(r["dynamic_run_l2_rel"], 1.2e-3)))
    d = os.path.join(dat, "se_%s" % fam)
    gnuplot(os.path.join(out, "speed_error_%s.png" % fam), "1000,650", """set logscale xy
set yrange [1e-3:0.3]
set grid
set key right top
set format y '%%.0e'
set xlabel 'static solve time: factorization + 1 solve (s)'
set ylabel 'asymmetry l2_rel'
set title '%s: static asymmetry against solve cost (2 cores)'
plot '%s_refined.dat' u 2:3 w lp pt 7 t 'refined, median random held-out', \\
     '%s_refined.dat' u 2:4 w lp pt 5 t 'refined, named loads (geomean)', \\
     '%s_optimized.dat' u 2:3 w p pt 9 ps 2 t 'optimized, median random held-out', \\
     '%s_optimized.dat' u 2:4 w p pt 11 ps 2 t 'optimized, named loads', \\
     '%s_mirrored.dat' u 2:3 w p pt 13 ps 2 t 'exactly symmetric mesh (l2_rel ~1e-14, drawn at the bottom)'
""" % (fam, d, d, d, d, d))
    gnuplot(os.path.join(out, "speed_error_dynamic_%s.png" % fam), "1000,650", """set logscale xy
set yrange [1e-3:1]
set grid
set key right top
set format y '%%.0e'
set xlabel 'wall time of a 1 s linear implicit-Euler run, symmat_simulate (s)'
set ylabel 'run l2_rel of the motion'
set title '%s: asymmetry of a 1 s dynamic run (impulse, free vibration) against its cost (2 cores)'
plot '%s_refined.dat' u 5:6 w lp pt 7 t 'refined (s = 1)', \\
     '%s_optimized.dat' u 5:6 w p pt 9 ps 2 t 'optimized coarse mesh', \\
     '%s_mirrored.dat' u 5:6 w p pt 13 ps 2 t 'exactly symmetric mesh (drawn at the bottom)'
""" % (fam, d, d, d))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--work", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--mode", default="full")
    args = ap.parse_args()
    rep = os.path.join(args.work, "reports")
    out = args.out
    md = []

    # ---- Table 1 ----------------------------------------------------------------------------
    table = []
    for line in open(os.path.join(rep, "table1_runs.txt")):
        family, name, max_iters = line.split()
        opt_path = os.path.join(rep, name + ".opt.json")
        if not os.path.exists(opt_path):
            print("no report for %s" % name, file=sys.stderr)
            continue
        r = json.load(open(opt_path))
        t = read_time_v(os.path.join(rep, name + ".time.txt"))
        s = read_kv(os.path.join(rep, name + ".solve.txt"))
        named_b, rand_b = load_metrics(r["loads"], "before")
        named_a, rand_a = load_metrics(r["loads"], "after")
        it = r["iterations"]
        row = {"family": family, "scene": name, "nodes": r["scene"]["nodes"], "tets": r["scene"]["tets"],
               "rows_S": r["scene"]["rows_S_volume"], "kernel_dofs": r["scene"]["free_dofs"],
               "nnz_L": r["solver"]["factor_nnz"], "forces": r["training"]["num_forces"],
               "compressed_forces": r["training"].get("compressed_forces", r["training"]["num_forces"]),
               "training_s": r["training_seconds"], "optimization_s": r["optimization_seconds"],
               "iterations": it, "max_iterations": int(max_iters), "evaluations": r["evaluations"],
               "capped": "yes" if it >= int(max_iters) else "no",
               "s_per_iteration": r["optimization_seconds"] / max(it, 1),
               # optimization_seconds also holds Initialize() (analysis, factorization, solve) and the
               # Gauss-Newton preconditioner, about two evaluations' worth: amortized over only a few
               # iterations they inflate s/iter, so also estimate the cost of one evaluation.
               "s_per_eval_est": r["optimization_seconds"] / (r["evaluations"] + 2),
               "total_s": r["training_seconds"] + r["optimization_seconds"],
               "wall_s": t.get("wall_s", float("nan")), "peak_rss_mb": t.get("peak_rss_mb", float("nan")),
               "factorization_s": s.get("factorization_seconds", float("nan")),
               "solve1_s": s.get("solve1_seconds", float("nan")),
               "solve40_s": s.get("solve40_seconds", float("nan")),
               "median_l2_rel_random_before": median(rand_b), "median_l2_rel_random_after": median(rand_a),
               "reduction_random": median(rand_b) / median(rand_a) if rand_a else float("nan"),
               "solver_message": r["solver"]["message"]}
        for k, v in named_b.items():
            row["l2_rel_%s_before" % k] = v
            row["l2_rel_%s_after" % k] = named_a[k]
        table.append(row)
    table.sort(key=lambda r: (r["family"], r["tets"]))
    fields = ["family", "scene", "nodes", "tets", "rows_S", "kernel_dofs", "nnz_L", "forces", "compressed_forces", "training_s",
              "optimization_s", "iterations", "max_iterations", "capped", "evaluations", "s_per_iteration", "s_per_eval_est",
              "total_s", "wall_s", "peak_rss_mb", "factorization_s", "solve1_s", "solve40_s",
              "median_l2_rel_random_before", "median_l2_rel_random_after", "reduction_random", "solver_message"]
    write_csv(os.path.join(out, "table1.csv"), table, fields)

    md.append("## Table 1 (symmat_optimize, default options: 40 modes, 30 bump and 20 smooth probe "
              "loads compressed to the directions that carry F(1), L-BFGS-B, Gauss-Newton "
              "preconditioner, end-pull guards switched on where a pull got worse, the safeguard on "
              "120 validation loads)\n")
    md.append("Only meshes up to 4k tets ran to convergence (cap 500, or 50 in quick mode); bigger ones "
              "ran with the small iteration cap in the `(cap)` column (20; fewer for the largest meshes): "
              "their optimization time is for those iterations, not to convergence (a run that switched "
              "the guards on counts the iterations of both its runs, up to twice the cap); compare `s/iter` (optimization time / "
              "iterations, so it includes the one-time Initialize() and preconditioner). `kernel` is "
              "TrainingForces::num_dofs (with the default density force model, every free dof). "
              "`total` = training + optimization as reported; `wall` and `RSS` are the whole process "
              "(mesh reading, setup, evaluations before and after) from `/usr/bin/time -v`.\n")
    md.append("`s/eval` = optimization time / (evaluations + 2): Initialize() and the preconditioner cost about "
              "two evaluations, which inflate `s/iter` when only a few iterations ran.\n")
    md.append("| scene | vertices | tets | rows S | kernel | nnz(L) | forces (compressed) | training s | optimization s | iterations (cap) | evaluations | s/iter | s/eval | total s | wall s | peak RSS MB |")
    md.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in table:
        md.append("| %s | %d | %d | %d | %d | %.2gM | %d (%d) | %.2f | %.2f | %d (%d) | %d | %.3f | %.3f | %.1f | %.1f | %.0f |" % (
            r["scene"], r["nodes"], r["tets"], r["rows_S"], r["kernel_dofs"], r["nnz_L"] / 1e6, r["forces"],
            r["compressed_forces"], r["training_s"],
            r["optimization_s"], r["iterations"], r["max_iterations"], r["evaluations"], r["s_per_iteration"],
            r["s_per_eval_est"], r["total_s"],
            r["wall_s"], r["peak_rss_mb"]))

    # ---- Growth exponents -------------------------------------------------------------------
    exps = []
    md.append("\n## Growth exponents (least squares of log time on log tets, all sizes of a series)\n")
    md.append("| family | sizes | training | time per iteration | time per evaluation | factorization | wall (mixed caps) | peak RSS |")
    md.append("|---|---|---|---|---|---|---|---|")
    for family in sorted({r["family"] for r in table}):
        rows = [r for r in table if r["family"] == family]
        tets = [r["tets"] for r in rows]
        e = {"family": family, "sizes": len(rows), "tets_min": min(tets), "tets_max": max(tets)}
        for q in ("training_s", "s_per_iteration", "s_per_eval_est", "factorization_s", "wall_s", "peak_rss_mb"):
            f = fit_loglog(tets, [r[q] for r in rows])
            e["exponent_" + q] = f[1] if f else float("nan")
        exps.append(e)
        md.append("| %s | %d (%d..%d tets) | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |" % (
            family, len(rows), min(tets), max(tets), e["exponent_training_s"], e["exponent_s_per_iteration"],
            e["exponent_s_per_eval_est"],
            e["exponent_factorization_s"], e["exponent_wall_s"], e["exponent_peak_rss_mb"]))
    write_csv(os.path.join(out, "exponents.csv"), exps,
              ["family", "sizes", "tets_min", "tets_max", "exponent_training_s", "exponent_s_per_iteration", "exponent_s_per_eval_est",
               "exponent_factorization_s", "exponent_wall_s", "exponent_peak_rss_mb"])

    # ---- Targets -------------------------------------------------------------------------------
    budget = read_budget(rep)
    md.append("\n## Targets (measured, not asserted)\n")
    def nearest(family, tets):
        rows = [r for r in table if r["family"] == family]
        return min(rows, key=lambda r: abs(math.log(r["tets"] / tets))) if rows else None
    # Iterations to the paper's termination (tolerance or 500) at about 12k tets, per family: from
    # the budget step's unlimited run; without it, the iteration limit.
    family_of = {r["scene"]: r["family"] for r in table}
    unlimited = {family_of.get(b["scene"]): b for b in budget if b["time_limit_s"] == 0}
    for fam in ("cuboid", "cross", "fan"):
        b = unlimited.get(fam)
        if b:
            ten = [x for x in budget if x["scene"] == b["scene"] and x["time_limit_s"] == 10]
            md.append("- About 12k tets (%s, %d tets), run to the paper's termination: training %.2f s (target <= 2 s: "
                      "%s), optimization %.1f s in %d iterations (%s; target <= 10 s: %s)%s." % (
                          b["scene"], b["tets"], b["training_s"], "met" if b["training_s"] <= 2 else "NOT met",
                          b["optimization_s"], b["iterations"], b["solver_message"],
                          "met" if b["optimization_s"] <= 10 else "NOT met",
                          "; with `--time_limit=10`: %d iterations, held-out median reduction %.2fx against %.2fx "
                          "unlimited" % (ten[0]["iterations"], ten[0]["median_reduction_random"],
                                         b["median_reduction_random"]) if ten else ""))
    for fam in ("cuboid", "cross", "fan"):
        r100 = nearest(fam, 100000)
        if r100 and r100["tets"] > 50000:
            iters = unlimited[fam]["iterations"] if fam in unlimited else 500
            # about one evaluation per iteration once the line search settles
            est = r100["wall_s"] - r100["optimization_s"] + r100["s_per_eval_est"] * (iters + 2)
            md.append("- About 100k tets (%s, %d tets): %d capped iterations took wall %.1f s, peak RSS %.0f MB "
                      "(target 4 GB: %s). End to end with %d iterations (what the 12k-tet run of the family "
                      "needed) extrapolates to %.0f s (target <= 180 s: %s)." % (
                          r100["scene"], r100["tets"], r100["iterations"], r100["wall_s"], r100["peak_rss_mb"],
                          "met" if r100["peak_rss_mb"] <= 4096 else "NOT met", iters, est,
                          "met" if est <= 180 else "NOT met"))

    # ---- Iteration ratio ------------------------------------------------------------------------
    ratio_rows = []
    rr = os.path.join(rep, "ratio_runs.txt")
    for name in (open(rr).read().split() if os.path.exists(rr) else []):
        k = read_kv(os.path.join(rep, name + ".ratio.txt"))
        if k:
            k["scene"] = name
            ratio_rows.append(k)
    rfields = ["scene", "tets", "free_dofs", "forces", "nnz_L", "factorization_seconds", "floor_seconds",
               "evaluate_value_seconds", "evaluate_gradient_seconds", "preconditioner_seconds", "lbfgs_iterations",
               "lbfgs_evaluations", "iteration_seconds", "ratio_evaluate_to_floor", "ratio_iteration_to_floor",
               "peak_rss_mb"]
    write_csv(os.path.join(out, "iteration_ratio.csv"), ratio_rows, rfields)
    md.append("\n## One iteration against factorization + one 40-RHS solve (bm_iteration_ratio, one process)\n")
    md.append("| scene | tets | N forces | factorization s | floor (fact + 40-RHS solve) s | evaluate value s | evaluate + gradient s | L-BFGS iteration s (evals/iters) | evaluate / floor | iteration / floor |")
    md.append("|---|---|---|---|---|---|---|---|---|---|")
    for k in ratio_rows:
        md.append("| %s | %d | %d | %.4f | %.4f | %.4f | %.4f | %.4f (%d/%d) | %.2f | %.2f |" % (
            k["scene"], k["tets"], k["forces"], k["factorization_seconds"], k["floor_seconds"],
            k["evaluate_value_seconds"], k["evaluate_gradient_seconds"], k["iteration_seconds"],
            k["lbfgs_evaluations"], k["lbfgs_iterations"], k["ratio_evaluate_to_floor"], k["ratio_iteration_to_floor"]))

    # ---- Micro-benchmarks -------------------------------------------------------------------------
    micro = read_benchmark_csv(os.path.join(out, "bm_fem.csv")) + read_benchmark_csv(os.path.join(out, "bm_energy.csv"))
    med = [m for m in micro if m["stat"] == "median"]
    scenes = []
    for m in med:
        if m["scene"] not in scenes:
            scenes.append(m["scene"])
    kernels = []
    for m in med:
        if m["kernel"] not in kernels:
            kernels.append(m["kernel"])
    by = {(m["kernel"], m["scene"]): m for m in med}
    krows = []
    for sc in scenes:
        row = {"scene": sc}
        for kn in kernels:
            if (kn, sc) in by:
                row["tets"] = int(by[(kn, sc)]["tets"])
                row[kn + "_ms"] = by[(kn, sc)]["real_time_ms"]
                if kn == "BM_Locate":  # serial: its CPU time is what a loaded machine does not inflate
                    row["BM_Locate_cpu_ms"] = by[(kn, sc)]["cpu_time_ms"]
                    row["locate_us_per_point_cpu"] = by[(kn, sc)]["cpu_time_ms"] * 1e3 / 10000
        v, g, s70 = row.get("BM_EnergyValue_ms"), row.get("BM_EnergyValueAndGradient_ms"), row.get("BM_BlockSolve70_ms")
        if v and g and s70:
            row["gather_estimate_ms"] = g - v - s70
        if g and row.get("BM_Gather_ms"):
            row["gather_share_of_gradient_eval"] = row["BM_Gather_ms"] / g
        krows.append(row)
    kfields = ["scene", "tets"] + [k + "_ms" for k in kernels] + ["BM_Locate_cpu_ms", "locate_us_per_point_cpu", "gather_estimate_ms", "gather_share_of_gradient_eval"]
    write_csv(os.path.join(out, "kernels.csv"), krows, kfields)
    md.append("\n## Kernels (Google Benchmark medians of wall time, ms; Locate is per batch of 10,000 random points of the bounding box enlarged by 10%, serial, so its CPU time is also given)\n")
    md.append("gather_estimate = EnergyValueAndGradient - EnergyValue - BlockSolve70 (the adjoint solve): "
              "the O(N |E|) gather plus S^T W S U; BM_Gather times the gather loop alone, and "
              "gather_share_of_gradient_eval = BM_Gather / EnergyValueAndGradient.\n")
    md.append("| " + " | ".join(kfields) + " |")
    md.append("|" + "---|" * len(kfields))
    for r in krows:
        md.append("| " + " | ".join(("%.3g" % r[f]) if isinstance(r.get(f), float) else str(r.get(f, "")) for f in kfields) + " |")

    # ---- Speed-error study ------------------------------------------------------------------------
    def dynamic(tag):
        """wall_seconds and run_l2_rel of a 1 s symmat_simulate run of step 5b (NaN if absent)."""
        k = read_kv(os.path.join(rep, tag + ".txt"))
        def number(key):
            return k[key] if isinstance(k.get(key), float) else float("nan")
        return number("wall_seconds"), number("run_l2_rel")
    def accuracy(tag):
        """Medians over the random loads of step 5a's relative_error and l2_rel_floor (NaN if absent)."""
        path = os.path.join(rep, tag + ".json")
        if not os.path.exists(path):
            return float("nan"), float("nan")
        loads = [v["reference"] for k, v in json.load(open(path))["loads"].items() if k.startswith("random:")]
        return median([r["relative_error"] for r in loads]), median([r["l2_rel_floor"] for r in loads])
    se = []
    def add_row(family, kind, scene, tets, static_s, dynamic_tag, median_random, named, accuracy_tag=""):
        dyn_s, dyn_l2 = dynamic(dynamic_tag)
        error, floor = accuracy(accuracy_tag)
        se.append({"family": family, "kind": kind, "scene": scene, "tets": tets, "static_solve_s": static_s,
                   "dynamic_1s_s": dyn_s, "dynamic_run_l2_rel": dyn_l2, "median_l2_rel_random": median_random,
                   "geomean_l2_rel_named": geomean(list(named.values())),
                   "median_relative_error_random": error, "median_l2_rel_floor_random": floor})
    for r in (r for r in table if r["family"] in SPEED_ERROR_FAMILIES):
        static_s = r["factorization_s"] + r["solve1_s"]
        named_b = {k[7:-7]: v for k, v in r.items() if k.startswith("l2_rel_") and k.endswith("_before")}
        add_row(r["family"], "refined (s = 1)", r["scene"], r["tets"], static_s, r["scene"] + ".dyn",
                r["median_l2_rel_random_before"], named_b, r["scene"] + ".accuracy")
        if r["max_iterations"] > 20:  # the coarse meshes, optimized to convergence (or to the cap of 500 / 50)
            named_a = {k[7:-6]: v for k, v in r.items() if k.startswith("l2_rel_") and k.endswith("_after")}
            add_row(r["family"], "optimized", r["scene"], r["tets"], static_s, r["scene"] + ".dynopt",
                    r["median_l2_rel_random_after"], named_a, r["scene"] + ".accuracy_opt")
    mr = os.path.join(rep, "mirror_runs.txt")
    for name in (open(mr).read().split() if os.path.exists(mr) else []):
        ev = json.load(open(os.path.join(rep, name + ".eval.json")))
        k = read_kv(os.path.join(rep, name + ".solve.txt"))
        named, rand = load_metrics(ev["loads"], None)
        add_row(name.split("_mirror")[0], "mirrored (exactly symmetric)", name, ev["scene"]["tets"],
                k["factorization_seconds"] + k["solve1_seconds"], name + ".dyn", median(rand), named)
    write_csv(os.path.join(out, "speed_error.csv"), se,
              ["family", "kind", "scene", "tets", "static_solve_s", "dynamic_1s_s", "median_l2_rel_random",
               "geomean_l2_rel_named", "dynamic_run_l2_rel", "median_relative_error_random",
               "median_l2_rel_floor_random"])
    answers = []
    for fam in SPEED_ERROR_FAMILIES:
        rows_f = [r for r in se if r["family"] == fam]
        if not rows_f:
            continue
        md.extend(speed_error_section(fam, rows_f, answers))
        plot_speed_error(fam, rows_f, os.path.join(args.work, "plot"), out)
    write_csv(os.path.join(out, "speed_error_answer.csv"), answers,
              ["family", "metric", "optimized_scene", "optimized_tets", "optimized_l2_rel", "refined_tets_needed",
               "element_ratio", "solve_s_optimized", "solve_s_optimized_fit", "solve_s_needed", "solve_time_ratio", "extrapolated"])

    # ---- Plots ----------------------------------------------------------------------------------
    dat = os.path.join(args.work, "plot")
    os.makedirs(dat, exist_ok=True)
    fams = sorted({r["family"] for r in table})
    for fam in fams:
        with open(os.path.join(dat, "table1_%s.dat" % fam), "w") as f:
            for r in sorted((r for r in table if r["family"] == fam), key=lambda r: r["tets"]):
                f.write("%d %g %g %g %g %g %g\n" % (r["tets"], r["training_s"], r["s_per_iteration"], r["factorization_s"],
                                                    r["wall_s"], r["peak_rss_mb"], r["s_per_eval_est"]))
    plots = ",\\\n  ".join(
        "'%s/table1_%s.dat' u 1:%d w lp t '%s %s'" % (dat, fam, col, fam, lab)
        for fam in fams for col, lab in ((2, "training"), (3, "per iteration"), (7, "per evaluation (est.)")))
    gnuplot(os.path.join(out, "table1_scaling.png"), "900,600", """set logscale xy
set grid
set key left top
set xlabel 'tets'
set ylabel 'seconds'
set title 'symmat_optimize scaling (2 cores): training and time per L-BFGS-B iteration'
plot %s
""" % plots)
    plots = ",\\\n  ".join("'%s/table1_%s.dat' u 1:6 w lp t '%s'" % (dat, fam, fam) for fam in fams)
    gnuplot(os.path.join(out, "table1_memory.png"), "900,600", """set logscale xy
set grid
set key left top
set xlabel 'tets'
set ylabel 'peak RSS (MB)'
set title 'symmat_optimize peak resident memory (/usr/bin/time -v)'
plot %s
""" % plots)

    # ---- Held-out asymmetry against a time budget ------------------------------------------
    if budget:
        write_csv(os.path.join(out, "budget.csv"), budget,
                  ["scene", "tets", "time_limit_s", "training_s", "optimization_s", "iterations",
                   "median_reduction_random", "worst_reduction_random", "named", "solver_message"])
        md.append("\n## Held-out asymmetry against the optimization time budget (about 12k tets)\n")
        md.append("`symmat_optimize --time_limit=T` (0: no limit, i.e. 500 iterations or the tolerance). "
                  "Reduction = before / after of l2_rel on the 20 held-out random loads (median, worst) and on "
                  "the named loads. The paper's own reductions at a similar size (METHOD.md section 9): cuboid "
                  "4.5x (down) and 11x (outward), cross 58x (down) and 4.7x (spin), in 83 s on 4 cores.\n")
        md.append("| scene | tets | limit s | training s | optimization s | iterations | median reduction | worst | named |")
        md.append("|---|---|---|---|---|---|---|---|---|")
        for b in budget:
            md.append("| %s | %d | %s | %.2f | %.1f | %d | %.2fx | %.2fx | %s |" % (
                b["scene"], b["tets"], "%g" % b["time_limit_s"] if b["time_limit_s"] > 0 else "none",
                b["training_s"], b["optimization_s"], b["iterations"], b["median_reduction_random"],
                b["worst_reduction_random"], b["named"]))
        dat_dir = os.path.join(args.work, "plot")
        plots = []
        for name in sorted({b["scene"] for b in budget}):
            with open(os.path.join(dat_dir, "budget_%s.dat" % name), "w") as f:
                for b in sorted((b for b in budget if b["scene"] == name), key=lambda b: b["optimization_s"]):
                    f.write("%g %g %g\n" % (b["optimization_s"], b["median_reduction_random"], b["worst_reduction_random"]))
            plots.append("'%s/budget_%s.dat' u 1:2 w lp pt 7 t '%s median'" % (dat_dir, name, name))
            plots.append("'%s/budget_%s.dat' u 1:3 w lp dt 2 t '%s worst'" % (dat_dir, name, name))
        gnuplot(os.path.join(out, "budget.png"), "900,600", """set logscale x
set grid
set key left top
set xlabel 'optimization time (s)'
set ylabel 'held-out l2_rel reduction (before / after)'
set title 'about 12k tets, 2 cores: held-out asymmetry reduction against the time budget'
plot %s
""" % (",\\\n  ".join(plots)))

    header = ["# Benchmark summary (%s mode)\n" % args.mode,
              "Machine: %s, %s, %d cores; written by benchmarks/scripts/analyze.py from the run of "
              "scripts/run_benchmarks.sh%s. Times are medians or single runs on a machine shared with other "
              "work: read ratios measured side by side, not absolute values.\n" % (
                  platform.node(), platform.processor() or platform.machine(), os.cpu_count(),
                  " --quick" if args.mode == "quick" else "")]
    open(os.path.join(out, "summary.md"), "w").write("\n".join(header + md) + "\n")
    print("\n".join(header + md))


if __name__ == "__main__":
    main()
