#include "experiment/sweep_comparison.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <system_error>
#include <tuple>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/status_macros.h"
#include "experiment/paper_defaults.h"
#include "experiment/sweep_config.h"
#include "experiment/sweep_report.h"
#include "planning/planning_rules.h"
#include "sweepdir/sweep_config_file.h"
#include "sweepdir/sweep_directory.h"

namespace ponder {
namespace {

namespace fs = std::filesystem;

// One directory's sweep as read.
struct Source {
  std::string dir;
  SweepConfig spec;
  std::vector<RunRecord> runs = {};  // finished, their own axes and names
  std::vector<std::string> unfinished = {};  // "3 n8-s2"
  // Per combination of its own axes: every setting of those runs (all but
  // n_mcts, seed and planning), as their configuration's texts, so that a
  // value written two ways is one value.
  std::map<SweepSettings, SweepSettings> settings = {};
};

absl::StatusOr<Source> ReadSource(const std::string& dir) {
  absl::StatusOr<SweepConfig> spec = ReadSweepConfig(dir);
  if (absl::IsNotFound(spec.status())) {
    return absl::NotFoundError(absl::StrCat(dir, " holds no ", kSweepConfigFile,
                                            ": not a sweep directory"));
  }
  PONDER_RETURN_IF_ERROR(spec.status());
  Source source{.dir = dir, .spec = *std::move(spec)};
  absl::StatusOr<ExperimentConfig> base =
      ExperimentConfigFromTexts(source.spec.settings);
  if (!base.ok()) {
    return absl::FailedPreconditionError(
        absl::StrCat(dir, "/", kSweepConfigFile,
                     ": its settings do not read as a configuration (",
                     base.status().message(), ")"));
  }
  for (const SweepRun& run : source.spec.Runs()) {
    if (source.settings.contains(run.axes)) continue;
    absl::StatusOr<ExperimentConfig> config = run.ConfigFrom(*base);
    if (!config.ok()) {
      return absl::FailedPreconditionError(
          absl::StrCat(dir, ": ", config.status().message()));
    }
    source.settings[run.axes] = SweepConfigFor(*config, {}).settings;
  }
  PONDER_ASSIGN_OR_RETURN(source.runs, CollectFinishedRuns(dir, source.spec));
  source.unfinished = UnfinishedRuns(dir, source.spec);
  return source;
}

// The distinct values of setting `name` over `source`'s runs, in their
// order.
std::vector<std::string> ValuesOf(const Source& source,
                                  const std::string& name) {
  std::vector<std::string> values;
  for (const SweepRun& run : source.spec.Runs()) {
    const SweepSettings& settings = source.settings.at(run.axes);
    auto value = settings.find(name);
    const std::string text = value == settings.end() ? "" : value->second;
    if (std::find(values.begin(), values.end(), text) == values.end()) {
      values.push_back(text);
    }
  }
  return values;
}

absl::Status CheckComparedAlike(const std::vector<Source>& sources) {
  for (const char* name : kComparedAlike) {
    const std::vector<std::string> first = ValuesOf(sources.front(), name);
    for (const Source& other : sources) {
      const std::vector<std::string> values = ValuesOf(other, name);
      if (values == first) continue;
      return absl::FailedPreconditionError(absl::StrCat(
          "--", name, " differs between the sweeps: ", sources.front().dir,
          " has ", name, "=", absl::StrJoin(first, ","), " but ", other.dir,
          " has ", name, "=", absl::StrJoin(values, ","),
          "; runs of another environment or budget are no comparison"));
    }
  }
  return absl::OkStatus();
}

// The combined axes: every source's own, and every setting whose text is
// not the same in every run of every source.
std::set<std::string> AxisNames(const std::vector<Source>& sources) {
  std::set<std::string> names;
  std::vector<const SweepSettings*> all;
  for (const Source& source : sources) {
    for (const auto& [name, values] : source.spec.grid) names.insert(name);
    for (const auto& [axes, settings] : source.settings) {
      all.push_back(&settings);
    }
  }
  for (const SweepSettings* settings : all) {
    for (const auto& [name, text] : *settings) {
      for (const SweepSettings* other : all) {
        auto value = other->find(name);
        if (value == other->end() || value->second != text) names.insert(name);
      }
    }
  }
  return names;
}

// `path` absolute, with its links resolved as far as it exists.
fs::path Resolved(const std::string& path) {
  std::error_code error;
  const fs::path absolute = fs::absolute(path, error).lexically_normal();
  fs::path resolved = fs::weakly_canonical(absolute, error);
  return error ? absolute : resolved;
}

// Whether `inner` is `outer` or a folder inside it.
bool Within(const fs::path& inner, const fs::path& outer) {
  auto [rest, unused] =
      std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
  return rest == outer.end();
}

// The run's folder as a path from `out_dir`: sweep.csv's `dir` is relative
// to the directory holding it.
std::string FolderFrom(const std::string& out_dir, const std::string& path) {
  return Resolved(path).lexically_relative(Resolved(out_dir)).generic_string();
}

// Whether two records of one run say the same of it: every column of
// sweep.csv but `dir`.
bool SameResults(const RunRecord& a, const RunRecord& b) {
  const RunSummary& x = a.summary;
  const RunSummary& y = b.summary;
  return std::tie(x.final_performance, x.final_window_episodes, x.episodes,
                  x.unfinished_episodes, x.real_steps, x.traces, x.updates,
                  x.weights_version, x.samples_dropped, x.bad_messages,
                  x.overshoot_s, x.budget_s, x.budget_kind) ==
             std::tie(y.final_performance, y.final_window_episodes, y.episodes,
                      y.unfinished_episodes, y.real_steps, y.traces, y.updates,
                      y.weights_version, y.samples_dropped, y.bad_messages,
                      y.overshoot_s, y.budget_s, y.budget_kind) &&
         a.traces_per_step == b.traces_per_step &&
         a.split.seconds == b.split.seconds;
}

template <typename T>
size_t PositionOf(const std::vector<T>& values, const T& value) {
  return std::find(values.begin(), values.end(), value) - values.begin();
}

template <typename T>
void AppendNew(const T& value, std::vector<T>* values) {
  if (PositionOf(*values, value) == values->size()) values->push_back(value);
}

// Whether `setting` is an option of a planning rule other than `rule`
// (e.g. gumbel_c_scale for a fixed run): one the run never reads, so its
// value does not describe the run.
bool IgnoredByRule(const std::string& rule, const std::string& setting) {
  bool rule_option = false;
  for (const RuleRegistration* registration : PlanningRules()) {
    for (const RuleOption& option : registration->options) {
      if (option.name != setting) continue;
      if (registration->name == rule) return false;
      rule_option = true;
    }
  }
  return rule_option;
}

// Whether the run's rule reads a setting among `axes` that is some rule's
// option (gumbel_c_scale for gumbel): the runs whose combinations others
// are listed under.
bool ReadsARuleOption(const std::string& rule, const SweepSettings& axes) {
  const RuleRegistration* registration = FindPlanningRule(rule);
  if (registration == nullptr) return false;
  for (const RuleOption& option : registration->options) {
    if (axes.contains(option.name)) return true;
  }
  return false;
}

// The combinations a run whose own are `own` is listed under: its own if
// its rule reads every axis; else every combination of `listed` that
// agrees with it on the axes it reads (its own if none does).
std::vector<SweepSettings> CombinationsOf(
    const std::string& rule, const SweepSettings& own,
    const std::vector<SweepSettings>& listed) {
  std::vector<std::string> read;
  bool ignores = false;
  for (const auto& [name, value] : own) {
    if (IgnoredByRule(rule, name)) {
      ignores = true;
    } else {
      read.push_back(name);
    }
  }
  if (!ignores) return {own};
  std::vector<SweepSettings> combinations;
  for (const SweepSettings& combination : listed) {
    bool agrees = true;
    for (const std::string& name : read) {
      agrees = agrees && combination.at(name) == own.at(name);
    }
    if (agrees) combinations.push_back(combination);
  }
  if (combinations.empty()) combinations.push_back(own);
  return combinations;
}

// The notes of results.md and what the terminal hears of unfinished runs.
void WriteNotes(const std::vector<Source>& sources,
                const std::set<std::string>& axes, size_t duplicates,
                SweepComparison* comparison) {
  std::vector<std::string> listed;
  size_t finished = 0;
  size_t total = 0;
  std::vector<std::string> unfinished;
  for (const Source& source : sources) {
    listed.push_back(absl::StrCat("`", source.dir, "` (", source.runs.size(),
                                  " finished runs)"));
    finished += source.runs.size();
    total += source.spec.Runs().size();
    if (!source.unfinished.empty()) {
      unfinished.push_back(absl::StrCat(
          "in ", source.dir, ": ", absl::StrJoin(source.unfinished, ", ")));
    }
  }
  std::string sources_note = absl::StrCat(
      "Compared by `ponder compare` from the finished runs of ", sources.size(),
      " sweep directories: ", absl::StrJoin(listed, ", "),
      ". Runs of the same seed in different directories are paired as in "
      "one sweep.");
  if (duplicates > 0) {
    absl::StrAppend(&sources_note, " ", duplicates,
                    " runs were in two directories with the same results and "
                    "are counted once.");
  }
  comparison->notes.push_back(sources_note);
  if (!axes.empty()) {
    comparison->notes.push_back(absl::StrCat(
        "Axes (settings that differ between the runs, each as `--grid` "
        "makes one): `",
        absl::StrJoin(axes, "`, `"),
        "`. Each combination of their values has its own best, and its rows "
        "are compared with that best only. A run whose rule does not read an "
        "axis (another rule's option, as gumbel_c_scale is to fixed) is "
        "listed under every combination of the runs that read such an "
        "option which agrees with it on the axes it reads."));
  }
  if (!unfinished.empty()) {
    comparison->unfinished =
        absl::StrCat(total - finished, " of ", total,
                     " runs are missing or unfinished (index name) ",
                     absl::StrJoin(unfinished, "; "));
    comparison->notes.push_back(absl::StrCat(
        "**Incomplete:** ", finished, " of ", total,
        " runs finished; unfinished (index name) ",
        absl::StrJoin(unfinished, "; "),
        "; finish them in their sweep directories and compare again."));
  }
}

}  // namespace

absl::StatusOr<SweepComparison> CombineSweeps(
    const std::vector<std::string>& sweep_dirs, const std::string& out_dir) {
  std::vector<Source> sources;
  for (const std::string& dir : sweep_dirs) {
    PONDER_ASSIGN_OR_RETURN(Source source, ReadSource(dir));
    sources.push_back(std::move(source));
  }
  if (sources.empty()) {
    return absl::InvalidArgumentError("no sweep directory to compare");
  }
  PONDER_RETURN_IF_ERROR(CheckComparedAlike(sources));
  const std::set<std::string> axes = AxisNames(sources);

  SweepComparison comparison;
  SweepConfig& spec = comparison.spec;
  spec.planning.clear();
  spec.seeds.clear();
  std::set<int> seeds;
  std::set<int> n_mcts;
  for (const Source& source : sources) {
    for (const std::string& rule : source.spec.planning) {
      AppendNew(rule, &spec.planning);
      const std::vector<int>& budgets = source.spec.NmctsOf(rule);
      n_mcts.insert(budgets.begin(), budgets.end());
    }
    seeds.insert(source.spec.seeds.begin(), source.spec.seeds.end());
  }
  spec.seeds.assign(seeds.begin(), seeds.end());
  spec.n_mcts.assign(n_mcts.begin(), n_mcts.end());

  // Each finished run's own combination of the axes; the combinations of
  // the runs that read a rule option among them (else all), which a run
  // whose rule does not read an axis is listed under.
  std::vector<std::vector<SweepSettings>> own(sources.size());
  std::vector<SweepSettings> listed;
  std::vector<SweepSettings> all;
  for (size_t i = 0; i < sources.size(); ++i) {
    for (const RunRecord& record : sources[i].runs) {
      SweepSettings combination;
      for (const std::string& name : axes) {
        combination[name] = sources[i].settings.at(record.run.axes).at(name);
      }
      if (ReadsARuleOption(record.run.planning, combination)) {
        AppendNew(combination, &listed);
      }
      AppendNew(combination, &all);
      own[i].push_back(std::move(combination));
    }
  }
  if (listed.empty()) listed = all;

  // Each run under the combined axes, once, and where it came from.
  using RunKey = std::tuple<SweepSettings, std::string, int, int>;
  std::map<RunKey, std::pair<const RunRecord*, std::string>> found;
  size_t duplicates = 0;
  for (size_t i = 0; i < sources.size(); ++i) {
    const Source& source = sources[i];
    for (size_t r = 0; r < source.runs.size(); ++r) {
      const RunRecord& record = source.runs[r];
      const std::string path =
          SweepDirectory(source.dir).Run(record.run.Name());
      for (const SweepSettings& combination :
           CombinationsOf(record.run.planning, own[i][r], listed)) {
        for (const auto& [name, value] : combination) {
          AppendNew(value, &spec.grid[name]);
        }
        RunRecord combined = record;
        combined.run.axes = combination;
        combined.dir = FolderFrom(out_dir, path);
        const RunKey key = {combined.run.axes, combined.run.planning,
                            combined.run.n_mcts, combined.run.seed};
        auto [seen, added] = found.try_emplace(key, &record, path);
        if (added) {
          comparison.runs.push_back(std::move(combined));
          continue;
        }
        if (!SameResults(*seen->second.first, record)) {
          return absl::FailedPreconditionError(absl::StrCat(
              seen->second.second, " and ", path,
              " are the same run (the same settings and seed) with different "
              "results; compare without one of their directories"));
        }
        ++duplicates;
      }
    }
  }
  if (comparison.runs.empty()) {
    return absl::FailedPreconditionError(
        absl::StrCat("no finished run in ", absl::StrJoin(sweep_dirs, ", ")));
  }
  // Outside the axes every run has the same texts: any finished run's.
  for (const Source& source : sources) {
    if (source.runs.empty()) continue;
    spec.settings = source.settings.at(source.runs.front().run.axes);
    break;
  }
  for (const std::string& name : axes) spec.settings.erase(name);

  // The combined grid's order (sweepdir/sweep_records.h): the axes' values
  // (the first axis by name slowest), the rules, n_mcts, the seed.
  auto order = [&spec](const RunRecord& record) {
    std::vector<size_t> positions;
    for (const auto& [name, value] : record.run.axes) {
      positions.push_back(PositionOf(spec.grid.at(name), value));
    }
    return std::make_tuple(positions,
                           PositionOf(spec.planning, record.run.planning),
                           record.run.n_mcts, record.run.seed);
  };
  std::sort(comparison.runs.begin(), comparison.runs.end(),
            [&order](const RunRecord& a, const RunRecord& b) {
              return order(a) < order(b);
            });
  WriteNotes(sources, axes, duplicates, &comparison);
  return comparison;
}

absl::Status CheckComparisonOut(const std::string& out,
                                const std::vector<std::string>& sweeps) {
  if (out.empty()) {
    return absl::InvalidArgumentError(
        "--out=DIR is required: the folder of the combined tables");
  }
  for (const std::string& sweep : sweeps) {
    if (Within(Resolved(out), Resolved(sweep))) {
      return absl::InvalidArgumentError(absl::StrCat(
          "--out=", out, " is ", sweep,
          " or inside it, a sweep directory it reads: write the comparison "
          "elsewhere"));
    }
  }
  std::error_code error;
  if (!fs::exists(out, error)) return absl::OkStatus();
  if (!fs::is_directory(out, error)) {
    return absl::FailedPreconditionError(
        absl::StrCat("--out=", out, " exists and is not a folder"));
  }
  if (fs::is_empty(out, error) ||
      fs::exists(SweepDirectory(out).compare_sources(), error)) {
    return absl::OkStatus();
  }
  return absl::FailedPreconditionError(absl::StrCat(
      "--out=", out, " holds something other than a comparison (no ",
      kCompareSourcesFile, "); use a new or empty folder"));
}

}  // namespace ponder
