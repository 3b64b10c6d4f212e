#include "tests/testing/envelope_mutator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "google/protobuf/descriptor.h"
#include "google/protobuf/message.h"

namespace ponder {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;

// A field of some message inside the envelope being mutated.
struct FieldRef {
  Message* message;
  const FieldDescriptor* field;
};

// Every field of `message` and of the messages it holds, set or not (setting
// an unset member of the body's oneof switches the message type).
void CollectFields(Message* message, std::vector<FieldRef>* out) {
  const google::protobuf::Descriptor* descriptor = message->GetDescriptor();
  const Reflection* reflection = message->GetReflection();
  for (int i = 0; i < descriptor->field_count(); ++i) {
    const FieldDescriptor* field = descriptor->field(i);
    out->push_back({message, field});
    if (field->cpp_type() != FieldDescriptor::CPPTYPE_MESSAGE) continue;
    if (field->is_repeated()) {
      for (int j = 0; j < reflection->FieldSize(*message, field); ++j) {
        CollectFields(reflection->MutableRepeatedMessage(message, field, j),
                      out);
      }
    } else if (reflection->HasField(*message, field)) {
      CollectFields(reflection->MutableMessage(message, field), out);
    }
  }
}

}  // namespace

EnvelopeMutator::EnvelopeMutator(std::vector<proto::Envelope> seeds,
                                 const MutatorOptions& options)
    : seeds_(std::move(seeds)), options_(options), rng_(options.seed) {}

std::string EnvelopeMutator::RandomBytes(size_t count) {
  std::string bytes(count, '\0');
  for (char& c : bytes) c = static_cast<char>(rng_());
  return bytes;
}

template <typename T>
T HostileInteger(uint64_t pick, uint64_t random) {
  switch (pick % 6) {
    case 0:
      return 0;
    case 1:
      return static_cast<T>(-1);
    case 2:
      return std::numeric_limits<T>::max();
    case 3:
      return std::numeric_limits<T>::min();
    case 4:
      return static_cast<T>(random % 1000);
    default:
      return static_cast<T>(random);
  }
}

template <typename T>
T HostileReal(uint64_t pick, uint64_t random) {
  switch (pick % 9) {
    case 0:
      return std::numeric_limits<T>::quiet_NaN();
    case 1:
      return std::numeric_limits<T>::infinity();
    case 2:
      return -std::numeric_limits<T>::infinity();
    case 3:
      return -1;
    case 4:
      return -0.0;
    case 5:
      return std::numeric_limits<T>::max();
    case 6:
      return std::numeric_limits<T>::lowest();
    case 7:
      return std::numeric_limits<T>::denorm_min();
    default:
      return static_cast<T>(static_cast<int64_t>(random % 20001) - 10000) / 7;
  }
}

void EnvelopeMutator::MutateField(proto::Envelope* envelope) {
  std::vector<FieldRef> fields;
  CollectFields(envelope, &fields);
  // Not a structured binding: clang 14 cannot capture one in a lambda.
  const FieldRef chosen = fields[Below(fields.size())];
  Message* const message = chosen.message;
  const FieldDescriptor* const field = chosen.field;
  const Reflection* r = message->GetReflection();
  int index = -1;  // singular
  if (field->is_repeated()) {
    const int size = r->FieldSize(*message, field);
    switch (Below(4)) {
      case 0:
        r->ClearField(message, field);
        return;
      case 1:
        if (size > 0) r->RemoveLast(message, field);
        return;
      case 2: {
        // Many more values: past the time limit, the network's size or the
        // settings' count.
        const uint64_t extra = Below(8) == 0 ? Below(5000) : 1 + Below(3);
        for (uint64_t i = 0; i < extra; ++i) {
          if (field->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
            r->AddMessage(message, field);
          } else if (field->cpp_type() == FieldDescriptor::CPPTYPE_FLOAT) {
            r->AddFloat(message, field, 0.5f);
          }  // ponder.proto repeats only messages and floats
        }
        return;
      }
      default:
        if (size == 0) return;
        index = static_cast<int>(Below(size));
    }
  }
  const uint64_t pick = rng_();
  const uint64_t random = rng_();
  // Sets the singular field, or the repeated field's element `index`.
  auto set = [&](auto value, auto setter, auto repeated_setter) {
    index < 0 ? (r->*setter)(message, field, value)
              : (r->*repeated_setter)(message, field, index, value);
  };
  switch (field->cpp_type()) {
    case FieldDescriptor::CPPTYPE_INT32:
      set(HostileInteger<int32_t>(pick, random), &Reflection::SetInt32,
          &Reflection::SetRepeatedInt32);
      break;
    case FieldDescriptor::CPPTYPE_INT64:
      set(HostileInteger<int64_t>(pick, random), &Reflection::SetInt64,
          &Reflection::SetRepeatedInt64);
      break;
    case FieldDescriptor::CPPTYPE_UINT32:
      set(HostileInteger<uint32_t>(pick, random), &Reflection::SetUInt32,
          &Reflection::SetRepeatedUInt32);
      break;
    case FieldDescriptor::CPPTYPE_UINT64:
      set(HostileInteger<uint64_t>(pick, random), &Reflection::SetUInt64,
          &Reflection::SetRepeatedUInt64);
      break;
    case FieldDescriptor::CPPTYPE_FLOAT:
      set(HostileReal<float>(pick, random), &Reflection::SetFloat,
          &Reflection::SetRepeatedFloat);
      break;
    case FieldDescriptor::CPPTYPE_DOUBLE:
      set(HostileReal<double>(pick, random), &Reflection::SetDouble,
          &Reflection::SetRepeatedDouble);
      break;
    case FieldDescriptor::CPPTYPE_ENUM:
      // proto3 enums are open: any number parses.
      set(HostileInteger<int32_t>(pick, random), &Reflection::SetEnumValue,
          &Reflection::SetRepeatedEnumValue);
      break;
    case FieldDescriptor::CPPTYPE_BOOL:
      if (index < 0) r->SetBool(message, field, !r->GetBool(*message, field));
      break;
    case FieldDescriptor::CPPTYPE_STRING: {
      // Empty, random bytes (rarely UTF-8, so the encoding does not parse),
      // past the Hello's limits, or now and then as long as a frame allows.
      const size_t lengths[] = {0, random % 64, 300, 5000,
                                random % options_.max_bytes};
      const size_t length = lengths[pick % (pick % 16 == 0 ? 5 : 4)];
      std::string v = pick % 3 == 0 ? RandomBytes(length)
                                    : std::string(length, 'a' + random % 26);
      index < 0 ? r->SetString(message, field, std::move(v))
                : r->SetRepeatedString(message, field, index, std::move(v));
      break;
    }
    case FieldDescriptor::CPPTYPE_MESSAGE:
      if (index < 0) {
        pick % 2 == 0 ? r->ClearField(message, field)
                      : static_cast<void>(r->MutableMessage(message, field));
      }
      break;
  }
}

std::string EnvelopeMutator::MutateBytes(std::string bytes) {
  const size_t size = bytes.size();
  switch (Below(8)) {
    case 0:
    case 1:  // bit flips
      for (uint64_t n = 1 + Below(8); size > 0 && n > 0; --n) {
        bytes[Below(size)] ^= static_cast<char>(1 << Below(8));
      }
      return bytes;
    case 2:  // truncation
      bytes.resize(Below(size + 1));
      return bytes;
    case 3: {  // splice: the start of one encoding, the end of another
      const std::string other = AnySeed().SerializeAsString();
      return bytes.substr(0, Below(size + 1)) +
             other.substr(Below(other.size() + 1));
    }
    case 4:  // concatenation: protobuf merges the two
      return bytes + AnySeed().SerializeAsString();
    case 5: {  // random bytes inserted
      const size_t at = Below(size + 1);
      return bytes.insert(at, RandomBytes(1 + Below(16)));
    }
    case 6: {  // a range deleted or repeated
      const size_t at = Below(size + 1);
      const size_t length = Below(size - at + 1);
      return Below(2) == 0 ? bytes.erase(at, length)
                           : bytes.insert(at, bytes.substr(at, length));
    }
    default: {
      // A field of an unknown number, or a varint that never ends.
      static const std::string kTails[] = {
          std::string("\xf8\xff\xff\xff\x0f\x01", 6), std::string(11, '\xff'),
          std::string("\x7a\xff\xff\xff\xff\x0f", 6),
          std::string("\x12\x80\x80\x80\x80\x10", 6)};
      return bytes + kTails[Below(4)];
    }
  }
}

std::string EnvelopeMutator::Mutated() {
  std::string bytes;
  const uint64_t kind = Below(100);
  if (kind < 3) {
    bytes = AnySeed().SerializeAsString();
  } else if (kind < 8) {
    bytes = RandomBytes(Below(256));
  } else if (kind < 15) {
    proto::Envelope envelope = AnySeed();
    static const int kVersions[] = {0, 1, 2, 5, 99, -7, 1 << 30};
    envelope.set_protocol_version(
        static_cast<proto::ProtocolVersion>(kVersions[Below(7)]));
    bytes = envelope.SerializeAsString();
  } else if (kind < 50) {
    proto::Envelope envelope = AnySeed();
    for (uint64_t n = 1 + Below(3); n > 0; --n) MutateField(&envelope);
    bytes = envelope.SerializeAsString();
    if (Below(4) == 0) bytes = MutateBytes(std::move(bytes));
  } else {
    bytes = MutateBytes(AnySeed().SerializeAsString());
    if (Below(5) == 0) bytes = MutateBytes(std::move(bytes));
  }
  if (bytes.size() > options_.max_bytes) bytes.resize(options_.max_bytes);
  return bytes;
}

std::vector<std::string> EnvelopeMutator::Next() {
  if (Below(20) != 0) return {Mutated()};
  std::vector<std::string> frames;
  for (uint64_t n = 2 + Below(3); n > 0; --n) {
    frames.push_back(Below(4) == 0 ? std::string() : Mutated());
  }
  return frames;
}

}  // namespace ponder
