#!/usr/bin/env bash
# No code outside the registry chooses a path by an environment's name (issue 16 goal 2,
# shared/spec/ARCHITECTURE.md): src/ and apps/ read scenarios::EnvId or the fields of
# env::EnvironmentSpec (src/env/env_spec.h) instead of comparing a name to a literal.
# Fails listing each compare found.   usage: env_name_lint.sh <source dir>
set -euo pipefail
root=${1:-$(dirname "$0")/..}
cd "$root"
names='ring|figure_eight|intersection|merge|bottleneck'
pattern="(==|!=) *\"($names)\"|\"($names)\" *(==|!=)"
# Files still allowed to compare names: none. A file added here must say why; the list may
# only shrink ("not yet converted, issue 16 goal 2").
allowed=()
found=$(grep -rnE --include='*.cpp' --include='*.h' "$pattern" src apps || true)
for f in "${allowed[@]}"; do
  found=$(grep -v "^$f:" <<<"$found" || true)
done
if [[ -n "$found" ]]; then
  echo "environment names compared outside the registry (read env::EnvironmentSpec instead):"
  echo "$found"
  exit 1
fi
echo "env_name_lint: no environment-name compares in src/ or apps/"
