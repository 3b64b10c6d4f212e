#include "transport/convert.h"

namespace ponder {

proto::Weights ToProto(const Parameters& parameters, uint64_t version) {
  proto::Weights weights;
  weights.set_version(version);
  weights.set_content_hash(parameters.ContentHash());
  weights.mutable_values()->Add(parameters.values.begin(),
                                parameters.values.end());
  return weights;
}

Parameters FromProto(const proto::Weights& weights) {
  Parameters parameters;
  parameters.version = weights.version();
  parameters.values.assign(weights.values().begin(), weights.values().end());
  return parameters;
}

void ToProto(const std::vector<Setting>& settings,
             google::protobuf::RepeatedPtrField<proto::Setting>* out) {
  for (const auto& [name, value] : settings) {
    proto::Setting* setting = out->Add();
    setting->set_name(name);
    setting->set_value(value);
  }
}

std::vector<Setting> FromProto(
    const google::protobuf::RepeatedPtrField<proto::Setting>& settings) {
  std::vector<Setting> out;
  for (const proto::Setting& setting : settings) {
    out.emplace_back(setting.name(), setting.value());
  }
  return out;
}

void ToProto(const CategorySeconds& seconds, proto::CategorySeconds* out) {
  out->set_plan(seconds[TimeCategory::kPlan]);
  out->set_act(seconds[TimeCategory::kAct]);
  out->set_learn(seconds[TimeCategory::kLearn]);
  out->set_messaging(seconds[TimeCategory::kMessaging]);
  out->set_waiting(seconds[TimeCategory::kWaiting]);
  out->set_other(seconds[TimeCategory::kOther]);
}

CategorySeconds FromProto(const proto::CategorySeconds& seconds) {
  CategorySeconds out;
  out[TimeCategory::kPlan] = seconds.plan();
  out[TimeCategory::kAct] = seconds.act();
  out[TimeCategory::kLearn] = seconds.learn();
  out[TimeCategory::kMessaging] = seconds.messaging();
  out[TimeCategory::kWaiting] = seconds.waiting();
  out[TimeCategory::kOther] = seconds.other();
  return out;
}

void ToProto(const OperationCounts& counts, proto::OperationCounts* out) {
  out->set_traces(counts.traces);
  out->set_path_steps(counts.path_steps);
  out->set_model_steps(counts.model_steps);
  out->set_evaluations(counts.evaluations);
  out->set_real_steps(counts.real_steps);
  out->set_episodes(counts.episodes);
  out->set_updates(counts.updates);
  out->set_update_samples(counts.update_samples);
  out->set_training_calls(counts.training_calls);
}

OperationCounts FromProto(const proto::OperationCounts& counts) {
  OperationCounts out;
  out.traces = counts.traces();
  out.path_steps = counts.path_steps();
  out.model_steps = counts.model_steps();
  out.evaluations = counts.evaluations();
  out.real_steps = counts.real_steps();
  out.episodes = counts.episodes();
  out.updates = counts.updates();
  out.update_samples = counts.update_samples();
  out.training_calls = counts.training_calls();
  return out;
}

void ToProto(const ChargeRates& rates, proto::ChargeRates* out) {
  out->set_trace(rates.trace);
  out->set_search_step(rates.search_step);
  out->set_replay_path(rates.replay_path);
  out->set_evaluation(rates.evaluation);
  out->set_real_step(rates.real_step);
  out->set_episode(rates.episode);
  out->set_update(rates.update);
  out->set_update_sample(rates.update_sample);
  out->set_training_call(rates.training_call);
  out->set_check_between_episodes(rates.check == BudgetCheck::kBetweenEpisodes);
  if (rates.replay_depth.has_value()) {
    proto::ReplayDepth* depth = out->mutable_replay_depth();
    depth->set_start(rates.replay_depth->start);
    depth->set_end(rates.replay_depth->end);
    depth->set_ramp_from(rates.replay_depth->ramp_from);
    depth->set_ramp_to(rates.replay_depth->ramp_to);
  }
}

ChargeRates FromProto(const proto::ChargeRates& rates) {
  ChargeRates out;
  out.trace = rates.trace();
  out.search_step = rates.search_step();
  out.replay_path = rates.replay_path();
  out.evaluation = rates.evaluation();
  out.real_step = rates.real_step();
  out.episode = rates.episode();
  out.update = rates.update();
  out.update_sample = rates.update_sample();
  out.training_call = rates.training_call();
  out.check = rates.check_between_episodes() ? BudgetCheck::kBetweenEpisodes
                                             : BudgetCheck::kEveryCharge;
  if (rates.has_replay_depth()) {
    const proto::ReplayDepth& depth = rates.replay_depth();
    out.replay_depth = ReplayDepth{.start = depth.start(),
                                   .end = depth.end(),
                                   .ramp_from = depth.ramp_from(),
                                   .ramp_to = depth.ramp_to()};
  }
  return out;
}

Sample FromProto(const proto::Sample& sample) {
  Sample out;
  out.observation.assign(sample.observation().begin(),
                         sample.observation().end());
  out.policy.assign(sample.policy().begin(), sample.policy().end());
  out.value = sample.value();
  if (sample.has_policy_weight()) out.policy_weight = sample.policy_weight();
  if (sample.has_value_weight()) out.value_weight = sample.value_weight();
  return out;
}

proto::Schedule ToProto(Schedule schedule) {
  return schedule == Schedule::kSync ? proto::SCHEDULE_SYNC
                                     : proto::SCHEDULE_ASYNC;
}

Schedule FromProto(proto::Schedule schedule) {
  return schedule == proto::SCHEDULE_ASYNC ? Schedule::kAsync : Schedule::kSync;
}

}  // namespace ponder
