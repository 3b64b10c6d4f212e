#include "learner/training_pass.h"

#include <algorithm>
#include <numeric>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"

namespace ponder {
namespace {

// One shuffled pass over `samples` (pointers), adding to `report`.
absl::Status TrainOnePass(int batch_size, std::vector<const Sample*>* samples,
                          Trainer* trainer, std::mt19937_64* rng,
                          TrainingPassReport* report) {
  std::shuffle(samples->begin(), samples->end(), *rng);
  if (!samples->empty()) ++report->calls;
  size_t begin = 0;
  for (size_t size : MinibatchSizes(samples->size(), batch_size)) {
    PONDER_ASSIGN_OR_RETURN(
        UpdateReport step,
        trainer->Update(absl::MakeConstSpan(samples->data() + begin, size)));
    begin += size;
    ++report->updates;
    report->samples += static_cast<int64_t>(size);
    if (step.skipped) {
      ++report->skipped;
      continue;
    }
    report->mean_loss += step.loss;
    report->mean_value_loss += step.value_loss;
    report->mean_policy_loss += step.policy_loss;
  }
  return absl::OkStatus();
}

}  // namespace

std::vector<size_t> MinibatchSizes(size_t count, int batch_size) {
  if (count == 0 || batch_size < 1) return {};
  const size_t size = static_cast<size_t>(batch_size);
  const size_t batches = std::max<size_t>(1, count / size);
  std::vector<size_t> sizes(batches, size);
  sizes.back() = count - (batches - 1) * size;
  return sizes;
}

absl::StatusOr<TrainingPassReport> RunEpisodeTrainingPass(
    const TrainingPassOptions& options, const ReplayBuffer& buffer,
    absl::Span<const Sample> last_episode, Trainer* trainer,
    std::mt19937_64* rng) {
  if (options.batch_size < 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "training pass: batch_size must be >= 1, got ", options.batch_size));
  }
  TrainingPassReport report;
  std::vector<const Sample*> samples(buffer.size());
  for (size_t i = 0; i < buffer.size(); ++i) samples[i] = &buffer.at(i);
  PONDER_RETURN_IF_ERROR(
      TrainOnePass(options.batch_size, &samples, trainer, rng, &report));
  samples.resize(last_episode.size());
  for (size_t i = 0; i < last_episode.size(); ++i) {
    samples[i] = &last_episode[i];
  }
  PONDER_RETURN_IF_ERROR(
      TrainOnePass(options.batch_size, &samples, trainer, rng, &report));
  if (const int applied = report.updates - report.skipped; applied > 0) {
    report.mean_loss /= applied;
    report.mean_value_loss /= applied;
    report.mean_policy_loss /= applied;
  }
  return report;
}

}  // namespace ponder
