#include "core/model/feature_ids.h"

#include <charconv>

namespace mf {
namespace {

template <size_t N>
std::optional<int> parseFeature(const std::array<FeatureInfo, N>& table, std::string_view text) {
    for (size_t i = 1; i < N; ++i)
        if (table[i].name == text) return table[i].id;
    int number = -1;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), number);
    if (ec != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
    if (number < 0 || number >= static_cast<int>(N) - 1) return std::nullopt;
    return number;
}

}  // namespace

std::optional<CurveFeatureID> parseCurveFeatureID(std::string_view text) {
    if (auto id = parseFeature(kCurveFeatures, text)) return static_cast<CurveFeatureID>(*id);
    return std::nullopt;
}

std::optional<SurfaceFeatureID> parseSurfaceFeatureID(std::string_view text) {
    if (auto id = parseFeature(kSurfaceFeatures, text)) return static_cast<SurfaceFeatureID>(*id);
    return std::nullopt;
}

}  // namespace mf
