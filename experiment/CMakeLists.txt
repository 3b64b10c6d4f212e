# Running experiments: child processes, `ponder run`'s launcher and progress
# display, sweeps over n_mcts and seeds, their tables and figures, and the
# files that run them on Kubernetes and Slurm.

# plot/plot_sweep.py and the modules it imports, plot/run_files.py and
# plot/sweep_files.py, and plot/plot_eval_paths.py are compiled in, so
# `ponder plot` and `ponder eval` need no source tree.
set(PONDER_PLOT_SCRIPT_SOURCE ${CMAKE_SOURCE_DIR}/plot/plot_sweep.py)
set(PONDER_PLOT_EVAL_PATHS_SOURCE ${CMAKE_SOURCE_DIR}/plot/plot_eval_paths.py)
set(PONDER_RUN_FILES_SOURCE ${CMAKE_SOURCE_DIR}/plot/run_files.py)
set(PONDER_SWEEP_FILES_SOURCE ${CMAKE_SOURCE_DIR}/plot/sweep_files.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PONDER_PLOT_SCRIPT_SOURCE} ${PONDER_RUN_FILES_SOURCE}
             ${PONDER_SWEEP_FILES_SOURCE} ${PONDER_PLOT_EVAL_PATHS_SOURCE})
file(READ ${PONDER_PLOT_SCRIPT_SOURCE} PONDER_PLOT_SCRIPT)
file(READ ${PONDER_RUN_FILES_SOURCE} PONDER_RUN_FILES_MODULE)
file(READ ${PONDER_SWEEP_FILES_SOURCE} PONDER_SWEEP_FILES_MODULE)
file(READ ${PONDER_PLOT_EVAL_PATHS_SOURCE} PONDER_PLOT_EVAL_PATHS_SCRIPT)
configure_file(plot_script.cc.in ${CMAKE_CURRENT_BINARY_DIR}/plot_script.cc
               @ONLY)

# The paper's per-environment defaults, on their own: the local agent (agent/)
# takes its exploration schedule from here too.
add_library(ponder_paper_defaults paper_defaults.cc)
target_link_libraries(ponder_paper_defaults
  PUBLIC ponder_base ponder_common ponder_settings ponder_mcts absl::status
  absl::statusor
  PRIVATE ponder_envs absl::strings)

add_library(ponder_experiment
  child_process.cc
  figures.cc
  policy_entropy.cc
  progress_view.cc
  status_line.cc
  run_launcher.cc
  slurm_scripts.cc
  sweep_config.cc
  sweep_manifests.cc
  sweep_presets.cc
  sweep_comparison.cc
  sweep_report.cc
  sweep_runner.cc
  tuner.cc
  ${CMAKE_CURRENT_BINARY_DIR}/plot_script.cc
)
# net/ is an implementation detail: policy_entropy.cc reads checkpoints.
target_link_libraries(ponder_experiment
  PUBLIC ponder_base ponder_common ponder_rundir ponder_sweepdir absl::status
  absl::statusor
  PRIVATE ponder_budget ponder_net ponder_paper_defaults ponder_planning
  absl::strings absl::str_format)
