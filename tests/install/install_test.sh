#!/usr/bin/env bash
# install_test.sh CMAKE BUILD_DIR: installs BUILD_DIR into a temporary prefix
# and checks that the installed program finds its installed assets from any
# working folder, and that a program without them says so (exit 2).
set -u
cmake_bin=$1
build=$2

tmp=$(mktemp -d "${TMPDIR:-/tmp}/hb-install-test.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
unset HAPTICBOARD_ASSETS

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

prefix=$tmp/prefix
assets=$prefix/share/hapticboard/assets
"$cmake_bin" --install "$build" --prefix "$prefix" >"$tmp/install.out" 2>&1 ||
  fail "cmake --install: $(cat "$tmp/install.out")"
[[ -x $prefix/bin/hapticboard ]] || fail "no $prefix/bin/hapticboard"
[[ -f $assets/levels/modified.json && -f $assets/meshes/board.obj ]] || fail "no assets in $assets"

work=$tmp/work
mkdir "$work" || fail "cannot make $work"
cd "$work" || fail "cannot enter $work"

# 1. the default level and a script from the installed assets, 0.5 s: header + 500 ticks
"$prefix/bin/hapticboard" run --stylus "scripted:$assets/scripts/demo_force.csv" --duration 0.5 \
  --log out.csv >run.out 2>&1 || fail "installed run exited $?: $(cat run.out)"
lines=$(wc -l <out.csv)
[[ $lines -eq 501 ]] || fail "out.csv has $lines lines, expected 501"

# 2. the default level is the installed one: a broken installed level is refused, naming it
cp "$assets/levels/modified.json" saved.json
echo '{ not json' >"$assets/levels/modified.json"
"$prefix/bin/hapticboard" run --stylus simulated --duration 0.5 >broken.out 2>&1
rc=$?
[[ $rc -eq 2 ]] || fail "a broken installed level gave exit $rc, expected 2: $(cat broken.out)"
grep -qF "$assets/levels/modified.json" broken.out ||
  fail "the error does not name the installed level: $(cat broken.out)"
cp saved.json "$assets/levels/modified.json"

# 3. the program copied to a prefix without share/: exit 2 naming the assets folder it looked for
mkdir -p "$tmp/bare/bin" && cp "$prefix/bin/hapticboard" "$tmp/bare/bin/"
"$tmp/bare/bin/hapticboard" run --stylus simulated --duration 0.5 --log bare.csv >bare.out 2>&1
rc=$?
[[ $rc -eq 2 ]] || fail "the program without assets gave exit $rc, expected 2: $(cat bare.out)"
grep -qF "$tmp/bare/share/hapticboard/assets" bare.out ||
  fail "the error does not name the assets folder: $(cat bare.out)"
grep -qF "HAPTICBOARD_ASSETS" bare.out || fail "the error does not name HAPTICBOARD_ASSETS: $(cat bare.out)"
[[ ! -e bare.csv ]] || fail "the refused run left bare.csv behind"
# an empty HAPTICBOARD_ASSETS counts as unset
HAPTICBOARD_ASSETS='' "$tmp/bare/bin/hapticboard" run --stylus simulated --duration 0.5 \
  >empty.out 2>&1
rc=$?
[[ $rc -eq 2 ]] || fail "an empty HAPTICBOARD_ASSETS gave exit $rc, expected 2"

# 4. ... and runs when HAPTICBOARD_ASSETS names the installed assets
HAPTICBOARD_ASSETS=$assets "$tmp/bare/bin/hapticboard" run --stylus simulated --duration 0.5 \
  --log env.csv >env.out 2>&1 || fail "with HAPTICBOARD_ASSETS: exit $?: $(cat env.out)"
lines=$(wc -l <env.csv)
[[ $lines -eq 501 ]] || fail "env.csv has $lines lines, expected 501"

echo "install test passed"
