// Writes the fuzz targets' seed corpus, made with the real builders and
// writers, so it follows the code instead of being committed as blobs:
//
//   ponder_fuzz_corpus OUT    # OUT/envelope, OUT/checkpoint, OUT/run_files
//
// OUT is replaced, so a corpus never mixes seeds of two versions.
//
// envelope/: one valid message of every kind for each side and each
// environment (tests/testing/valid_envelopes.h); checkpoint/: a checkpoint
// of the first environment's network after one update;
// run_files/: a run directory as a learner leaves it (rundir/run_writer.h).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/file_util.h"
#include "common/status_macros.h"
#include "fuzz/fuzz_configs.h"
#include "net/network.h"
#include "net/trainer.h"
#include "rundir/run_writer.h"
#include "settings/experiment_settings.h"
#include "tests/testing/valid_envelopes.h"
#include "transport/wire_shape.h"

namespace ponder {
namespace {

absl::Status WriteEnvelopes(const std::string& dir) {
  for (const ExperimentConfig& config : FuzzConfigs()) {
    PONDER_ASSIGN_OR_RETURN(const ValidEnvelopes valid,
                            MakeValidEnvelopes(config));
    for (const auto& [side, envelopes] :
         {std::pair{"to_learner", &valid.to_learner},
          std::pair{"to_actor", &valid.to_actor}}) {
      for (size_t i = 0; i < envelopes->size(); ++i) {
        PONDER_RETURN_IF_ERROR(WriteFileAtomically(
            absl::StrCat(dir, "/", config.env.name, "-", side, "-", i),
            (*envelopes)[i].SerializeAsString()));
      }
    }
  }
  return absl::OkStatus();
}

absl::Status WriteCheckpoint(const std::string& dir) {
  PONDER_ASSIGN_OR_RETURN(const WireShape shape,
                          WireShape::For(FuzzConfigs().front()));
  PONDER_ASSIGN_OR_RETURN(PolicyValueNetwork network,
                          PolicyValueNetwork::Create(shape.network, 1));
  Trainer trainer(TrainerOptions(), &network);
  Sample sample;
  sample.observation.assign(shape.network.observation_size, 0.25f);
  sample.policy.assign(shape.network.num_actions,
                       1.0f / shape.network.num_actions);
  sample.value = 0.5f;
  const Sample* batch[] = {&sample};
  PONDER_RETURN_IF_ERROR(trainer.Update(batch).status());
  return trainer.SaveCheckpoint(dir + "/checkpoint.bin");
}

absl::Status WriteRunFiles(const std::string& dir) {
  RunConfig config;
  config.settings = FuzzConfigs().front();
  PONDER_ASSIGN_OR_RETURN(std::unique_ptr<RunWriter> writer,
                          RunWriter::Create(dir, config));
  for (int i = 0; i < 3; ++i) {
    EpisodeRow episode;
    episode.time_s = 0.5 + i;
    episode.actor = "actor-0";
    episode.episode = i;
    episode.weights_version = 1 + i;
    episode.result.set_total_return(21.0 + i);
    episode.result.set_length(21 + i);
    episode.result.set_finished(true);
    episode.result.set_traces_per_step(8.0);
    episode.result.set_mean_depth(2.5);
    writer->AppendEpisode(episode);
    LearnerRow learner;
    learner.time_s = 0.75 + i;
    learner.updates = 37 * (i + 1);
    learner.loss = 0.5;
    learner.weights_version = 2 + i;
    writer->AppendLearner(learner);
  }
  PONDER_RETURN_IF_ERROR(writer->Flush());
  RunProgress progress;
  progress.state = proto::RUN_STATE_RUNNING;
  progress.episodes = 3;
  progress.recent_mean_return = 22.0;
  PONDER_RETURN_IF_ERROR(writer->WriteProgress(progress));
  RunSummary summary;
  summary.env = config.settings.env.Canonical();
  summary.episodes = 3;
  summary.final_performance = 23.0;
  summary.cost_profile = "paper2019";
  summary.finished = true;
  PONDER_RETURN_IF_ERROR(writer->WriteSummary(summary));
  BudgetReport budget;
  budget.kind = BudgetKind::kModeled;
  budget.cost_profile = "paper2019";
  budget.processes.resize(2);
  budget.processes[0].name = "learner";
  budget.processes[1].name = "actor-0";
  budget.processes[1].modeled = CategorySeconds();
  budget.processes[1].operations.traces = 192;
  PONDER_RETURN_IF_ERROR(writer->WriteBudget(budget));
  return writer->WriteEndpoint("tcp://127.0.0.1:40001");
}

absl::Status WriteCorpus(const std::string& out) {
  std::filesystem::remove_all(out);
  for (const char* dir : {"envelope", "checkpoint"}) {
    std::filesystem::create_directories(absl::StrCat(out, "/", dir));
  }
  PONDER_RETURN_IF_ERROR(WriteEnvelopes(out + "/envelope"));
  PONDER_RETURN_IF_ERROR(WriteCheckpoint(out + "/checkpoint"));
  return WriteRunFiles(out + "/run_files");
}

}  // namespace
}  // namespace ponder

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: ponder_fuzz_corpus OUT_DIR\n");
    return 2;
  }
  if (absl::Status status = ponder::WriteCorpus(argv[1]); !status.ok()) {
    std::fprintf(stderr, "ponder_fuzz_corpus: %s\n",
                 std::string(status.message()).c_str());
    return 1;
  }
  return 0;
}
