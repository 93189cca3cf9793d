# Sourced by the golden tests with TERRACE SOURCE_DIR as $1 $2: runs from the
# source folder, with a temporary folder $tmp removed on exit.
terrace=$1
src=$2
cd "$src" || exit 1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
manifest_entries() { python3 tests/golden/manifest_entries.py "$@"; }
# The log hash of an MCAP file, from `terrace info --json`.
log_hash() { "$terrace" info "$1" --json | sed -n 's/.*"hash":"\([0-9a-f]*\)".*/\1/p'; }
