#include "metrics/run_metrics.h"

#include <algorithm>
#include <initializer_list>

#include "budget/budget_kind.h"
#include "budget/time_ledger.h"

namespace ponder {
namespace {

MetricLabels With(
    const MetricLabels& labels,
    std::initializer_list<std::pair<std::string, std::string>> more) {
  MetricLabels all = labels;
  all.insert(all.end(), more.begin(), more.end());
  return all;
}

void AddProgress(const RunProgress& progress, const MetricLabels& labels,
                 MetricFamilies* metrics) {
  const MetricLabels kind =
      With(labels, {{"kind", BudgetKindName(progress.budget_kind)}});
  metrics->Add({"ponder_budget_seconds", "gauge",
                "The run's whole budget, in seconds of its kind."},
               kind, progress.budget_s);
  metrics->Add({"ponder_budget_spent_seconds", "gauge",
                "Budget spent so far, in seconds of its kind."},
               kind, progress.time_s);
  metrics->Add({"ponder_budget_left_seconds", "gauge",
                "Budget left, in seconds of its kind."},
               kind, std::max(0.0, progress.budget_s - progress.time_s));
  metrics->Add({"ponder_weights_version", "gauge",
                "How many times the learner has published weights."},
               labels, static_cast<double>(progress.weights_version));
  if (progress.recent_mean_return.has_value()) {
    metrics->Add({"ponder_recent_mean_return", "gauge",
                  "Mean return of the last 20 finished episodes."},
                 labels, *progress.recent_mean_return);
  }
  for (const proto::RunState state :
       {proto::RUN_STATE_WAITING_FOR_ACTORS, proto::RUN_STATE_RUNNING,
        proto::RUN_STATE_FINISHING, proto::RUN_STATE_DONE,
        proto::RUN_STATE_FAILED}) {
    metrics->Add({"ponder_run_state", "gauge",
                  "1 for the state the run is in, 0 for the others."},
                 With(labels, {{"state", RunStateName(state)}}),
                 state == progress.state ? 1.0 : 0.0);
  }
}

void AddCounts(const RunSummary& summary, int64_t refused_hellos,
               const MetricLabels& labels, MetricFamilies* metrics) {
  const auto counter = [&](const char* name, const char* help, int64_t value) {
    metrics->Add({name, "counter", help}, labels, static_cast<double>(value));
  };
  counter("ponder_samples_received_total",
          "Samples (real steps) the learner received.",
          summary.samples_received);
  counter("ponder_samples_dropped_total",
          "Samples dropped as too stale for training.",
          summary.samples_dropped);
  counter("ponder_traces_total", "Search traces of the samples received.",
          summary.traces);
  counter("ponder_updates_total", "Updates (minibatch Adam steps).",
          summary.updates);
  counter("ponder_skipped_updates_total",
          "Updates skipped for a loss or gradient that was not finite.",
          summary.skipped_updates);
  counter("ponder_actors_departed_total",
          "Actor processes that left before the run's end.",
          summary.departures);
  counter("ponder_actors_refused_total",
          "Actors refused: their Hello (settings that differ, every slot "
          "held) or their CURVE handshake.",
          refused_hellos + summary.refused_connections);
  counter("ponder_bad_messages_total",
          "Messages dropped as malformed or impossible, the learner's and "
          "those its actors reported.",
          summary.bad_messages);
  counter("ponder_checkpoint_failures_total",
          "Checkpoints that could not be written.",
          summary.checkpoint_failures);
}

void AddBudget(const BudgetReport& budget, const MetricLabels& labels,
               MetricFamilies* metrics) {
  int64_t actors = 0;
  for (const ProcessBudget& process : budget.processes) {
    if (process.name != "learner") actors += process.processes;
    const std::pair<const char*, const CategorySeconds*> clocks[] = {
        {"wall", &process.wall},
        {"cpu", &process.cpu},
        {"modeled", process.modeled ? &*process.modeled : nullptr}};
    for (const auto& [clock, seconds] : clocks) {
      if (seconds == nullptr) continue;
      for (int c = 0; c < kNumTimeCategories; ++c) {
        const auto category = static_cast<TimeCategory>(c);
        metrics->Add(
            {"ponder_process_seconds_total", "counter",
             "Seconds of the budget each process spent per category, on "
             "each clock."},
            With(labels, {{"process", process.name},
                          {"category", TimeCategoryName(category)},
                          {"clock", clock}}),
            (*seconds)[category]);
      }
    }
  }
  metrics->Add({"ponder_actors_admitted_total", "counter",
                "Actor processes admitted into a slot, replacements included."},
               labels, static_cast<double>(actors));
}

}  // namespace

void AddRunMetrics(const RunMetricsInputs& run, const MetricLabels& labels,
                   MetricFamilies* metrics) {
  // A live run in a sweep has only its progress, which counts episodes too.
  const int64_t* episodes = run.summary != nullptr    ? &run.summary->episodes
                            : run.progress != nullptr ? &run.progress->episodes
                                                      : nullptr;
  if (episodes != nullptr) {
    metrics->Add({"ponder_episodes_total", "counter",
                  "Episodes finished within the budget."},
                 labels, static_cast<double>(*episodes));
  }
  if (run.progress != nullptr) AddProgress(*run.progress, labels, metrics);
  if (run.summary != nullptr) {
    AddCounts(*run.summary, run.refused_hellos, labels, metrics);
  }
  if (run.budget != nullptr) AddBudget(*run.budget, labels, metrics);
}

}  // namespace ponder
