#include "core/io/png_writer.h"

#include <catch2/catch.hpp>

#include <zlib.h>

using namespace mf;

namespace {
uint32_t readBigEndian(const uint8_t* p) { return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3]; }
}  // namespace

TEST_CASE("PNG output decodes back to the same pixels", "[io][png-writer]") {
    const int width = 7, height = 5;
    std::vector<uint8_t> rgba(width * height * 4);
    for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<uint8_t>(i * 37 + 11);
    const std::vector<uint8_t> png = encodePng(width, height, rgba);
    REQUIRE(png.size() > 8 + 25);
    CHECK(std::equal(png.begin(), png.begin() + 8, std::vector<uint8_t>{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'}.begin()));
    // Walk the chunks, check every CRC, collect IDAT.
    std::vector<uint8_t> idat;
    size_t at = 8;
    std::vector<std::string> types;
    while (at + 12 <= png.size()) {
        const uint32_t length = readBigEndian(&png[at]);
        const std::string type(png.begin() + static_cast<long>(at) + 4, png.begin() + static_cast<long>(at) + 8);
        types.push_back(type);
        const uint32_t crc = readBigEndian(&png[at + 8 + length]);
        CHECK(crc == crc32(0, &png[at + 4], length + 4));
        if (type == "IHDR") {
            CHECK(readBigEndian(&png[at + 8]) == width);
            CHECK(readBigEndian(&png[at + 12]) == height);
        }
        if (type == "IDAT") idat.insert(idat.end(), &png[at + 8], &png[at + 8 + length]);
        at += 12 + length;
    }
    CHECK(types == std::vector<std::string>{"IHDR", "IDAT", "IEND"});
    std::vector<uint8_t> raw((width * 4 + 1) * height);
    uLongf rawSize = static_cast<uLongf>(raw.size());
    REQUIRE(uncompress(raw.data(), &rawSize, idat.data(), static_cast<uLong>(idat.size())) == Z_OK);
    REQUIRE(rawSize == raw.size());
    // Undo the Sub filter and compare.
    for (int y = 0; y < height; ++y) {
        const uint8_t* row = &raw[static_cast<size_t>(y) * (width * 4 + 1)];
        REQUIRE(row[0] == 1);
        std::vector<uint8_t> decoded(width * 4);
        for (int x = 0; x < width * 4; ++x) decoded[x] = static_cast<uint8_t>(row[1 + x] + (x >= 4 ? decoded[x - 4] : 0));
        CHECK(std::equal(decoded.begin(), decoded.end(), rgba.begin() + y * width * 4));
    }
}

TEST_CASE("a PNG with the wrong byte count is refused", "[io][png-writer]") {
    const std::vector<uint8_t> rgba(10);
    CHECK(writePng("/tmp/x.png", 2, 2, rgba).message() == "/tmp/x.png: image of 2 x 2 with 10 bytes is not RGBA");
}
