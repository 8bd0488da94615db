#!/usr/bin/env bash
# Reruns every benchmark of issue 6 and rewrites benchmarks/results/ (CSV, PNG, summary.md).
#
# Usage:
#   scripts/run_benchmarks.sh            # full: gmsh series ~1k..200k tets of cuboid, cross, fan
#   scripts/run_benchmarks.sh --quick    # a few minutes: committed scenes only, fewer iterations
# Options:
#   --no-build     use the binaries already in the build folder
#   --work DIR     generated meshes, reports, logs (default /tmp/symmat_bench; never committed)
#   --out DIR      results folder (default benchmarks/results)
# Environment: SYMMAT_BENCH_BUILD (default build-bench), GMSH (default gmsh), and to rerun a part:
#   BENCH_FAMILIES   series to run (default "cuboid cross fan")
#   BENCH_STEPS      steps to run (default "micro table1 mirror accuracy dynamic ratio budget analyze")
#   BENCH_APPEND=1   keep the Table 1 runs already in WORK (a scene run again replaces its row)
#   BENCH_ITER_BIG, BENCH_ITER_HUGE   iteration caps above 4k and above BENCH_HUGE tets (20, 10)
#   BENCH_HUGE       default 150000
#   BENCH_ONLY       extended regex: run Table 1 only on scene names that match
#
# Steps: 1 build (Release, tests off) -> 2 meshes (series, mirrored symmetric references) ->
# 3 micro-benchmarks (bm_fem, bm_energy) -> 4 Table 1 (symmat_optimize under /usr/bin/time -v;
# meshes above 4k tets are capped at
# --max_iterations=20, above 150k at 10) -> 5 static solve cost (bm_iteration_ratio
# --solve_only) and asymmetry of the mirrored meshes (symmat_eval) -> 6 iteration / floor ratio
# (bm_iteration_ratio); 5a the error of every cuboid mesh up to 50k tets, unscaled and optimized,
# against a mirrored mesh of 426k tets (symmat_eval --reference_mesh);
# 5b a measured 1-second linear dynamic run (symmat_simulate) per cuboid and cross mesh
# -> 7 held-out asymmetry against an optimization time budget at about 12k
# tets (--time_limit 5, 10, 20, 40 s and no limit) -> 8 benchmarks/scripts/analyze.py: CSVs, fits,
# gnuplot PNGs, summary.md.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD=${SYMMAT_BENCH_BUILD:-$ROOT/build-bench}
WORK=/tmp/symmat_bench
OUT=$ROOT/benchmarks/results
QUICK=0
BUILD_FIRST=1
while [[ $# -gt 0 ]]; do
  case "$1" in
    --quick) QUICK=1 ;;
    --no-build) BUILD_FIRST=0 ;;
    --work) WORK=$2; shift ;;
    --out) OUT=$2; shift ;;
    -h|--help) sed -n '2,19p' "$0"; exit 0 ;;
    *) echo "unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
done
PY=/usr/bin/python3
GMSH=${GMSH:-gmsh}
FAMILIES=${BENCH_FAMILIES:-cuboid cross fan}
STEPS=" ${BENCH_STEPS:-micro table1 mirror accuracy dynamic ratio budget analyze} "
step() { [[ $STEPS == *" $1 "* ]]; }
mkdir -p "$WORK/series" "$WORK/mirror" "$WORK/scenes" "$WORK/reports" "$OUT"
log() { echo "[$(date +%H:%M:%S)] $*" >&2; }

# 1. Build.
if [[ $BUILD_FIRST == 1 ]]; then
  log "building in $BUILD"
  cmake -S "$ROOT" -B "$BUILD" -DSYMMAT_BUILD_TESTS=OFF -DCMAKE_BUILD_TYPE=Release >"$WORK/cmake.log"
  cmake --build "$BUILD" -j2 >"$WORK/build.log"
fi
bin() { find "$BUILD" -type f -name "$1" -perm -u+x | head -1; }
OPT=$(bin symmat_optimize); EVAL=$(bin symmat_eval); SIM=$(bin symmat_simulate)
BM_FEM=$(bin bm_fem); BM_ENERGY=$(bin bm_energy); BM_RATIO=$(bin bm_iteration_ratio)
for b in "$OPT" "$EVAL" "$SIM" "$BM_FEM" "$BM_ENERGY" "$BM_RATIO"; do [[ -x $b ]] || { echo "missing binary in $BUILD" >&2; exit 1; }; done

# A scene file for a generated mesh: the committed scene's settings with another mesh.
make_scene() {  # TEMPLATE.json MESH NAME -> prints the new scene path
  local out="$WORK/scenes/$3.json"
  "$PY" - "$1" "$2" "$3" "$out" <<'PYEOF'
import json, os, sys
scene = json.load(open(sys.argv[1]))
scene["name"] = sys.argv[3]
scene["mesh"] = os.path.abspath(sys.argv[2])
json.dump(scene, open(sys.argv[4], "w"), indent=2)
PYEOF
  echo "$out"
}
num_tets() { "$PY" -c "import json,sys; print(json.load(open(sys.argv[1]))['scene']['tets'])" "$1"; }

# 2. Meshes.
SCENES_TXT="$WORK/scenes.txt"  # lines: family scene.json
: >"$SCENES_TXT"
if [[ $QUICK == 1 ]]; then
  for s in cuboid_1k cuboid_5k cuboid_12k cross_2k cross_6k fan_2k fan_6k; do
    echo "${s%%_*} $ROOT/scenes/$s.json" >>"$SCENES_TXT"
  done
  MIRROR_H="0.196"; CROSS_MIRROR_H="0.2"
else
  for family in $FAMILIES; do
    if ! ls "$WORK/series/${family}"_h[0-9]*.msh >/dev/null 2>&1 || [[ $(ls "$WORK/series/${family}"_h[0-9]*.msh | wc -l) -lt 6 ]]; then
      log "meshing the $family series"
      GMSH=$GMSH "$ROOT/scripts/generate_scenes.sh" --series "$family" "$WORK/series" >>"$WORK/series.log"
    fi
    template="$ROOT/scenes/${family}_2k.json"; [[ $family == cuboid ]] && template="$ROOT/scenes/cuboid_1k.json"
    # coarse to fine: by the h in the name, decreasing
    for msh in $(ls "$WORK/series/${family}"_h[0-9]*.msh | awk -F_h '{print $NF, $0}' | sort -g -r | cut -d' ' -f2); do
      name=$(basename "$msh" .msh)
      echo "$family $(make_scene "$template" "$msh" "$name")" >>"$SCENES_TXT"
    done
  done
  MIRROR_H="0.196 0.119"; CROSS_MIRROR_H="0.2 0.12"
fi
# Exactly symmetric references: half cuboid meshed by gmsh, reflected about x = 0; an eighth of
# the cross reflected about y = x, x = 0 and y = 0.
MIRRORS=()
mirror_scene() {  # PIECE.geo H PLANES TEMPLATE.json NAME -> prints the scene path
  local piece="$WORK/mirror/$5_piece.msh" whole="$WORK/mirror/$5.mesh"
  if [[ ! -f $whole ]]; then
    "$GMSH" -3 -nt 1 -setnumber h "$2" "$1" -o "$piece" >"$WORK/gmsh_half.log" 2>&1
    "$PY" "$ROOT/benchmarks/scripts/mirror_mesh.py" "$piece" "$whole" --planes "$3" >&2
  fi
  make_scene "$4" "$whole" "$5"
}
for h in $MIRROR_H; do
  MIRRORS+=("$(mirror_scene "$ROOT/benchmarks/scenes/cuboid_half.geo" "$h" x "$ROOT/scenes/cuboid_1k.json" "cuboid_mirror_h$h")")
done
if [[ " $FAMILIES " == *" cross "* ]]; then
  for h in $CROSS_MIRROR_H; do
    MIRRORS+=("$(mirror_scene "$ROOT/benchmarks/scenes/cross_eighth.geo" "$h" xy,x,y "$ROOT/scenes/cross_2k.json" "cross_mirror_h$h")")
  done
fi

# 3. Micro-benchmarks (Google Benchmark, CSV).
if ! step micro; then :
elif [[ $QUICK == 1 ]]; then
  MICRO_SCENES="$ROOT/scenes/cuboid_1k.json,$ROOT/scenes/cuboid_5k.json,$ROOT/scenes/cuboid_12k.json"
  GB_FLAGS=(--benchmark_repetitions=3 --benchmark_min_time=0.05 --benchmark_report_aggregates_only=true --benchmark_format=csv)
else
  MICRO_SCENES=$(awk '$1 == "cuboid" {print $2}' "$SCENES_TXT" | head -3 | paste -sd,)
  GB_FLAGS=(--benchmark_repetitions=5 --benchmark_min_time=0.1 --benchmark_report_aggregates_only=true --benchmark_format=csv)
fi
if step micro; then
  log "bm_fem on $MICRO_SCENES"
  SYMMAT_BENCH_SCENES=$MICRO_SCENES "$BM_FEM" "${GB_FLAGS[@]}" >"$OUT/bm_fem.csv" 2>"$WORK/bm_fem.log"
  log "bm_energy"
  SYMMAT_BENCH_SCENES=$MICRO_SCENES "$BM_ENERGY" "${GB_FLAGS[@]}" >"$OUT/bm_energy.csv" 2>"$WORK/bm_energy.log"
fi

# 4. Table 1: symmat_optimize on every scene, under /usr/bin/time -v.
# Only the coarse meshes run to convergence (at most 500 iterations, the paper's limit); bigger
# ones are capped (time per iteration is what they measure): 20 iterations, 10 above HUGE.
BIG=4000; HUGE=${BENCH_HUGE:-150000}
if [[ $QUICK == 1 ]]; then ITER_SMALL=50; else ITER_SMALL=500; fi
ITER_BIG=${BENCH_ITER_BIG:-20}; ITER_HUGE=${BENCH_ITER_HUGE:-10}
RUNS="$WORK/reports/table1_runs.txt"
step table1 && [[ ${BENCH_APPEND:-0} != 1 ]] && : >"$RUNS"
touch "$RUNS"
step table1 && while read -r family scene; do
  name=$(basename "$scene" .json)
  [[ -n ${BENCH_ONLY:-} ]] && ! [[ $name =~ $BENCH_ONLY ]] && continue
  # The size decides the iteration cap: read it from a cheap solve-only run first.
  "$BM_RATIO" --scene="$scene" --solve_only --repetitions=9 >"$WORK/reports/$name.solve.txt" 2>"$WORK/reports/$name.solve.log"
  tets=$(awk -F= '$1 == "tets" {print $2}' "$WORK/reports/$name.solve.txt")
  iters=$ITER_SMALL; [[ $tets -gt $BIG ]] && iters=$ITER_BIG; [[ $tets -gt $HUGE ]] && iters=$ITER_HUGE
  log "symmat_optimize $name ($tets tets, --max_iterations=$iters)"
  # the meshes optimized to convergence keep their material for the dynamic runs of step 5
  material=(); [[ $tets -le $BIG ]] && material=(--output="$WORK/reports/$name.material.vtu")
  /usr/bin/time -v -o "$WORK/reports/$name.time.txt" "$OPT" --scene="$scene" --progress=false \
    --max_iterations="$iters" --num_held_out=20 --report="$WORK/reports/$name.opt.json" "${material[@]}" \
    >"$WORK/reports/$name.opt.log" 2>&1 || log "symmat_optimize failed on $name (see $WORK/reports/$name.opt.log)"
  grep -v " $name " "$RUNS" >"$RUNS.new" || true
  echo "$family $name $iters" >>"$RUNS.new"
  mv "$RUNS.new" "$RUNS"
done <"$SCENES_TXT"

# 5. The exactly symmetric references, measured with the same loads: the scene's named loads and
# the 20 held-out random ones.
RANDOM_LOADS="$(for k in $(seq 1001 1020); do printf ',random:%d' "$k"; done)"
scene_loads() { "$PY" -c "import json,sys; print(','.join(json.load(open(sys.argv[1]))['loads']))" "$1"; }
LOADS="$(scene_loads "$ROOT/scenes/cuboid_1k.json")$RANDOM_LOADS"
step mirror && : >"$WORK/reports/mirror_runs.txt"
step mirror && for scene in "${MIRRORS[@]}"; do
  name=$(basename "$scene" .json)
  log "symmat_eval $name"
  "$EVAL" --scene="$scene" --load="$(scene_loads "$scene")$RANDOM_LOADS" \
    --report="$WORK/reports/$name.eval.json" >"$WORK/reports/$name.eval.log" 2>&1
  "$BM_RATIO" --scene="$scene" --solve_only --repetitions=9 >"$WORK/reports/$name.solve.txt" 2>/dev/null
  echo "$name" >>"$WORK/reports/mirror_runs.txt"
done

# 5a. Accuracy: the cuboid meshes of up to 50k tets (the reference must be at least 2x finer in h),
# unscaled and, where step 4 kept it, with the optimized material, against the mirrored mesh at
# h = 0.035 (426k tets, 2.7 GB, about 25 s a run): relative_error and the measurement's floor.
ACCURACY_H=0.035
step accuracy && : >"$WORK/reports/accuracy_runs.txt"
if step accuracy; then
  reference="$WORK/mirror/cuboid_mirror_h$ACCURACY_H.mesh"
  if [[ ! -f $reference ]]; then
    "$GMSH" -3 -nt 1 -setnumber h "$ACCURACY_H" "$ROOT/benchmarks/scenes/cuboid_half.geo" \
      -o "$WORK/mirror/cuboid_half_h$ACCURACY_H.msh" >"$WORK/gmsh_half.log" 2>&1
    "$PY" "$ROOT/benchmarks/scripts/mirror_mesh.py" "$WORK/mirror/cuboid_half_h$ACCURACY_H.msh" "$reference" >&2
  fi
  while read -r family scene; do
    [[ $family == cuboid ]] || continue
    name=$(basename "$scene" .json)
    [[ $name == *_h[0-9]* ]] || continue  # a series member, named by its h
    h=${name##*_h}
    awk -v h="$h" -v r="$ACCURACY_H" 'BEGIN { exit !(h >= 2 * r) }' || continue
    for material in "" "$WORK/reports/$name.material.vtu"; do
      tag=$name.accuracy; flag=()
      if [[ -n $material ]]; then
        [[ -f $material ]] || continue
        tag=$name.accuracy_opt; flag=(--material="$material")
      fi
      log "symmat_eval $tag (against $(basename "$reference"))"
      "$EVAL" --scene="$scene" "${flag[@]}" --load="$LOADS" --reference_mesh="$reference" \
        --report="$WORK/reports/$tag.json" >"$WORK/reports/$tag.log" 2>&1 ||
        { log "symmat_eval failed ($tag)"; continue; }
      echo "$tag" >>"$WORK/reports/accuracy_runs.txt"
    done
  done <"$SCENES_TXT"
fi

# 5b. A 1-second dynamic run (linear implicit Euler, h = 0.01, an impulse of down_ends, then free
# vibration) on every cuboid and cross mesh, unoptimized and (where step 4 kept it) with the
# optimized material, and on the mirrored references: the wall time of symmat_simulate and the
# run l2_rel.
run_dynamic() {  # SCENE MATERIAL_OR_EMPTY TAG
  local flags=(--scene="$1" --model=linear --duration=1 --scenario=impulse --frame_every=0
               --variants=material --output_prefix="$WORK/dynamic/$3")
  [[ -n $2 ]] && flags+=(--material="$2")
  local t0 t1
  t0=$(date +%s.%N)
  "$SIM" "${flags[@]}" </dev/null >"$WORK/reports/$3.log" 2>&1 || { log "symmat_simulate failed ($3)"; return 0; }
  t1=$(date +%s.%N)
  awk -v wall="$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')" '$1 == "material" {
      for (i = 1; i <= NF; ++i) { if ($i == "run") run = $(i + 2); if ($i == "time-averaged") avg = $(i + 2) }
    } END { printf "wall_seconds=%s\nrun_l2_rel=%s\nmean_l2_rel=%s\n", wall, run, avg }' \
    "$WORK/reports/$3.log" >"$WORK/reports/$3.txt"
}
step dynamic && mkdir -p "$WORK/dynamic" && : >"$WORK/reports/dynamic_runs.txt"
step dynamic && while read -r family scene; do
  [[ $family == cuboid || $family == cross ]] || continue
  name=$(basename "$scene" .json)
  log "symmat_simulate $name (1 s, linear)"
  run_dynamic "$scene" "" "$name.dyn"
  if [[ -f $WORK/reports/$name.material.vtu ]]; then
    run_dynamic "$scene" "$WORK/reports/$name.material.vtu" "$name.dynopt"
  fi
  echo "$name" >>"$WORK/reports/dynamic_runs.txt"
done <"$SCENES_TXT"
step dynamic && for scene in "${MIRRORS[@]}"; do
  name=$(basename "$scene" .json)
  log "symmat_simulate $name (1 s, linear)"
  run_dynamic "$scene" "" "$name.dyn"
  echo "$name" >>"$WORK/reports/dynamic_runs.txt"
done

# 6. One optimizer iteration against one factorization + one 40-RHS solve, side by side.
step ratio && : >"$WORK/reports/ratio_runs.txt"
RATIO_SCENES=("$ROOT/scenes/cuboid_12k.json")
# and the cuboid series member of about 100k tets (h = 0.0574)
[[ $QUICK == 0 && -f $WORK/scenes/cuboid_h0.0574.json ]] && RATIO_SCENES+=("$WORK/scenes/cuboid_h0.0574.json")
step ratio && for scene in "${RATIO_SCENES[@]}"; do
  name=$(basename "$scene" .json)
  if [[ $QUICK == 1 ]]; then flags=(--repetitions=3 --lbfgs_iterations=5); else flags=(--repetitions=5 --lbfgs_iterations=10); fi
  # 100k tets: fewer repetitions of the kernels, but as many L-BFGS-B iterations as at 12k: the
  # first iteration's line search takes several evaluations, and 3 iterations overweight it.
  [[ $name == cuboid_h* ]] && flags=(--repetitions=3 --lbfgs_iterations=10)
  log "bm_iteration_ratio $name ${flags[*]}"
  "$BM_RATIO" --scene="$scene" "${flags[@]}" >"$WORK/reports/$name.ratio.txt" 2>"$WORK/reports/$name.ratio.log"
  echo "$name" >>"$WORK/reports/ratio_runs.txt"
done

# 7. Held-out asymmetry against a time budget, on the series members of about 12k tets (the
# issue's "12k tets in 10 s" target); "0" is no limit (500 iterations or the tolerance).
step budget && : >"$WORK/reports/budget_runs.txt"
if [[ $QUICK == 1 ]]; then BUDGET_SCENES=("$ROOT/scenes/cuboid_12k.json"); BUDGETS="5 10"
else
  BUDGET_SCENES=()
  for n in cuboid_h0.119 cross_h0.116 fan_h0.0682; do
    [[ -f $WORK/scenes/$n.json ]] && BUDGET_SCENES+=("$WORK/scenes/$n.json")
  done
  BUDGETS="5 10 20 40 0"
fi
step budget && for scene in "${BUDGET_SCENES[@]}"; do
  name=$(basename "$scene" .json)
  for limit in $BUDGETS; do
    log "symmat_optimize $name --time_limit=$limit"
    "$OPT" --scene="$scene" --progress=false --time_limit="$limit" --num_held_out=20 \
      --report="$WORK/reports/$name.budget$limit.opt.json" >"$WORK/reports/$name.budget$limit.log" 2>&1 ||
      log "symmat_optimize failed on $name (see $WORK/reports/$name.budget$limit.log)"
    echo "$name $limit" >>"$WORK/reports/budget_runs.txt"
  done
done

# 8. CSVs, fits, plots, summary.
step analyze || exit 0
log "analyzing"
"$PY" "$ROOT/benchmarks/scripts/analyze.py" --work "$WORK" --out "$OUT" --mode "$([[ $QUICK == 1 ]] && echo quick || echo full)"
log "done: $OUT"
