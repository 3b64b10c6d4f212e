// What `ponder serve PATH` serves: a run directory (it holds config.json) or
// a sweep directory (sweep.json), and which paths under it a request may
// name. Nothing outside PATH is ever read for a request.
//
//   PONDER_ASSIGN_OR_RETURN(ServedKind kind, KindOfDirectory("sweeps/cp"));
//   absl::StatusOr<std::string> file =
//       ResolveInside("sweeps/cp", "runs/n8-s1/episodes.csv");
//   if (!file.ok()) ...  // outside the sweep, or no such file: 404
#ifndef PONDER_SERVE_SERVED_DIRECTORY_H_
#define PONDER_SERVE_SERVED_DIRECTORY_H_

#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace ponder {

enum class ServedKind { kRun, kSweep };

// "run" or "sweep".
const char* ServedKindName(ServedKind kind);

// A sweep if `path` holds sweep.json, a run if it holds config.json;
// otherwise InvalidArgument saying it is neither (or NotFound if there is
// no such directory).
absl::StatusOr<ServedKind> KindOfDirectory(const std::string& path);

// `relative` (a request's path, decoded, without a leading '/') as a path
// inside `root`, symlinks followed: PermissionDenied if it leads outside
// root (a "..", an absolute path, a symlink out), NotFound if nothing is
// there. The empty path is root itself.
absl::StatusOr<std::string> ResolveInside(const std::string& root,
                                          absl::string_view relative);

}  // namespace ponder

#endif  // PONDER_SERVE_SERVED_DIRECTORY_H_
