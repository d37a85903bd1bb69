#!/usr/bin/env bash
# expect.sh EXIT_CODE REGEX [--absent REGEX] -- COMMAND...
# Runs COMMAND; passes only if it exits with EXIT_CODE and its combined output matches REGEX
# (grep -E) and, with --absent, does not match that one. ctest's PASS_REGULAR_EXPRESSION alone
# would ignore the exit code.
set -u
want_code=$1; want_regex=$2; shift 2
absent=""
if [ "${1:-}" = "--absent" ]; then absent=$2; shift 2; fi
[ "${1:-}" = "--" ] && shift
output=$("$@" 2>&1); code=$?
printf '%s\n' "$output"
if [ "$code" != "$want_code" ]; then
  echo "expect.sh: exit code $code, expected $want_code" >&2; exit 1
fi
if ! grep -Eq -- "$want_regex" <<<"$output"; then
  echo "expect.sh: output does not match: $want_regex" >&2; exit 1
fi
if [ -n "$absent" ] && grep -Eq -- "$absent" <<<"$output"; then
  echo "expect.sh: output matches what must be absent: $absent" >&2; exit 1
fi
exit 0
