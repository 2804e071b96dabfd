#include "core/util/atomic_file.h"

#include <catch2/catch.hpp>

#include <unistd.h>
#include <filesystem>
#include <fstream>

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

TEST_CASE("a failed write leaves what was there untouched and no temporary behind", "[io][atomic-file]") {
    const fs::path dir = scratchDir();
    // The target is a non-empty directory: the temporary is written, the rename fails.
    const fs::path target = dir / "saved";
    fs::create_directories(target);
    REQUIRE(writeFileAtomically((target / "inside.txt").string(), "precious\n").ok());
    const Status s = writeFileAtomically(target.string(), "data");
    CHECK(s.message().find("saved: cannot replace") != std::string::npos);
    CHECK(*readTextFile((target / "inside.txt").string()) == "precious\n");
    int entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
    CHECK(entries == 1);  // only the directory: the temporary was removed
    // A missing directory fails at the start.
    CHECK(writeFileAtomically((dir / "missing" / "x.txt").string(), "data").message().find("cannot write") !=
          std::string::npos);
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
