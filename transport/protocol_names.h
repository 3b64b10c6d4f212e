// Names both sides of the protocol (proto/ponder.proto) must spell the same.
//
//   if (refusal.setting() == kSlotsTakenSetting) { /* try again later */ }
#ifndef PONDER_TRANSPORT_PROTOCOL_NAMES_H_
#define PONDER_TRANSPORT_PROTOCOL_NAMES_H_

namespace ponder {

// Refusal.setting when every actor slot is held: a replacement that comes
// before its predecessor's death is noticed says Hello again later.
inline constexpr char kSlotsTakenSetting[] = "actor_slots";

}  // namespace ponder

#endif  // PONDER_TRANSPORT_PROTOCOL_NAMES_H_
