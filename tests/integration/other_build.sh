# shellcheck shell=bash
# The other DDS vendor's build, for the tests that run one run on both vendors. Source it, then
#   other_vendor_build LAUNCHER SOURCE_DIR
# sets own (LAUNCHER's vendor), other (the next vendor of common/dds/VENDORS) and other_build
# (SOURCE_DIR/build/test-OTHER, which tests/run builds before it tests); without that build it
# says so and exits 77 (ctest's SKIP_RETURN_CODE for these tests).
other_vendor_build() {
  own=$("$1" --version | awk '/^DDS vendor:/ {print $3}')
  other=$(grep -v '^#' "$2/common/dds/VENDORS" | grep -vx "$own" | head -1)
  other_build="$2/build/test-$other"
  if [ ! -x "$other_build/services/launch/upwash-launch" ]; then
    echo "SKIPPED: no $other build in $other_build (tests/run builds it before testing)"; exit 77
  fi
}
