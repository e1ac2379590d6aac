#!/usr/bin/env bash
# Times Pinocchio's C++ library on the bundled URDF models, the same way `cargo xtask bench rbd`
# times tether-rbd (see scripts/bench_pinocchio.cpp for the method). Prints JSON
# {"MODEL": {"ALGORITHM": median_ns_per_call}} on stdout.
#
# Needs: the PyPI `pin` package (Pinocchio 4.1 with its C++ headers and libraries under the cmeel
# prefix: `pip install pin==4.1.0`; its Python bindings parse the URDF files), Eigen 3.4 headers
# (`apt-get install libeigen3-dev`), g++.
# Usage: scripts/bench_pinocchio.sh [OUTPUT_BINARY]
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"
models="$root/models"
binary="${1:-$root/target/bench_pinocchio}"

prefix="$(python3 -c 'import cmeel, os; print(os.path.join(os.path.dirname(os.path.dirname(cmeel.__file__)), "cmeel.prefix"))')"
if [[ ! -f "$prefix/include/pinocchio/config.hpp" ]]; then
  echo "Pinocchio headers not found under $prefix (pip install pin==4.1.0)" >&2
  exit 1
fi
eigen="/usr/include/eigen3"
if [[ ! -f "$eigen/Eigen/Core" ]]; then
  echo "Eigen headers not found in $eigen (apt-get install libeigen3-dev)" >&2
  exit 1
fi

mkdir -p "$(dirname "$binary")"
# Compiling takes minutes: rebuild only when the source is newer than the binary.
if [[ ! -x "$binary" || "$here/bench_pinocchio.cpp" -nt "$binary" ]]; then
  g++ -std=c++17 -O3 -march=native -DNDEBUG \
    -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 \
    -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12 \
    -I"$prefix/include" -isystem "$eigen" \
    "$here/bench_pinocchio.cpp" -o "$binary" \
    -L"$prefix/lib" -Wl,-rpath,"$prefix/lib" -lboost_serialization
fi

# MODEL:FRAME[:ff] entries (override with BENCH_MODELS="name:frame[:ff] ..."): the same models
# and end-effector frames as xtask/src/bench_rbd.rs; `:ff` loads the URDF with a free-flyer root
# joint, `buildModelFromUrdf(urdf, JointModelFreeFlyer())`, as tether-rbd's
# `Model::from_urdf_file_with_free_flyer`. Each URDF is parsed by Pinocchio's Python bindings and
# handed to the benchmark as a serialised model.
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
args=()
default_models="puma560:flange planar2:tip planar3:tip panda:ee humanoid:l_palm:ff"
default_models+=" binary_tree384:tip chain384:tip"
for entry in ${BENCH_MODELS:-$default_models}; do
  IFS=: read -r name frame base <<<"$entry"
  urdf="$models/$name.urdf"
  if [[ ! -f "$urdf" ]]; then
    echo "missing model $urdf" >&2
    exit 1
  fi
  python3 -c '
import sys, pinocchio
urdf, out, base = sys.argv[1:]
if base == "ff":
    model = pinocchio.buildModelFromUrdf(urdf, pinocchio.JointModelFreeFlyer())
else:
    model = pinocchio.buildModelFromUrdf(urdf)
model.saveToText(out)' "$urdf" "$work/$name.txt" "${base:-}"
  args+=("$name" "$work/$name.txt" "$frame")
done
"$binary" "${args[@]}"
