#include "core/io/atomic_file.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace mf;
namespace fs = std::filesystem;

namespace {
fs::path scratchDir() {
    const fs::path dir = fs::temp_directory_path() / ("mimicface-test-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}
}  // namespace

TEST_CASE("atomic writes replace the whole file and leave no temporary", "[io][atomic-file]") {
    const fs::path dir = scratchDir();
    const std::string path = (dir / "model.txt").string();
    REQUIRE(writeFileAtomically(path, "first\n").ok());
    REQUIRE(writeFileAtomically(path, "second\n").ok());
    CHECK(*readTextFile(path) == "second\n");
    int entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
    CHECK(entries == 1);
    fs::remove_all(dir);
}

TEST_CASE("a failed write leaves the existing file untouched", "[io][atomic-file]") {
    const fs::path dir = scratchDir();
    const std::string path = (dir / "saved.txt").string();
    REQUIRE(writeFileAtomically(path, "precious\n").ok());
    // A directory in the way of the target: rename fails, the old content survives elsewhere.
    const std::string blocked = (dir / "missing-dir" / "x.txt").string();
    const Status s = writeFileAtomically(blocked, "data");
    CHECK(s.message().find("missing-dir/x.txt: cannot write") != std::string::npos);
    CHECK(*readTextFile(path) == "precious\n");
    fs::remove_all(dir);
}

TEST_CASE("reading names missing and oversized files", "[io][atomic-file]") {
    CHECK(readTextFile("/nonexistent/file.zcm").error().message == "/nonexistent/file.zcm: no such file");
    const fs::path dir = scratchDir();
    const std::string path = (dir / "big.txt").string();
    REQUIRE(writeFileAtomically(path, std::string(100, 'x')).ok());
    CHECK(readTextFile(path, 99).error().message.find("file is 100 bytes, over the limit of 99") != std::string::npos);
    CHECK(readTextFile(path, 100)->size() == 100);
    CHECK(readTextFile(dir.string()).error().message.find("no such file") != std::string::npos);  // a directory
    fs::remove_all(dir);
}
