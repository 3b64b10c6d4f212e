// `ponder tune`'s decisions: which runs to do next to find the best n_mcts
// of one planning rule with few runs. It starts on a coarse log grid with
// few seeds, then, round by round, gives more seeds only to the budgets that
// cannot yet be told apart from the best at 95% (racing, with the paired
// bootstrap of sweepdir/sweep_statistics.h) and adds grid points beside the
// best and inside the range tied with it, until no budget is left to refine
// or to race, or the run cap is reached. The runs are ordinary sweep runs
// (SweepRun, in one sweep directory); the decisions depend only on the finished
// runs' results, so a tune rerun over the same directory asks for the same runs
// and a resumed tune continues where it stopped.
//
//   PONDER_ASSIGN_OR_RETURN(Tuner tuner, Tuner::Make(settings));
//   do {
//     ... run tuner.Runs() (finished ones are skipped) ...
//   } while (tuner.Advance(finished_records));
//   std::puts(tuner.StopReason().c_str());
//
// A round: the grid points halfway in log n (NiceMidpoint) between the best
// and its neighbours join with first_seeds seeds (beyond the grid's end by
// a factor of 4 when the best is at that end, within 1..kTuneMaxNmcts), and
// so do those between any two neighbours that are both tied with the best
// (the optimum may lie anywhere on a plateau), nearest the best first; then
// every budget tied with the best (the best included) with fewer than
// max_seeds seeds gets twice its seeds, at most max_seeds, best mean first.
// Budgets worse at 95%, or without a final performance, get nothing more,
// but are judged again every round with the others. When the cap cuts a
// round short, the runs are served in that order.
#ifndef PONDER_EXPERIMENT_TUNER_H_
#define PONDER_EXPERIMENT_TUNER_H_

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "sweepdir/sweep_records.h"
#include "sweepdir/sweep_tables.h"

namespace ponder {

inline constexpr int kTuneMaxNmcts = 1024;

struct TuneSettings {
  std::string planning = kFixedPlanning;  // a rule that takes n_mcts
  std::vector<int> coarse_grid = {1, 4, 16, 64, 256};  // ascending
  int first_seeds = 5;  // seeds of a new grid point
  int max_seeds = 10;   // seeds a budget gets at most
  int max_runs = 80;    // runs in all, at most
};

// The nice number (2^k or 3 x 2^k) strictly between `low` and `high` that
// is closest to their geometric mean in log n, the smaller on a tie: 8 and
// 16 give 12, 4 and 16 give 8; none when none lies between (1 and 2, 4 and
// 6).
std::optional<int> NiceMidpoint(int low, int high);

class Tuner {
 public:
  // InvalidArgument naming the setting at fault. The first round (the
  // coarse grid x seeds 1..first_seeds, cut to max_runs) is asked for.
  static absl::StatusOr<Tuner> Make(TuneSettings settings);

  // Every run asked for so far, n_mcts ascending, then seed.
  std::vector<SweepRun> Runs() const;
  // The grid points asked for so far, ascending, and the most seeds any
  // has: sweep.json's grid.
  std::vector<int> Grid() const;
  int MostSeeds() const;

  // Decides the next round from the finished runs (records of other runs
  // are ignored; every run of Runs() must be among them). False when the
  // tune stops: StopReason() says why.
  bool Advance(const std::vector<RunRecord>& finished);

  // One line per round so far: what it asked for and why.
  const std::vector<std::string>& Rounds() const { return rounds_; }
  const std::string& StopReason() const { return stop_reason_; }
  // The rows of the finished runs Advance last judged.
  const std::vector<BudgetRow>& Rows() const { return rows_; }

 private:
  explicit Tuner(TuneSettings settings) : settings_(std::move(settings)) {}
  int RunsAsked() const;

  TuneSettings settings_;
  std::map<int, int> seeds_;  // n_mcts -> seeds 1..k asked for
  std::vector<std::string> rounds_;
  std::string stop_reason_;
  std::vector<BudgetRow> rows_;
};

}  // namespace ponder

#endif  // PONDER_EXPERIMENT_TUNER_H_
