#include "core/io/png_writer.h"

#include "core/util/atomic_file.h"

#include <zlib.h>

namespace mf {
namespace {

void appendBigEndian(std::vector<uint8_t>& out, uint32_t value) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<uint8_t>(value >> shift));
}

void appendChunk(std::vector<uint8_t>& out, const char (&type)[5], std::span<const uint8_t> data) {
    appendBigEndian(out, static_cast<uint32_t>(data.size()));
    const size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data.begin(), data.end());
    const uLong crc = crc32(0, out.data() + start, static_cast<uInt>(out.size() - start));
    appendBigEndian(out, static_cast<uint32_t>(crc));
}

}  // namespace

std::vector<uint8_t> encodePng(int width, int height, std::span<const uint8_t> rgba) {
    const size_t stride = static_cast<size_t>(width) * 4;
    // Each row: filter type 1 (Sub: each byte minus the byte one pixel to the left), which
    // compresses rendered images far better than no filter.
    std::vector<uint8_t> raw;
    raw.reserve((stride + 1) * static_cast<size_t>(height));
    for (int y = 0; y < height; ++y) {
        const uint8_t* row = rgba.data() + static_cast<size_t>(y) * stride;
        raw.push_back(1);
        for (size_t x = 0; x < stride; ++x) raw.push_back(static_cast<uint8_t>(row[x] - (x >= 4 ? row[x - 4] : 0)));
    }
    uLongf compressedSize = compressBound(static_cast<uLong>(raw.size()));
    std::vector<uint8_t> compressed(compressedSize);
    compress2(compressed.data(), &compressedSize, raw.data(), static_cast<uLong>(raw.size()), 6);
    compressed.resize(compressedSize);

    std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::vector<uint8_t> header;
    appendBigEndian(header, static_cast<uint32_t>(width));
    appendBigEndian(header, static_cast<uint32_t>(height));
    header.insert(header.end(), {8, 6, 0, 0, 0});  // 8 bits, RGBA, deflate, adaptive filters, no interlace
    appendChunk(png, "IHDR", header);
    appendChunk(png, "IDAT", compressed);
    appendChunk(png, "IEND", {});
    return png;
}

Status writePng(const std::string& path, int width, int height, std::span<const uint8_t> rgba) {
    if (width <= 0 || height <= 0 || rgba.size() != static_cast<size_t>(width) * static_cast<size_t>(height) * 4)
        return Error{path + ": image of " + std::to_string(width) + " x " + std::to_string(height) + " with " +
                     std::to_string(rgba.size()) + " bytes is not RGBA"};
    const std::vector<uint8_t> png = encodePng(width, height, rgba);
    return writeFileAtomically(path, std::string(png.begin(), png.end()));
}

}  // namespace mf
