#include "core/detect/image_io.h"

#include "tests/support/scratch_dir.h"

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <string>

using namespace mf::detect;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
    static const mf::test::ScratchDir dir("mimicface-detect-tests");  // removed when the test process ends
    return dir.path() / name;
}

void writeBytes(const fs::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

// A PNG signature and IHDR chunk declaring the size, with no image data after it.
std::string pngHeader(unsigned width, unsigned height) {
    std::string s("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR", 16);
    for (unsigned v : {width, height})
        for (int shift = 24; shift >= 0; shift -= 8) s += static_cast<char>((v >> shift) & 0xFF);
    return s + std::string("\x08\x02\0\0\0", 5);
}

}  // namespace

TEST_CASE("headerImageSize reads PNG and JPEG headers", "[detect][io]") {
    const cv::Mat image(37, 53, CV_8UC3, cv::Scalar(10, 20, 30));
    std::vector<uchar> png, jpeg;
    REQUIRE(cv::imencode(".png", image, png));
    REQUIRE(cv::imencode(".jpg", image, jpeg));
    CHECK(headerImageSize(std::string(png.begin(), png.end())) == cv::Size(53, 37));
    CHECK(headerImageSize(std::string(jpeg.begin(), jpeg.end())) == cv::Size(53, 37));
    CHECK_FALSE(headerImageSize("not an image"));
}

TEST_CASE("loadImage decodes a good file as 8-bit BGR", "[detect][io]") {
    const fs::path path = scratch("good.png");
    REQUIRE(cv::imwrite(path.string(), cv::Mat(20, 30, CV_8UC3, cv::Scalar(1, 2, 3))));
    const auto image = loadImage(path.string());
    REQUIRE(image.ok());
    CHECK(image->size() == cv::Size(30, 20));
    CHECK(image->type() == CV_8UC3);
}

TEST_CASE("loadImage reports bad input clearly", "[detect][io]") {
    using Catch::Contains;
    const auto missing = loadImage(scratch("does_not_exist.png").string());
    REQUIRE_FALSE(missing.ok());
    CHECK_THAT(missing.error().message, Contains("no such file") && Contains("does_not_exist.png"));

    writeBytes(scratch("empty.png"), "");
    const auto empty = loadImage(scratch("empty.png").string());
    REQUIRE_FALSE(empty.ok());
    CHECK_THAT(empty.error().message, Contains("empty"));

    writeBytes(scratch("corrupt.jpg"), "\xFF\xD8 this is not really a JPEG");
    const auto corrupt = loadImage(scratch("corrupt.jpg").string());
    REQUIRE_FALSE(corrupt.ok());
    CHECK_THAT(corrupt.error().message, Contains("cannot decode") && Contains("corrupt.jpg"));

    writeBytes(scratch("zero.png"), pngHeader(0, 10));
    const auto zero = loadImage(scratch("zero.png").string());
    REQUIRE_FALSE(zero.ok());
    CHECK_THAT(zero.error().message, Contains("zero size"));

    writeBytes(scratch("huge.png"), pngHeader(10000, 10000));  // 100 megapixels, refused before decoding
    const auto huge = loadImage(scratch("huge.png").string());
    REQUIRE_FALSE(huge.ok());
    CHECK_THAT(huge.error().message, Contains("over the limit of 50000000"));

    const auto directory = loadImage(fs::temp_directory_path().string());
    CHECK_FALSE(directory.ok());
}
