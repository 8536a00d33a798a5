#!/usr/bin/env bash
# The repository stands alone: no file in it (build trees aside) names the folder of briefs that
# our own checkouts have beside them, so nothing can read or cite it; a clone with nothing beside
# it has every file its build, tests and docs use.
#   stands_alone_check.sh SOURCE_DIR
set -u
source_dir=$1
# The folder's name is spelt with a bracket so that this line does not match itself.
hits=$(grep -rIn --exclude-dir=.git --exclude-dir='build*' -E '\.\./shar[e]d' "$source_dir")
if [[ -n $hits ]]; then
  echo "files that name a folder outside the repository:" >&2
  echo "$hits" >&2
  exit 1
fi
echo "no file names a folder outside the repository"
