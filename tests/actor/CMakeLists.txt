ponder_test(actor_test
  episode_player_test.cc
  episode_targets_test.cc
  player_resume_wire_test.cc
  slot_player_factory_test.cc
  LIBS ponder_actor ponder_actor_process ponder_mcts ponder_net ponder_envs
  ponder_common ponder_paper_defaults ponder_testing_toy_mdp)
# The actor's link to its learner, over inproc:// with a simulated clock.
ponder_test(learner_link_test
  learner_link_test.cc
  LIBS ponder_actor_process ponder_transport)
# The actor's session with a test playing its learner, over inproc:// (and
# TCP, for a dropped connection) with a simulated clock.
ponder_test(actor_session_test
  actor_session_test.cc
  LIBS ponder_actor_process ponder_actor ponder_transport ponder_net)
