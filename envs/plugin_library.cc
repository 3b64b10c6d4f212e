#include "envs/plugin_library.h"

#include <dlfcn.h>

#include <map>
#include <mutex>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/checksum.h"
#include "common/file_util.h"
#include "common/status_macros.h"

namespace ponder {
namespace {

absl::Status Refused(const std::string& path, absl::string_view why) {
  return absl::InvalidArgumentError(absl::StrCat("plugin:", path, ": ", why));
}

// The table's required entries, by the names the header gives them.
absl::Status CheckTable(const std::string& path, const ponder_env_api& api) {
  if (api.abi_version != PONDER_ENV_ABI_VERSION) {
    return Refused(
        path,
        absl::StrCat("built for plugin ABI version ", api.abi_version,
                     "; this Ponder loads version ", PONDER_ENV_ABI_VERSION,
                     " (rebuild it against this Ponder's "
                     "include/ponder_env_plugin.h)"));
  }
  if (api.struct_size < sizeof(ponder_env_api)) {
    return Refused(
        path, absl::StrCat("its function table is ", api.struct_size,
                           " bytes, version ", PONDER_ENV_ABI_VERSION, "'s is ",
                           sizeof(ponder_env_api)));
  }
  const std::pair<const char*, bool> required[] = {
      {"name", api.name != nullptr},
      {"create", api.create != nullptr},
      {"destroy", api.destroy != nullptr},
      {"describe", api.describe != nullptr},
      {"reset", api.reset != nullptr},
      {"step", api.step != nullptr},
      {"observe", api.observe != nullptr},
      {"save", api.save != nullptr},
      {"restore", api.restore != nullptr},
  };
  for (const auto& [field, present] : required) {
    if (!present) {
      return Refused(
          path, absl::StrCat("its function table leaves ", field, " NULL"));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<std::shared_ptr<const PluginLibrary>> Open(
    const std::string& path) {
  absl::StatusOr<std::string> bytes = ReadFile(path);
  if (!bytes.ok()) return Refused(path, bytes.status().message());
  const std::string hash = absl::StrFormat("%016x", Checksum64(*bytes));
  const std::string where =
      path.find('/') == std::string::npos ? "./" + path : path;
  void* handle = dlopen(where.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* reason = dlerror();
    return Refused(path, absl::StrCat("dlopen failed: ",
                                      reason != nullptr ? reason : "unknown"));
  }
  using Entry = const ponder_env_api* (*)();
  auto entry = reinterpret_cast<Entry>(dlsym(handle, PONDER_ENV_ENTRY_NAME));
  absl::Status status;
  const ponder_env_api* api = nullptr;
  if (entry == nullptr) {
    status = Refused(path,
                     absl::StrCat("exports no function ", PONDER_ENV_ENTRY_NAME,
                                  " (not a Ponder plugin, or built "
                                  "without PONDER_ENV_EXPORT)"));
  } else if ((api = entry()) == nullptr) {
    status =
        Refused(path, absl::StrCat(PONDER_ENV_ENTRY_NAME, "() returned NULL"));
  } else {
    status = CheckTable(path, *api);
  }
  if (!status.ok()) {
    dlclose(handle);
    return status;
  }
  return std::make_shared<const PluginLibrary>(api, hash);
}

}  // namespace

absl::StatusOr<std::shared_ptr<const PluginLibrary>> PluginLibrary::Load(
    const std::string& path) {
  static std::mutex mutex;
  static auto* const loaded =
      new std::map<std::string, std::shared_ptr<const PluginLibrary>>;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = loaded->find(path); it != loaded->end()) return it->second;
  PONDER_ASSIGN_OR_RETURN(std::shared_ptr<const PluginLibrary> library,
                          Open(path));
  loaded->emplace(path, library);
  return library;
}

}  // namespace ponder
