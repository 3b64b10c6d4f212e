// The rows of episodes.csv and learner.csv: their columns, and each row as a
// line of text and back (docs/run_directory.md).
//
//   std::string csv = CsvHeader(EpisodeColumns()) + FormatRow(row);
//   PONDER_ASSIGN_OR_RETURN(std::vector<EpisodeRow> rows,
//                           ParseEpisodesCsv(csv));
//
// episodes.csv's columns are time_s, actor, episode, weights_version, then
// every field of proto::EpisodeResult but `finished`, in field order (the
// field total_return is the column "return"), then replay_terminated_share.
// Adding a field to EpisodeResult adds a column, with nothing else to edit.
// Numbers are written in their shortest exact form, time_s with three
// decimals and booleans as 0 or 1. plot/run_files.py holds the same column
// names for the Python scripts; a test keeps the two equal.
#ifndef PONDER_RUNDIR_CSV_ROWS_H_
#define PONDER_RUNDIR_CSV_ROWS_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "rundir/records.h"

namespace ponder {

const std::vector<std::string>& EpisodeColumns();
const std::vector<std::string>& LearnerColumns();

// "a,b,c\n".
std::string CsvHeader(const std::vector<std::string>& columns);

// One line, ending in "\n".
std::string FormatRow(const EpisodeRow& row);
std::string FormatRow(const LearnerRow& row);

// A whole file: its header must be the expected columns. Errors name the
// line and the column. A last line cut short (a killed writer) is an error
// too: callers that want what a crashed run kept can drop the last line.
absl::StatusOr<std::vector<EpisodeRow>> ParseEpisodesCsv(
    absl::string_view text);
absl::StatusOr<std::vector<LearnerRow>> ParseLearnerCsv(absl::string_view text);

}  // namespace ponder

#endif  // PONDER_RUNDIR_CSV_ROWS_H_
