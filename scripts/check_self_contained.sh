#!/usr/bin/env bash
# The repository is complete on its own: no tracked file names the folder beside the
# checkout that the developers' machines have and a user's clone does not (the data
# are in data/, the toolchain notes in docs/). Prints every hit; exit 1 if any.
set -euo pipefail
cd "$(dirname "$0")/.."
pattern='\.\./'"shared"'\b'
if hits=$(git grep -n -E "$pattern" -- . 2>/dev/null); then
  echo "self-contained: tracked files name the folder beside the checkout:"
  echo "$hits"
  exit 1
fi
echo "self-contained: no tracked file names a folder outside the repository"
