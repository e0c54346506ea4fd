# What scenarios/*/convert.sh share, sourced with the script's own arguments (HEXSWARM_BINARY [--check]):
# a scratch folder $work, and keep_or_check, which puts a scenario just made in place or, with --check,
# says whether the shipped one is still what the importer makes.
set -euo pipefail
bin=$(realpath "$1")
check=${2:-}
script=$0
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0

# keep_or_check NAME DIR: $work/NAME.yaml (its import's messages in $work/NAME.log) against DIR/NAME.yaml.
keep_or_check() {
  local name=$1 dir=$2
  if [[ "$check" == --check ]]; then
    if ! cmp -s "$work/$name.yaml" "$dir/$name.yaml"; then
      echo "convert: $dir/$name.yaml is not what the importer makes now (run $script $bin to remake it):" >&2
      diff "$dir/$name.yaml" "$work/$name.yaml" | head -20 >&2 || true
      status=1
    fi
  else
    mv "$work/$name.yaml" "$dir/$name.yaml"
    echo "wrote $dir/$name.yaml: $(grep "^import: $name:" "$work/$name.log" | sed "s/^import: $name: //")"
  fi
}

# finish WHAT: the verdict of a --check ("every shipped WHAT scenario is ..."), and the exit status.
finish() {
  [[ "$check" == --check && $status == 0 ]] && echo "convert: every shipped $1 scenario is what the importer makes"
  exit $status
}
