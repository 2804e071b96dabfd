#include "core/detect/image_io.h"

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

namespace mf::detect {
namespace {

unsigned byteAt(const std::string& s, size_t i) { return static_cast<unsigned char>(s[i]); }
unsigned be16(const std::string& s, size_t i) { return byteAt(s, i) << 8 | byteAt(s, i + 1); }
unsigned long be32(const std::string& s, size_t i) { return static_cast<unsigned long>(be16(s, i)) << 16 | be16(s, i + 2); }

std::optional<cv::Size> pngSize(const std::string& s) {
    static const char kSignature[] = "\x89PNG\r\n\x1a\n";
    if (s.size() < 24 || s.compare(0, 8, kSignature, 8) != 0 || s.compare(12, 4, "IHDR") != 0) return std::nullopt;
    const unsigned long w = be32(s, 16), h = be32(s, 20);
    if (w > 0x7fffffff || h > 0x7fffffff) return std::nullopt;
    return cv::Size(static_cast<int>(w), static_cast<int>(h));
}

std::optional<cv::Size> jpegSize(const std::string& s) {
    if (s.size() < 4 || byteAt(s, 0) != 0xFF || byteAt(s, 1) != 0xD8) return std::nullopt;
    size_t i = 2;
    while (i + 4 <= s.size()) {
        if (byteAt(s, i) != 0xFF) return std::nullopt;
        const unsigned marker = byteAt(s, i + 1);
        if (marker == 0xFF) { ++i; continue; }  // fill byte
        if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD9)) { i += 2; continue; }  // no length
        const unsigned length = be16(s, i + 2);
        const bool startOfFrame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
        if (startOfFrame) {
            if (i + 9 > s.size()) return std::nullopt;
            return cv::Size(static_cast<int>(be16(s, i + 7)), static_cast<int>(be16(s, i + 5)));
        }
        i += 2 + length;
    }
    return std::nullopt;
}

}  // namespace

std::optional<cv::Size> headerImageSize(const std::string& bytes) {
    if (auto size = pngSize(bytes)) return size;
    return jpegSize(bytes);
}

Result<cv::Mat> loadImage(const std::string& path, long long maxPixels) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return Error{"cannot open '" + path + "': no such file"};
    if (!std::filesystem::is_regular_file(path, ec)) return Error{"cannot open '" + path + "': not a regular file"};
    const auto fileSize = std::filesystem::file_size(path, ec);
    if (ec) return Error{"cannot read '" + path + "': " + ec.message()};
    if (fileSize == 0) return Error{"cannot decode '" + path + "': the file is empty (0 bytes)"};
    // A compressed file cannot hold more than a few bytes per pixel; refuse what is plainly too big.
    if (fileSize > static_cast<std::uintmax_t>(maxPixels) * 4)
        return Error{"cannot decode '" + path + "': the file is " + std::to_string(fileSize) + " bytes, too large"};
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in && !in.eof()) return Error{"cannot read '" + path + "'"};

    auto tooLarge = [&](cv::Size size) {
        return Error{"image '" + path + "' is " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                     " = " + std::to_string(static_cast<long long>(size.width) * size.height) +
                     " pixels, over the limit of " + std::to_string(maxPixels)};
    };
    if (const auto size = headerImageSize(bytes)) {  // checked before decoding
        if (size->width <= 0 || size->height <= 0)
            return Error{"image '" + path + "' has zero size (" + std::to_string(size->width) + "x" +
                         std::to_string(size->height) + ")"};
        if (static_cast<long long>(size->width) * size->height > maxPixels) return tooLarge(*size);
    }
    cv::Mat image;
    try {
        const std::vector<uchar> buffer(bytes.begin(), bytes.end());
        image = cv::imdecode(buffer, cv::IMREAD_COLOR);
    } catch (const cv::Exception& e) {
        return Error{"cannot decode '" + path + "': " + e.what()};
    }
    if (image.empty()) return Error{"cannot decode '" + path + "': not an image in a known format, or corrupt"};
    if (static_cast<long long>(image.total()) > maxPixels) return tooLarge(image.size());
    return image;
}

}  // namespace mf::detect
