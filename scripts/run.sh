#!/usr/bin/env bash
# Install what is missing, build, and run a scene with mpirun.
#   ./scripts/run.sh                          the default scene (dam break with a floating box, 2 ranks)
#   ./scripts/run.sh SCENE.yaml [RANKS] [tsunagi options and PETSc options...]
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
install_dependencies
build_tsunagi

scene="${1:-$TSUNAGI_ROOT/input/default.yaml}"
ranks="${2:-2}"
shift $(( $# > 2 ? 2 : $# )) || true
echo "== running $scene on $ranks MPI ranks"
cd "$TSUNAGI_ROOT"
exec mpirun -n "$ranks" --oversubscribe "$BUILD_DIR/tsunagi" "$scene" "$@"
