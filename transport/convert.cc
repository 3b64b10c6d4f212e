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

Sample FromProto(const proto::Sample& sample) {
  Sample out;
  out.observation.assign(sample.observation().begin(),
                         sample.observation().end());
  out.policy.assign(sample.policy().begin(), sample.policy().end());
  out.value = sample.value();
  return out;
}

}  // namespace ponder
