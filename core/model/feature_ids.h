#pragma once
// The face model's feature identifiers: 34 curve features and 21 surface features, with the names,
// numbers and descriptions of the source document's tables 5.3 and 5.4. Left and right are as in a
// mirror (the document's convention): cfLeftEye is the eye on the viewer's left.
//
// Plain enums with a fixed int type, as in the document: a value converts to an array index, and
// cfNull / sfNull (-1) stand for "no feature".

#include <array>
#include <optional>
#include <string_view>

namespace mf {

enum CurveFeatureID : int {
    cfNull = -1,
    cfForehead = 0,
    cfLeftEyebrow = 1,
    cfRightEyebrow = 2,
    cfLeftEye = 3,
    cfRightEye = 4,
    cfNoseTop = 5,
    cfNoseCentre = 6,
    cfNoseLeft = 7,
    cfNoseRight = 8,
    cfNoseBottom = 9,
    cfPhiltrum = 10,
    cfPhiltrumLine = 11,
    cfUpperLip = 12,
    cfLowerLip = 13,
    cfChin = 14,
    cfJawLine = 15,
    cfForeheadLine = 16,
    cfRightNoseMouthCorner = 17,
    cfLeftMouthNoseCorner = 18,
    cfMouthRight = 19,
    cfMouthLeft = 20,
    cfRightEyeOuter = 21,
    cfRightEyeInner = 22,
    cfRightEyebrowInner = 23,
    cfRightEyebrowOuter = 24,
    cfLeftEyebrowInner = 25,
    cfLeftEyebrowOuter = 26,
    cfLeftEyeOuter = 27,
    cfLeftEyeInner = 28,
    cfLeftNostril = 29,
    cfRightNostril = 30,
    cfRightCheek = 31,
    cfLeftCheek = 32,
    cfNoseBottomLine = 33,
};

enum SurfaceFeatureID : int {
    sfNull = -1,
    sfLeftUpperEyebrow = 0,
    sfRightUpperEyebrow = 1,
    sfLeftForehead = 2,
    sfRightForehead = 3,
    sfLeftEyebrow = 4,
    sfRightEyebrow = 5,
    sfLeftLowerEyebrow = 6,
    sfRightLowerEyebrow = 7,
    sfLeftEye = 8,
    sfRightEye = 9,
    sfLeftCheek = 10,
    sfRightCheek = 11,
    sfLeftUpperJaw = 12,
    sfRightUpperJaw = 13,
    sfLeftLowerJaw = 14,
    sfRightLowerJaw = 15,
    sfNose = 16,
    sfPhiltrum = 17,
    sfUpperLip = 18,
    sfLowerLip = 19,
    sfNostril = 20,
};

inline constexpr int kCurveFeatureCount = 34;
inline constexpr int kSurfaceFeatureCount = 21;

struct FeatureInfo {
    int id;
    std::string_view name;         // the enumerator's name, e.g. "cfNoseCentre"
    std::string_view description;  // the table's "Feature Description"
};

// Tables 5.3 and 5.4, row for row; entry [id + 1] describes id, entry [0] the null value.
inline constexpr std::array<FeatureInfo, kCurveFeatureCount + 1> kCurveFeatures = {{
    {cfNull, "cfNull", "NULL, invalid for any curve feature ID"},
    {cfForehead, "cfForehead", "Forehead"},
    {cfLeftEyebrow, "cfLeftEyebrow", "Left Eyebrow"},
    {cfRightEyebrow, "cfRightEyebrow", "Right Eyebrow"},
    {cfLeftEye, "cfLeftEye", "Left Eye"},
    {cfRightEye, "cfRightEye", "Right Eye"},
    {cfNoseTop, "cfNoseTop", "Nose Top Edge"},
    {cfNoseCentre, "cfNoseCentre", "Nose Centre Line"},
    {cfNoseLeft, "cfNoseLeft", "Nose Left Edge"},
    {cfNoseRight, "cfNoseRight", "Nose Right Edge"},
    {cfNoseBottom, "cfNoseBottom", "Nose Bottom Edge (not the real bottom)"},
    {cfPhiltrum, "cfPhiltrum", "Philtrum Boundary"},
    {cfPhiltrumLine, "cfPhiltrumLine", "Philtrum Centre Line"},
    {cfUpperLip, "cfUpperLip", "Upper Lip"},
    {cfLowerLip, "cfLowerLip", "Lower Lip"},
    {cfChin, "cfChin", "Chin Profile"},
    {cfJawLine, "cfJawLine", "Jaw Centre Line"},
    {cfForeheadLine, "cfForeheadLine", "Forehead Centre Line"},
    {cfRightNoseMouthCorner, "cfRightNoseMouthCorner", "Right Nose Edge to Right Mouth Corner"},
    {cfLeftMouthNoseCorner, "cfLeftMouthNoseCorner", "Left Nose Edge to Left Mouth Corner"},
    {cfMouthRight, "cfMouthRight", "Mouth Right Corner to Right Cheek Edge"},
    {cfMouthLeft, "cfMouthLeft", "Mouth Left Corner to Left Cheek Edge"},
    {cfRightEyeOuter, "cfRightEyeOuter", "Right Eye Outer Corner to Right Temple"},
    {cfRightEyeInner, "cfRightEyeInner", "Right Eye Inner Corner to Nose Right Edge"},
    {cfRightEyebrowInner, "cfRightEyebrowInner", "Right Eyebrow Inner Corner to Nose Right Edge"},
    {cfRightEyebrowOuter, "cfRightEyebrowOuter", "Right Eyebrow Outer Corner to Right Temple"},
    {cfLeftEyebrowInner, "cfLeftEyebrowInner", "Left Eyebrow Inner Corner to Nose Left Edge"},
    {cfLeftEyebrowOuter, "cfLeftEyebrowOuter", "Left Eyebrow Outer Corner to Left Temple"},
    {cfLeftEyeOuter, "cfLeftEyeOuter", "Left Eye Outer Corner to Left Temple"},
    {cfLeftEyeInner, "cfLeftEyeInner", "Left Eye Inner Corner to Nose Left Edge"},
    {cfLeftNostril, "cfLeftNostril", "Left Nostril"},
    {cfRightNostril, "cfRightNostril", "Right Nostril"},
    {cfRightCheek, "cfRightCheek", "Right Cheek"},
    {cfLeftCheek, "cfLeftCheek", "Left Cheek"},
    {cfNoseBottomLine, "cfNoseBottomLine", "Nose Bottom Line (adjacent to Philtrum)"},
}};

inline constexpr std::array<FeatureInfo, kSurfaceFeatureCount + 1> kSurfaceFeatures = {{
    {sfNull, "sfNull", "NULL, invalid for any surface feature ID"},
    {sfLeftUpperEyebrow, "sfLeftUpperEyebrow", "Area above Left Eyebrow"},
    {sfRightUpperEyebrow, "sfRightUpperEyebrow", "Area above Right Eyebrow"},
    {sfLeftForehead, "sfLeftForehead", "Left Forehead"},
    {sfRightForehead, "sfRightForehead", "Right Forehead"},
    {sfLeftEyebrow, "sfLeftEyebrow", "Left Eyebrow"},
    {sfRightEyebrow, "sfRightEyebrow", "Right Eyebrow"},
    {sfLeftLowerEyebrow, "sfLeftLowerEyebrow", "Area between Left Eyebrow and Left Eye"},
    {sfRightLowerEyebrow, "sfRightLowerEyebrow", "Area between Right Eyebrow and Right Eye"},
    {sfLeftEye, "sfLeftEye", "Left Eye"},
    {sfRightEye, "sfRightEye", "Right Eye"},
    {sfLeftCheek, "sfLeftCheek", "Left Cheek"},
    {sfRightCheek, "sfRightCheek", "Right Cheek"},
    {sfLeftUpperJaw, "sfLeftUpperJaw", "Area between Nose and Mouth on the Left"},
    {sfRightUpperJaw, "sfRightUpperJaw", "Area between Nose and Mouth on the Right"},
    {sfLeftLowerJaw, "sfLeftLowerJaw", "Left Lower Jaw"},
    {sfRightLowerJaw, "sfRightLowerJaw", "Right Lower Jaw"},
    {sfNose, "sfNose", "Nose"},
    {sfPhiltrum, "sfPhiltrum", "Philtrum"},
    {sfUpperLip, "sfUpperLip", "Upper Lip"},
    {sfLowerLip, "sfLowerLip", "Lower Lip"},
    {sfNostril, "sfNostril", "Nostril"},
}};

namespace detail {
template <size_t N>
constexpr bool tableIsInIdOrder(const std::array<FeatureInfo, N>& table) {
    for (size_t i = 0; i < N; ++i)
        if (table[i].id != static_cast<int>(i) - 1) return false;
    return true;
}
// The entry for id, or the null entry [0] for any id outside the table.
template <size_t N>
constexpr const FeatureInfo& featureInfo(const std::array<FeatureInfo, N>& table, int id) {
    return id >= 0 && id < static_cast<int>(N) - 1 ? table[static_cast<size_t>(id) + 1] : table[0];
}
}  // namespace detail

static_assert(detail::tableIsInIdOrder(kCurveFeatures) && detail::tableIsInIdOrder(kSurfaceFeatures));

constexpr bool isValid(CurveFeatureID id) { return id >= 0 && id < kCurveFeatureCount; }
constexpr bool isValid(SurfaceFeatureID id) { return id >= 0 && id < kSurfaceFeatureCount; }

// Name and description; any value outside 0..count-1 reads as the null entry.
constexpr std::string_view featureName(CurveFeatureID id) { return detail::featureInfo(kCurveFeatures, id).name; }
constexpr std::string_view featureName(SurfaceFeatureID id) { return detail::featureInfo(kSurfaceFeatures, id).name; }
constexpr std::string_view featureDescription(CurveFeatureID id) {
    return detail::featureInfo(kCurveFeatures, id).description;
}
constexpr std::string_view featureDescription(SurfaceFeatureID id) {
    return detail::featureInfo(kSurfaceFeatures, id).description;
}

// A valid feature from its enumerator name ("cfNoseCentre") or its number ("6"); nullopt for
// anything else, including the null value, which names no feature.
std::optional<CurveFeatureID> parseCurveFeatureID(std::string_view text);
std::optional<SurfaceFeatureID> parseSurfaceFeatureID(std::string_view text);

}  // namespace mf
