#include "mcts/mcts.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"
#include "common/status_macros.h"

namespace ponder {
namespace {

// Below this share of eta, eta - nu^2 is rounding noise of the subtraction
// rather than a spread of returns.
constexpr double kRelativeVarianceFloor = 1e-9;
// Compaction is skipped for trees smaller than this: copying them would cost
// more than the memory it frees.
constexpr size_t kMinCompactionSize = 1024;

}  // namespace

absl::Status MctsOptions::Validate() const {
  if (!std::isfinite(gamma) || gamma < 0.0 || gamma > 1.0) {
    return absl::InvalidArgumentError(
        absl::StrCat("mcts: gamma must be in [0, 1], got ", gamma));
  }
  if (!std::isfinite(temperature) || temperature <= 0.0) {
    return absl::InvalidArgumentError(
        absl::StrCat("mcts: temperature must be positive, got ", temperature));
  }
  if (!std::isfinite(beta0) || beta0 <= 0.0 || beta0 > 1.0) {
    return absl::InvalidArgumentError(
        absl::StrCat("mcts: beta0 must be in (0, 1], got ", beta0));
  }
  return absl::OkStatus();
}

Mcts::Mcts(const MctsOptions& options, Environment* model, Evaluator* evaluator,
           uint64_t seed)
    : options_(options),
      options_status_(options.Validate()),
      model_(model),
      evaluator_(evaluator),
      rng_(seed) {
  if (model_ == nullptr || evaluator_ == nullptr) {
    options_status_ =
        absl::InvalidArgumentError("mcts: model and evaluator are required");
    return;
  }
  observation_size_ = model_->observation_size();
  num_actions_ = model_->num_actions();
  if (options_status_.ok() &&
      (observation_size_ != evaluator_->observation_size() ||
       num_actions_ != evaluator_->num_actions())) {
    options_status_ = absl::InvalidArgumentError(absl::StrCat(
        "mcts: the model has ", observation_size_, " observations and ",
        num_actions_, " actions but the evaluator expects ",
        evaluator_->observation_size(), " and ", evaluator_->num_actions()));
  }
  observation_scratch_.resize(observation_size_);
  prior_scratch_.resize(num_actions_);
}

absl::Status Mcts::CheckReady() const {
  PONDER_RETURN_IF_ERROR(options_status_);
  if (root_ < 0) {
    return absl::FailedPreconditionError("mcts: call StartEpisode first");
  }
  return absl::OkStatus();
}

absl::Status Mcts::CheckAction(int action) const {
  if (action < 0 || action >= num_actions_) {
    return absl::InvalidArgumentError(absl::StrCat(
        "mcts: action ", action, " out of range [0, ", num_actions_, ")"));
  }
  return absl::OkStatus();
}

absl::Status Mcts::StartEpisode(const Snapshot& root_state) {
  PONDER_RETURN_IF_ERROR(options_status_);
  root_ = -1;
  model_node_ = -1;
  nodes_.clear();
  edges_.clear();
  observations_.clear();
  snapshot_heap_bytes_ = 0;
  PONDER_RETURN_IF_ERROR(model_->Restore(root_state));
  root_ = AddNode(/*reward=*/0.0, /*terminal=*/false);
  model_node_ = root_;
  compacted_size_ = 1;
  step_ = 0;
  step_returns_.clear();
  reused_visits_ = 0;
  return absl::OkStatus();
}

int32_t Mcts::AddNode(double reward, bool terminal) {
  const int32_t index = static_cast<int32_t>(nodes_.size());
  Node& node = nodes_.emplace_back();
  node.snapshot = model_->Save();
  snapshot_heap_bytes_ += node.snapshot.MemoryBytes() - sizeof(Snapshot);
  node.reward = reward;
  node.terminal = terminal;
  model_->Observe(absl::MakeSpan(observation_scratch_));
  const size_t offset = observations_.size();
  observations_.resize(offset + observation_size_);
  float* observation = observations_.data() + offset;
  for (int i = 0; i < observation_size_; ++i) {
    observation[i] = static_cast<float>(observation_scratch_[i]);
  }
  // A terminal node is never selected from, so it needs neither priors nor
  // edges, and its value is 0 by definition.
  if (terminal) return index;
  ++counts_.evaluations;
  evaluator_->Evaluate(absl::MakeConstSpan(observation, observation_size_), 1,
                       absl::MakeSpan(prior_scratch_),
                       absl::MakeSpan(&node.value, 1));
  node.first_edge = static_cast<int32_t>(edges_.size());
  for (int a = 0; a < num_actions_; ++a) {
    Edge& edge = edges_.emplace_back();
    edge.q = node.value;
    edge.prior = prior_scratch_[a];
  }
  return index;
}

bool Mcts::TakeTie(int ties) {
  return std::uniform_int_distribution<int>(0, ties - 1)(rng_) == 0;
}

int Mcts::Select(const Node& node, double c) {
  const double exploration = c * std::sqrt(static_cast<double>(node.n));
  const double nu = normalization_.nu;
  const double sigma = normalization_.sigma;
  const Edge* edges = edges_.data() + node.first_edge;
  double best_score = -std::numeric_limits<double>::infinity();
  int best = 0;
  int ties = 0;
  for (int a = 0; a < num_actions_; ++a) {
    const Edge& edge = edges[a];
    const double score =
        (edge.q - nu) / sigma + exploration * edge.prior / (1.0 + edge.n);
    if (score > best_score) {
      best_score = score;
      best = a;
      ties = 1;
    } else if (score == best_score && TakeTie(++ties)) {
      best = a;
    }
  }
  return best;
}

absl::StatusOr<int32_t> Mcts::Expand(int32_t parent, int action) {
  if (model_node_ != parent) {
    model_node_ = -1;
    PONDER_RETURN_IF_ERROR(model_->Restore(nodes_[parent].snapshot));
  }
  model_node_ = -1;
  ++counts_.model_steps;
  PONDER_ASSIGN_OR_RETURN(StepResult step, model_->Step(action));
  const int32_t child = AddNode(step.reward, step.terminated);
  edges_[nodes_[parent].first_edge + action].child = child;
  model_node_ = child;
  return child;
}

absl::Status Mcts::RunTrace(int first_action, double c) {
  path_.clear();
  int32_t node = root_;
  int action = first_action >= 0 ? first_action : Select(nodes_[node], c);
  while (true) {
    path_.emplace_back(node, action);
    const int32_t child = edges_[nodes_[node].first_edge + action].child;
    if (child < 0) {
      PONDER_ASSIGN_OR_RETURN(node, Expand(node, action));
      break;
    }
    node = child;
    if (nodes_[node].terminal) break;
    action = Select(nodes_[node], c);
  }
  ++counts_.traces;
  counts_.path_steps += static_cast<int64_t>(path_.size());
  double value = nodes_[node].terminal ? 0.0 : nodes_[node].value;
  for (auto it = path_.rbegin(); it != path_.rend(); ++it) {
    Node& parent = nodes_[it->first];
    Edge& edge = edges_[parent.first_edge + it->second];
    value = nodes_[edge.child].reward + options_.gamma * value;
    edge.n += 1;
    edge.w += value;
    edge.q = edge.w / edge.n;
    parent.n += 1;
    parent.return_sum += value;
    parent.return_square_sum += value * value;
  }
  // The loop ends at the root, with the return backed up through it.
  step_returns_.push_back(value);
  return absl::OkStatus();
}

absl::StatusOr<int> Mcts::Search(int traces, double c,
                                 absl::FunctionRef<bool()> should_stop) {
  return RunTraces(/*first_action=*/-1, traces, c, should_stop);
}

absl::StatusOr<int> Mcts::SearchThrough(int action, int traces, double c,
                                        absl::FunctionRef<bool()> should_stop) {
  PONDER_RETURN_IF_ERROR(CheckAction(action));
  return RunTraces(action, traces, c, should_stop);
}

absl::StatusOr<int> Mcts::RunTraces(int first_action, int traces, double c,
                                    absl::FunctionRef<bool()> should_stop) {
  PONDER_RETURN_IF_ERROR(CheckReady());
  if (traces < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("mcts: traces must be >= 0, got ", traces));
  }
  if (!std::isfinite(c) || c < 0.0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "mcts: exploration constant must be finite and >= 0, got ", c));
  }
  if (nodes_[root_].terminal) {
    return absl::FailedPreconditionError(
        "mcts: the root is terminal; start a new episode");
  }
  // Reserved up front, so that the traces themselves allocate nothing here;
  // doubling keeps a rule that searches in small chunks linear.
  const size_t needed = step_returns_.size() + traces;
  if (step_returns_.capacity() < needed) {
    step_returns_.reserve(std::max(needed, 2 * step_returns_.capacity()));
  }
  int ran = 0;
  while (ran < traces && !should_stop()) {
    PONDER_RETURN_IF_ERROR(RunTrace(first_action, c));
    ++ran;
  }
  return ran;
}

RootTargets Mcts::Targets() const {
  RootTargets targets;
  targets.policy.assign(num_actions_, 0.0f);
  if (root_ < 0) return targets;
  const Node& root = nodes_[root_];
  if (root.terminal) return targets;
  const Edge* edges = edges_.data() + root.first_edge;
  int max_visits = 0;
  int64_t total = 0;
  for (int a = 0; a < num_actions_; ++a) {
    max_visits = std::max(max_visits, edges[a].n);
    total += edges[a].n;
  }
  if (total == 0) {
    std::fill(targets.policy.begin(), targets.policy.end(),
              1.0f / static_cast<float>(num_actions_));
    targets.value = root.value;
    return targets;
  }
  // Dividing by the largest count first keeps n^(1/T) finite for small T.
  const double exponent = 1.0 / options_.temperature;
  double policy_sum = 0.0;
  double value = 0.0;
  for (int a = 0; a < num_actions_; ++a) {
    const double weight =
        std::pow(static_cast<double>(edges[a].n) / max_visits, exponent);
    policy_sum += weight;
    value += static_cast<double>(edges[a].n) / total * edges[a].q;
  }
  for (int a = 0; a < num_actions_; ++a) {
    const double weight =
        std::pow(static_cast<double>(edges[a].n) / max_visits, exponent);
    targets.policy[a] = static_cast<float>(weight / policy_sum);
  }
  targets.value = static_cast<float>(value);
  return targets;
}

int Mcts::ChooseAction() {
  if (root_ < 0 || nodes_[root_].terminal) return 0;
  const Edge* edges = edges_.data() + nodes_[root_].first_edge;
  if (options_.argmax_action) {
    int best = 0;
    int ties = 0;
    for (int a = 0; a < num_actions_; ++a) {
      if (ties == 0 || edges[a].n > edges[best].n) {
        best = a;
        ties = 1;
      } else if (edges[a].n == edges[best].n && TakeTie(++ties)) {
        best = a;
      }
    }
    return best;
  }
  const RootTargets targets = Targets();
  double total = 0.0;
  for (float p : targets.policy) total += p;
  double draw = std::uniform_real_distribution<double>(0.0, total)(rng_);
  int last_possible = 0;
  for (int a = 0; a < num_actions_; ++a) {
    if (targets.policy[a] <= 0.0f) continue;
    last_possible = a;
    draw -= targets.policy[a];
    if (draw < 0.0) return a;
  }
  // Rounding can leave a sliver of `draw`; it belongs to the last action
  // with positive probability.
  return last_possible;
}

void Mcts::UpdateNormalization() {
  const Node& root = nodes_[root_];
  if (root.n == 0) return;
  const double mean = root.return_sum / root.n;
  const double mean_square = root.return_square_sum / root.n;
  // At t = 0 the formula is beta0 / beta0 = 1, but 1 - (1 - beta0) rounds,
  // which would leave a trace of the previous episode's statistics.
  const double denominator =
      step_ == 0 ? options_.beta0
                 : 1.0 - std::pow(1.0 - options_.beta0, step_ + 1);
  const double beta = options_.beta0 / denominator;
  ReturnNormalization& stats = normalization_;
  stats.nu = (1.0 - beta) * stats.nu + beta * mean;
  stats.eta = (1.0 - beta) * stats.eta + beta * mean_square;
  const double variance = stats.eta - stats.nu * stats.nu;
  if (std::isfinite(variance) &&
      variance > kRelativeVarianceFloor * std::abs(stats.eta)) {
    stats.sigma = std::sqrt(variance);
  }
}

absl::Status Mcts::Advance(int action) {
  PONDER_RETURN_IF_ERROR(CheckReady());
  PONDER_RETURN_IF_ERROR(CheckAction(action));
  const Node& root = nodes_[root_];
  const int32_t child =
      root.terminal ? -1 : edges_[root.first_edge + action].child;
  if (child < 0) {
    return absl::FailedPreconditionError(absl::StrCat(
        "mcts: action ", action,
        " has no child at the root (never tried); run traces before Advance"));
  }
  UpdateNormalization();
  ++step_;
  root_ = child;
  step_returns_.clear();
  reused_visits_ = nodes_[root_].n;
  MaybeCompact();
  return absl::OkStatus();
}

void Mcts::MaybeCompact() {
  if (nodes_.size() < std::max(kMinCompactionSize, 2 * compacted_size_)) {
    return;
  }
  remap_.assign(nodes_.size(), -1);
  spare_nodes_.clear();
  spare_edges_.clear();
  spare_observations_.clear();
  snapshot_heap_bytes_ = 0;
  // Breadth first: nodes are appended in the order they are visited, so the
  // k-th node copied is also the k-th whose edges are copied.
  remap_[root_] = 0;
  std::vector<int32_t>& order = order_;
  order.assign(1, root_);
  for (size_t k = 0; k < order.size(); ++k) {
    Node& old = nodes_[order[k]];
    Node& node = spare_nodes_.emplace_back(std::move(old));
    snapshot_heap_bytes_ += node.snapshot.MemoryBytes() - sizeof(Snapshot);
    const float* observation =
        observations_.data() +
        static_cast<size_t>(order[k]) * observation_size_;
    spare_observations_.insert(spare_observations_.end(), observation,
                               observation + observation_size_);
    if (node.first_edge < 0) continue;
    const int32_t first = node.first_edge;
    node.first_edge = static_cast<int32_t>(spare_edges_.size());
    for (int a = 0; a < num_actions_; ++a) {
      Edge edge = edges_[first + a];
      if (edge.child >= 0) {
        remap_[edge.child] = static_cast<int32_t>(order.size());
        order.push_back(edge.child);
        edge.child = remap_[edge.child];
      }
      spare_edges_.push_back(edge);
    }
  }
  model_node_ = model_node_ >= 0 ? remap_[model_node_] : -1;
  root_ = 0;
  nodes_.swap(spare_nodes_);
  edges_.swap(spare_edges_);
  observations_.swap(spare_observations_);
  // The old arena still owns the discarded nodes' snapshots.
  spare_nodes_.clear();
  compacted_size_ = nodes_.size();
}

int Mcts::root_visits() const { return root_ < 0 ? 0 : nodes_[root_].n; }

float Mcts::root_value() const {
  return root_ < 0 ? 0.0f : nodes_[root_].value;
}

bool Mcts::root_terminal() const {
  return root_ >= 0 && nodes_[root_].terminal;
}

absl::Span<const float> Mcts::RootObservation() const {
  if (root_ < 0) return {};
  return absl::MakeConstSpan(
      observations_.data() + static_cast<size_t>(root_) * observation_size_,
      observation_size_);
}

absl::StatusOr<std::vector<ActionStats>> Mcts::ActionStatsAt(
    absl::Span<const int> path) const {
  PONDER_RETURN_IF_ERROR(CheckReady());
  int32_t node = root_;
  for (int action : path) {
    if (action < 0 || action >= num_actions_ || nodes_[node].terminal ||
        edges_[nodes_[node].first_edge + action].child < 0) {
      return absl::NotFoundError("mcts: no node at that action path");
    }
    node = edges_[nodes_[node].first_edge + action].child;
  }
  if (nodes_[node].terminal) {
    return absl::NotFoundError("mcts: the node at that path is terminal");
  }
  std::vector<ActionStats> stats(num_actions_);
  const Edge* edges = edges_.data() + nodes_[node].first_edge;
  for (int a = 0; a < num_actions_; ++a) {
    stats[a] = {edges[a].n, edges[a].q, edges[a].prior, edges[a].child >= 0};
  }
  return stats;
}

size_t Mcts::MemoryBytes() const {
  return sizeof(*this) + nodes_.capacity() * sizeof(Node) +
         edges_.capacity() * sizeof(Edge) +
         observations_.capacity() * sizeof(float) + snapshot_heap_bytes_ +
         spare_nodes_.capacity() * sizeof(Node) +
         spare_edges_.capacity() * sizeof(Edge) +
         spare_observations_.capacity() * sizeof(float) +
         remap_.capacity() * sizeof(int32_t) +
         order_.capacity() * sizeof(int32_t) +
         path_.capacity() * sizeof(path_[0]) +
         step_returns_.capacity() * sizeof(double) +
         observation_scratch_.capacity() * sizeof(double) +
         prior_scratch_.capacity() * sizeof(float);
}

}  // namespace ponder
