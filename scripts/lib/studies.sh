# The studies: which script makes which results/ folders. Sourced by
# scripts/studies.sh and scripts/check_results.sh.

# Every study, by the name of its results/ folder (population also writes
# population_bmi30/; a name of either runs scripts/population.sh).
LIMBMPC_STUDIES=(paper beyond ablations robustness population arm hold_study limbs tissue robustness_filter python planning)

# limbmpc_study_folders STUDY: the results/ folders STUDY's script writes.
limbmpc_study_folders() {
  case $1 in
    population | population_bmi30) echo population population_bmi30 ;;
    *) echo "$1" ;;
  esac
}

# limbmpc_study_known STUDY: exit 0 for a study name.
limbmpc_study_known() {
  case $1 in
    paper | beyond | ablations | robustness | population | population_bmi30 | arm | hold_study | limbs | tissue | robustness_filter | python | planning) return 0 ;;
    *) return 1 ;;
  esac
}

# limbmpc_run_study STUDY: runs STUDY's script from the repository's top,
# writing into $(limbmpc_results_dir) (LIMBMPC_RESULTS_DIR, else results/).
limbmpc_run_study() {
  case $1 in
    paper) scripts/reproduce.sh ;;
    beyond) scripts/goal_map.sh ;;
    ablations) scripts/ablations.sh ;;
    robustness) scripts/robustness.sh ;;
    population | population_bmi30) scripts/population.sh ;;
    arm) scripts/arm.sh ;;
    limbs) scripts/limbs.sh ;;
    tissue) scripts/tissue.sh ;;
    robustness_filter) scripts/robustness_filter.sh ;;
    python) scripts/python_baseline.sh ;;  # trains the ARS policy, then 50 trials: 2 min on an idle machine
    # 48 runs, about 20 min on an idle machine; planning.sh does not build.
    planning)
      (source scripts/lib/packages.sh && limbmpc_study_setup) && scripts/planning.sh
      ;;
    # The trials of results/hold_study/README.md that
    # results/hold_study/trials holds (paper_mpc and velocity_mpc); the
    # script does not build, so build/limbmpc first.
    hold_study)
      (source scripts/lib/packages.sh && limbmpc_study_setup) &&
        scripts/hold_study.sh "$(limbmpc_results_dir)/hold_study/trials" controllers
      ;;
    *) echo "unknown study: $1 (known: ${LIMBMPC_STUDIES[*]} population_bmi30)" >&2; return 2 ;;
  esac
}
