// Every file in corpus/ breaks one rule of the ZCM or ZSM format; corpus/MANIFEST names the error
// its reading must report. The same files seed the fuzzer (tests/fuzz).

#include "core/util/atomic_file.h"
#include "core/io/zcm.h"
#include "core/io/zsm.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <sstream>

using namespace mf;

namespace {

const std::string kCorpus = MIMICFACE_CORPUS_DIR;

std::map<std::string, std::string> readManifest() {
    auto text = readTextFile(kCorpus + "/MANIFEST");
    REQUIRE(text.ok());
    std::map<std::string, std::string> expected;
    std::istringstream lines(*text);
    for (std::string line; std::getline(lines, line);) {
        if (line.empty() || line[0] == '#') continue;
        const size_t tab = line.find('\t');
        REQUIRE(tab != std::string::npos);
        expected[line.substr(0, tab)] = line.substr(tab + 1);
    }
    return expected;
}

std::string readError(const std::string& path) {
    if (path.ends_with(".zcm")) {
        auto model = readZcm(path);
        return model ? std::string() : model.error().message;
    }
    auto model = readZsm(path);
    return model ? std::string() : model.error().message;
}

}  // namespace

TEST_CASE("every malformed corpus file gives its specific error", "[io][zcm][zsm][corpus]") {
    const auto manifest = readManifest();
    CHECK(manifest.size() >= 60);
    for (const auto& [name, expected] : manifest) {
        const std::string path = kCorpus + "/" + name;
        const std::string error = readError(path);
        INFO(name << "\n  expected: " << path << ":" << expected << "\n  got: " << error);
        CHECK(error.find(path + ":" + expected) != std::string::npos);
    }
}

TEST_CASE("every corpus file is listed in the manifest", "[io][corpus]") {
    const auto manifest = readManifest();
    for (const auto& entry : std::filesystem::directory_iterator(kCorpus)) {
        const std::string name = entry.path().filename().string();
        if (name == "MANIFEST") continue;
        INFO(name);
        CHECK(manifest.count(name) == 1);
    }
}

TEST_CASE("the valid files the corpus was made from read", "[io][zcm][zsm][corpus]") {
    const std::string data = std::filesystem::path(kCorpus).parent_path().string() + "/data";
    const auto curve = readZcm(data + "/valid_curve.zcm");
    REQUIRE(curve.ok());
    CHECK(curvePoint(curve->features[0].curve, 0.5) == Vec3<double>(1.5, 0, 0));
    const auto surface = readZsm(data + "/valid_surface.zsm");
    REQUIRE(surface.ok());
    CHECK(surfacePoint(surface->features[0].surface, 0.25, 0.5) == Vec3<double>(0.25, 0.5, 0));
}
