#!/usr/bin/env bash
# `cpack -G DEB`: one package named for the vendor, its Depends, its file list (all under
# /opt/upwash-VENDOR/, so the other vendor's package can be installed beside it); installed by
# dpkg into a scratch root, its programs run the paper scenario with the source and build trees hidden
# (lib.sh, run_installed). Runs inside tests/netns-run.
# usage: package_test.sh BUILD_DIR SOURCE_DIR VENDOR DOMAIN PROGRAM...
set -uo pipefail
main() {
  local build="$1" src="$2" vendor="$3" domain="$4"; shift 4
  source "$src/tests/install/lib.sh"
  tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
  local version name="upwash-$vendor" prefix="/opt/upwash-$vendor"
  version="$(sed -n 's/^set(CPACK_PACKAGE_VERSION "\(.*\)")$/\1/p' "$build/CPackConfig.cmake")"
  (cd "$tmp" && cpack --config "$build/CPackConfig.cmake" -G DEB -B "$tmp/pkg") > "$tmp/cpack.log" 2>&1
  local rc=$?
  check "cpack -G DEB exits 0" test "$rc" -eq 0
  [ "$rc" -eq 0 ] || tail -20 "$tmp/cpack.log"
  local deb
  deb="$(ls "$tmp"/pkg/*.deb 2>/dev/null)"
  check "one package" test "$(echo "$deb" | grep -c '\.deb$')" -eq 1
  check "file named for the vendor" test "$(basename "$deb")" = "${name}_${version}_$(dpkg --print-architecture).deb"
  check "package named for the vendor" test "$(dpkg-deb -f "$deb" Package)" = "$name"
  local depends
  depends="$(dpkg-deb -f "$deb" Depends)"
  echo "Depends: $depends"
  case "$vendor" in
    fastdds) vendor_libs=(libfastrtps libfastcdr) ;;
    cyclonedds) vendor_libs=(libddsc) ;;
  esac
  for lib in "${vendor_libs[@]}" libyaml-cpp libstdc++6 libc6; do
    check "Depends names $lib" grep -q "\(^\|, \)$lib" <<< "$depends"
  done
  check "every Depends is a Debian package this system knows" bash -c "
    for d in \$(echo '$depends' | tr ',' '\n' | sed 's/(.*//; s/|.*//; s/ //g'); do
      apt-cache show \"\$d\" > /dev/null 2>&1 || { echo \"unknown package \$d\"; exit 1; }
    done"
  dpkg-deb -c "$deb" | awk '{print $6}' | sed 's|^\./|/|' > "$tmp/files"
  check "every path is under $prefix/ (no path shared with another vendor's package)" \
    test -z "$(grep -Ev "^(/|/opt/|$prefix/.*)$" "$tmp/files")"
  mapfile -t expected < <(installed_files "$@" | tr ' ' '\n' | sed "s|^|$prefix/|")
  check "package holds programs, scenarios, DDS profiles, plot scripts" bash -c "
    for f in ${expected[*]}; do grep -qx \"\$f\" '$tmp/files' || { echo \"missing \$f\"; exit 1; }; done"
  # Installed by dpkg into a scratch root with a database of its own; the runtime libraries it
  # depends on are the host's (checked above to be Debian packages), hence --force-depends.
  local root="$tmp/root"
  mkdir -p "$root/var/lib/dpkg/info" "$root/var/lib/dpkg/updates" && touch "$root/var/lib/dpkg/status"
  dpkg --root="$root" --force-depends -i "$deb" > "$tmp/dpkg.log" 2>&1
  check "dpkg --root -i exits 0" test $? -eq 0
  check "dpkg lists it installed" bash -c "dpkg --root='$root' -l '$name' | grep -q '^ii  $name '"
  check "no packaged file names the source or build tree" no_tree_paths "$root" "$src" "$build"
  cp "$src/tests/integration/compare_runs.py" "$tmp/"
  hide_trees "$build" "$src"
  run_installed "$root$prefix" "$vendor" "$domain" "$tmp" "$@"
  finish
}
main "$@"
