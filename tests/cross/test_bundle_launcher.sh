#!/usr/bin/env bash
# bundle.launcher: the launcher starts a program from a complete bundle, and names the missing
# piece with exit code 127 when the loader or the program is gone; the bundle stays small.
#   test_bundle_launcher.sh BUNDLE_SCRIPT BUILD_DIR
BUNDLE="$1" BUILD="$2"
# shellcheck source=tests/cross/bundle_common.sh
source "$(dirname "$0")/bundle_common.sh"

make_bundle "$scratch/out" --no-tarball
root="$scratch/out/naokick-test"

# expect_missing PROGRAM PATH: PROGRAM exits 127 and its message names PATH.
expect_missing() {
  local rc=0
  "$root/bin/$1" --help >"$scratch/out.txt" 2>"$scratch/err.txt" || rc=$?
  [[ $rc == 127 ]] || fail "bin/$1 exited $rc, not 127, with $2 gone: $(cat "$scratch/err.txt")"
  grep -qF "$2" "$scratch/err.txt" || fail "bin/$1's message does not name $2: $(cat "$scratch/err.txt")"
  echo "bin/$1 without $2: exit 127, '$(cat "$scratch/err.txt")'"
}

"$root/bin/naokick-tool" --help >/dev/null || fail "bin/naokick-tool --help fails in a complete bundle"

# The programs link only what they use (docs/bundle.md#size): none of OpenCV's videoio, imgcodecs
# or highgui and nothing of their trees (FFmpeg, GStreamer, GDAL), and the bundle under 60 MB.
for lib in libopencv_videoio libopencv_imgcodecs libopencv_highgui libavcodec libgstreamer-1.0 libgdal; do
  if compgen -G "$root/lib/$lib.so*" >/dev/null; then fail "the bundle carries lib/$lib (docs/bundle.md#size)"; fi
done
size="$(du -sb "$root" | cut -f1)"
echo "bundle: $size bytes in $(find "$root" -type f | wc -l) files"
((size <= 60000000)) || fail "the bundle is $size bytes, over 60 MB; largest: $(ls -S "$root/lib" | head -5 | tr '\n' ' ')"
mv "$root/libexec/fakelola" "$scratch/"
expect_missing fakelola "$root/libexec/fakelola"
rm "$root/lib/ld-linux-x86-64.so.2"
expect_missing naokick-tool "$root/lib/ld-linux-x86-64.so.2"
echo "PASS"
