#include "budget/cost_profile.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>
#include <set>
#include <utility>

#include "absl/algorithm/container.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/types/span.h"
#include "budget/builtin_profiles.h"
#include "common/file_util.h"
#include "common/status_macros.h"
#include "envs/registry.h"

namespace ponder {
namespace {

// Every cost key of a section, in the order docs/modeled_clock.md lists
// them. replay_path is a flag (stored as 0 or 1); the rest are seconds.
constexpr absl::string_view kCostKeys[] = {
    "trace_s",         "search_step_s", "replay_path", "evaluation_s",
    "real_step_s",     "episode_s",     "update_s",    "update_sample_s",
    "training_call_s", "flop_s"};
constexpr absl::string_view kReplayPath = "replay_path";
constexpr absl::string_view kDefaultSection = "default";
// The original's trace depth over a run (ReplayDepth), optional and all or
// none in a section: mean depths before and after the ramp at one trace per
// real step and their rise per doubling of the traces, clamped to [1, most];
// where the ramp starts and ends, in real steps' worth of traces at one
// trace per step, scaling as (traces per step)^-exponent.
constexpr absl::string_view kDepthStart = "replay_depth_start";
constexpr absl::string_view kDepthStartPerDoubling =
    "replay_depth_start_per_doubling";
constexpr absl::string_view kDepthEnd = "replay_depth_end";
constexpr absl::string_view kDepthEndPerDoubling =
    "replay_depth_end_per_doubling";
constexpr absl::string_view kDepthMost = "replay_depth_most";
constexpr absl::string_view kRampFromSteps = "replay_depth_ramp_from_steps";
constexpr absl::string_view kRampToSteps = "replay_depth_ramp_to_steps";
constexpr absl::string_view kRampExponent = "replay_depth_ramp_exponent";
constexpr absl::string_view kDepthKeys[] = {
    kDepthStart, kDepthStartPerDoubling, kDepthEnd,    kDepthEndPerDoubling,
    kDepthMost,  kRampFromSteps,         kRampToSteps, kRampExponent};

constexpr absl::string_view kSignedDepthKeys[] = {
    kDepthStart, kDepthStartPerDoubling, kDepthEnd, kDepthEndPerDoubling,
    kRampExponent};

bool IsIn(absl::string_view key, absl::Span<const absl::string_view> keys) {
  return absl::c_linear_search(keys, key);
}

bool IsCostKey(absl::string_view key) {
  return IsIn(key, kCostKeys) || IsIn(key, kDepthKeys);
}

absl::Status Bad(absl::string_view origin, absl::string_view what) {
  return absl::InvalidArgumentError(
      absl::StrCat("cost profile ", origin, ": ", what));
}

absl::Status CheckKeys(const Json& object, absl::string_view where,
                       const std::set<absl::string_view>& allowed,
                       absl::string_view origin) {
  for (const auto& [key, value] : object.items()) {
    if (!allowed.contains(key)) {
      return Bad(origin,
                 absl::StrCat("unknown key '", key, "' in ", where,
                              " (known: ", absl::StrJoin(allowed, ", "), ")"));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<std::map<std::string, double>> ParseSection(
    const Json& section, const std::string& name, absl::string_view origin) {
  if (!section.is_object()) {
    return Bad(origin, absl::StrCat("costs.", name, " must be an object"));
  }
  std::map<std::string, double> values;
  for (const auto& [key, value] : section.items()) {
    const std::string where = absl::StrCat("costs.", name, ".", key);
    if (!IsCostKey(key)) {
      return Bad(origin, absl::StrCat("unknown key '", where, "' (known: ",
                                      absl::StrJoin(kCostKeys, ", "), ", ",
                                      absl::StrJoin(kDepthKeys, ", "), ")"));
    }
    if (key == kReplayPath) {
      if (!value.is_boolean())
        return Bad(origin, where + " must be true or false");
      values[key] = value.get<bool>() ? 1.0 : 0.0;
      continue;
    }
    // A depth's intercepts, rises and the ramp's exponent may have any
    // sign: the depths they give are clamped to [1, replay_depth_most].
    const bool any_sign = IsIn(key, kSignedDepthKeys);
    if (!value.is_number() || !std::isfinite(value.get<double>()) ||
        (!any_sign && value.get<double>() < 0.0)) {
      const char* kind = any_sign                ? "finite number"
                         : IsIn(key, kDepthKeys) ? "number >= 0"
                                                 : "number of seconds >= 0";
      return Bad(origin, absl::StrCat(where, " must be a ", kind, " (got ",
                                      DumpJson(value), ")"));
    }
    values[key] = value.get<double>();
  }
  return values;
}

// A section's replay depths: all of the keys or none, a ramp that ends
// after it starts, a most of at least the one step every trace takes, and
// only where traces replay their path (`replays`: the section's
// replay_path, or the default's).
absl::Status CheckReplayDepth(const std::map<std::string, double>& values,
                              const std::string& name, bool replays,
                              absl::string_view origin) {
  std::vector<absl::string_view> missing;
  for (absl::string_view key : kDepthKeys) {
    if (!values.contains(std::string(key))) missing.push_back(key);
  }
  if (missing.size() == std::size(kDepthKeys)) return absl::OkStatus();
  const std::string where = absl::StrCat("costs.", name);
  if (!missing.empty()) {
    return Bad(origin, absl::StrCat(where,
                                    " gives some replay_depth_* keys "
                                    "but not ",
                                    absl::StrJoin(missing, ", "),
                                    " (all of them or none)"));
  }
  if (!replays) {
    return Bad(origin, absl::StrCat(where,
                                    ".replay_depth_* need replay_path "
                                    "true (they price a replayed path)"));
  }
  if (values.at(std::string(kDepthMost)) < 1.0) {
    return Bad(origin, absl::StrCat(where, ".", kDepthMost,
                                    " must be >= 1 (a trace takes at least "
                                    "one step)"));
  }
  if (values.at(std::string(kRampFromSteps)) >
      values.at(std::string(kRampToSteps))) {
    return Bad(origin, absl::StrCat(where, ".", kRampFromSteps,
                                    " must not exceed ", kRampToSteps));
  }
  return absl::OkStatus();
}

double Value(const std::map<std::string, double>& values,
             absl::string_view key) {
  return values.at(std::string(key));
}

// The replay depths of a run of `traces_per_step` traces per real step
// from the merged section `values`, if it gives them.
std::optional<ReplayDepth> ReplayDepthFor(
    const std::map<std::string, double>& values, int traces_per_step) {
  if (!values.contains(std::string(kDepthStart))) return std::nullopt;
  const double traces = std::max(traces_per_step, 1);
  const double doublings = std::log2(traces);
  const double most = Value(values, kDepthMost);
  const auto depth = [&](absl::string_view at_one, absl::string_view rise) {
    return std::clamp(Value(values, at_one) + Value(values, rise) * doublings,
                      1.0, most);
  };
  // Traces in one real step's worth of progress, scaled by the exponent.
  const double traces_per_ramp_step =
      traces * std::pow(traces, -Value(values, kRampExponent));
  ReplayDepth replay;
  replay.start = depth(kDepthStart, kDepthStartPerDoubling);
  replay.end = depth(kDepthEnd, kDepthEndPerDoubling);
  replay.ramp_from = Value(values, kRampFromSteps) * traces_per_ramp_step;
  replay.ramp_to = Value(values, kRampToSteps) * traces_per_ramp_step;
  return replay;
}

}  // namespace

const char* BudgetCheckName(BudgetCheck check) {
  return check == BudgetCheck::kEveryCharge ? "charge" : "episode";
}

double ReplayDepth::StepsOf(int64_t traces) const {
  const double t = static_cast<double>(traces);
  double steps = start * t;
  if (t <= ramp_from) return steps;
  // The ramp adds (end - start), growing linearly over its width.
  const double width = ramp_to - ramp_from;
  const double rise = end - start;
  if (t <= ramp_to)
    return steps + rise * (t - ramp_from) * (t - ramp_from) / (2.0 * width);
  return steps + rise * (width / 2.0 + (t - ramp_to));
}

double ChargeRates::ChargedSearchSteps(const OperationCounts& counts) const {
  if (!replay_path) return static_cast<double>(counts.model_steps);
  if (replay_depth.has_value()) return replay_depth->StepsOf(counts.traces);
  return static_cast<double>(counts.path_steps);
}

CategorySeconds ChargeRates::Charge(const OperationCounts& counts) const {
  CategorySeconds seconds;
  seconds[TimeCategory::kPlan] =
      trace * static_cast<double>(counts.traces) +
      search_step * ChargedSearchSteps(counts) +
      evaluation * static_cast<double>(counts.evaluations);
  seconds[TimeCategory::kAct] =
      real_step * static_cast<double>(counts.real_steps) +
      episode * static_cast<double>(counts.episodes);
  seconds[TimeCategory::kLearn] =
      update * static_cast<double>(counts.updates) +
      update_sample * static_cast<double>(counts.update_samples) +
      training_call * static_cast<double>(counts.training_calls);
  return seconds;
}

double ChargeRates::Seconds(const OperationCounts& counts) const {
  // Summed in the category order of Charge(), so both give the same bits.
  const CategorySeconds seconds = Charge(counts);
  return seconds.Total();
}

std::vector<std::string> CostProfile::BuiltinNames() {
  std::vector<std::string> names;
  for (const BuiltinProfile& profile : BuiltinProfiles()) {
    names.emplace_back(profile.name);
  }
  return names;
}

absl::StatusOr<CostProfile> CostProfile::Load(absl::string_view name_or_path) {
  for (const BuiltinProfile& profile : BuiltinProfiles()) {
    if (profile.name == name_or_path) {
      return Parse(profile.text, absl::StrCat("'", name_or_path, "'"));
    }
  }
  absl::StatusOr<std::string> text = ReadFile(std::string(name_or_path));
  if (!text.ok()) {
    return absl::NotFoundError(absl::StrCat(
        "--cost_profile=", name_or_path, " is neither a built-in profile (",
        absl::StrJoin(BuiltinNames(), ", "),
        ") nor a readable file: ", text.status().message()));
  }
  return Parse(*text, name_or_path);
}

absl::StatusOr<CostProfile> CostProfile::Parse(absl::string_view text,
                                               absl::string_view origin) {
  absl::StatusOr<Json> parsed = ParseJson(text);
  if (!parsed.ok()) return Bad(origin, parsed.status().message());
  const Json& json = *parsed;
  if (!json.is_object()) return Bad(origin, "must be a JSON object");
  PONDER_RETURN_IF_ERROR(CheckKeys(
      json, "the profile",
      {"name", "description", "budget_check", "costs", "sources"}, origin));
  CostProfile profile;
  for (const char* key : {"name", "description", "budget_check"}) {
    absl::StatusOr<std::string> value = JsonGet<std::string>(json, key);
    if (!value.ok() || value->empty()) {
      return Bad(origin,
                 absl::StrCat("'", key, "' must be a non-empty string"));
    }
  }
  profile.name_ = json["name"].get<std::string>();
  const std::string check = json["budget_check"].get<std::string>();
  if (check == "charge") {
    profile.check_ = BudgetCheck::kEveryCharge;
  } else if (check == "episode") {
    profile.check_ = BudgetCheck::kBetweenEpisodes;
  } else {
    return Bad(origin, absl::StrCat("budget_check must be charge or episode, "
                                    "not '",
                                    check, "'"));
  }
  absl::StatusOr<const Json*> costs = JsonGetObject(json, "costs");
  if (!costs.ok()) return Bad(origin, "'costs' must be an object");
  for (const auto& [section, costs_of_section] : (*costs)->items()) {
    if (section != kDefaultSection && !FindEnvironment(section).ok()) {
      return Bad(origin, absl::StrCat("costs.", section,
                                      ": not an environment (known: default, ",
                                      absl::StrJoin(EnvironmentNames(), ", "),
                                      " and python:FILE.py:CLASS)"));
    }
    PONDER_ASSIGN_OR_RETURN(profile.sections_[section],
                            ParseSection(costs_of_section, section, origin));
  }
  auto defaults = profile.sections_.find(std::string(kDefaultSection));
  if (defaults == profile.sections_.end()) {
    return Bad(origin, "costs.default is missing");
  }
  for (absl::string_view key : kCostKeys) {
    if (!defaults->second.contains(std::string(key))) {
      return Bad(origin, absl::StrCat("costs.default.", key, " is missing"));
    }
  }
  for (const auto& [section, values] : profile.sections_) {
    auto replays = values.find(std::string(kReplayPath));
    PONDER_RETURN_IF_ERROR(CheckReplayDepth(
        values, section,
        (replays != values.end() ? replays->second
                                 : Value(defaults->second, kReplayPath)) != 0.0,
        origin));
  }
  if (json.contains("sources")) {
    const Json& sources = json["sources"];
    if (!sources.is_object()) return Bad(origin, "'sources' must be an object");
    for (const auto& [key, source] : sources.items()) {
      const size_t dot = key.find('.');
      const std::string section = key.substr(0, dot);
      auto it = profile.sections_.find(section);
      if (dot == std::string::npos || it == profile.sections_.end() ||
          !it->second.contains(key.substr(dot + 1))) {
        return Bad(origin, absl::StrCat("sources.", key,
                                        " names no cost of the profile"));
      }
      if (!source.is_string()) {
        return Bad(origin, absl::StrCat("sources.", key, " must be a string"));
      }
    }
  }
  profile.json_ = json;
  return profile;
}

absl::Status CostProfile::CheckPrices(absl::string_view env) const {
  if (sections_.contains(std::string(env))) return absl::OkStatus();
  std::vector<std::string> priced;
  for (const auto& [section, costs] : sections_) {
    if (section != kDefaultSection) priced.push_back(section);
  }
  return absl::InvalidArgumentError(absl::StrCat(
      "cost profile ", name_, " does not price environment ", env,
      " (it prices ", priced.empty() ? "none" : absl::StrJoin(priced, ", "),
      "); measure it with `ponder calibrate --env=", env,
      " --out=FILE` and run with --cost_profile=FILE"));
}

absl::StatusOr<ChargeRates> CostProfile::RatesFor(absl::string_view env,
                                                  double forward_flops,
                                                  int traces_per_step) const {
  PONDER_RETURN_IF_ERROR(CheckPrices(env));
  std::map<std::string, double> values =
      sections_.at(std::string(kDefaultSection));
  // Replay depths come whole (all or none in a section), from the
  // environment's section or from the default.
  for (const auto& [key, value] : sections_.at(std::string(env))) {
    values[key] = value;
  }
  const double flop = values.at("flop_s");
  ChargeRates rates;
  rates.trace = values.at("trace_s");
  rates.search_step = values.at("search_step_s");
  rates.replay_path = values.at("replay_path") != 0.0;
  if (rates.replay_path) {
    rates.replay_depth = ReplayDepthFor(values, traces_per_step);
  }
  rates.evaluation = values.at("evaluation_s") + flop * forward_flops;
  rates.real_step = values.at("real_step_s");
  rates.episode = values.at("episode_s");
  rates.update = values.at("update_s");
  rates.update_sample =
      values.at("update_sample_s") + flop * 3.0 * forward_flops;
  rates.training_call = values.at("training_call_s");
  rates.check = check_;
  return rates;
}

}  // namespace ponder
