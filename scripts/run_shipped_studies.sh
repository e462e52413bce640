#!/bin/sh
# Re-runs the shipped studies from scratch, each into its own folder under results/: trials.csv,
# study.json, summary.json, summary.md and the plots (after a change of the physics, the
# controllers or the mission, so that the committed results say what the code does).
#   scripts/run_shipped_studies.sh [NAME...]      (default: every results/*/study.yaml and the
#                                                  approach studies, results/approach/*/study.yaml)
# THREADS sets the trials run at once (default: every core); PANELSIM names the binary (default:
# build/panelsim). A study's old outputs are removed first: its study file is kept.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
panelsim=${PANELSIM:-$root/build/panelsim}
[ -x "$panelsim" ] || { echo "$0: no $panelsim: build first (cmake -S . -B build && cmake --build build -j2)" >&2; exit 2; }
if [ $# -eq 0 ]; then
  set -- $(cd "$root/results" && for f in */study.yaml approach/*/study.yaml; do if [ -f "$f" ]; then dirname "$f"; fi; done)
fi
cd "$root"  # study.json records the study file's path as given: keep it relative
for name in "$@"; do
  dir=results/$name
  [ -f "$dir/study.yaml" ] || { echo "$0: no study file $dir/study.yaml" >&2; exit 2; }
  rm -f "$dir/trials.csv" "$dir/study.json" "$dir/summary.json" "$dir/summary.md" "$dir"/*.png
  echo "== $name" >&2
  start=$(date +%s)
  "$panelsim" study "$dir/study.yaml" --out "$dir" ${THREADS:+--threads "$THREADS"}
  echo "== $name: $(( $(date +%s) - start )) s" >&2
done
