#!/usr/bin/env bash
# Regenerate the committed symmat scene meshes from their gmsh .geo scripts,
# or write a mesh-size scaling series of one scene.
#
# Usage:
#   scripts/generate_scenes.sh                       # rewrite every committed scenes/*.msh
#   scripts/generate_scenes.sh --series NAME OUTDIR  # NAME in: cuboid cuboid_graded
#                                                    #   cuboid_graded10 cross fan fan5 bird
#   scripts/generate_scenes.sh --list                # list committed meshes and their h
#
# Meshes are written as MSH 4.1 ASCII, linear tetrahedra only (only the
# Physical Volume is saved), meshed single-threaded (-nt 1) for determinism.
# The series (about 1k, 3k, 12k, 50k, 100k, 200k tets) is NOT committed; the
# tet and node counts of each series member are printed.
# Environment: GMSH (default: gmsh).
set -euo pipefail

GMSH=${GMSH:-gmsh}
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SCENES="$ROOT/scenes"

# committed meshes: output name, .geo script, mesh size h
COMMITTED=(
  "cuboid_1k          cuboid           0.25"
  "cuboid_5k          cuboid           0.16"
  "cuboid_12k         cuboid           0.115"
  "cuboid_graded_5k   cuboid_graded    0.13"
  "cuboid_graded10_4k cuboid_graded10  0.13"
  "cross_2k           cross            0.22"
  "cross_6k           cross            0.145"
  "fan_2k             fan              0.15"
  "fan_6k             fan              0.09"
  "fan5_3k            fan5             0.13"
  "bird_2k            bird             0.16"
  "bird_6k            bird             0.11"
  "star3_graded_2k    star3_graded     0.12"
  "star6_graded_4k    star6_graded     0.1"
  "gear5_graded_5k    gear5_graded     0.11"
  "bracket_graded_3k  bracket_graded   0.12"
  "star7_tilted_4k    star7_tilted     0.1"
  "bracket_oblique_2k bracket_oblique  0.12"
  "star2_graded_3k    star2_graded     0.09"
  "star8_graded_7k    star8_graded     0.09"
)

# scaling series: h values giving about 1k 3k 12k 50k 100k 200k tets
series_h() {
  case "$1" in
    cuboid)          echo "0.294 0.196 0.119 0.0727 0.0574 0.0454" ;;
    cuboid_graded)   echo "0.241 0.159 0.0976 0.0597 0.0471 0.0372" ;;
    cuboid_graded10) echo "0.218 0.149 0.0917 0.0561 0.0444 0.0351" ;;
    cross)           echo "0.307 0.196 0.116 0.0704 0.0554 0.0437" ;;
    fan)             echo "0.212 0.123 0.0682 0.0413 0.0326 0.0254" ;;
    fan5)            echo "0.236 0.135 0.0729 0.0441 0.0351 0.0272" ;;
    bird)            echo "0.225 0.144 0.0845 0.0515 0.0406 0.0321" ;;
    *) return 1 ;;
  esac
}

# mesh_one GEO H OUT : mesh and print "OUT h=H nodes=N tets=T"
mesh_one() {
  local geo=$1 h=$2 out=$3 log
  log="$(mktemp)"
  if ! "$GMSH" -3 -nt 1 -setnumber h "$h" "$geo" -o "$out" >"$log" 2>&1; then
    cat "$log" >&2; rm -f "$log"; echo "gmsh failed for $geo (h=$h)" >&2; return 1
  fi
  if grep -q '^Error' "$log"; then grep '^Error' "$log" >&2; fi
  rm -f "$log"
  # all saved elements are tetrahedra (only the Physical Volume is saved)
  awk -v name="$(basename "$out")" -v h="$h" '
    prev == "$Nodes" { n = $2 } prev == "$Elements" { e = $2 } { prev = $0 }
    END { printf "%-24s h=%-6s nodes=%-8d tets=%d\n", name, h, n, e }' "$out"
}

case "${1:-}" in
  "")
    for row in "${COMMITTED[@]}"; do
      read -r name geo h <<<"$row"
      mesh_one "$SCENES/$geo.geo" "$h" "$SCENES/$name.msh"
    done
    ;;
  --list)
    printf '%s\n' "${COMMITTED[@]}"
    ;;
  --series)
    name=${2:?"--series needs a scene name"}
    outdir=${3:?"--series needs an output directory"}
    hs=$(series_h "$name") || { echo "unknown scene '$name'" >&2; exit 2; }
    mkdir -p "$outdir"
    for h in $hs; do
      mesh_one "$SCENES/$name.geo" "$h" "$outdir/${name}_h$h.msh"
    done
    ;;
  -h|--help)
    sed -n '2,15p' "$0"
    ;;
  *)
    echo "unknown argument '$1' (try --help)" >&2; exit 2
    ;;
esac
