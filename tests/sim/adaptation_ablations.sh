#!/usr/bin/env bash
# The ablation table of dsn~f15-adaptation-diagnosis~1: each diagnostic switch of `andi run`
# alone, against the design, with the claims' metrics: sim2's three RMS(Delta - nu_ad)/RMS(Delta)
# ratios after 1 s (criterion <= 0.25), sim2's RMS errors, the frame-rate share of sim2's nu_ad
# (beta), and sim1's max |beta| (departure when it passes 10 deg). Not a ctest test: it prints
# the table the item quotes. Usage: tests/sim/adaptation_ablations.sh [path to andi]
set -euo pipefail
andi=${1:-build/release/andi}
ablations=(
  "design|"
  "true E in place of E_hat|--diag-true-error"
  "e-modification|--diag-e-mod"
  "Gamma x 0.3|--diag-gamma-scale 0.3"
  "Gamma x 3|--diag-gamma-scale 3"
  "P x 3 (p_s only)|--diag-p-scale 3,1,1"
  "P x 0.3 (all)|--diag-p-scale 0.3,0.3,0.3"
  "P x 3 (all)|--diag-p-scale 3,3,3"
  "NN input scales x 0.5|--diag-nn-input-scale 0.5"
  "NN input scales x 2|--diag-nn-input-scale 2"
  "control-quotient scales x 10|--diag-control-quotient-scale 10"
  "control-quotient scales x 1e6|--diag-control-quotient-scale 1e6"
  "V0 scale 0|--v0-scale 0"
  "V0 scale 2|--v0-scale 2"
  "k_obs 10|--observer-speed 10"
  "k_obs 100|--observer-speed 100"
  "no hedge (NN on)|--diag-no-hedge"
  "NN in p_s only|--diag-nn p_s"
  "NN in alpha only|--diag-nn alpha"
  "NN in beta only|--diag-nn beta"
  "no NN (PCH on)|--diag-nn none"
)
field() { sed -n "s/.*$1 \([-0-9.naif]*\).*/\1/p" | head -1; }
echo "| ablation | sim2 ratio p_s | alpha | beta | sim2 RMS alpha error (deg) | RMS p_s error (deg/s) | frame-rate share of nu_ad beta | sim1 max abs beta (deg) |"
echo "|---|---|---|---|---|---|---|---|"
for entry in "${ablations[@]}"; do
  label=${entry%%|*}
  read -r -a args <<< "${entry#*|}"
  s2=$("${andi}" run sim2 "${args[@]}" 2>&1) || { echo "| ${label} | sim2 failed: $(echo "$s2" | tail -1) |"; continue; }
  rep=$("${andi}" run sim2 --adaptation-report "${args[@]}" 2>&1)
  s1=$("${andi}" run sim1 "${args[@]}" 2>&1) || s1="max |beta| failed"
  ratios=$(echo "$s2" | sed -n 's/.*after 1 s: p_s \([0-9.]*\), alpha \([0-9.]*\), beta \([0-9.]*\).*/\1 | \2 | \3/p')
  rms=$(echo "$s2" | sed -n 's/.*RMS error after 1 s: alpha \([0-9.]*\) deg, p_s \([0-9.]*\) deg\/s.*/\1 | \2/p')
  osc=$(echo "$rep" | awk -F'|' '$2 ~ /^ beta $/ {gsub(/ /, "", $11); print $11; exit}')
  beta1=$(echo "$s1" | sed -n 's/.*max |beta| \([0-9.]*\) deg.*/\1/p')
  echo "| ${label} | ${ratios} | ${rms} | ${osc} | ${beta1:-failed} |"
done
