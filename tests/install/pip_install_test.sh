#!/usr/bin/env bash
# pip install into a fresh virtual environment (made with --system-site-packages, as docs/python.md says),
# offline and without build isolation, reusing the CMake build folder; then the package and its `airbrush`
# command used from outside the source tree. ctest's python.pytest runs the pytest suite on this environment.
#
#   pip_install_test.sh SOURCE_DIR BUILD_DIR VENV PYTHON
set -euo pipefail
source_dir=$1 build=$2 venv=$3 python=$4
rm -rf "$venv"
"$python" -m venv --system-site-packages "$venv"
cd "$source_dir"
before=$(git status --porcelain --ignored 2>/dev/null | grep -v '^!! build' || true)
AIRBRUSH_CMAKE_BUILD_DIR=$build "$venv/bin/pip" install --quiet --no-build-isolation --no-index "$source_dir"
after=$(git status --porcelain --ignored 2>/dev/null | grep -v '^!! build' || true)
[ "$before" = "$after" ] || { echo "pip install wrote into the source tree outside build*/:"; diff <(echo "$before") <(echo "$after"); exit 1; }

cd "$venv"  # nothing from the source or build trees on any path from here on
unset PYTHONPATH
[ "$(PATH="$venv/bin:$PATH" command -v airbrush)" = "$venv/bin/airbrush" ]
cli_version=$("$venv/bin/airbrush" --version)
"$venv/bin/airbrush" render builtin:cube --size 32x40 -o cube.png
test -s cube.png
set +e
"$venv/bin/airbrush" render builtin:nothing -o x.png 2>err.txt
rc=$?
set -e
[ $rc -eq 2 ] && grep -q '^airbrush: ' err.txt || { echo "bad input through the installed command: rc $rc"; cat err.txt; exit 1; }
"$venv/bin/python" - "$venv" "$cli_version" <<'PY'
import sys
from pathlib import Path
import airbrush
venv, cli_version = sys.argv[1], sys.argv[2]
assert Path(airbrush.__file__).is_relative_to(venv), airbrush.__file__
assert cli_version == "airbrush " + airbrush.__version__, (cli_version, airbrush.__version__)
picture = airbrush.Renderer(32, 40).render(airbrush.Mesh.load("builtin:cube"))
assert picture.shape == (40, 32, 4) and picture[..., 3].max() == 255
print("pip-installed airbrush", airbrush.__version__, "works from", venv)
PY
