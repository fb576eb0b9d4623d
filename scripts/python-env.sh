#!/usr/bin/env bash
# The project's Python: a virtual environment in .venv over Debian's /usr/bin/python3 (its
# headers come from python3-dev, see install-deps.sh), with python/requirements.txt from
# PyPI, and the mtc package (python/ and the module built in build/release/python) on its
# path. Idempotent: pip runs only when the requirements changed. Prints the interpreter.
#   bash scripts/python-env.sh   ->   /abs/path/.venv/bin/python
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
venv="$root/.venv"
req=python/requirements.txt
if [[ ! -x "$venv/bin/python" ]]; then
  /usr/bin/python3 -m venv "$venv" >&2
fi
stamp="$venv/.requirements.sha256"
want=$(sha256sum "$req" | cut -d' ' -f1)
if [[ ! -e "$stamp" || "$(cat "$stamp")" != "$want" ]]; then
  echo "python-env: installing $req into .venv" >&2
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r "$req" >&2
  echo "$want" >"$stamp"
fi
# `import mtc` from the venv: the pure-Python package and the release build's module.
site=$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
printf '%s\n%s\n' "$root/python" "$root/build/release/python" >"$site/mtc.pth"
echo "$venv/bin/python"
