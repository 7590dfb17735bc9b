#!/usr/bin/env bash
# Runs a command under a fresh virtual X server (xvfb-run -a). The server's start is not part of
# what the test checks, so a run whose client could not connect to it ("bad X server connection",
# seen once under load in a parallel ctest) is retried, up to three attempts, and said so.
# Any other failure is returned as it is.
set -uo pipefail
log=$(mktemp)
trap 'rm -f "$log"' EXIT
for attempt in 1 2 3; do
  xvfb-run -a "$@" >"$log" 2>&1
  status=$?
  cat "$log"
  if [ $status -eq 0 ] || ! grep -q "bad X server connection" "$log"; then
    exit $status
  fi
  echo "with_xvfb.sh: attempt $attempt could not connect to the virtual X server; retrying" >&2
  sleep 2
done
exit $status
