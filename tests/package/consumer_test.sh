#!/usr/bin/env bash
# Installs the build into a scratch prefix, then configures, builds and runs an outside project that
# uses find_package(paperfold) against it. Usage: consumer_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 src=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build" --prefix "$scratch/prefix" > "$scratch/install.log"
for h in core/fold.h core/sheet/options.h core/creases/crease_solver.h io/mesh_formats.h io/scene_json.h; do
  test -f "$scratch/prefix/include/paperfold/$h" || { echo "missing header $h"; exit 1; }
done
ls "$scratch"/prefix/lib/libpaperfold_core_fold.a "$scratch"/prefix/lib/libpaperfold_core_sheet.a "$scratch"/prefix/lib/libpaperfold_io.a "$scratch"/prefix/lib/cmake/paperfold/paperfold-config.cmake
cmake -S "$src/tests/package/consumer" -B "$scratch/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$scratch/prefix" > "$scratch/configure.log" || { cat "$scratch/configure.log"; exit 1; }
cmake --build "$scratch/build" > "$scratch/build.log" || { cat "$scratch/build.log"; exit 1; }
"$scratch/build/core_only"
"$scratch/build/consumer" "$scratch/out.obj"
grep -q "^f " "$scratch/out.obj"
if [ -n "${PYTHON3:-}" ]; then  # the installed Python module imports and folds
  PYTHONPATH="$scratch/prefix/lib/python3/dist-packages" "$PYTHON3" -c \
    "import paperfold; f = paperfold.fold_scene(paperfold.example('accordion')); print('python:', f)"
fi
echo "consumer_test: passed"
