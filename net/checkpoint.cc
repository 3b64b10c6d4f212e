#include "net/checkpoint.h"

#include <cstring>

#include "absl/strings/str_cat.h"
#include "common/checksum.h"
#include "common/file_util.h"
#include "common/status_macros.h"
#include "net/layout.h"

namespace ponder {
namespace {

constexpr char kMagic[8] = {'P', 'O', 'N', 'D', 'C', 'K', 'P', 'T'};
// Magic, format version, 4 shape ints, count, version, Adam step.
constexpr size_t kHeaderSize = 8 + 4 + 4 * 4 + 8 + 8 + 8;
constexpr size_t kChecksumSize = 8;

template <typename T>
void Append(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

void AppendFloats(std::string& out, const std::vector<float>& values) {
  out.append(reinterpret_cast<const char*>(values.data()),
             values.size() * sizeof(float));
}

// Reads consecutive fields from a buffer whose size was checked up front.
class Reader {
 public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  template <typename T>
  T Next() {
    T value;
    std::memcpy(&value, bytes_.data() + position_, sizeof(T));
    position_ += sizeof(T);
    return value;
  }
  std::vector<float> NextFloats(size_t count) {
    std::vector<float> values(count);
    std::memcpy(values.data(), bytes_.data() + position_,
                count * sizeof(float));
    position_ += count * sizeof(float);
    return values;
  }

 private:
  const std::string& bytes_;
  size_t position_ = 0;
};

uint64_t Checksum(const std::string& bytes, size_t length) {
  return Checksum64(absl::string_view(bytes.data(), length));
}

}  // namespace

absl::StatusOr<std::string> EncodeCheckpoint(const Checkpoint& checkpoint) {
  if (absl::Status status = checkpoint.shape.Validate(); !status.ok()) {
    return status;
  }
  const size_t count = Layout::For(checkpoint.shape).parameter_count;
  if (checkpoint.parameters.values.size() != count ||
      checkpoint.adam_m.size() != count || checkpoint.adam_v.size() != count) {
    return absl::InvalidArgumentError(
        absl::StrCat("checkpoint for shape ", checkpoint.shape.ShapeString(),
                     " needs ", count, " parameters and Adam moments, got ",
                     checkpoint.parameters.values.size(), ", ",
                     checkpoint.adam_m.size(), ", ", checkpoint.adam_v.size()));
  }
  std::string bytes;
  bytes.reserve(kHeaderSize + 3 * count * sizeof(float) + kChecksumSize);
  bytes.append(kMagic, sizeof(kMagic));
  Append(bytes, kCheckpointFormatVersion);
  Append(bytes, static_cast<int32_t>(checkpoint.shape.observation_size));
  Append(bytes, static_cast<int32_t>(checkpoint.shape.num_actions));
  Append(bytes, static_cast<int32_t>(checkpoint.shape.hidden_units));
  Append(bytes, static_cast<int32_t>(checkpoint.shape.hidden_layers));
  Append(bytes, static_cast<uint64_t>(count));
  Append(bytes, checkpoint.parameters.version);
  Append(bytes, checkpoint.adam_step);
  AppendFloats(bytes, checkpoint.parameters.values);
  AppendFloats(bytes, checkpoint.adam_m);
  AppendFloats(bytes, checkpoint.adam_v);
  Append(bytes, Checksum(bytes, bytes.size()));
  return bytes;
}

absl::Status WriteCheckpoint(const std::string& path,
                             const Checkpoint& checkpoint) {
  PONDER_ASSIGN_OR_RETURN(std::string bytes, EncodeCheckpoint(checkpoint));
  return WriteFileAtomically(path, bytes);
}

absl::StatusOr<Checkpoint> ReadCheckpoint(const std::string& path) {
  PONDER_ASSIGN_OR_RETURN(std::string bytes, ReadFile(path));
  return DecodeCheckpoint(bytes, path);
}

absl::StatusOr<Checkpoint> DecodeCheckpoint(const std::string& bytes,
                                            const std::string& path) {
  if (bytes.size() < kHeaderSize + kChecksumSize) {
    return absl::DataLossError(
        absl::StrCat("checkpoint ", path, " is truncated: ", bytes.size(),
                     " bytes, shorter than the ", kHeaderSize + kChecksumSize,
                     "-byte header and checksum"));
  }
  if (std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    return absl::DataLossError(
        absl::StrCat(path, " is not a Ponder checkpoint (bad magic)"));
  }
  Reader reader(bytes);
  reader.Next<uint64_t>();  // the magic, already checked
  const uint32_t format = reader.Next<uint32_t>();
  if (format != kCheckpointFormatVersion) {
    return absl::DataLossError(absl::StrCat(
        "checkpoint ", path, " has format version ", format,
        ", this build reads only version ", kCheckpointFormatVersion,
        format < kCheckpointFormatVersion
            ? " (an older Ponder wrote it with a checksum this build no "
              "longer computes: load it with that build, or rerun the run)"
            : " (a newer Ponder wrote it)"));
  }
  Checkpoint checkpoint;
  checkpoint.shape.observation_size = reader.Next<int32_t>();
  checkpoint.shape.num_actions = reader.Next<int32_t>();
  checkpoint.shape.hidden_units = reader.Next<int32_t>();
  checkpoint.shape.hidden_layers = reader.Next<int32_t>();
  const uint64_t count = reader.Next<uint64_t>();
  checkpoint.parameters.version = reader.Next<uint64_t>();
  checkpoint.adam_step = reader.Next<int64_t>();
  const uint64_t expected_size =
      kHeaderSize + 3 * count * sizeof(float) + kChecksumSize;
  if (count > bytes.size() || bytes.size() != expected_size) {
    return absl::DataLossError(absl::StrCat(
        "checkpoint ", path, " is truncated or has trailing bytes: ",
        bytes.size(), " bytes, its header promises ", expected_size));
  }
  uint64_t stored_checksum;
  std::memcpy(&stored_checksum, bytes.data() + bytes.size() - kChecksumSize,
              kChecksumSize);
  if (stored_checksum != Checksum(bytes, bytes.size() - kChecksumSize)) {
    return absl::DataLossError(
        absl::StrCat("checkpoint ", path, " is corrupt: checksum mismatch"));
  }
  // Every layer holds parameters: a header claiming more layers than
  // parameters is refused before Layout::For builds an entry for each.
  if (absl::Status status = checkpoint.shape.Validate();
      !status.ok() ||
      static_cast<uint64_t>(checkpoint.shape.hidden_layers) > count ||
      Layout::For(checkpoint.shape).parameter_count != count) {
    return absl::DataLossError(absl::StrCat(
        "checkpoint ", path, " has an inconsistent shape header (",
        checkpoint.shape.ShapeString(), ", ", count, " parameters)"));
  }
  checkpoint.parameters.values = reader.NextFloats(count);
  checkpoint.adam_m = reader.NextFloats(count);
  checkpoint.adam_v = reader.NextFloats(count);
  return checkpoint;
}

}  // namespace ponder
