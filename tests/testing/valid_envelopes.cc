#include "tests/testing/valid_envelopes.h"

#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "budget/budget_meter.h"
#include "common/status_macros.h"
#include "envs/registry.h"
#include "learner/learner_messages.h"
#include "net/layout.h"
#include "net/network.h"
#include "transport/convert.h"
#include "transport/sample_batch.h"
#include "transport/validation.h"
#include "transport/wire_shape.h"

namespace ponder {
namespace {

// Long enough for a batch of several samples, short enough that a fuzzer
// mutates it quickly.
constexpr int kEpisodeSteps = 5;

// A few real steps of the environment under a uniform policy.
absl::StatusOr<proto::Envelope> EpisodeBatch(const ExperimentConfig& config) {
  PONDER_ASSIGN_OR_RETURN(std::unique_ptr<Environment> env,
                          MakeEnvironment(config.env));
  env->Reset(config.seed);
  const int actions = env->num_actions();
  SampleBatchBuilder builder(
      {.sequence = 1, .episode = 0, .actor_index = 0, .weights_version = 1});
  std::vector<double> observation(env->observation_size());
  double total_return = 0.0;
  OperationCounts counts;
  counts.episodes = 1;
  StepResult step;
  for (int t = 0; t < kEpisodeSteps && !step.terminated && !step.truncated;
       ++t) {
    env->Observe(absl::MakeSpan(observation));
    Sample sample;
    sample.observation.assign(observation.begin(), observation.end());
    sample.policy.assign(actions, 1.0f / actions);
    sample.value = 0.5f;
    builder.AddSample(sample, config.n_mcts);
    PONDER_ASSIGN_OR_RETURN(step, env->Step(t % actions));
    total_return += step.reward;
    counts.traces += config.n_mcts;
    counts.path_steps += 2 * config.n_mcts;
    counts.model_steps += 2 * config.n_mcts;
    counts.evaluations += config.n_mcts;
    counts.real_steps += 1;
  }
  proto::EpisodeResult* result = builder.mutable_result();
  result->set_total_return(total_return);
  // Cut short unless the environment ended it: finished only then.
  result->set_finished(step.terminated || step.truncated);
  result->set_terminated(step.terminated);
  builder.mutable_resume_point()->set_total_real_steps(counts.real_steps);
  builder.mutable_resume_point()->set_sigma(1.0);
  result->set_mean_depth(2.0);
  result->set_policy_entropy(0.69);
  return builder.Finish(counts);
}

proto::Envelope Ledger(bool final) {
  return MakeEnvelope([&](proto::Envelope* e) {
    proto::LedgerReport* report = e->mutable_ledger_report();
    CategorySeconds seconds;
    seconds[TimeCategory::kPlan] = 1.5;
    seconds[TimeCategory::kMessaging] = 0.25;
    ToProto(seconds, report->mutable_wall());
    ToProto(seconds, report->mutable_cpu());
    OperationCounts counts;
    counts.traces = 40;
    counts.real_steps = 5;
    counts.episodes = 1;
    ToProto(counts, report->mutable_counts());
    report->set_final(final);
  });
}

absl::Status Check(const std::vector<proto::Envelope>& envelopes,
                   const WireShape& shape, Receiver receiver) {
  for (const proto::Envelope& envelope : envelopes) {
    if (absl::Status status = ValidateEnvelope(envelope, shape, receiver);
        !status.ok()) {
      return absl::InternalError(
          absl::StrCat("a seed envelope is not valid: ", status.message()));
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<ValidEnvelopes> MakeValidEnvelopes(
    const ExperimentConfig& config) {
  PONDER_ASSIGN_OR_RETURN(const WireShape shape, WireShape::For(config));
  ValidEnvelopes valid;

  valid.to_learner.push_back(MakeEnvelope([&](proto::Envelope* e) {
    proto::Hello* hello = e->mutable_hello();
    hello->set_actor_name("actor-seed");
    hello->set_settings_hash(config.SettingsHash());
    ToProto(config.AgreedSettings(), hello->mutable_settings());
  }));
  PONDER_ASSIGN_OR_RETURN(proto::Envelope batch, EpisodeBatch(config));
  valid.to_learner.push_back(std::move(batch));
  valid.to_learner.push_back(MakeEnvelope(
      [](proto::Envelope* e) { e->mutable_weights_ack()->set_version(1); }));
  valid.to_learner.push_back(Ledger(/*final=*/false));
  valid.to_learner.push_back(Ledger(/*final=*/true));
  valid.to_learner.push_back(MakeEnvelope(
      [](proto::Envelope* e) { e->mutable_ping()->set_nonce(7); }));

  PONDER_ASSIGN_OR_RETURN(const PolicyValueNetwork network,
                          PolicyValueNetwork::Create(shape.network, 1));
  ActorEntry slot;
  slot.resume_point.set_next_episode(3);  // a replacement's Welcome
  slot.resume_point.set_sigma(1.0);
  valid.to_actor.push_back(
      WelcomeMessage(slot, Schedule::kSync, shape, /*run_id=*/42));
  valid.to_actor.push_back(WeightsMessage(network.parameters(), 1));
  PONDER_ASSIGN_OR_RETURN(const CostProfile profile,
                          CostProfile::Load(config.cost_profile));
  PONDER_ASSIGN_OR_RETURN(
      const ChargeRates rates,
      profile.RatesFor(config.env.name,
                       Layout::For(shape.network).ForwardFlops(),
                       config.n_mcts));
  const Prices prices{profile.name(), rates};
  for (BudgetKind kind :
       {BudgetKind::kWall, BudgetKind::kCpu, BudgetKind::kModeled}) {
    valid.to_actor.push_back(StartMessage(
        *BudgetMeter::Make(kind, 60.0, /*clock=*/nullptr, prices)));
  }
  valid.to_actor.push_back(SampleAckMessage(1, 2, 59.5));
  valid.to_actor.push_back(StopMessage("the budget is spent"));
  proto::Refusal refusal;
  refusal.set_reason("setting n_mcts differs");
  refusal.set_setting("n_mcts");
  valid.to_actor.push_back(RefusalMessage(refusal));
  proto::Pong pong;
  pong.set_nonce(7);
  pong.set_state(proto::RUN_STATE_RUNNING);
  pong.set_actors_joined(1);
  pong.set_actors_expected(1);
  pong.set_time_s(12.5);
  pong.set_budget_s(60.0);
  valid.to_actor.push_back(PongMessage(pong));

  PONDER_RETURN_IF_ERROR(Check(valid.to_learner, shape, Receiver::kLearner));
  PONDER_RETURN_IF_ERROR(Check(valid.to_actor, shape, Receiver::kActor));
  return valid;
}

}  // namespace ponder
