#!/usr/bin/env bash
# bundle.empty_root: the bundle alone in an empty root (chroot: no /usr, no /lib64, no /proc,
# no shell) stands naokick up against the build's fakelola outside, sits it down and exits.
#   test_bundle_empty_root.sh BUNDLE_SCRIPT BUILD_DIR FAKELOLA
BUNDLE="$1" BUILD="$2" FAKELOLA="$3"
# shellcheck source=tests/cross/bundle_common.sh
source "$(dirname "$0")/bundle_common.sh"

# chroot as root, else in a user namespace; `chroot DIR /nonexistent` exits 127 once the
# chroot itself worked (the command is what is missing), 125 when it was refused.
mkdir "$scratch/probe"
if [[ "$(id -u)" == 0 ]] && { chroot "$scratch/probe" /nonexistent 2>/dev/null; [[ $? == 127 ]]; }; then
  in_root=(chroot)
elif { unshare -r chroot "$scratch/probe" /nonexistent 2>/dev/null; [[ $? == 127 ]]; }; then
  in_root=(unshare -r chroot)
else
  skip "cannot chroot: not root and no user namespaces (unshare -r)"
fi
echo "running inside with: ${in_root[*]}"

make_bundle "$scratch/out" --no-tarball
root="$scratch/root"
mkdir "$root"
mv "$scratch/out/naokick-test"/* "$root/"
mkdir -p "$root/run/lola"

# Nothing in the root but the bundle: whatever runs there loads only the bundle's files.
actual="$(find "$root" -mindepth 1 -maxdepth 1 -printf '%f\n' | LC_ALL=C sort | tr '\n' ' ')"
expected="SHA256SUMS VERSION bin config lib libexec manifest.json run "
[[ "$actual" == "$expected" ]] || fail "the root holds '$actual', not just '$expected'"
for p in usr lib64 etc proc bin/sh; do [[ ! -e "$root/$p" ]] || fail "$root/$p exists"; done

# Config is found inside: naokick-tool reads nao_v6.yaml from /config through the launcher's
# NAOKICK_CONFIG_DIR, and fails when that points elsewhere.
fk="$("${in_root[@]}" "$root" /bin/naokick-tool fk --leg left --joints 0,0,0,0,0,0 2>&1)" ||
  fail "naokick-tool fk in the empty root: $fk"
echo "$fk"
grep -q "left sole" <<<"$fk" || fail "naokick-tool fk printed no pose"
if NAOKICK_CONFIG_DIR=/no-such-config "${in_root[@]}" "$root" /bin/naokick-tool fk --leg left \
  --joints 0,0,0,0,0,0 >/dev/null 2>&1; then
  fail "naokick-tool fk succeeded without its config; the check above proves nothing"
fi

sock="$root/run/lola/lola.sock"
"$FAKELOLA" --echo --socket "$sock" --exit-on-disconnect --frames 20000 \
  --report "$scratch/fake.json" --config "$BUILD/config" >"$scratch/fake.txt" 2>&1 &
fake_pid=$!
cleanup_hooks+=("kill $fake_pid 2>/dev/null")
for _ in $(seq 500); do [[ -S "$sock" ]] && break; sleep 0.01; done
[[ -S "$sock" ]] || fail "fakelola made no socket: $(cat "$scratch/fake.txt")"

rc=0
timeout 120 "${in_root[@]}" "$root" /bin/naokick --lola /run/lola/lola.sock --stand \
  --max-frames 400 --report /run/lola/naokick.json >"$scratch/nao.txt" 2>&1 || rc=$?
fake_rc=0
timeout 10 tail --pid="$fake_pid" -f /dev/null || fail "fakelola did not stop when naokick left"
wait "$fake_pid" || fake_rc=$?
[[ $rc == 0 ]] || fail "naokick in the empty root exited $rc: $(tail -20 "$scratch/nao.txt")"
[[ $fake_rc == 0 ]] || fail "fakelola exited $fake_rc: $(tail -20 "$scratch/fake.txt")"
[[ -f "$root/run/lola/naokick.json" ]] || fail "naokick wrote no report inside the root"

# The same checks as tests/integration/test_stand_sit.cpp, on the reports.
python3 - "$root/run/lola/naokick.json" "$scratch/fake.json" <<'PY'
import json, sys
nao, fake = (json.load(open(p)) for p in sys.argv[1:3])
print("naokick:", json.dumps(nao))
print("fakelola:", json.dumps(fake))
errors = []
if nao["exit"] != "finished": errors.append(f"naokick exit {nao['exit']!r}")
if nao["final_max_stiffness"] != 0: errors.append(f"final stiffness {nao['final_max_stiffness']}")
if nao["frames_answered"] < 400: errors.append(f"{nao['frames_answered']} frames answered")
if fake["replies_valid"] < 400: errors.append(f"{fake['replies_valid']} valid replies")
if fake["missed_cycles"] > 2: errors.append(f"{fake['missed_cycles']} missed cycles")
# A reply can straddle a deadline fakelola itself missed (the VM took the CPU away for a whole
# cycle: deadlines_skipped); it then counts as an extra reply. That much is the host's, not
# the bundle's; any other invalid reply fails.
extra_allowed = fake.get("deadlines_skipped", 0)
for k, n in fake["invalid_replies"].items():
    if n != 0 and not (k == "extra_replies" and n <= extra_allowed):
        errors.append(f"{n} invalid replies: {k}")
if errors: sys.exit("FAIL: " + "; ".join(errors))
PY
echo "PASS: naokick ran from the bundle alone in an empty root"
