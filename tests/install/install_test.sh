#!/usr/bin/env bash
# install_test.sh CMAKE BUILD_DIR: installs BUILD_DIR into a temporary prefix
# and checks that the installed program finds its installed assets from any
# working folder, and that a program without them says so (exit 2); and that
# the .delta.h5 logs' HDF5 plugin is installed where h5py can be pointed to it.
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

# 5. the .delta.h5 logs' HDF5 filter plugin under <prefix>/lib*/hdf5/plugin, and h5py reads
# the installed program's .delta.h5 with it on HDF5_PLUGIN_PATH (docs/log-format.md)
plugin=$(ls "$prefix"/lib*/hdf5/plugin/libhapticboard_h5delta.so 2>/dev/null | head -n1)
[[ -n $plugin ]] || fail "no libhapticboard_h5delta.so under $prefix/lib*/hdf5/plugin"
"$prefix/bin/hapticboard" run --stylus simulated --duration 0.5 --log d.delta.h5 >delta.out 2>&1 ||
  fail "installed run with --log d.delta.h5 exited $?: $(cat delta.out)"
if /usr/bin/python3 -c 'import h5py' 2>/dev/null; then
  HDF5_PLUGIN_PATH=$(dirname "$plugin") /usr/bin/python3 -c "
import h5py
with h5py.File('d.delta.h5', 'r') as f:
    t = f['t'][:]
    assert len(t) == 500 and t[-1] == 0.499, (len(t), t[-1])
" >h5py.out 2>&1 || fail "h5py cannot read d.delta.h5 with the installed plugin: $(cat h5py.out)"
fi

echo "install test passed"
