#!/usr/bin/env bash
# CI: one corpus cell end to end through the shipped pipeline as a user runs it, then its fixture.
# run_fixture.sh CELLMAP fixtures/ROBOT-PLACEMENT[-mesh|-frames|-nojoints|-table1|-wiggle|-wiggle3|-scale].fixture.yaml
# Simulates ROBOT in PLACEMENT (cell.sh: 12 frames, the seed 6.4 cm / 6 deg off), writes the cell with
# `cellmap new-cell` (the recording; -mesh: the spatial mesh; -frames: both; -nojoints: the recording, the cell's
# robot.yaml without the joint values, as new-cell writes it when --joint is forgotten; -table1: the recording, sim's
# range bias of the paper's Table I instead of the radial default; -wiggle, -wiggle3: the recording, sim's wiggle
# form, 5 or 3 mm over a 1.2 m period of the range; -scale: the recording, every range 0.7% too long) and
# `cellmap check`s the fixture on check.yaml, which runs the new cell's cell.yaml and measures it against the truth.
set -euo pipefail
cellmap=$(realpath "$1") fixture=$(realpath "$2")
here=$(cd "$(dirname "$0")" && pwd)
name=$(basename "$fixture" .fixture.yaml)
IFS=- read -r robot placement input <<<"$name"
work=$(mktemp -d "${TMPDIR:-/tmp}/cellmap-corpus-$name.XXXXXX")
trap 'rm -rf "$work"' EXIT
variant=${input:-recording}
bias_form=radial
[ "$variant" = nojoints ] && input=recording
[ "$variant" = table1 ] && input=recording bias_form=table1
[ "$variant" = wiggle ] && input=recording bias_form=wiggle:0.005:1.2
[ "$variant" = wiggle3 ] && input=recording bias_form=wiggle:0.003:1.2
[ "$variant" = scale ] && input=recording bias_form=scale:0.014
bash "$here/cell.sh" "$cellmap" "$robot" "$placement" "$work" 12 1 0.05 -0.04 6 0.02 "${input:-recording}" "$bias_form" >/dev/null
[ "$variant" = nojoints ] && sed -i 's/^\(      joints: \).*/\1{}/' "$work/cell/robot.yaml"
cp "$fixture" "$work/"
"$cellmap" check "$work"
