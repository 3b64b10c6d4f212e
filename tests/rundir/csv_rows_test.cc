#include "rundir/csv_rows.h"

#include <algorithm>
#include <string>

#include "google/protobuf/descriptor.h"
#include "gtest/gtest.h"

namespace ponder {
namespace {

using google::protobuf::FieldDescriptor;

// Every EpisodeResult field set to a value of its own, so a field the CSV
// forgot cannot round-trip by accident.
proto::EpisodeResult DistinctResult() {
  proto::EpisodeResult result;
  const auto* reflection = result.GetReflection();
  const auto* descriptor = result.GetDescriptor();
  for (int i = 0; i < descriptor->field_count(); ++i) {
    const FieldDescriptor* field = descriptor->field(i);
    switch (field->cpp_type()) {
      case FieldDescriptor::CPPTYPE_DOUBLE:
        reflection->SetDouble(&result, field, 0.1 * (i + 1) + 1e-9);
        break;
      case FieldDescriptor::CPPTYPE_INT32:
        reflection->SetInt32(&result, field, 100 + i);
        break;
      case FieldDescriptor::CPPTYPE_BOOL:
        reflection->SetBool(&result, field, true);
        break;
      default:
        ADD_FAILURE() << "EpisodeResult." << field->name()
                      << " has a type episodes.csv cannot hold";
    }
  }
  return result;
}

TEST(CsvRowsTest, EveryEpisodeResultFieldButFinishedIsAColumn) {
  const std::vector<std::string>& columns = EpisodeColumns();
  const auto* descriptor = proto::EpisodeResult::descriptor();
  for (int i = 0; i < descriptor->field_count(); ++i) {
    const std::string name(descriptor->field(i)->name());
    const std::string column = name == "total_return" ? "return" : name;
    const bool present =
        std::find(columns.begin(), columns.end(), column) != columns.end();
    EXPECT_EQ(present, name != "finished") << name;
  }
  EXPECT_EQ(columns.front(), "time_s");
  EXPECT_EQ(columns.back(), "replay_terminated_share");
}

TEST(CsvRowsTest, EpisodeRowsRoundTrip) {
  EpisodeRow row;
  row.time_s = 12.345;
  row.actor = "actor-1";
  row.episode = 17;
  row.weights_version = (uint64_t{1} << 60) + 3;
  row.result = DistinctResult();
  row.replay_terminated_share = 0.0625;
  EpisodeRow second = row;
  second.episode = 18;
  second.result.set_terminated(false);

  const std::string csv =
      CsvHeader(EpisodeColumns()) + FormatRow(row) + FormatRow(second);
  absl::StatusOr<std::vector<EpisodeRow>> rows = ParseEpisodesCsv(csv);
  ASSERT_TRUE(rows.ok()) << rows.status();
  ASSERT_EQ(rows->size(), 2u);
  const EpisodeRow& back = (*rows)[0];
  EXPECT_EQ(back.time_s, 12.345);
  EXPECT_EQ(back.actor, "actor-1");
  EXPECT_EQ(back.episode, 17);
  EXPECT_EQ(back.weights_version, row.weights_version);
  EXPECT_EQ(back.replay_terminated_share, 0.0625);
  EXPECT_EQ(back.result.SerializeAsString(), row.result.SerializeAsString());
  EXPECT_FALSE((*rows)[1].result.terminated());
}

TEST(CsvRowsTest, TimeHasThreeDecimalsAndBooleansAreDigits) {
  EpisodeRow row;
  row.time_s = 2.0;
  row.result.set_terminated(true);
  const std::string line = FormatRow(row);
  EXPECT_EQ(line.substr(0, 6), "2.000,");
  EXPECT_NE(line.find(",1,"), std::string::npos);
}

TEST(CsvRowsTest, LearnerRowsRoundTrip) {
  LearnerRow row;
  row.time_s = 1.5;
  row.updates = 324;
  row.loss = 0.6931471805599453;
  row.value_loss = 0.25;
  row.policy_loss = 0.1;
  row.buffer_size = 5000;
  row.weights_version = 9;
  row.samples_received = 5200;
  row.samples_dropped = 12;
  absl::StatusOr<std::vector<LearnerRow>> rows =
      ParseLearnerCsv(CsvHeader(LearnerColumns()) + FormatRow(row));
  ASSERT_TRUE(rows.ok()) << rows.status();
  ASSERT_EQ(rows->size(), 1u);
  EXPECT_EQ((*rows)[0].loss, row.loss);
  EXPECT_EQ((*rows)[0].samples_dropped, 12);
  EXPECT_EQ((*rows)[0].buffer_size, 5000);
}

TEST(CsvRowsTest, BadFilesNameTheLineAndColumn) {
  absl::StatusOr<std::vector<LearnerRow>> header =
      ParseLearnerCsv("time_s,updates\n");
  EXPECT_FALSE(header.ok());
  EXPECT_NE(header.status().message().find("header"), std::string::npos);

  LearnerRow row;
  std::string line = FormatRow(row);
  line.replace(line.find(",0,"), 3, ",x,");
  absl::StatusOr<std::vector<LearnerRow>> cell =
      ParseLearnerCsv(CsvHeader(LearnerColumns()) + line);
  EXPECT_FALSE(cell.ok());
  EXPECT_NE(cell.status().message().find("line 2"), std::string::npos)
      << cell.status();
  EXPECT_NE(cell.status().message().find("column updates"), std::string::npos)
      << cell.status();

  // A writer killed mid-line leaves a row with too few cells.
  const std::string cut = FormatRow(row).substr(0, 8);
  EXPECT_FALSE(ParseLearnerCsv(CsvHeader(LearnerColumns()) + cut).ok());
}

}  // namespace
}  // namespace ponder
