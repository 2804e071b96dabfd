#pragma once
// Whole-file reads with a size limit, and writes that never leave a half-written file: the text
// goes to a temporary beside the target, is flushed, then renamed over it.

#include "core/util/result.h"

#include <cstdint>
#include <string>

namespace mf {

inline constexpr std::uintmax_t kMaxTextFileBytes = 64u << 20;  // 64 MiB: far above any face model

Result<std::string> readTextFile(const std::string& path, std::uintmax_t maxBytes = kMaxTextFileBytes);
Status writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace mf
