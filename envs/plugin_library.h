// A loaded environment plugin: the shared library behind `--env=plugin:PATH`
// (the C ABI of include/ponder_env_plugin.h), its checked function table and
// the content hash of its file.
//
//   PONDER_ASSIGN_OR_RETURN(std::shared_ptr<const PluginLibrary> library,
//                           PluginLibrary::Load("examples/catch.so"));
//   const ponder_env_api& api = library->api();
//   std::string hash = library->file_hash();  // "3f2a..." (16 hex digits)
//
// A path is loaded once per process and stays loaded until the process
// ends (environments share it, and no plugin's code is unmapped under a
// live instance). Every way loading can fail is an error naming the path
// and what failed: an unreadable file, dlopen's reason, the missing entry
// point, another ABI version, a table too short or without a required
// function.
#ifndef PONDER_ENVS_PLUGIN_LIBRARY_H_
#define PONDER_ENVS_PLUGIN_LIBRARY_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "include/ponder_env_plugin.h"

namespace ponder {

class PluginLibrary {
 public:
  // `path` as the user wrote it; one without a slash is taken relative to
  // the working directory (dlopen would search the library path).
  static absl::StatusOr<std::shared_ptr<const PluginLibrary>> Load(
      const std::string& path);

  const ponder_env_api& api() const { return *api_; }
  // Checksum64 (XXH3-64) of the file's bytes as 16 lowercase hex digits:
  // the same file gives the same hash on every host.
  const std::string& file_hash() const { return file_hash_; }

  PluginLibrary(const ponder_env_api* api, std::string file_hash)
      : api_(api), file_hash_(std::move(file_hash)) {}

 private:
  const ponder_env_api* api_;
  std::string file_hash_;
};

}  // namespace ponder

#endif  // PONDER_ENVS_PLUGIN_LIBRARY_H_
