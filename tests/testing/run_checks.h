// What the end-to-end tests ask of a run directory while its run goes on
// and after: whether its budget runs, whether every episode its summary
// counts is a row of episodes.csv, and how often a log says something.
//
//   ASSERT_TRUE(WaitUntil(run, [&] { return BudgetRuns(out); }));
//   ExpectNoEpisodeLost(out);
//   EXPECT_LE(CountOf(log, "the checkpoint at"), 3);
#ifndef PONDER_TESTS_TESTING_RUN_CHECKS_H_
#define PONDER_TESTS_TESTING_RUN_CHECKS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "rundir/records.h"
#include "rundir/run_reader.h"

namespace ponder {

// True once the learner's budget runs and it has recorded an episode.
inline bool BudgetRuns(const std::string& out) {
  absl::StatusOr<RunProgress> progress = ReadRunProgress(out);
  return progress.ok() && progress->state == proto::RUN_STATE_RUNNING &&
         progress->episodes >= 1;
}

// The run finished, and every episode its summary counts is a row of
// episodes.csv.
inline void ExpectNoEpisodeLost(const std::string& out) {
  absl::StatusOr<RunSummary> summary = ReadRunSummary(out);
  ASSERT_TRUE(summary.ok()) << summary.status();
  EXPECT_TRUE(summary->finished);
  absl::StatusOr<std::vector<EpisodeRow>> rows = ReadEpisodes(out);
  ASSERT_TRUE(rows.ok()) << rows.status();
  EXPECT_EQ(static_cast<int64_t>(rows->size()), summary->episodes);
}

// How often `part` occurs in `text`.
inline int CountOf(const std::string& text, const std::string& part) {
  int count = 0;
  for (size_t at = text.find(part); at != std::string::npos;
       at = text.find(part, at + 1)) {
    ++count;
  }
  return count;
}

}  // namespace ponder

#endif  // PONDER_TESTS_TESTING_RUN_CHECKS_H_
