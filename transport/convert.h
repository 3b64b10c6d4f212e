// Conversions between Ponder's types and their wire messages (the budget
// kind's are in budget/budget_kind.h, beside its other names).
//
//   proto::Weights message = ToProto(parameters, version);
//   Parameters received = FromProto(message);
//
// These copy without checking; validation.h checks a message before it is
// converted.
#ifndef PONDER_TRANSPORT_CONVERT_H_
#define PONDER_TRANSPORT_CONVERT_H_

#include <cstdint>
#include <vector>

#include "budget/budget_kind.h"
#include "budget/cost_profile.h"
#include "budget/operation_counts.h"
#include "budget/time_ledger.h"
#include "settings/experiment_config.h"
#include "common/sample.h"
#include "net/parameters.h"
#include "proto/checkpoint.pb.h"
#include "proto/ponder.pb.h"
#include "settings/experiment_config.h"

namespace ponder {

// `version` replaces parameters.version: on the wire a weights version
// counts publications, not updates.
proto::Weights ToProto(const Parameters& parameters, uint64_t version);
Parameters FromProto(const proto::Weights& weights);

void ToProto(const std::vector<Setting>& settings,
             google::protobuf::RepeatedPtrField<proto::Setting>* out);
std::vector<Setting> FromProto(
    const google::protobuf::RepeatedPtrField<proto::Setting>& settings);

void ToProto(const CategorySeconds& seconds, proto::CategorySeconds* out);
CategorySeconds FromProto(const proto::CategorySeconds& seconds);

Sample FromProto(const proto::Sample& sample);
void ToProto(const OperationCounts& counts, proto::OperationCounts* out);
OperationCounts FromProto(const proto::OperationCounts& counts);
void ToProto(const ChargeRates& rates, proto::ChargeRates* out);
ChargeRates FromProto(const proto::ChargeRates& rates);

proto::Schedule ToProto(Schedule schedule);
// kSync for anything but SCHEDULE_ASYNC (validation refuses the rest).
Schedule FromProto(proto::Schedule schedule);

// The envelope around `body`, stamped with the current protocol version.
template <typename Fill>
proto::Envelope MakeEnvelope(Fill fill) {
  proto::Envelope envelope;
  envelope.set_protocol_version(proto::PROTOCOL_VERSION_CURRENT);
  fill(&envelope);
  return envelope;
}

}  // namespace ponder

#endif  // PONDER_TRANSPORT_CONVERT_H_
