// Writes a file so that readers see either the old content or the new, never a
// half-written one: write a temporary file beside it, then rename.
#pragma once

#include <filesystem>
#include <string_view>

namespace wtcheck {

void write_file_atomic(const std::filesystem::path& path, std::string_view content);

}  // namespace wtcheck
