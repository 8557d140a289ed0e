#include "io/shared_object.h"

#include <dlfcn.h>

#include <filesystem>

#include "io/input_error.h"

namespace wtcheck {
namespace {

std::string last_dl_error() {
  const char* e = dlerror();
  return e ? e : "unknown dynamic loader error";
}

}  // namespace

void* open_shared_object(const std::string& path, const char* symbol, const char* what, void*& handle) {
  const std::string kind(what);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a folder, not a " + kind + " (a shared object)");
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "", "no such " + kind + " file");
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path, "", "is not a regular file (a " + kind + " is a shared object)");
  // dlopen searches the library path for a bare name; a user's object is always a file path.
  const std::string file = path.find('/') == std::string::npos ? "./" + path : path;
  handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw InputError(path, "", "cannot load the " + kind + ": " + last_dl_error());
  dlerror();
  void* sym = dlsym(handle, symbol);
  if (!sym) {
    const std::string why = last_dl_error();
    dlclose(handle);
    throw InputError(path, symbol, "symbol not exported (" + why + ")");
  }
  return sym;
}

void close_shared_object(void* handle) {
  if (handle) dlclose(handle);
}

bool valid_user_name(std::string_view name) {
  if (name.empty() || name.size() > 64) return false;
  for (char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.'))
      return false;
  return true;
}

}  // namespace wtcheck
