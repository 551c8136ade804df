#!/usr/bin/env bash
# jitter.short: naokick-tool jitter for 2500 frames under --load other-core. Exit 77 (CTest's
# skip) only when stress-ng or cyclictest is not installed; otherwise the tool's own exit code:
# 0 pass, 1 more than 0.2 % (5) missed cycles or a failed run, 2 a start error.
set -euo pipefail
tool="$1" bin="$2" out="$3"
for program in stress-ng cyclictest; do
  if ! command -v "$program" >/dev/null; then
    echo "jitter.short: skipped, '$program' is not installed (scripts/setup installs it)"
    exit 77
  fi
done
exec "$tool" jitter --frames 2500 --load other-core --name short --out "$out" --bin "$bin" \
  --max-missed-fraction 0.002
