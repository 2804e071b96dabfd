#include "core/util/atomic_file.h"

#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace mf {

Result<std::string> readTextFile(const std::string& path, std::uintmax_t maxBytes) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return Error{path + ": no such file"};
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) return Error{path + ": " + ec.message()};
    if (size > maxBytes)
        return Error{path + ": file is " + std::to_string(size) + " bytes, over the limit of " +
                     std::to_string(maxBytes)};
    std::ifstream in(path, std::ios::binary);
    if (!in) return Error{path + ": cannot open: " + std::strerror(errno)};
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) return Error{path + ": read error"};
    return text.str();
}

Status writeFileAtomically(const std::string& path, const std::string& contents) {
    const std::string temporary = path + ".tmp-" + std::to_string(::getpid());
    std::FILE* file = std::fopen(temporary.c_str(), "wb");
    if (!file) return Error{path + ": cannot write: " + std::strerror(errno)};
    const bool written = std::fwrite(contents.data(), 1, contents.size(), file) == contents.size();
    const bool flushed = std::fflush(file) == 0 && ::fsync(fileno(file)) == 0;
    const bool closed = std::fclose(file) == 0;
    if (!written || !flushed || !closed) {
        const std::string reason = std::strerror(errno);
        std::remove(temporary.c_str());
        return Error{path + ": write failed: " + reason};
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        std::remove(temporary.c_str());
        return Error{path + ": cannot replace: " + reason};
    }
    return {};
}

}  // namespace mf
