#!/usr/bin/env bash
# The F-111A chain (docs/pipeline.md): every step starts from a point of an earlier step's
# result, named by a selector (FILE#SELECTOR); no file is edited by hand.
# Usage: resources/recipes/f111a-chain.sh [OUTPUT_DIR]   (SPINSCAPE=path/to/spinscape)
set -euo pipefail
spinscape="${SPINSCAPE:-spinscape}"
mkdir -p "${1:-out/f111a-chain}"
cd "${1:-out/f111a-chain}"

# 1. Level flight at 20,000 ft and 500 ft/s: solves alpha, theta, delta_e and thrust.
"$spinscape" trim --model f111a --condition level --set h=20000 --set V=500 --output trim.json
# 2. The elevator branch from that trim: its thrust and delta_e come along.
"$spinscape" continue --model f111a --free delta_e=-25:10 --start trim.json --both --show alpha \
  --special branch.json --output branch.csv
# 3. The Hopf curve in (delta_e, delta_a) from the Hopf point where the trim's branch loses
#    stability (the HB nearest delta_e = -13.4 deg; HB1 would be the first one listed).
"$spinscape" curve --from 'branch.json#HB,delta_e=-13.4' --free delta_a=-10:10 --special hopf.json \
  --output hopf.csv
# 4. Spin search: equilibria from random starts at the controls of the branch point nearest
#    the elevator stop, delta_e = -25 deg (its thrust, delta_e, ... come along).
"$spinscape" trim --model f111a --multistart 32 --start 'branch.json#delta_e=-25' --output spins.json
# 5. The departure: a simulation from the branch point nearest delta_e = -14 deg, just past
#    the subcritical Hopf point, nudged by 1 deg of sideslip, with Warley's departure test.
"$spinscape" simulate --model f111a --init 'branch.json#delta_e=-14' --perturb beta=1 --duration 60 \
  --departure --output departure.csv --events departure.json
