#include "transport/validation.h"

#include <cmath>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/status_macros.h"
#include "net/parameters.h"
#include "transport/convert.h"

namespace ponder {
namespace {

using proto::Envelope;

// Generous limits for the text fields of a Hello.
constexpr size_t kMaxNameBytes = 256;
constexpr int kMaxSettings = 256;
constexpr size_t kMaxSettingBytes = 4096;
// Any seconds figure beyond a year is nonsense.
constexpr double kMaxSeconds = 365.0 * 24 * 3600;

absl::Status Bad(absl::string_view what) {
  return absl::InvalidArgumentError(std::string(what));
}

absl::Status CheckSeconds(absl::string_view what, double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0 || seconds > kMaxSeconds) {
    return Bad(absl::StrCat(what, " is not a valid number of seconds"));
  }
  return absl::OkStatus();
}

absl::Status CheckSeconds(absl::string_view what,
                          const proto::CategorySeconds& seconds) {
  const CategorySeconds values = FromProto(seconds);
  for (int i = 0; i < kNumTimeCategories; ++i) {
    PONDER_RETURN_IF_ERROR(CheckSeconds(
        absl::StrCat(what, ".", TimeCategoryName(static_cast<TimeCategory>(i))),
        values.seconds[i]));
  }
  return absl::OkStatus();
}

absl::Status CheckCounts(absl::string_view what,
                         const proto::OperationCounts& counts) {
  for (int64_t count :
       {counts.traces(), counts.path_steps(), counts.model_steps(),
        counts.evaluations(), counts.real_steps(), counts.episodes(),
        counts.updates(), counts.update_samples(), counts.training_calls()}) {
    if (count < 0) return Bad(absl::StrCat(what, ": a negative count"));
  }
  return absl::OkStatus();
}

absl::Status CheckRates(const proto::ChargeRates& rates) {
  for (double seconds : {rates.trace(), rates.search_step(), rates.evaluation(),
                         rates.real_step(), rates.episode(), rates.update(),
                         rates.update_sample(), rates.training_call()}) {
    PONDER_RETURN_IF_ERROR(CheckSeconds("start.rates", seconds));
  }
  if (!rates.has_replay_depth()) return absl::OkStatus();
  // Depths of at least the one step every trace takes; a ramp over traces
  // that ends after it starts.
  const proto::ReplayDepth& depth = rates.replay_depth();
  const auto is_depth = [](double d) { return std::isfinite(d) && d >= 1.0; };
  if (!is_depth(depth.start()) || !is_depth(depth.end()) ||
      !std::isfinite(depth.ramp_to()) || !(depth.ramp_from() >= 0.0) ||
      depth.ramp_from() > depth.ramp_to()) {
    return Bad("start.rates.replay_depth is not a valid depth and ramp");
  }
  return absl::OkStatus();
}

template <typename Floats>
bool AllFinite(const Floats& values) {
  for (float v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

absl::Status CheckHello(const proto::Hello& hello) {
  if (hello.actor_name().size() > kMaxNameBytes) {
    return Bad("hello: name too long");
  }
  if (hello.settings_size() > kMaxSettings)
    return Bad("hello: too many settings");
  for (const proto::Setting& setting : hello.settings()) {
    if (setting.name().size() + setting.value().size() > kMaxSettingBytes) {
      return Bad("hello: setting too long");
    }
  }
  return absl::OkStatus();
}

std::string Describe(const Interval& interval) {
  return absl::StrCat("[", interval.low, ", ", interval.high, "]");
}

// "<what> = <value> outside [low, high] (<why>)".
absl::Status Outside(absl::string_view what, double value,
                     const Interval& bounds, absl::string_view why) {
  return Bad(absl::StrCat(what, " = ", value, " outside ", Describe(bounds),
                          " (", why, ")"));
}

// An absent weight is 1; a present one must be in [0, 1] (NaN is not).
template <typename Where>
absl::Status CheckLossWeight(Where where, absl::string_view name, bool present,
                             float weight) {
  if (!present || (weight >= 0.0f && weight <= 1.0f)) return absl::OkStatus();
  return Bad(absl::StrCat(where(), " has ", name, " = ", weight,
                          ", not a loss weight in [0, 1]"));
}

absl::Status CheckSample(const proto::Sample& sample, const WireShape& shape,
                         int index) {
  // Names the sample; built only for a refusal, so that checking stays cheap.
  auto where = [index] { return absl::StrCat("sample_batch: sample ", index); };
  if (sample.observation_size() != shape.network.observation_size) {
    return Bad(absl::StrCat(where(), " has ", sample.observation_size(),
                            " observation values, expected ",
                            shape.network.observation_size));
  }
  if (sample.policy_size() != shape.network.num_actions) {
    return Bad(absl::StrCat(where(), " has ", sample.policy_size(),
                            " policy values, expected ",
                            shape.network.num_actions));
  }
  if (!AllFinite(sample.observation()) || !AllFinite(sample.policy()) ||
      !std::isfinite(sample.value())) {
    return Bad(absl::StrCat(where(), " holds a non-finite number"));
  }
  for (int i = 0; i < sample.observation_size(); ++i) {
    if (!shape.observation_bounds[i].Contains(sample.observation(i))) {
      return Outside(absl::StrCat(where(), " observation[", i, "]"),
                     sample.observation(i), shape.observation_bounds[i],
                     "the environment's observation space");
    }
  }
  if (!shape.value.Contains(sample.value())) {
    return Outside(absl::StrCat(where(), " value"), sample.value(), shape.value,
                   "the returns an episode can earn, with the search's "
                   "headroom");
  }
  double sum = 0.0;
  for (float p : sample.policy()) {
    if (p < 0.0f) return Bad(absl::StrCat(where(), " has a negative policy"));
    sum += p;
  }
  if (std::abs(sum - 1.0) > 1e-3) {
    return Bad(absl::StrCat(where(), "'s policy sums to ", sum, ", not 1"));
  }
  if (sample.traces() < 0) return Bad(absl::StrCat(where(), " has traces < 0"));
  PONDER_RETURN_IF_ERROR(CheckLossWeight(where, "policy_weight",
                                         sample.has_policy_weight(),
                                         sample.policy_weight()));
  PONDER_RETURN_IF_ERROR(CheckLossWeight(
      where, "value_weight", sample.has_value_weight(), sample.value_weight()));
  return absl::OkStatus();
}

// The checks of one message; those of the whole episode follow in
// ValidateEpisode once all its parts are there.
absl::Status CheckSampleBatch(const proto::SampleBatch& batch,
                              const WireShape& shape) {
  if (batch.sequence() == 0) return Bad("sample_batch: sequence 0");
  if (batch.episode() < 0) return Bad("sample_batch: negative episode");
  if (batch.part() < 0 || batch.part() > shape.max_episode_steps) {
    return Bad(absl::StrCat("sample_batch: part ", batch.part(),
                            " outside [0, ", shape.max_episode_steps,
                            "] (the time limit)"));
  }
  if (batch.samples_size() > shape.max_part_samples) {
    return Bad(absl::StrCat("sample_batch: ", batch.samples_size(),
                            " samples, more than the ", shape.max_part_samples,
                            " one message may carry"));
  }
  if (!batch.last_part() && batch.has_result()) {
    return Bad(absl::StrCat("sample_batch: part ", batch.part(),
                            " carries a result but is not the last part"));
  }
  for (int i = 0; i < batch.samples_size(); ++i) {
    PONDER_RETURN_IF_ERROR(CheckSample(batch.samples(i), shape, i));
  }
  PONDER_RETURN_IF_ERROR(CheckCounts("sample_batch.counts", batch.counts()));
  if (batch.part() == 0 && batch.last_part()) {
    return ValidateEpisode(batch, shape);
  }
  return absl::OkStatus();
}

absl::Status CheckWeights(const proto::Weights& weights,
                          const WireShape& shape) {
  if (static_cast<size_t>(weights.values_size()) != shape.parameter_count) {
    return Bad(absl::StrCat("weights: ", weights.values_size(),
                            " values, the network has ",
                            shape.parameter_count));
  }
  if (!AllFinite(weights.values())) return Bad("weights: non-finite value");
  if (ContentHashOf(weights.values()) != weights.content_hash()) {
    return Bad("weights: content hash does not match the values");
  }
  return absl::OkStatus();
}

absl::Status CheckForLearner(const Envelope& envelope, const WireShape& shape) {
  switch (envelope.body_case()) {
    case Envelope::kHello:
      return CheckHello(envelope.hello());
    case Envelope::kSampleBatch:
      return CheckSampleBatch(envelope.sample_batch(), shape);
    case Envelope::kLedgerReport: {
      const proto::LedgerReport& report = envelope.ledger_report();
      PONDER_RETURN_IF_ERROR(CheckSeconds("ledger_report.wall", report.wall()));
      PONDER_RETURN_IF_ERROR(CheckSeconds("ledger_report.cpu", report.cpu()));
      if (report.bad_messages() < 0) return Bad("ledger_report: bad count");
      return CheckCounts("ledger_report.counts", report.counts());
    }
    case Envelope::kWeightsAck:
    case Envelope::kPing:
      return absl::OkStatus();
    default:
      return Bad(absl::StrCat("the learner does not accept message type ",
                              envelope.body_case()));
  }
}

absl::Status CheckForActor(const Envelope& envelope, const WireShape& shape) {
  switch (envelope.body_case()) {
    case Envelope::kWelcome:
      if (envelope.welcome().actor_index() < 0) {
        return Bad("welcome: negative actor index");
      }
      if (envelope.welcome().schedule() != proto::SCHEDULE_SYNC &&
          envelope.welcome().schedule() != proto::SCHEDULE_ASYNC) {
        return Bad("welcome: unknown schedule");
      }
      return absl::OkStatus();
    case Envelope::kWeights:
      return CheckWeights(envelope.weights(), shape);
    case Envelope::kStart:
      if (!std::isfinite(envelope.start().remaining_seconds())) {
        return Bad("start: non-finite remaining seconds");
      }
      if (!proto::BudgetKind_IsValid(envelope.start().budget_kind()) ||
          envelope.start().budget_kind() == proto::BUDGET_KIND_UNSPECIFIED) {
        return Bad("start: unknown budget kind");
      }
      return CheckRates(envelope.start().rates());
    case Envelope::kSampleAck:
      if (!std::isfinite(envelope.sample_ack().remaining_seconds())) {
        return Bad("sample_ack: non-finite remaining seconds");
      }
      return absl::OkStatus();
    case Envelope::kRefusal:
    case Envelope::kStop:
    case Envelope::kPong:
      return absl::OkStatus();
    default:
      return Bad(absl::StrCat("an actor does not accept message type ",
                              envelope.body_case()));
  }
}

}  // namespace

absl::Status ValidateEpisode(const proto::SampleBatch& episode,
                             const WireShape& shape) {
  const int length = episode.samples_size();
  const int limit = shape.max_episode_steps;
  if (length > limit) {
    return Bad(absl::StrCat("sample_batch: ", length,
                            " samples, more than the time limit ", limit));
  }
  const proto::EpisodeResult& result = episode.result();
  if (result.length() != length) {
    return Bad(absl::StrCat("sample_batch: result.length ", result.length(),
                            " differs from the ", length, " samples"));
  }
  if (!std::isfinite(result.total_return()) ||
      !std::isfinite(result.traces_per_step())) {
    return Bad("sample_batch: result holds a non-finite number");
  }
  int64_t traces = 0;
  for (const proto::Sample& sample : episode.samples()) {
    traces += sample.traces();
  }
  const double mean_traces =
      length > 0 ? static_cast<double>(traces) / length : 0.0;
  if (std::abs(result.traces_per_step() - mean_traces) >
      1e-9 * std::max(1.0, mean_traces)) {
    return Bad(absl::StrCat("sample_batch: result.traces_per_step ",
                            result.traces_per_step(),
                            " is not the samples' mean of ", mean_traces));
  }
  if (result.terminated() && !result.finished()) {
    return Bad("sample_batch: result.terminated but not finished");
  }
  if (result.finished() && length == 0) {
    return Bad("sample_batch: result.finished with no samples");
  }
  if (result.finished() && !result.terminated() && length != limit) {
    return Bad(absl::StrCat(
        "sample_batch: result.finished by the time limit at length ", length,
        ", the time limit is ", limit));
  }
  if (!result.finished() && length >= limit) {
    return Bad(absl::StrCat("sample_batch: result.finished is false at length ",
                            length, ", the time limit"));
  }
  // shape.reward carries the rounding slack, proportionally for sums.
  const Interval returns = {shape.reward.low * length,
                            shape.reward.high * length};
  if (!returns.Contains(result.total_return())) {
    return Outside("sample_batch: result.total_return", result.total_return(),
                   returns,
                   absl::StrCat("the reward range ", Describe(shape.reward),
                                " times ", length, " steps"));
  }
  if (shape.value_target == ValueTarget::kReturn && result.finished()) {
    for (int i = 0; i < length; ++i) {
      const int left = length - i;
      const Interval rewards_left = {shape.reward.low * left,
                                     shape.reward.high * left};
      if (!rewards_left.Contains(episode.samples(i).value())) {
        return Outside(
            absl::StrCat("sample_batch: sample ", i, " return target"),
            episode.samples(i).value(), rewards_left,
            absl::StrCat("the reward range times the ", left, " steps left"));
      }
    }
  }
  if (!std::isfinite(result.mean_depth()) || result.mean_depth() < 0.0) {
    return Bad("sample_batch: invalid mean depth");
  }
  for (double value :
       {result.value_bias(), result.value_abs_error(), result.policy_entropy(),
        result.sigma(), result.nu(), result.exploration_c()}) {
    if (!std::isfinite(value)) {
      return Bad("sample_batch: a non-finite episode diagnostic");
    }
  }
  return absl::OkStatus();
}

absl::Status ValidateEnvelope(const Envelope& envelope, const WireShape& shape,
                              Receiver receiver) {
  if (envelope.protocol_version() != proto::PROTOCOL_VERSION_CURRENT) {
    return Bad(absl::StrCat("protocol version ", envelope.protocol_version(),
                            ", expected ",
                            static_cast<int>(proto::PROTOCOL_VERSION_CURRENT)));
  }
  if (envelope.body_case() == Envelope::BODY_NOT_SET) {
    return Bad("message without a body (unknown type?)");
  }
  return receiver == Receiver::kLearner ? CheckForLearner(envelope, shape)
                                        : CheckForActor(envelope, shape);
}

absl::StatusOr<Envelope> DecodeEnvelope(absl::string_view bytes,
                                        const WireShape& shape,
                                        Receiver receiver) {
  if (bytes.size() > shape.max_message_bytes) {
    return Bad(absl::StrCat("message of ", bytes.size(),
                            " bytes, more than the limit of ",
                            shape.max_message_bytes));
  }
  Envelope envelope;
  if (!envelope.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()))) {
    return Bad(
        absl::StrCat("message of ", bytes.size(), " bytes does not parse"));
  }
  PONDER_RETURN_IF_ERROR(ValidateEnvelope(envelope, shape, receiver));
  return envelope;
}

}  // namespace ponder
