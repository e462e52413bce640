#!/bin/sh
# Re-runs the shipped edges from scratch, each into its own folder under results/edges/ (after a
# change of the physics, the controllers or the mission): edge.json, edge.md, edge.png,
# trials.csv and study.json beside the study file the edge searches.
#   scripts/run_shipped_edges.sh [NAME...]     (default: all of them, in the order below)
# THREADS sets the trials run at once (default: every core); PANELSIM names the binary (default:
# build/panelsim); TRIALS the trials per edge (default: the table's, 36 where it names none, six
# batches of six). Each edge takes a few minutes on the 2-core machine.
# The currents question is measured against a grid run for real: currents_vkc_*_grid runs the
# 6-level grid with 12 trials a level, then currents_vkc_* runs the sequential design until its
# interval is as narrow as the grid's (--width @NAME: that edge's width in its edge.json), with at
# most as many trials; all of them when the grid's interval is open.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
panelsim=${PANELSIM:-$root/build/panelsim}
[ -x "$panelsim" ] || { echo "$0: no $panelsim: build first (cmake -S . -B build && cmake --build build -j2)" >&2; exit 2; }
cd "$root"  # study.json records the study file's path as given: keep it relative

# name | study folder | edge arguments | trials (default 36)
edges() {
  cat <<'TABLE'
currents_vkc_on_grid|currents_vkc_on|--factor current.gauss_markov.speed.mean --success 0.9 --task both --grid|72
currents_vkc_on|currents_vkc_on|--factor current.gauss_markov.speed.mean --success 0.9 --task both --width @currents_vkc_on_grid|72
currents_vkc_off_grid|currents_vkc_off|--factor current.gauss_markov.speed.mean --success 0.9 --task both --grid|72
currents_vkc_off|currents_vkc_off|--factor current.gauss_markov.speed.mean --success 0.9 --task both --width @currents_vkc_off_grid|72
encoder_offset_vkc_off|encoder_offset_vkc_off|--factor arm.encoders.offset --success 0.9 --task both
panel_yaw_valve_up|panel_yaw_valve|--factor panel.pose.rpy.2 --success 0.9 --task valve --range -90deg:-60deg
panel_yaw_valve_down|panel_yaw_valve|--factor panel.pose.rpy.2 --success 0.9 --task valve --range -120deg:-90deg
marker_valve|marker_valve|--factor deviations.markers.valve_marker.pose.xyz.0 --success 0.9 --task valve
marker_hotstab|marker_hotstab|--factor deviations.markers.hotstab_marker.pose.xyz.0 --success 0.9 --task hotstab
TABLE
}
[ $# -gt 0 ] || set -- $(edges | cut -d'|' -f1)
for name in "$@"; do
  line=$(edges | grep "^$name|") || { echo "$0: no shipped edge $name (one of: $(edges | cut -d'|' -f1 | tr '\n' ' '))" >&2; exit 2; }
  study=results/edges/$(echo "$line" | cut -d'|' -f2)/study.yaml
  args=$(echo "$line" | cut -d'|' -f3)
  trials=${TRIALS:-$(echo "$line" | cut -d'|' -f4)}
  case $args in *@*)  # --width @NAME: the interval width that edge reached
    ref=$(echo "$args" | sed 's/.*@\([a-z_]*\).*/\1/')
    width=$(/usr/bin/python3 -c 'import json, sys; print(repr(json.load(open(sys.argv[1]))["crossing"]["width"]))' "results/edges/$ref/edge.json") ||
      { echo "$0: $name needs results/edges/$ref/edge.json: run $ref first" >&2; exit 2; }
    if [ "$width" = None ]; then  # the grid's interval is open: nothing to reach, so all the trials
      echo "$0: $ref's interval is open: $name runs all its trials" >&2
      args=$(echo "$args" | sed "s/--width @$ref//")
    else
      args=$(echo "$args" | sed "s/@$ref/$width/")
    fi ;;
  esac
  out=results/edges/$name
  [ "$out" = "$(dirname "$study")" ] || mkdir -p "$out"
  rm -f "$out/trials.csv" "$out/study.json" "$out/edge.json" "$out/edge.md" "$out/edge.png"
  echo "== $name" >&2
  start=$(date +%s)
  # shellcheck disable=SC2086  # the table's arguments are words
  "$panelsim" edge "$study" $args --trials "${trials:-36}" --out "$out" ${THREADS:+--threads "$THREADS"}
  echo "== $name: $(( $(date +%s) - start )) s" >&2
done
