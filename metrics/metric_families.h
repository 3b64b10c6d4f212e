// Metrics in Prometheus' text exposition format (version 0.0.4), gathered
// by family so that each family's HELP, TYPE and samples stand together
// however the samples were added (a sweep adds every run's in turn).
//
//   MetricFamilies metrics;
//   metrics.Add({"ponder_episodes_total", "counter", "Episodes finished."},
//               {{"env", "cartpole"}}, 12);
//   std::string text = metrics.Text({{"run_id", "1f2e..."}});
#ifndef PONDER_METRICS_METRIC_FAMILIES_H_
#define PONDER_METRICS_METRIC_FAMILIES_H_

#include <string>
#include <utility>
#include <vector>

namespace ponder {

// Label names and values, in the order they are written.
using MetricLabels = std::vector<std::pair<std::string, std::string>>;

struct MetricFamily {
  std::string name;  // counters end in _total
  std::string type;  // "counter" or "gauge"
  std::string help;
};

class MetricFamilies {
 public:
  // One sample of `family`; the first sample of a name fixes its type and
  // help.
  void Add(const MetricFamily& family, const MetricLabels& labels,
           double value);
  bool empty() const { return families_.empty(); }
  // Every family in the order first added, each sample's labels after
  // `constant` ones; label values escaped as the format says.
  std::string Text(const MetricLabels& constant = {}) const;

 private:
  struct Samples {
    MetricFamily family;
    std::vector<std::pair<MetricLabels, double>> samples;
  };
  std::vector<Samples> families_;
};

}  // namespace ponder

#endif  // PONDER_METRICS_METRIC_FAMILIES_H_
