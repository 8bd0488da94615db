#!/usr/bin/env bash
# Held-out reduction of the static step on load families other than the acceptance table's:
# the band loads (band:0..8), bumps with seeds training never uses (bump:1001..1010), narrow
# bumps on the tips (tip:1001..1010), random tractions on the boundary (surface:1001..1010) and
# samples of a smooth Gaussian random field (field:1001..1010). Prints, per scene and family, the
# median and worst l2_rel reduction and how many loads got worse.
#   scripts/load_families.sh [OUT_DIR] [SCENE...] [-- extra symmat_optimize flags...]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/table_scenes.sh
parse_table_args out/load_families FAMILY_SCENES "$@"
bin=build/bin/symmat_optimize
[ -x "$bin" ] || { echo "build first: bash scripts/run_main.sh (or cmake --build build)"; exit 1; }
mkdir -p "$out"
# band:all: the bands symmetric under the scene's group (a dihedral group has no tangential one).
loads=$(python3 -c "print(','.join(['band:all'] + ['bump:%d' % k for k in range(1001, 1011)] + ['tip:%d' % k for k in range(1001, 1011)] + ['surface:%d' % k for k in range(1001, 1011)] + ['field:%d' % k for k in range(1001, 1011)]))")
for s in "${scenes[@]}"; do
  echo "== $s" >&2
  "$bin" --scene="scenes/$s.json" --progress=false --load="$loads" --num_held_out=0 --report="$out/$s.json" "${flags[@]}" \
    > "$out/$s.log" 2>&1 || { echo "symmat_optimize failed on $s, see $out/$s.log" >&2; exit 1; }
done
python3 benchmarks/acceptance/families_table.py "$out" "${scenes[@]}"
