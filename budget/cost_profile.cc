#include "budget/cost_profile.h"

#include <set>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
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

bool IsCostKey(absl::string_view key) {
  for (absl::string_view known : kCostKeys) {
    if (key == known) return true;
  }
  return false;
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
                                      absl::StrJoin(kCostKeys, ", "), ")"));
    }
    if (key == kReplayPath) {
      if (!value.is_boolean())
        return Bad(origin, where + " must be true or false");
      values[key] = value.get<bool>() ? 1.0 : 0.0;
      continue;
    }
    if (!value.is_number() || value.get<double>() < 0.0) {
      return Bad(origin,
                 absl::StrCat(where, " must be a number of seconds >= 0 (got ",
                              DumpJson(value), ")"));
    }
    values[key] = value.get<double>();
  }
  return values;
}

}  // namespace

const char* BudgetCheckName(BudgetCheck check) {
  return check == BudgetCheck::kEveryCharge ? "charge" : "episode";
}

CategorySeconds ChargeRates::Charge(const OperationCounts& counts) const {
  CategorySeconds seconds;
  seconds[TimeCategory::kPlan] =
      trace * static_cast<double>(counts.traces) +
      search_step * static_cast<double>(ChargedSearchSteps(counts)) +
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
                                                  double forward_flops) const {
  PONDER_RETURN_IF_ERROR(CheckPrices(env));
  std::map<std::string, double> values =
      sections_.at(std::string(kDefaultSection));
  for (const auto& [key, value] : sections_.at(std::string(env))) {
    values[key] = value;
  }
  const double flop = values.at("flop_s");
  ChargeRates rates;
  rates.trace = values.at("trace_s");
  rates.search_step = values.at("search_step_s");
  rates.replay_path = values.at("replay_path") != 0.0;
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
