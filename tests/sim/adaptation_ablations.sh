#!/usr/bin/env bash
# The ablation table of dsn~f15-adaptation-diagnosis~1: each diagnostic parameter of `andi run --set`
# alone, against the design, with the claims' metrics: sim2's three RMS(Delta - nu_ad)/RMS(Delta)
# ratios after 1 s (criterion <= 0.25), sim2's RMS errors, the frame-rate share of sim2's nu_ad
# (beta), and sim1's max |beta| (departure when it passes 10 deg). Not a ctest test: it prints
# the table the item quotes. Usage: tests/sim/adaptation_ablations.sh [path to andi]
set -euo pipefail
andi=${1:-build/release/andi}
ablations=(
  "design|"
  "true E in place of E_hat|--set controller.true_error=1"
  "e-modification|--set controller.e_modification=1"
  "Gamma x 0.3|--set controller.gamma_scale=0.3"
  "Gamma x 3|--set controller.gamma_scale=3"
  "P x 3 (p_s only)|--set controller.p_scale.p_s=3"
  "P x 0.3 (all)|--set controller.p_scale.p_s=0.3 --set controller.p_scale.alpha=0.3 --set controller.p_scale.beta=0.3"
  "P x 3 (all)|--set controller.p_scale.p_s=3 --set controller.p_scale.alpha=3 --set controller.p_scale.beta=3"
  "NN input scales x 0.5|--set controller.nn_input_scale=0.5"
  "NN input scales x 2|--set controller.nn_input_scale=2"
  "control-quotient scales x 10|--set controller.control_quotient_scale=10"
  "control-quotient scales x 1e6|--set controller.control_quotient_scale=1e6"
  "V0 scale 0|--set controller.v0_scale=0"
  "V0 scale 2|--set controller.v0_scale=2"
  "k_obs 10|--set controller.observer_speed=10"
  "k_obs 100|--set controller.observer_speed=100"
  "no hedge (NN on)|--set controller.hedge=0"
  "NN in p_s only|--set controller.nn.alpha=0 --set controller.nn.beta=0"
  "NN in alpha only|--set controller.nn.p_s=0 --set controller.nn.beta=0"
  "NN in beta only|--set controller.nn.p_s=0 --set controller.nn.alpha=0"
  "no NN (PCH on)|--set controller.nn.p_s=0 --set controller.nn.alpha=0 --set controller.nn.beta=0"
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
