#!/usr/bin/env bash
# An unknown command is named, with exit 2, with or without --help after it; a known one still runs.
# Usage: unknown_command.sh CELLMAP
set -uo pipefail
cellmap=$1
fail=0
expect() {  # expect WHAT CODE PATTERN -- ARGS...
  local what=$1 code=$2 pattern=$3
  shift 4
  local out rc
  out=$("$cellmap" "$@" 2>&1)
  rc=$?
  if [ "$rc" != "$code" ] || ! grep -qE -- "$pattern" <<<"$out"; then
    echo "FAIL $what: exit $rc (want $code), output:"
    sed 's/^/  /' <<<"$out"
    fail=1
  fi
}
expect "unknown command" 2 "^error: unknown command 'frobnicate' \(the commands: run, validate, .*serve" -- frobnicate
expect "unknown command with --help" 2 "^error: unknown command 'frobnicate'" -- frobnicate --help
expect "unknown command after an option" 2 "^error: unknown command 'frobnicate'" -- -q frobnicate graph.yaml
expect "no command" 2 "A subcommand is required" --
expect "a known command's help" 0 "Validate a graph, then run it" -- run --help
expect "the main help" 0 "Subcommands:" -- --help
exit $fail
