#!/bin/bash
# sievelab-gui refuses a floating-point option that is not a finite number (NaN passes CLI11's
# range checks): exit 2 and the option named, before any window opens (no display needed).
gui=$1
failures=0
for flags in "--draw-cost nan" "--min-fps nan" "--fps inf" "--speed-limit nan" "--run-for nan" "--timeout -inf"; do
  err=$("$gui" $flags --quit 2>&1 >/dev/null)
  status=$?
  if [ "$status" -ne 2 ] || ! grep -qF -- "${flags%% *}: not a finite number" <<<"$err"; then
    echo "FAIL: sievelab-gui $flags: exit $status (wanted 2): $err"
    failures=$((failures + 1))
  fi
done
exit $((failures > 0))
