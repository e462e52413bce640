#!/bin/sh
# Builds the libFuzzer targets (tests/fuzz) in build-fuzz (clang, AddressSanitizer and
# UndefinedBehaviorSanitizer, coverage) and runs each for SECONDS (default 20) on seeds made from
# the project's own files, with a dictionary of the words the formats and worlds/README.md use.
#   scripts/fuzz.sh [SECONDS] [TARGET...]      targets: world_yaml study planner_set
#                                              trajectory_csv urdf mesh (default: all)
#   scripts/fuzz.sh --runs N [TARGET...]       each target for N executions instead, with no
#                                              time limit (the long run: N = 1000000)
#   FUZZ_SANITIZE=undefined scripts/fuzz.sh --runs N [TARGET...]
#                                              the same without AddressSanitizer (build-fuzz-ub):
#                                              several times faster (the mesh target ~40x), for
#                                              a long run; then `scripts/fuzz.sh --runs 0 TARGET`
#                                              replays the corpus it grew under ASan
# Prints each target's executions and coverage; exit 1 when a target found anything (a crash,
# an escaped exception, a sanitizer report, a leak, a hang over 60 s, more than 2 GB of memory),
# with the input that did it in build-fuzz/findings/TARGET/. Corpora grow in build-fuzz/corpus/
# (for either build) from run to run. Needs Debian's clang and libfuzzer-14-dev (scripts/setup.sh).
# Speed: every execution writes its input to a file and reads it with the reader the CLI uses.
# The study target keeps one model::LoadCache across inputs (the URDF and meshes parsed once, as
# loadStudy does within one study), so its time goes to the study and world readers. The mesh
# target is bound by assimp 5.2's OBJ importer, which allocates and fills a 16 MiB buffer for
# every file: under ASan each is a fresh mmap, tens of ms of page faults; STL inputs skip it.
# DEVELOPERS.md ("Fuzzing") has each target's rate.
set -eu
cd "$(dirname "$0")/.."
root=$(pwd)
runs=
if [ "${1:-}" = --runs ]; then
  runs=${2:?fuzz: --runs needs a number of executions}
  shift 2
  seconds=0
else
  seconds=${1:-20}
  [ $# -gt 0 ] && shift
fi
targets=${*:-world_yaml study planner_set trajectory_csv urdf mesh}
sanitize=${FUZZ_SANITIZE:-address,undefined}
case $sanitize in
  address,undefined) build=${FUZZ_BUILD:-build-fuzz} ;;
  undefined) build=${FUZZ_BUILD:-build-fuzz-ub} ;;
  *) echo "fuzz: FUZZ_SANITIZE must be address,undefined or undefined, not '$sanitize'" >&2; exit 2 ;;
esac
corpus=build-fuzz/corpus
mkdir -p "$build"

CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPANELSIM_SANITIZE="$sanitize" \
  -DPANELSIM_FUZZ=ON -DPANELSIM_BUILD_TESTS=OFF -DPANELSIM_BUILD_BENCHMARKS=OFF > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log" >&2; exit 1; }
cmake --build "$build" -j2 --target fuzzers

# --- seeds and dictionaries, remade from the repository's files on every run, in a folder of
# the run's own (two runs of different targets may share a build: a long run beside a short one)
seeds=$(mktemp -d "$build/seeds.XXXXXX")
trap 'rm -rf "$seeds"' EXIT
for t in world_yaml study planner_set trajectory_csv urdf mesh; do mkdir -p "$seeds/$t" "$corpus/$t" "$build/findings/$t"; done
cp worlds/*.yaml "$seeds/world_yaml/"
for s in results/*/study.yaml; do cp "$s" "$seeds/study/$(basename "$(dirname "$s")").yaml"; done
cp planners/*.yaml "$seeds/planner_set/"
cp worlds/robots/*.urdf "$seeds/urdf/"
cp meshes/*.obj "$seeds/mesh/"
# STL seeds (ASCII and binary) from two of the OBJ meshes.
/usr/bin/python3 - "$seeds/mesh" meshes/valve_handle.obj meshes/hotstab_socket.obj <<'PY'
import struct, sys, os
out = sys.argv[1]
for obj in sys.argv[2:]:
    v, faces = [], []
    for line in open(obj):
        p = line.split()
        if p and p[0] == "v": v.append(tuple(map(float, p[1:4])))
        if p and p[0] == "f":
            idx = [int(x.split("/")[0]) - 1 for x in p[1:]]
            faces += [(idx[0], idx[i], idx[i + 1]) for i in range(1, len(idx) - 1)]
    name = os.path.splitext(os.path.basename(obj))[0]
    with open(os.path.join(out, name + "_ascii.stl"), "w") as f:
        f.write("solid %s\n" % name)
        for a, b, c in faces:
            f.write("facet normal 0 0 0\n outer loop\n")
            for i in (a, b, c): f.write("  vertex %g %g %g\n" % v[i])
            f.write(" endloop\nendfacet\n")
        f.write("endsolid %s\n" % name)
    with open(os.path.join(out, name + "_binary.stl"), "wb") as f:
        f.write(b"\0" * 80 + struct.pack("<I", len(faces)))
        for a, b, c in faces: f.write(struct.pack("<12fH", 0, 0, 0, *v[a], *v[b], *v[c], 0))
PY
# Trajectory seeds: paths `panelsim plan` writes, when a build of it is there; and a short one.
printf 'time,Slew,Shoulder,Elbow,JawRotate,JawOpening\n0,0,1,1.4,0,0\n0.5,0.1,1,1.3,0.2,0.3\n' > "$seeds/trajectory_csv/short.csv"
panelsim=${PANELSIM:-build/panelsim}
if [ -x "$panelsim" ]; then
  for w in pre_manipulation manipulation; do
    "$panelsim" plan worlds/tank.yaml --task valve --waypoint "$w" --out "$seeds/trajectory_csv/valve_$w.csv" > /dev/null 2>&1 || true
  done
fi
dict() { sort -u | grep . | sed 's/.*/"&"/'; }
# YAML: every word of the keys and values worlds/README.md and README.md write in backticks.
{ cat worlds/README.md README.md | grep -o '`[^`]*`' | tr -c 'a-z_\n' '\n' | grep -E '^[a-z_]{2,}$'; printf '%s\n' ': ' '- ' '{' '}' '[' ']' '&a ' '*a' '<<: ' '!!str ' '"' "'" '#' '10deg' '.nan' '.inf' '~'; } | dict > "$seeds/yaml.dict"
# URDF: its element and attribute names.
{ grep -o '<[a-z_]*' worlds/robots/*.urdf | sed 's/.*://'; grep -o ' [a-z_]*=' worlds/robots/*.urdf | sed 's/.*: *//'; printf '%s\n' '/>' '</' 'package://' 'revolute' 'continuous' 'prismatic' 'fixed' 'floating' 'planar'; } | dict > "$seeds/urdf.dict"
printf '%s\n' 'v ' 'vn ' 'vt ' 'f ' 'o ' 'g ' 's ' 'l ' 'p ' 'mtllib ' 'usemtl ' 'newmtl ' '/' '//' '-1' 'nan' 'inf' '1e38' \
  'solid ' 'facet normal ' 'outer loop' 'vertex ' 'endloop' 'endfacet' 'endsolid' | dict > "$seeds/mesh.dict"
printf '%s\n' 'time' 'Slew' 'Shoulder' 'Elbow' 'JawRotate' 'JawOpening' 'part0' ',' '#' 'nan' 'inf' '1e308' '-0' | dict > "$seeds/csv.dict"

# LeakSanitizer reports leaks in third-party libraries too: tests/sanitizers/lsan.supp says which.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_stack_use_after_return=0}"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:suppressions=$root/tests/sanitizers/ubsan.supp"
failed=0; passed=0
for t in $targets; do
  case $t in
    world_yaml|study|planner_set) d=yaml.dict ;;
    urdf) d=urdf.dict ;;
    mesh) d=mesh.dict ;;
    trajectory_csv) d=csv.dict ;;
    *) echo "fuzz: unknown target $t" >&2; exit 2 ;;
  esac
  log="$build/findings/$t/last.log"
  status=0
  start=$(date +%s)
  "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" ${runs:+-runs=$runs} -timeout=60 -rss_limit_mb=2048 -print_final_stats=1 \
    -dict="$seeds/$d" -artifact_prefix="$build/findings/$t/" "$corpus/$t" "$seeds/$t" > "$log" 2>&1 || status=$?
  wall=$(($(date +%s) - start))
  executed=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 | grep -o 'cov: [0-9]* ft: [0-9]* corp: [0-9]*' || true)
  peak=$(grep -o 'stat::peak_rss_mb: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)
  if [ "$status" -eq 0 ]; then
    passed=$((passed + 1))
    echo "fuzz: $t: ${executed:-?} executions in $wall s, $last, peak ${peak:-?} MB, no finding"
  else
    failed=$((failed + 1))
    echo "fuzz: $t: FOUND something after ${executed:-?} executions (exit $status); the input is in $build/findings/$t/:" >&2
    grep -E 'ERROR|SUMMARY|fuzz:|runtime error|==[0-9]+==' "$log" | head -15 >&2
  fi
done
echo "fuzz: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
