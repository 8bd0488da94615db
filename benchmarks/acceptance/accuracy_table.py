"""The table of scripts/accuracy_study.sh: per scene and --weight_reg, the held-out asymmetry
reduction (symmat_optimize's report) beside the error against the finer reference mesh
(symmat_eval --reference_mesh), for the unscaled mesh (s = 1) and the optimized material.

usage: accuracy_table.py OUT_DIR "W1 W2 ..." SCENE..."""
import math
import statistics
import sys

from reports import held_out_loads, markdown_header, markdown_row, read_report, spread


def reference_medians(report, loads):
    """Medians over `loads` of relative_error, relative_error_scaled, best_scale, l2_rel_floor."""
    entries = [report["loads"][name]["reference"] for name in loads]
    return [statistics.median(e[key] for e in entries)
            for key in ("relative_error", "relative_error_scaled", "best_scale", "l2_rel_floor")]


def error_with_factor(reference, c):
    """|u / c - r| / |r| from a load's relative_error e and best_scale b: with beta = |u|^2/|r|^2
    and alpha = <u, r>/|r|^2 (volume-weighted), e^2 = beta - 2 alpha + 1 and b = alpha / beta."""
    e, b = reference["relative_error"], reference["best_scale"]
    beta = (1 - e * e) / (2 * b - 1)
    k = 1 / c
    return math.sqrt(max(0.0, k * k * beta - 2 * k * b * beta + 1))


def main(folder, weights, scenes):
    print(markdown_header(["scene", "weight_reg", "held-out median reduction", "worst",
                           "median compliance ratio", "median error vs reference",
                           "with E x that ratio",
                           "after the best factor on E", "that factor",
                           "median l2_rel", "floor of the measurement"]))
    for scene in scenes:
        first = read_report(folder, f"{scene}_w{weights[0]}")
        loads = sorted(held_out_loads(first))
        unscaled = read_report(folder, f"{scene}_unscaled_ref")
        error, scaled, factor, floor = reference_medians(unscaled, loads)
        # The floor means what it says only when the reference answers are symmetric themselves.
        symmetric = max(unscaled["loads"][n]["reference"]["reference_l2_rel"] for n in loads) < 1e-8
        floor_text = f"{floor:.2e}" if symmetric else "(reference not symmetric)"
        before = statistics.median(unscaled["loads"][n]["l2_rel"] for n in loads)
        print(markdown_row([scene, "s = 1", "", "", "1", f"{100 * error:.1f}%", "",
                            f"{100 * scaled:.1f}%", f"{factor:.3f}", f"{before:.2e}",
                            floor_text]))
        for w in weights:
            report = read_report(folder, f"{scene}_w{w}")
            held = held_out_loads(report)
            median, worst, _ = spread([v["l2_rel_reduction"] for v in held.values()])
            compliance = statistics.median(v["compliance_ratio"] for v in held.values())
            optimized = read_report(folder, f"{scene}_w{w}_ref")
            error, scaled, factor, floor = reference_medians(optimized, loads)
            restored = statistics.median(
                error_with_factor(optimized["loads"][n]["reference"], compliance) for n in loads)
            after = statistics.median(optimized["loads"][n]["l2_rel"] for n in loads)
            print(markdown_row([scene, w, f"{median:.1f}x", f"{worst:.2f}x", f"{compliance:.3f}",
                                f"{100 * error:.1f}%", f"{100 * restored:.1f}%",
                                f"{100 * scaled:.1f}%", f"{factor:.3f}", f"{after:.2e}", ""]))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2].split(), sys.argv[3:])
