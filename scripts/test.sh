#!/usr/bin/env bash
# Install what is missing, build, and run the whole test suite (unit, 2-rank MPI, validation).
#   ./scripts/test.sh [ctest options, e.g. -L unit or -R hydrostatic]
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
install_dependencies
build_tsunagi
cd "$BUILD_DIR"
echo "== running the test suite"
# Tests declare how many cores they use (PROCESSORS), so ctest never runs more than the
# machine has at once.
ctest --output-on-failure --timeout 1200 -j "$JOBS" "$@"
