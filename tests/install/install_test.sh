#!/bin/sh
# The installed package from outside: `cmake --install BUILD --prefix P` into a scratch prefix,
# the examples (examples/, outside projects) configured and built against P alone, then run; the
# library, the Python module and the installed CLI must each find the data under P, not the
# source tree. The prefix is a fixed folder in the build tree (removed first), so that ccache
# reuses the examples' objects from one run to the next.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -eu
build=$1
source=$2
scratch="$build/install_test"
prefix="$scratch/prefix"
rm -rf "$scratch"
mkdir -p "$scratch"
cmake --install "$build" --prefix "$prefix" >"$scratch/install.log"
data="$prefix/share/panelsim"
for f in worlds/tank.yaml worlds/robots/arm5e.urdf meshes/panel.obj planners/default.yaml scripts/plot_run.py web/replay/replay.html \
         include/panelsim/trial/intervention.hpp include/panelsim/trial/trial.hpp lib/cmake/panelsim/panelsimConfig.cmake; do
  case $f in include/*|lib/*) path="$prefix/$f" ;; *) path="$data/$f" ;; esac
  [ -f "$path" ] || { echo "install_test: not installed: $path" >&2; exit 1; }
done

launcher=""
command -v ccache >/dev/null 2>&1 && launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
cmake -S "$source/examples" -B "$scratch/examples" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" $launcher >"$scratch/configure.log"
cmake --build "$scratch/examples" -j2 >"$scratch/build.log" || { cat "$scratch/build.log" >&2; exit 1; }

# Nothing may fall back to the source tree: the examples run from elsewhere, without its data.
cd "$scratch"
unset PANELSIM_DATA_DIR
examples="$scratch/examples"
"$examples/run_valve/run_valve" >run_valve.out || { cat run_valve.out >&2; echo "install_test: run_valve failed" >&2; exit 1; }
cat run_valve.out
grep -qx "data: $data" run_valve.out || { echo "install_test: run_valve did not read the installed data ($data)" >&2; exit 1; }
grep -q "^valve: success after " run_valve.out
"$examples/own_controller/own_controller" >own_controller.out || { cat own_controller.out >&2; echo "install_test: own_controller failed" >&2; exit 1; }
cat own_controller.out
grep -q "^valve: success after " own_controller.out
status=0
"$examples/check_trajectory/check_trajectory" >check.out || status=$?
cat check.out
# (one test per line: under set -e a failing test before && would not stop the script)
[ "$status" -eq 1 ]
grep -q "^sweep: collision at t = .*–valve, penetration .* (between samples)$" check.out

"$examples/run_study/run_study" >run_study.out || { cat run_study.out >&2; echo "install_test: run_study failed" >&2; exit 1; }
cat run_study.out
grep -q "^4 trials ran, " run_study.out
grep -q "^current.speed = 0: 2 of 2 succeeded" run_study.out

# The installed CLI and Python module find the same data.
"$prefix/bin/panelsim" info >info.out
if [ -d "$prefix/lib/python3/dist-packages/panelsim" ]; then
  PYTHONPATH="$prefix/lib/python3/dist-packages" /usr/bin/python3 -c \
    "import panelsim; w = panelsim.load_world(); assert str(w.file) == '$data/worlds/tank.yaml', w.file; print('python:', w)"
fi
echo "install_test: ok"
