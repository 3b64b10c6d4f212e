// A resume point carried to another process must lose nothing.
#include "actor/player_resume_wire.h"

#include "gtest/gtest.h"

namespace ponder {
namespace {

TEST(PlayerResumeWire, RoundTripsExactly) {
  PlayerResumePoint point;
  point.next_episode = 41;
  point.total_real_steps = 8123;
  point.counts = {.traces = 1,
                  .path_steps = 2,
                  .model_steps = 3,
                  .evaluations = 4,
                  .real_steps = 5,
                  .episodes = 6,
                  .updates = 7,
                  .update_samples = 8,
                  .training_calls = 9};
  // Values whose decimal forms would round.
  point.normalization = {.nu = 0.1 + 0.2, .eta = 1.0 / 3.0, .sigma = 1e-300};
  point.planning_state = {-2.0 / 3.0, 0.0, 7.5};
  proto::PlayerResume message;
  ToProto(point, &message);
  proto::PlayerResume parsed;
  ASSERT_TRUE(parsed.ParseFromString(message.SerializeAsString()));
  const PlayerResumePoint back = FromProto(parsed);
  EXPECT_EQ(back.next_episode, point.next_episode);
  EXPECT_EQ(back.total_real_steps, point.total_real_steps);
  EXPECT_EQ(back.counts, point.counts);
  EXPECT_EQ(back.normalization.nu, point.normalization.nu);
  EXPECT_EQ(back.normalization.eta, point.normalization.eta);
  EXPECT_EQ(back.normalization.sigma, point.normalization.sigma);
  EXPECT_EQ(back.planning_state, point.planning_state);
}

}  // namespace
}  // namespace ponder
