#!/bin/bash
# Rewrites examples/*/expected/recognize-POST.json from `apo recognize PRE POST --json` for each observed
# task of each demonstration (consecutive observations). Review the diff before committing.
# usage: examples/regenerate-recognition.sh PATH/TO/apo
set -euo pipefail
apo=${1:?usage: regenerate-recognition.sh PATH/TO/apo}
here=$(cd "$(dirname "$0")" && pwd)
for demo in "$here"/*/demonstration.yaml; do
  dir=$(dirname "$demo")
  observations=$(python3 -c "import yaml,sys; print(' '.join(yaml.safe_load(open(sys.argv[1]))['observations']))" "$demo")
  mkdir -p "$dir/expected"
  prev=""
  for obs in $observations; do
    if [[ -n $prev ]]; then
      "$apo" recognize "$dir/$prev" "$dir/$obs" --json > "$dir/expected/recognize-${obs%.yaml}.json"
    fi
    prev=$obs
  done
done
