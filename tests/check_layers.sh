#!/usr/bin/env bash
# The layers of the tree, checked on its includes: core includes nothing from the
# distributed layer, the backends or the apps; neither core nor the distributed layer
# includes MPI, whose header only the transport's sources see; a backend (and the example
# plugin) includes only the plugin SDK and the backend contract (dwmpc/solver/, and the
# kept storage its evaluation arrays are made of: dwmpc/util/kept_storage.hpp). Exits 1
# naming each offending line. Usage: check_layers.sh SOURCE_DIR
set -euo pipefail
root=${1:?usage: check_layers.sh SOURCE_DIR}
status=0
offend() { echo "layering: $1"; status=1; }
[[ -d $root/core && -d $root/backends ]] || { echo "check_layers.sh: $root is not the source tree"; exit 2; }
# The sources of each layer must exist, or the checks below would pass on nothing.
for d in core/src subsystems/src mpi/src backends/sqp plugins/example; do
  [[ -n $(find "$root/$d" -name '*.cpp' -print -quit) ]] || { echo "check_layers.sh: no sources in $d"; exit 2; }
done
while IFS= read -r line; do offend "core includes a higher layer: $line"; done < <(
  grep -rnE '#include [<"](dwmpc/(subsystems|app)/|backends/|apps/)' "$root/core" || true)
while IFS= read -r line; do offend "core or the distributed layer includes MPI: $line"; done < <(
  grep -rnE '#include [<"](mpi\.h|dwmpc/mpi/)' "$root/core" "$root/subsystems" || true)
while IFS= read -r line; do offend "mpi.h outside the transport's sources: $line"; done < <(
  grep -rnE '#include [<"]mpi\.h' "$root/mpi/include" "$root/apps" "$root/python" || true)
while IFS= read -r line; do offend "a backend includes more than the contract: $line"; done < <(
  grep -rnE '#include <dwmpc/' "$root/backends" "$root/plugins/example" |
    grep -vE '#include <dwmpc/(solver/[a-z_]+\.hpp|plugin\.hpp|util/kept_storage\.hpp)>' || true)
exit $status
