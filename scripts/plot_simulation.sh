#!/bin/sh
# Plots the asymmetry over time of the runs of `symmat_simulate --variants=compare
# --output_prefix=PREFIX`: l2_rel of the displacement (paper's boundary samples) for the
# unoptimized, stiffness-only and stiffness-plus-mass material, into PREFIX_asymmetry.png.
#
#   scripts/plot_simulation.sh PREFIX [TITLE]
set -eu
if [ $# -lt 1 ]; then
  echo "usage: $0 PREFIX [TITLE]" >&2
  exit 2
fi
prefix=$1
title=${2:-$(basename "$prefix")}
for variant in unoptimized stiffness stiffness_mass; do
  if [ ! -f "${prefix}_${variant}.csv" ]; then
    echo "$0: missing ${prefix}_${variant}.csv (run symmat_simulate --variants=compare)" >&2
    exit 1
  fi
done
command -v gnuplot >/dev/null || { echo "$0: gnuplot not found" >&2; exit 1; }
gnuplot <<GNUPLOT
set terminal pngcairo size 1000,600
set output "${prefix}_asymmetry.png"
set datafile separator ","
set title "${title}: asymmetry of the motion" noenhanced
set xlabel "time (s)"
set ylabel "l2\\\\_rel of the displacement"
set logscale y
set key top right
plot "${prefix}_unoptimized.csv" every ::1 using 1:2 with lines lw 2 title "unoptimized", \
     "${prefix}_stiffness.csv" every ::1 using 1:2 with lines lw 2 title "stiffness s", \
     "${prefix}_stiffness_mass.csv" every ::1 using 1:2 with lines lw 2 title "stiffness s and mass r"
GNUPLOT
echo "wrote ${prefix}_asymmetry.png"
