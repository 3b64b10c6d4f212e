// Protobuf's own log lines through a rate limit: the library logs an error
// for every string field that is not UTF-8 it parses, so a peer sending 8
// bytes at a time could otherwise grow the log by megabytes a second
// (common/rate_limited_log.h keeps the first few and a line per interval).
//
//   RouteProtobufLogs();  // once, at the start of main
#ifndef PONDER_TRANSPORT_PROTOBUF_LOG_H_
#define PONDER_TRANSPORT_PROTOBUF_LOG_H_

namespace ponder {

// Protobuf logs as "protobuf: ..." lines (common/log.h) from now on, its
// fatal ones always, the others rate limited. Thread-safe once installed.
void RouteProtobufLogs();

}  // namespace ponder

#endif  // PONDER_TRANSPORT_PROTOBUF_LOG_H_
