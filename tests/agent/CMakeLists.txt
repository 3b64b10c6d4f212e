# The single-process agent learns CartPole (about 4 s).
ponder_test(agent_test
  local_agent_test.cc
  LIBS ponder_agent)
# `ponder diagnose`'s summary by episode step.
ponder_test(diagnosis_files_test
  diagnosis_files_test.cc
  LIBS ponder_run_diagnosis)
