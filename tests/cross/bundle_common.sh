# shellcheck shell=bash
# Sourced by the bundle tests: fail/skip, a scratch folder removed on exit (a bundle is tens of
# MB), and `make_bundle OUT [ARGS]` from the build under test.
set -euo pipefail

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
skip() {
  echo "SKIP: $*"
  exit 77 # SKIP_RETURN_CODE
}

scratch="$(mktemp -d "${TMPDIR:-/tmp}/naokick-bundle-test.XXXXXX")"
cleanup_hooks=()
cleanup() {
  for hook in "${cleanup_hooks[@]}"; do eval "$hook" || true; done
  rm -rf "$scratch"
}
trap cleanup EXIT

# make_bundle OUT [more cross/bundle arguments]: bundles BUILD (set by the caller) into OUT.
make_bundle() {
  local out="$1"
  shift
  local start=$SECONDS
  "$BUNDLE" --build "$BUILD" --out "$out" --version test "$@" >"$scratch/bundle.log" 2>&1 ||
    fail "cross/bundle failed: $(cat "$scratch/bundle.log")"
  echo "bundled in $((SECONDS - start)) s: $(tail -1 "$scratch/bundle.log")"
}
