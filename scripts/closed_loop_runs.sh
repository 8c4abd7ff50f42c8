#!/usr/bin/env bash
# The closed-loop evaluation of docs/results.md, shard by shard, in priority order: each shard is
# every 6th episode of the five ETH/UCY episode sets (20 per scene, 100 episodes) for one method.
# Resumable: `covnav run` skips episodes already in a shard's file, so rerunning this script
# continues where it stopped. Wall times go to results/closed_loop/wall_times.tsv.
#
# Usage: [GROUP=eth_ucy|synthetic|sampled|reactive|tracker|arrival_crossing|arrival_replace|
#   arrival_crossing_reactive|arrival_crossing_sampled|arrival_replace_reactive|...]
#   [ONLY="label ..."] scripts/closed_loop_runs.sh
#   [SHARD...] (default GROUP eth_ucy, shards 0 1 2 of 6). synthetic: the crossing and plaza sets;
#   sampled: the ETH/UCY sets with pedestrians drawn from the predictions (self-consistency);
#   reactive: the ETH/UCY sets with pedestrians simulated by the SFM, reacting to the robot;
#   tracker: the ETH/UCY sets seen through a tracker model (--tracker-*, docs/closed_loop.md).
#   arrival_crossing, arrival_replace: issue 32's rows, one promise per drive (--risk-budget), on
#   the crossing sets (shards of 6: 100 episodes each) and the replace-a-pedestrian sets (shards
#   of 5: 100 episodes each); the main rows are shards 0 1 2 of either. With the suffix _reactive
#   or _sampled the pedestrians react to the robot (SFM) or follow draws of the predictions.
#   ONLY: run just these method labels (two disjoint ONLY lists run side by side on two cores).
#   "_sd_" labels plan under the shared-draw chain bound (--risk-temporal shared-draw).
#   Since session 12 the episode sets themselves carry the planner's new defaults (shared-draw,
#   horizon 2.4 s, risk weight 10; docs/planner.md, "Defaults"): the rows committed before were
#   made with the sets' earlier planner line (any, 4.8 s, 100: `git show c5eef21:<set>`), and a
#   row without --risk-temporal now plans under shared-draw.
# Runs one job at a time under nice (a shared 2-core machine); for a cluster see
# docs/closed_loop.md (Slurm array, GNU parallel).
set -uo pipefail
cd "$(dirname "$0")/.."
covnav=${COVNAV:-build/bin/covnav}
group=${GROUP:-eth_ucy}
out=results/closed_loop/$group
sets=(scenarios/data/closed_loop/{eth,hotel,univ,zara1,zara2}.yaml)
[ "$group" = synthetic ] && sets=(scenarios/data/closed_loop/{crossing,plaza}.yaml)
[[ "$group" == arrival_replace* ]] &&
  sets=(scenarios/data/closed_loop/{eth,hotel,univ,zara1,zara2}_replace.yaml)
nshards=6
[[ "$group" == arrival_replace* ]] && nshards=5
extra=()
[[ "$group" == sampled || "$group" == arrival_*_sampled ]] && extra=(--motion sampled)
[[ "$group" == reactive || "$group" == arrival_*_reactive ]] && extra=(--motion reactive)
mkdir -p "$out"
times=results/closed_loop/wall_times.tsv
[ -s "$times" ] || printf 'method\tshard\tepisodes\twall_s\tfinished_utc\n' > "$times"

# method label, then the covnav run flags
if [ "$group" = eth_ucy ]; then
  methods=(
    "oracle_d0.05|--predictor oracle --delta 0.05"
    "cv_d0.05|--predictor cv --delta 0.05"
    "covnet_d0.05|--predictor covnet --delta 0.05"
    "sfm_fp_d0.05|--predictor sfm_fp --delta 0.05"
    "covnet_gsm_d0.05|--predictor covnet_gsm --delta 0.05"
    "covnet_ogsm_d0.05|--predictor covnet_ogsm --delta 0.05"
    "covnet_gsm_d0.01|--predictor covnet_gsm --delta 0.01"
    "covnet_cal_d0.05|--predictor covnet_cal --delta 0.05"
    "social_lstm_d0.05|--predictor social_lstm --delta 0.05"
    "trajectron_d0.05|--predictor trajectron --delta 0.05"
    "covnet_cal_d0.01|--predictor covnet_cal --delta 0.01"
    "none|--predictor none"
    "cv_margin0.3|--predictor cv --risk-model margin:0.3"
    "oracle_d0.01|--predictor oracle --delta 0.01"
    "cv_d0.01|--predictor cv --delta 0.01"
    "covnet_d0.01|--predictor covnet --delta 0.01"
    "sfm_fp_d0.01|--predictor sfm_fp --delta 0.01"
    "cv_margin0.1|--predictor cv --risk-model margin:0.1"
    "cv_margin0.2|--predictor cv --risk-model margin:0.2"
    "cv_margin0.4|--predictor cv --risk-model margin:0.4"
    "cv_margin0.5|--predictor cv --risk-model margin:0.5"
    "cv_margin0.6|--predictor cv --risk-model margin:0.6"
    # the conformal set constraint (issue 11): alpha 0.02 per agent and grid instant, the
    # smallest level every split's calibration pedestrians support is 0.0132 (univ)
    "covnet_conf_set0.02|--predictor covnet_conf --risk-model set:0.02"
    "cv_conf_set0.02|--predictor cv_conf --risk-model set:0.02"
    "cv_sd_d0.05|--predictor cv --delta 0.05 --risk-temporal shared-draw"
    "oracle_sd_d0.05|--predictor oracle --delta 0.05 --risk-temporal shared-draw"
    "sfm_fp_sd_d0.05|--predictor sfm_fp --delta 0.05 --risk-temporal shared-draw"
    "covnet_gsm_sd_d0.05|--predictor covnet_gsm --delta 0.05 --risk-temporal shared-draw"
    # every other registered predictor (recommended is covnet_gsm; the sfm_*gtgoal oracles need
    # the true future of the evaluation windows and have no loop form)
    "linear_d0.05|--predictor linear --delta 0.05"
    "linear_d0.01|--predictor linear --delta 0.01"
    "sfm_cvgoal_d0.05|--predictor sfm_cvgoal --delta 0.05"
    "sfm_cvgoal_d0.01|--predictor sfm_cvgoal --delta 0.01"
    "sfm_fp_cvgoal_d0.05|--predictor sfm_fp_cvgoal --delta 0.05"
    "sfm_fp_cvgoal_d0.01|--predictor sfm_fp_cvgoal --delta 0.01"
    "sfm_fp_q_cvgoal_d0.05|--predictor sfm_fp_q_cvgoal --delta 0.05"
    "sfm_fp_q_cvgoal_d0.01|--predictor sfm_fp_q_cvgoal --delta 0.01"
    "sfm_goal_d0.05|--predictor sfm_goal --delta 0.05"
    "sfm_goal_d0.01|--predictor sfm_goal --delta 0.01"
    "sfm_fp_q_d0.05|--predictor sfm_fp_q --delta 0.05"
    "sfm_fp_q_d0.01|--predictor sfm_fp_q --delta 0.01"
    "covnet_k_d0.05|--predictor covnet_k --delta 0.05"
    "covnet_k_d0.01|--predictor covnet_k --delta 0.01"
    "covnet_cv_d0.05|--predictor covnet_cv --delta 0.05"
    "covnet_cv_d0.01|--predictor covnet_cv --delta 0.01"
    "covnet_mix_d0.05|--predictor covnet_mix --delta 0.05"
    "covnet_mix_d0.01|--predictor covnet_mix --delta 0.01"
    "covnet_conf_d0.05|--predictor covnet_conf --delta 0.05"
    "covnet_conf_d0.01|--predictor covnet_conf --delta 0.01"
    "covnet_aci_d0.05|--predictor covnet_aci --delta 0.05"
    "covnet_aci_d0.01|--predictor covnet_aci --delta 0.01"
    "cv_gsm_d0.05|--predictor cv_gsm --delta 0.05"
    "cv_gsm_d0.01|--predictor cv_gsm --delta 0.01"
    "cv_conf_d0.05|--predictor cv_conf --delta 0.05"
    "cv_conf_d0.01|--predictor cv_conf --delta 0.01"
    "cv_aci_d0.05|--predictor cv_aci --delta 0.05"
    "cv_aci_d0.01|--predictor cv_aci --delta 0.01"
    "cv_ogsm_d0.05|--predictor cv_ogsm --delta 0.05"
    "cv_ogsm_d0.01|--predictor cv_ogsm --delta 0.01"
    "social_lstm_sampled_d0.05|--predictor social_lstm_sampled --delta 0.05"
    "social_lstm_sampled_d0.01|--predictor social_lstm_sampled --delta 0.01"
    "trajectron_top_d0.05|--predictor trajectron_top --delta 0.05"
    "trajectron_top_d0.01|--predictor trajectron_top --delta 0.01"
    "covnet_ogsm_d0.01|--predictor covnet_ogsm --delta 0.01"
    "social_lstm_d0.01|--predictor social_lstm --delta 0.01"
    "trajectron_d0.01|--predictor trajectron --delta 0.01"
  )
elif [[ "$group" == arrival_*_reactive || "$group" == arrival_*_sampled ]]; then
  # Issue 32's groups of moving pedestrians (100 episodes: shard 0); the oracle replays only.
  # main names covnet_gsm, the recommended predictor until session 17.
  methods=(
    "main|--predictor covnet_gsm --predictor cv --predictor sfm_fp --predictor social_lstm --risk-budget 0.05 --risk-budget 0.01"
    # the recommended predictor since session 17 (issue 28's selection rule)
    "igsm|--predictor covnet_igsm --risk-budget 0.05 --risk-budget 0.01"
    # since session 19: the executed part within the allocation, the whole plan within 0.3
    "igsm_p03|--predictor covnet_igsm --risk-budget 0.05 --risk-budget 0.01"
    "main_p03|--predictor covnet_gsm --predictor cv --predictor sfm_fp --predictor social_lstm --risk-budget 0.05 --risk-budget 0.01"
    # since session 20: calibrated births (a walker seen once) and the candidates as escapes
    "igsm_s20|--predictor covnet_igsm --risk-budget 0.05 --risk-budget 0.01"
    # session 22: covnet_gsm's means with no spread beside covnet_gsm, the same binary
    # (truemean_ needs replayed pedestrians)
    "split_s22|--predictor sharp_covnet_gsm --predictor covnet_gsm --risk-budget 0.05"
  )
  # sampled pedestrians follow draws of the robot's predictions: none has none to draw from
  [[ "$group" == *_reactive ]] && methods+=("none|--predictor none")
elif [ "$group" = arrival_crossing ] || [ "$group" = arrival_replace ]; then
  # Issue 32's main rows: the drive's risk budget D per drive (docs/planner.md, "One promise per
  # drive"), the predictors of the issue, then the references.
  methods=(
    "main|--predictor covnet_gsm --predictor cv --predictor sfm_fp --predictor social_lstm --predictor oracle --risk-budget 0.05 --risk-budget 0.01"
    "none|--predictor none"
    "cv_margin|--predictor cv --risk-model margin:0.1 --risk-model margin:0.3 --risk-model margin:0.5"
    # issue 28's online scale mixture (incremental updater), both budgets, shards 0 1 2
    "igsm|--predictor covnet_igsm --risk-budget 0.05 --risk-budget 0.01"
    # the other predictors, 100 episodes (shard 0)
    "others|--predictor covnet --predictor covnet_mix --predictor covnet_ogsm --predictor trajectron --predictor linear --predictor sfm_goal --risk-budget 0.05"
    # since session 19 each plan's executed part is held to the allocation and the whole plan to
    # 0.3 (NavigationLoopOptions::budget_plan_delta, the default): the rows above, made with the
    # binaries before it, held the whole plan within the allocation
    "igsm_p03|--predictor covnet_igsm --risk-budget 0.05 --risk-budget 0.01"
    "main_p03|--predictor covnet_gsm --predictor cv --predictor sfm_fp --predictor social_lstm --predictor oracle --risk-budget 0.05 --risk-budget 0.01"
    # since session 20: a walker seen once has the variance of an unknown velocity (the
    # CovarianceNet family), and the candidates compete as escapes
    "igsm_s20|--predictor covnet_igsm --risk-budget 0.05 --risk-budget 0.01"
    "gsm_s20|--predictor covnet_gsm --risk-budget 0.05 --risk-budget 0.01"
    "main_s20|--predictor cv --predictor sfm_fp --predictor social_lstm --predictor oracle --risk-budget 0.05 --risk-budget 0.01"
    # session 22, a diagnosis: covnet_gsm's spread around the true means, and its means with no
    # spread (docs/closed_loop.md, "Mean against spread"); covnet_gsm and the oracle are gsm_s20
    # and main_s20
    "split_s22|--predictor truemean_covnet_gsm --predictor sharp_covnet_gsm --risk-budget 0.05 --risk-budget 0.01"
    "split_cv_s22|--predictor truemean_cv --predictor sharp_cv --risk-budget 0.05 --risk-budget 0.01"
    # ... and covnet_gsm's spread narrowed around the true means (sigma x 0.5, x 0.25)
    "spread_s22|--predictor truemean0.5_covnet_gsm --predictor truemean0.25_covnet_gsm --risk-budget 0.05"
    # ... and covnet's own single Gaussian (no heavy components) around the true means
    "tails_s22|--predictor truemean_covnet --predictor covnet --risk-budget 0.05"
    # session 23 (issue 28): the recommended predictor learning each step once its time has
    # passed (--reveal-each-step), against igsm_s20 (whole predictions, 4.8 s later)
    "igsm_each_s23|--predictor covnet_igsm --risk-budget 0.05 --risk-budget 0.01 --reveal-each-step"
  )
elif [ "$group" = synthetic ]; then
  # Since session 18 the shipped crossing and plaza sets have walkers who come in from outside;
  # the rows made with the earlier sets are in results/closed_loop/synthetic_edge_s9.
  methods=(
    "covnet_igsm_d0.05|--predictor covnet_igsm --delta 0.05"
    "oracle_d0.05|--predictor oracle --delta 0.05"
    "cv_d0.05|--predictor cv --delta 0.05"
    "covnet_d0.05|--predictor covnet --delta 0.05"
    "sfm_fp_d0.05|--predictor sfm_fp --delta 0.05"
    "covnet_gsm_d0.05|--predictor covnet_gsm --delta 0.05"
    "none|--predictor none"
  )
elif [ "$group" = reactive ]; then
  methods=(
    "cv_d0.05|--predictor cv --delta 0.05"
    "covnet_gsm_d0.05|--predictor covnet_gsm --delta 0.05"
    "sfm_fp_d0.05|--predictor sfm_fp --delta 0.05"
    "none|--predictor none"
  )
elif [ "$group" = tracker ]; then
  # The loop through a tracker (issue 30): the recommended predictor and cv at each setting alone;
  # "perfect" is no tracker. The committed folders hold shards 0/12 and 6/12 of these (the same
  # episodes as shard 0 of 6, split over two workers; an episode is the same in any shard).
  methods=(
    "perfect_recommended|--predictor recommended --delta 0.05"
    "perfect_cv|--predictor cv --delta 0.05"
    "noise0.2_recommended|--predictor recommended --delta 0.05 --tracker-noise 0.2"
    "noise0.2_cv|--predictor cv --delta 0.05 --tracker-noise 0.2"
    "dropout0.3_recommended|--predictor recommended --delta 0.05 --tracker-dropout 0.3"
    "dropout0.3_cv|--predictor cv --delta 0.05 --tracker-dropout 0.3"
    "latency300_recommended|--predictor recommended --delta 0.05 --tracker-latency-ms 300"
    "latency300_cv|--predictor cv --delta 0.05 --tracker-latency-ms 300"
    "range6_recommended|--predictor recommended --delta 0.05 --tracker-range 6"
    "range6_cv|--predictor cv --delta 0.05 --tracker-range 6"
    "ghosts1_recommended|--predictor recommended --delta 0.05 --tracker-ghosts 1"
    "ghosts1_cv|--predictor cv --delta 0.05 --tracker-ghosts 1"
    "noise0.1_recommended|--predictor recommended --delta 0.05 --tracker-noise 0.1"
    "noise0.1_cv|--predictor cv --delta 0.05 --tracker-noise 0.1"
    "noise0.05_recommended|--predictor recommended --delta 0.05 --tracker-noise 0.05"
    "noise0.05_cv|--predictor cv --delta 0.05 --tracker-noise 0.05"
    "dropout0.1_recommended|--predictor recommended --delta 0.05 --tracker-dropout 0.1"
    "dropout0.1_cv|--predictor cv --delta 0.05 --tracker-dropout 0.1"
    "latency100_recommended|--predictor recommended --delta 0.05 --tracker-latency-ms 100"
    "latency100_cv|--predictor cv --delta 0.05 --tracker-latency-ms 100"
    "range10_recommended|--predictor recommended --delta 0.05 --tracker-range 10"
    "range10_cv|--predictor cv --delta 0.05 --tracker-range 10"
    "noise0.2_inflate0.2_recommended|--predictor recommended --delta 0.05 --tracker-noise 0.2 --tracker-inflate 0.2"
    "noise0.2_inflate0.2_cv|--predictor cv --delta 0.05 --tracker-noise 0.2 --tracker-inflate 0.2"
    "noise0.1_inflate0.1_recommended|--predictor recommended --delta 0.05 --tracker-noise 0.1 --tracker-inflate 0.1"
    "noise0.1_inflate0.1_cv|--predictor cv --delta 0.05 --tracker-noise 0.1 --tracker-inflate 0.1"
  )
else
  methods=(
    "cv_d0.05|--predictor cv --delta 0.05"
    "covnet_d0.05|--predictor covnet --delta 0.05"
    "sfm_fp_d0.05|--predictor sfm_fp --delta 0.05"
    "covnet_gsm_d0.05|--predictor covnet_gsm --delta 0.05"
  )
fi
# ONLY must name labels of this group: a mistyped label would otherwise run nothing, silently.
if [ -n "${ONLY:-}" ]; then
  known=" "
  for m in "${methods[@]}"; do known+="${m%%|*} "; done
  for want_label in $ONLY; do
    if [[ "$known" != *" $want_label "* ]]; then
      echo "closed_loop_runs: ONLY names '$want_label', not a method of GROUP=$group (known:$known)" >&2
      exit 2
    fi
  done
fi
# The rows one method's flags make: predictors x (deltas and budgets) x risk models, at least 1 each.
rows_of() {
  local np nd nm
  np=$(grep -o -- '--predictor ' <<< "$1" | wc -l)
  nd=$(grep -o -- '--delta \|--risk-budget ' <<< "$1" | wc -l)
  nm=$(grep -o -- '--risk-model ' <<< "$1" | wc -l)
  echo $(( (np > 0 ? np : 1) * (nd > 0 ? nd : 1) * (nm > 0 ? nm : 1) ))
}
shards=("$@")
[ ${#shards[@]} -gt 0 ] || shards=(0 1 2)
for shard in "${shards[@]}"; do
  for m in "${methods[@]}"; do
    label=${m%%|*}
    flags=${m#*|}
    if [ -n "${ONLY:-}" ] && [[ " $ONLY " != *" $label "* ]]; then continue; fi
    file="$out/$label/episodes_${shard}of${nshards}.jsonl"
    want=$(( ${#sets[@]} * 20 * $(rows_of "$flags") ))
    if [ -s "$file" ] && [ "$(wc -l < "$file")" -ge "$want" ]; then continue; fi
    start=$(date +%s)
    # shellcheck disable=SC2086
    nice -n 10 "$covnav" run "${sets[@]}" $flags "${extra[@]}" --shard "$shard/$nshards" --jobs 1 \
      --out "$out/$label" --no-progress > "$out/$label.shard$shard.log" 2>&1
    rc=$?
    end=$(date +%s)
    n=$( [ -s "$file" ] && wc -l < "$file" || echo 0)
    # Only a finished shard has a wall time (a refused lock or a killed run is not one).
    if [ $rc -eq 0 ]; then
      printf '%s\t%s\t%s\t%s\t%s\n' "$group/$label" "$shard" "$n" "$((end - start))" \
        "$(date -u +%FT%TZ)" >> "$times"
    else
      echo "closed_loop_runs: $label shard $shard failed (rc $rc), see $out/$label.shard$shard.log" >&2
    fi
  done
done
