// SPDX-License-Identifier: GPL-3.0-or-later
// Finding and loading meshpress_web.so (web_plugin.h).
#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <mutex>
#include <string>
#include <vector>

#include "formats/web_plugin.h"

namespace meshpress::formats::web {
namespace {

// Where the module is looked for, in order.
std::vector<std::string> Candidates() {
  // Set, it is the only place: a user who names a module means that one.
  if (const char* env = std::getenv("MESHPRESS_WEB_PLUGIN"); env != nullptr && *env != 0)
    return {env};
  std::vector<std::string> c;
  std::string exe(4096, '\0');
  const ssize_t n = ::readlink("/proc/self/exe", exe.data(), exe.size());
  if (n > 0 && static_cast<std::size_t>(n) < exe.size()) {
    exe.resize(static_cast<std::size_t>(n));
    if (const std::size_t slash = exe.rfind('/'); slash != std::string::npos)
      c.push_back(exe.substr(0, slash) + "/../" MESHPRESS_WEB_PLUGIN_RELATIVE);
  }
  c.emplace_back(MESHPRESS_WEB_PLUGIN_BUILD);
  c.emplace_back(MESHPRESS_WEB_PLUGIN_INSTALLED);
  return c;
}

Result<const Plugin*> LoadOnce() {
  const std::string key = AbiKey();
  std::string tried;
  for (const std::string& path : Candidates()) {
    if (::access(path.c_str(), F_OK) != 0) {
      tried += "\n  " + path + ": no such file";
      continue;
    }
    // RTLD_LOCAL: the module's symbols (Draco's, its model copy) stay its own.
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      tried += "\n  " + path + ": " + ::dlerror();
      continue;
    }
    auto entry = reinterpret_cast<EntryPoint>(::dlsym(handle, kEntryPoint));
    const Plugin* plugin = entry != nullptr ? entry(key.c_str()) : nullptr;
    if (plugin != nullptr) return plugin;  // never unloaded: its code may still be running
    tried += "\n  " + path +
             (entry == nullptr ? ": not a meshpress web plug-in" : ": of another meshpress build");
    ::dlclose(handle);
  }
  return Status(ErrorCode::kUnsupported,
                "cannot load the web plug-in meshpress_web.so, which reads and writes .drc and "
                ".glb (set MESHPRESS_WEB_PLUGIN to its path); tried:" +
                    tried);
}

}  // namespace

Result<image::WebImage> ToWebImage(std::span<const std::uint8_t> bytes, std::string_view file_name,
                                   Diagnostics& diag) {
  ASSIGN_OR_RETURN(const Plugin* web, Load());
  return web->to_web_image(bytes, file_name, diag);
}

Result<const Plugin*> Load() {
  static std::once_flag once;
  static Result<const Plugin*> loaded = Status(ErrorCode::kUnsupported, "not loaded");
  std::call_once(once, [] { loaded = LoadOnce(); });
  return loaded;
}

}  // namespace meshpress::formats::web
