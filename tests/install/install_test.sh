#!/usr/bin/env bash
# cmake --install into a fresh prefix, then everything used from there, outside the source and build trees:
# the CLI on the PATH, the Python package found under the prefix (not build/python), the Slurm recipe and the
# docs in their places, and the CLI's and the module's versions the project's one.
#
#   install_test.sh BUILD_DIR OUT
set -euo pipefail
build=$1 out=$2
rm -rf "$out"
mkdir -p "$out"
prefix=$out/prefix
cmake --install "$build" --prefix "$prefix" >"$out/install.log"
export PATH="$prefix/bin:$PATH"
site=$(echo "$prefix"/lib/python3.*/dist-packages)
cd "$out"  # nothing from the source tree on any path from here on
unset PYTHONPATH
[ "$(command -v airbrush)" = "$prefix/bin/airbrush" ] || { echo "airbrush is not the installed one"; exit 1; }
test -x "$prefix/bin/airbrush-studio"
test -x "$prefix/share/airbrush/airbrush-array.sbatch"
test -f "$prefix/share/doc/airbrush/README.md" && test -f "$prefix/share/doc/airbrush/python.md"
airbrush render builtin:cube --size 32x40 -o cube.png
test -s cube.png
cli_version=$(airbrush --version)
PYTHONPATH=$site /usr/bin/python3 - "$prefix" "$cli_version" <<'PY'
import sys
import airbrush
prefix, cli_version = sys.argv[1], sys.argv[2]
assert airbrush.__file__.startswith(prefix), airbrush.__file__
assert cli_version == "airbrush " + airbrush.__version__, (cli_version, airbrush.__version__)
picture = airbrush.Renderer(32, 40).render(airbrush.Mesh.load("builtin:cube"))
assert picture.shape == (40, 32, 4) and picture[..., 3].max() == 255
print("installed airbrush", airbrush.__version__, "works from", prefix)
PY
