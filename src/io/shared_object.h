// Users' shared objects (kernel plugins, tracers): opened once for the process's lifetime,
// their one entry symbol looked up; every failure an InputError naming the file. And the
// rule for the names users give their kernels, tracers and programs.
#pragma once

#include <string>
#include <string_view>

namespace wtcheck {

// Opens `path` (a file path: a bare name is taken relative to the working folder, never
// searched on the library path) and returns `symbol`. `what` names the kind in messages
// ("plugin", "tracer"). The object stays loaded when this returns; `close_shared_object`
// undoes it when the caller refuses what the symbol returned.
void* open_shared_object(const std::string& path, const char* symbol, const char* what, void*& handle);
void close_shared_object(void* handle);

// 1 to 64 letters, digits, '_', '-' or '.'.
bool valid_user_name(std::string_view name);
inline constexpr const char* kUserNameRule = "1 to 64 letters, digits, '_', '-' or '.'";

}  // namespace wtcheck
