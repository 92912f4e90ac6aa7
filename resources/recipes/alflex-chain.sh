#!/usr/bin/env bash
# The ALFLEX chain (docs/pipeline.md): every step starts from a point of an earlier step's
# result, named by a selector (FILE#SELECTOR); no file is edited by hand.
# Usage: resources/recipes/alflex-chain.sh [OUTPUT_DIR]   (SPINSCAPE=path/to/spinscape)
set -euo pipefail
spinscape="${SPINSCAPE:-spinscape}"
mkdir -p "${1:-out/alflex-chain}"
cd "${1:-out/alflex-chain}"

# 1. The trivial trim at Delta delta_e = 0 (delta_e = 3 deg): wings level, no rotation.
"$spinscape" trim --model alflex --condition equilibrium --set delta_e=3 --set delta_a=0 \
  --output trim.json
# 2. The aileron branches from that trim (its delta_e and delta_a come along), with the
#    disconnected rolling branches found by --discover.
"$spinscape" continue --model alflex --free delta_a=-20:20 --start trim.json --both --discover \
  --show p --special branch.json --output branch.csv
# 3. The fold curve from the first fold point (LP1), over the elevator.
"$spinscape" curve --from 'branch.json#LP1' --free delta_e=-2:8 --special fold.json --output fold.csv
# 4. The limit cycles born at the first Hopf point (HB1), its --from resolved like every
#    start; a short family (--max-steps) keeps the recipe quick (docs/cycles.md).
"$spinscape" cycles --from 'branch.json#HB1' --max-steps 30 --special cycles.json --output cycles.csv
# 5. A simulation from the steady roll nearest p = 300 deg/s (its delta_a and delta_e come
#    along), nudged by 5 deg/s of roll rate.
"$spinscape" simulate --model alflex --init 'branch.json#p=300' --perturb p=5 --duration 20 \
  --output roll.csv --events roll.json
# 6. The basins over the initial (p, r) at delta_a = 20 deg, with the equilibria the branches
#    end at there (the end points EP on the bound, so all at the same parameters).
"$spinscape" basin --model alflex --x p=-400:400:17 --y r=-60:60:9 --duration 20 \
  --equilibrium 'roll:branch.json#EP,delta_a=20,p=370' \
  --equilibrium 'trivial:branch.json#EP,delta_a=20,p=-65' --output basin.csv --json basin.json
