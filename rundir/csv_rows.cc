#include "rundir/csv_rows.h"

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/shortest_decimal.h"
#include "common/status_macros.h"
#include "google/protobuf/descriptor.h"
#include "google/protobuf/message.h"

namespace ponder {
namespace {

using google::protobuf::FieldDescriptor;

// The fixed columns of each row, once, in column order. A Visitor has
// Time(name, double&) for budget times (three decimals) and Field(name, T&)
// for the rest.
template <typename Row, typename Visitor>
void EpisodeHead(Row& row, Visitor& visit) {
  visit.Time("time_s", row.time_s);
  visit.Field("actor", row.actor);
  visit.Field("episode", row.episode);
  visit.Field("weights_version", row.weights_version);
}

template <typename Row, typename Visitor>
void EpisodeTail(Row& row, Visitor& visit) {
  visit.Field("replay_terminated_share", row.replay_terminated_share);
}

template <typename Row, typename Visitor>
void LearnerFields(Row& row, Visitor& visit) {
  visit.Time("time_s", row.time_s);
  visit.Field("updates", row.updates);
  visit.Field("loss", row.loss);
  visit.Field("value_loss", row.value_loss);
  visit.Field("policy_loss", row.policy_loss);
  visit.Field("buffer_size", row.buffer_size);
  visit.Field("weights_version", row.weights_version);
  visit.Field("samples_received", row.samples_received);
  visit.Field("samples_dropped", row.samples_dropped);
}

// The EpisodeResult fields that are columns, and their column names.
std::vector<const FieldDescriptor*> ResultFields() {
  std::vector<const FieldDescriptor*> fields;
  const auto* descriptor = proto::EpisodeResult::descriptor();
  for (int i = 0; i < descriptor->field_count(); ++i) {
    if (descriptor->field(i)->name() != "finished") {
      fields.push_back(descriptor->field(i));
    }
  }
  return fields;
}

std::string ColumnName(const FieldDescriptor* field) {
  return field->name() == "total_return" ? "return"
                                         : std::string(field->name());
}

struct NameCollector {
  std::vector<std::string>* names;
  template <typename T>
  void Field(const char* name, T&) {
    names->push_back(name);
  }
  void Time(const char* name, double&) { names->push_back(name); }
};

struct CellWriter {
  std::vector<std::string>* cells;
  void Time(const char*, double value) {
    cells->push_back(absl::StrFormat("%.3f", value));
  }
  void Field(const char*, double value) {
    cells->push_back(ShortestDecimal(value));
  }
  void Field(const char*, const std::string& value) { cells->push_back(value); }
  template <typename Integer>
  void Field(const char*, Integer value) {
    cells->push_back(absl::StrCat(value));
  }
};

// Reads the cells in column order; the first error sticks.
struct CellReader {
  const std::vector<absl::string_view>* cells;
  const std::vector<std::string>* columns;
  size_t next = 0;
  absl::Status status = absl::OkStatus();

  absl::string_view Take(const char** name) {
    *name = (*columns)[next].c_str();
    return (*cells)[next++];
  }
  absl::Status Bad(const char* name, absl::string_view cell,
                   absl::string_view expected) {
    return absl::InvalidArgumentError(
        absl::StrCat("column ", name, ": '", cell, "' is not ", expected));
  }
  void Time(const char*, double& value) { Field("", value); }
  void Field(const char*, double& value) {
    if (!status.ok()) return;
    const char* name;
    absl::string_view cell = Take(&name);
    if (!absl::SimpleAtod(cell, &value)) status = Bad(name, cell, "a number");
  }
  void Field(const char*, std::string& value) {
    if (!status.ok()) return;
    const char* name;
    value = std::string(Take(&name));
  }
  template <typename Integer>
  void Field(const char*, Integer& value) {
    if (!status.ok()) return;
    const char* name;
    absl::string_view cell = Take(&name);
    if (!absl::SimpleAtoi(cell, &value)) status = Bad(name, cell, "an integer");
  }
  void Result(const FieldDescriptor* field, proto::EpisodeResult* result) {
    if (!status.ok()) return;
    const char* name;
    absl::string_view cell = Take(&name);
    const auto* reflection = result->GetReflection();
    switch (field->cpp_type()) {
      case FieldDescriptor::CPPTYPE_DOUBLE: {
        double value = 0.0;
        if (!absl::SimpleAtod(cell, &value)) {
          status = Bad(name, cell, "a number");
        }
        reflection->SetDouble(result, field, value);
        break;
      }
      case FieldDescriptor::CPPTYPE_INT32: {
        int32_t value = 0;
        if (!absl::SimpleAtoi(cell, &value)) {
          status = Bad(name, cell, "an integer");
        }
        reflection->SetInt32(result, field, value);
        break;
      }
      case FieldDescriptor::CPPTYPE_BOOL:
        if (cell != "0" && cell != "1") status = Bad(name, cell, "0 or 1");
        reflection->SetBool(result, field, cell == "1");
        break;
      default:
        status = absl::InternalError(
            absl::StrCat("EpisodeResult.", field->name(),
                         " has a type episodes.csv cannot hold"));
    }
  }
};

void WriteResult(const proto::EpisodeResult& result,
                 std::vector<std::string>* cells) {
  const auto* reflection = result.GetReflection();
  for (const FieldDescriptor* field : ResultFields()) {
    switch (field->cpp_type()) {
      case FieldDescriptor::CPPTYPE_DOUBLE:
        cells->push_back(ShortestDecimal(reflection->GetDouble(result, field)));
        break;
      case FieldDescriptor::CPPTYPE_INT32:
        cells->push_back(absl::StrCat(reflection->GetInt32(result, field)));
        break;
      case FieldDescriptor::CPPTYPE_BOOL:
        cells->push_back(reflection->GetBool(result, field) ? "1" : "0");
        break;
      default:  // ParseEpisodesCsv reports it; a test writes every field
        cells->push_back("");
    }
  }
}

// The rows of `text` under `columns`, each parsed by `parse_row`.
template <typename Row, typename ParseRow>
absl::StatusOr<std::vector<Row>> ParseCsv(
    absl::string_view text, const std::vector<std::string>& columns,
    ParseRow parse_row) {
  std::vector<absl::string_view> lines = absl::StrSplit(text, '\n');
  if (!lines.empty() && lines.back().empty()) lines.pop_back();
  if (lines.empty()) return absl::InvalidArgumentError("no header line");
  const std::string header = absl::StrJoin(columns, ",");
  if (lines[0] != header) {
    return absl::InvalidArgumentError(absl::StrCat(
        "the header is '", lines[0], "', expected '", header, "'"));
  }
  std::vector<Row> rows;
  for (size_t i = 1; i < lines.size(); ++i) {
    std::vector<absl::string_view> cells = absl::StrSplit(lines[i], ',');
    absl::Status status =
        cells.size() != columns.size()
            ? absl::InvalidArgumentError(absl::StrCat(
                  cells.size(), " cells, expected ", columns.size()))
            : parse_row(cells, &rows.emplace_back());
    if (!status.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("line ", i + 1, ": ", status.message()));
    }
  }
  return rows;
}

}  // namespace

const std::vector<std::string>& EpisodeColumns() {
  static const auto* columns = [] {
    auto* names = new std::vector<std::string>;
    NameCollector collect{names};
    EpisodeRow row;
    EpisodeHead(row, collect);
    for (const FieldDescriptor* field : ResultFields()) {
      names->push_back(ColumnName(field));
    }
    EpisodeTail(row, collect);
    return names;
  }();
  return *columns;
}

const std::vector<std::string>& LearnerColumns() {
  static const auto* columns = [] {
    auto* names = new std::vector<std::string>;
    NameCollector collect{names};
    LearnerRow row;
    LearnerFields(row, collect);
    return names;
  }();
  return *columns;
}

std::string CsvHeader(const std::vector<std::string>& columns) {
  return absl::StrCat(absl::StrJoin(columns, ","), "\n");
}

std::string FormatRow(const EpisodeRow& row) {
  std::vector<std::string> cells;
  CellWriter write{&cells};
  EpisodeHead(row, write);
  WriteResult(row.result, &cells);
  EpisodeTail(row, write);
  return absl::StrCat(absl::StrJoin(cells, ","), "\n");
}

std::string FormatRow(const LearnerRow& row) {
  std::vector<std::string> cells;
  CellWriter write{&cells};
  LearnerFields(row, write);
  return absl::StrCat(absl::StrJoin(cells, ","), "\n");
}

absl::StatusOr<std::vector<EpisodeRow>> ParseEpisodesCsv(
    absl::string_view text) {
  return ParseCsv<EpisodeRow>(
      text, EpisodeColumns(),
      [](const std::vector<absl::string_view>& cells, EpisodeRow* row) {
        CellReader read{.cells = &cells, .columns = &EpisodeColumns()};
        EpisodeHead(*row, read);
        for (const FieldDescriptor* field : ResultFields()) {
          read.Result(field, &row->result);
        }
        EpisodeTail(*row, read);
        row->result.set_finished(true);  // only finished episodes are rows
        return read.status;
      });
}

absl::StatusOr<std::vector<LearnerRow>> ParseLearnerCsv(
    absl::string_view text) {
  return ParseCsv<LearnerRow>(
      text, LearnerColumns(),
      [](const std::vector<absl::string_view>& cells, LearnerRow* row) {
        CellReader read{.cells = &cells, .columns = &LearnerColumns()};
        LearnerFields(*row, read);
        return read.status;
      });
}

}  // namespace ponder
