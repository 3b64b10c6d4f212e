#include "metrics/metric_families.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "common/shortest_decimal.h"

namespace ponder {
namespace {

std::string EscapedLabelValue(const std::string& value) {
  std::string escaped;
  for (const char c : value) {
    if (c == '\\' || c == '"') {
      escaped += '\\';
      escaped += c;
    } else if (c == '\n') {
      escaped += "\\n";
    } else {
      escaped += c;
    }
  }
  return escaped;
}

std::string SampleValue(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "+Inf" : "-Inf";
  return ShortestDecimal(value);
}

}  // namespace

void MetricFamilies::Add(const MetricFamily& family, const MetricLabels& labels,
                         double value) {
  for (Samples& known : families_) {
    if (known.family.name == family.name) {
      known.samples.emplace_back(labels, value);
      return;
    }
  }
  families_.push_back({family, {{labels, value}}});
}

std::string MetricFamilies::Text(const MetricLabels& constant) const {
  std::string text;
  for (const Samples& family : families_) {
    absl::StrAppend(&text, "# HELP ", family.family.name, " ",
                    family.family.help, "\n# TYPE ", family.family.name, " ",
                    family.family.type, "\n");
    for (const auto& [labels, value] : family.samples) {
      text += family.family.name;
      const char* separator = "{";
      for (const MetricLabels* set : {&constant, &labels}) {
        for (const auto& [name, label_value] : *set) {
          absl::StrAppend(&text, separator, name, "=\"",
                          EscapedLabelValue(label_value), "\"");
          separator = ",";
        }
      }
      if (*separator == ',') text += "}";
      absl::StrAppend(&text, " ", SampleValue(value), "\n");
    }
  }
  return text;
}

}  // namespace ponder
