# The scene lists of the README's tables, in one place (sourced by acceptance_table.sh,
# oracle_bound.sh and load_families.sh). A new scene goes here and in generate_scenes.sh.

# The static table: every shipped static scene.
STATIC_SCENES=(cuboid_1k cuboid_5k cuboid_graded_5k cross_2k cross_6k fan_2k fan_6k fan5_3k bird_2k bird_6k
               star3_graded_2k star6_graded_4k gear5_graded_5k gear5_dihedral_5k bracket_graded_3k
               star7_tilted_4k bracket_oblique_2k star2_graded_3k star8_graded_7k cuboid_bridge_5k
               dumbbell_tetgen_4k wheel3_graded_3k prop4_pitched_4k star12_graded_6k cuboid_graded10_4k
               plate_d2_5k flange6_5k character_5k rotor9_ball_5k yoke_refined_6k star24_graded_12k
               fan_radial_6k tripod_graded_6k arch_graded_4k impeller7_graded_6k dome5_graded_6k)

# The load families: one mesh of each shape of the static table (not the hard case
# cuboid_graded10_4k, measured on its own in BUILD_NOTES.md).
FAMILY_SCENES=(cuboid_5k cross_2k fan5_3k bird_2k star3_graded_2k star6_graded_4k gear5_graded_5k
               gear5_dihedral_5k bracket_graded_3k star7_tilted_4k bracket_oblique_2k star2_graded_3k
               star8_graded_7k dumbbell_tetgen_4k wheel3_graded_3k prop4_pitched_4k star12_graded_6k
               plate_d2_5k flange6_5k character_5k rotor9_ball_5k yoke_refined_6k star24_graded_12k
               fan_radial_6k tripod_graded_6k arch_graded_4k impeller7_graded_6k dome5_graded_6k)

# The mass table (acceptance_table.sh --mass).
MASS_SCENES=(cuboid_1k cuboid_graded_5k cross_2k fan_2k fan5_3k bird_2k star3_graded_2k star6_graded_4k
             gear5_graded_5k bracket_graded_3k bracket_oblique_2k)

# parse_table_args DEFAULT_OUT DEFAULT_SCENES_NAME ARGS...: the arguments
# [OUT_DIR] [SCENE...] [-- extra symmat_optimize flags...] into out, scenes and flags; the scenes
# default to the array named DEFAULT_SCENES_NAME.
parse_table_args() {
  out=$1
  local -n default_scenes=$2
  shift 2
  if [ $# -gt 0 ] && [ "$1" != "--" ]; then out=$1; shift; fi
  scenes=()
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do scenes+=("$1"); shift; done
  [ $# -gt 0 ] && shift
  flags=("$@")
  [ ${#scenes[@]} -gt 0 ] || scenes=("${default_scenes[@]}")
}
