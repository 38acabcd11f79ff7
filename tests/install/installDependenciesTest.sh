#!/usr/bin/env bash
# etc/installDependencies against a fake dpkg-query and apt-get (nothing is installed):
#   - all packages present: exits 0 without apt;
#   - libvtk9-dev missing: asks apt for it;
#   - libvtk9-dev missing and python3-paraview present (after `apt-get install paraview`): one
#     line naming the conflict, exit 1, apt never called.
# usage: installDependenciesTest.sh ETC
set -euo pipefail
script=$(cd "$1" && pwd)/installDependencies
fake=$(mktemp -d)
trap 'rm -rf "$fake"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# dpkg-query -W -f=... PACKAGE: "installed" unless PACKAGE is in $ABSENT.
cat > "$fake/dpkg-query" <<'EOS'
#!/bin/sh
for p in $ABSENT; do [ "$p" = "$3" ] && exit 1; done
printf 'install ok installed'
EOS
printf '#!/bin/sh\necho "apt-get $*" >> "%s/apt.log"\n' "$fake" > "$fake/apt-get"
printf '#!/bin/sh\nexec "$@"\n' > "$fake/sudo"
chmod +x "$fake"/*
run() { rm -f "$fake/apt.log"; env PATH="$fake:$PATH" ABSENT="$1" "$script" > "$fake/out" 2>&1; }

run "python3-paraview" || fail "all present: $(cat "$fake/out")"
[ ! -e "$fake/apt.log" ] || fail "all present, yet apt was called"

run "libvtk9-dev python3-paraview" || fail "libvtk9-dev missing: $(cat "$fake/out")"
grep -q 'install .*libvtk9-dev' "$fake/apt.log" || fail "libvtk9-dev missing, not asked of apt"

if run "libvtk9-dev"; then fail "the ParaView conflict passed"; fi
[ ! -e "$fake/apt.log" ] || fail "the ParaView conflict went to apt"
[ "$(wc -l < "$fake/out")" -eq 1 ] && grep -q 'python3-paraview.*conflicts with python3-vtk9' "$fake/out" \
    || fail "the ParaView conflict is not said in one line: $(cat "$fake/out")"
cat "$fake/out"
echo "OK"
