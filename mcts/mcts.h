// The paper's Monte Carlo tree search for one player in a deterministic model.
//
// The environment is the model: each node holds the exact environment state
// (a Snapshot) reached by its action path, with the observation, the reward
// on arrival and the terminal flag. A trace descends from the root by
// selection until it picks an action that has no child yet (it expands
// exactly that one node, evaluated by the network) or reaches a terminal
// node; there is no depth limit and no rollout. Selection maximises
//   (Q(s,a) - nu) / sigma + c * P(s,a) * sqrt(n(s)) / (1 + n(s,a)),
// ties broken uniformly at random, where nu and sigma normalise the returns
// seen at the root (updated on every Advance). The real action's child
// becomes the next root with its statistics (tree reuse).
//
//   Mcts search(MctsOptions(), model.get(), &network, /*seed=*/1);
//   PONDER_RETURN_IF_ERROR(search.StartEpisode(real->Save()));
//   while (...) {
//     auto never = [] { return false; };
//     PONDER_ASSIGN_OR_RETURN(int ran, search.Search(8, c, never));
//     RootTargets targets = search.Targets();  // the training sample
//     int action = search.ChooseAction();
//     ... real->Step(action) ...
//     PONDER_RETURN_IF_ERROR(search.Advance(action));
//   }
//
// Terminal means StepResult::terminated only: the time limit belongs to the
// agent loop, so the model should not impose one (see
// actor/episode_environments.h).
// Not thread-safe. The same seed, options, model and evaluator give the same
// tree, targets and actions.
#ifndef PONDER_MCTS_MCTS_H_
#define PONDER_MCTS_MCTS_H_

#include <cstddef>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "absl/functional/function_ref.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "budget/operation_counts.h"
#include "envs/environment.h"
#include "net/evaluator.h"

namespace ponder {

struct MctsOptions {
  double gamma = 1.0;          // discount in the backup; the paper's 1.0
  double temperature = 1.0;    // T in pi = n^(1/T) / sum; the paper's 1, > 0
  double beta0 = 0.01;         // return-normalisation step size, in (0, 1]
  bool argmax_action = false;  // ChooseAction takes the most visited action

  absl::Status Validate() const;
};

// The search's training targets at the root.
struct RootTargets {
  std::vector<float> policy;  // pi(a) = n(a)^(1/T) / sum_b n(b)^(1/T)
  float value = 0.0f;         // V_hat = sum_a n(a) / N * Q(a), raw returns
};

// The root-return normalisation used in selection.
struct ReturnNormalization {
  double nu = 0.0;      // running mean of root returns
  double eta = 1000.0;  // running mean of squared root returns
  double sigma = 1.0;   // sqrt(eta - nu^2), guarded (see Advance)
};

// One action's statistics at a node, for inspection and tests.
struct ActionStats {
  int visits = 0;         // n(s,a)
  double q = 0.0;         // Q(s,a): W / n, or V(s) before the first visit
  float prior = 0.0f;     // P(s,a)
  bool expanded = false;  // whether the child node exists
};

class Mcts {
 public:
  // `model` is the environment the search plans in; the search restores
  // snapshots into it, so its state is clobbered. `evaluator` gives priors
  // and values. Both must outlive the search. Invalid options or sizes that
  // disagree between model and evaluator make StartEpisode fail.
  Mcts(const MctsOptions& options, Environment* model, Evaluator* evaluator,
       uint64_t seed);

  // Discards the tree and roots a new one at `root_state` (a snapshot of the
  // real environment); the step index t goes back to 0. The normalisation
  // statistics carry over, as in the original; the first Advance of the
  // episode replaces them (beta = 1 at t = 0).
  absl::Status StartEpisode(const Snapshot& root_state);

  // Runs up to `traces` new traces from the root with exploration constant
  // `c`, calling `should_stop` before each; returns the number run. Errors:
  // no episode started, a terminal root, traces < 0, c negative or not
  // finite, or a model/evaluator failure (the tree is then as it was before
  // the failing trace).
  absl::StatusOr<int> Search(int traces, double c,
                             absl::FunctionRef<bool()> should_stop);
  // The same, with the first action of every trace forced to `action` (the
  // root's child is expanded by the first trace if it has none); below it
  // selection is as in Search. For rules that choose the root's actions
  // themselves (planning/gumbel_rule.h). An action out of range is an error
  // too.
  absl::StatusOr<int> SearchThrough(int action, int traces, double c,
                                    absl::FunctionRef<bool()> should_stop);

  // pi and V_hat at the root. Before any trace: uniform pi and the root's
  // network value.
  RootTargets Targets() const;

  // Samples an action from pi with the search's RNG, or with
  // options.argmax_action the most visited one (ties at random).
  int ChooseAction();

  // Makes the child reached by `action` the root, keeping its subtree, after
  // updating the normalisation from the current root's returns with t = the
  // step index: beta = beta0 / (1 - (1 - beta0)^(t + 1)),
  // nu <- (1 - beta) nu + beta mean(R), eta <- (1 - beta) eta + beta mean(R^2),
  // sigma = sqrt(eta - nu^2). The root's returns are all the returns backed up
  // through it, including those recorded before it became the root, as the
  // original's per-node return lists. If eta - nu^2 is not above 1e-9 * eta
  // (all returns equal up to rounding) or not finite, sigma keeps its previous
  // value, so selection never divides by zero. An action out of range or one
  // whose child does not exist (never tried) is an error.
  absl::Status Advance(int action);

  int episode_step() const { return step_; }
  const ReturnNormalization& normalization() const { return normalization_; }
  // What a search must carry over to continue another one's run between
  // episodes (actor/episode_player.h Resume): the tie-break and action RNG
  // restarts from `seed`, the normalisation is replaced.
  void Reseed(uint64_t seed) { rng_.seed(seed); }
  void set_normalization(const ReturnNormalization& normalization) {
    normalization_ = normalization;
  }
  int num_actions() const { return num_actions_; }
  int root_visits() const;
  bool root_terminal() const;
  // The network's value of the root state (0 at a terminal root).
  float root_value() const;
  // The raw returns the traces since the last StartEpisode or Advance backed
  // up through the root, oldest first: what a planning rule reads of the
  // step's search (planning/planning_rule.h).
  absl::Span<const double> step_returns() const { return step_returns_; }
  // The root's visits at the last StartEpisode or Advance: those its subtree
  // kept from earlier steps.
  int reused_visits() const { return reused_visits_; }
  // The observation stored at the root node (the model's view of the state).
  absl::Span<const float> RootObservation() const;
  // The statistics of every action at the node reached from the root by
  // `path`; NotFound if that node does not exist or is terminal.
  absl::StatusOr<std::vector<ActionStats>> ActionStatsAt(
      absl::Span<const int> path) const;

  // Nodes held, including branches left behind by Advance that have not been
  // compacted away yet (compaction runs when they make up half the arena).
  size_t node_count() const { return nodes_.size(); }
  // Bytes held by the tree: arenas at capacity, snapshot heap storage and
  // scratch buffers.
  size_t MemoryBytes() const;

  // Planning work since construction, for the modeled clock: traces, the
  // actions from the root summed over them, the model steps simulated and
  // the network evaluations (the acting and learning fields stay 0).
  const OperationCounts& counts() const { return counts_; }

 private:
  struct Edge {
    double q = 0.0;  // W / n, or the parent's value before the first visit
    double w = 0.0;
    int32_t child = -1;  // index into nodes_, -1 until expanded
    int32_t n = 0;
    float prior = 0.0f;
  };
  struct Node {
    Snapshot snapshot;
    double reward = 0.0;  // reward on arriving in this state
    // Sums over every return backed up through this node; n counts them.
    double return_sum = 0.0;
    double return_square_sum = 0.0;
    float value = 0.0f;       // network value; 0 at a terminal
    int32_t n = 0;            // traces that passed through (not ended here)
    int32_t first_edge = -1;  // num_actions_ edges; -1 at a terminal
    bool terminal = false;
  };

  absl::Status CheckReady() const;
  absl::Status CheckAction(int action) const;
  // Appends a node for the model's current state; evaluates it unless it is
  // terminal. Returns its index.
  int32_t AddNode(double reward, bool terminal);
  int Select(const Node& node, double c);
  absl::StatusOr<int32_t> Expand(int32_t parent, int action);
  // Search and SearchThrough; `first_action` -1 selects at the root too.
  absl::StatusOr<int> RunTraces(int first_action, int traces, double c,
                                absl::FunctionRef<bool()> should_stop);
  absl::Status RunTrace(int first_action, double c);
  void UpdateNormalization();
  // Moves the subtree under root_ to the front of fresh arenas when discarded
  // nodes make up at least half of the held ones.
  void MaybeCompact();
  // Whether the newest of `ties` equal maxima replaces the current winner
  // (probability 1 / ties, so the final winner is uniform).
  bool TakeTie(int ties);

  MctsOptions options_;
  absl::Status options_status_;
  Environment* model_;
  Evaluator* evaluator_;
  std::mt19937_64 rng_;
  int observation_size_ = 0;
  int num_actions_ = 0;

  std::vector<Node> nodes_;
  std::vector<Edge> edges_;
  std::vector<float> observations_;  // observation_size_ floats per node
  size_t snapshot_heap_bytes_ = 0;
  int32_t root_ = -1;
  // The node whose state the model holds now, or -1 if unknown; spares a
  // Restore when a trace expands below the node expanded last.
  int32_t model_node_ = -1;
  size_t compacted_size_ = 1;
  int step_ = 0;
  ReturnNormalization normalization_;
  OperationCounts counts_;
  std::vector<double> step_returns_;
  int reused_visits_ = 0;

  // Reused buffers, so that a trace allocates nothing beyond its new node.
  std::vector<std::pair<int32_t, int32_t>> path_;  // (node, action)
  std::vector<double> observation_scratch_;
  std::vector<float> prior_scratch_;
  std::vector<int32_t> order_;  // compaction's breadth-first queue
  std::vector<Node> spare_nodes_;
  std::vector<Edge> spare_edges_;
  std::vector<float> spare_observations_;
  std::vector<int32_t> remap_;
};

}  // namespace ponder

#endif  // PONDER_MCTS_MCTS_H_
