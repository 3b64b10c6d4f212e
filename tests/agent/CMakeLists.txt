# The single-process agent learns CartPole (about 4 s).
ponder_test(agent_test
  local_agent_test.cc
  LIBS ponder_agent)
