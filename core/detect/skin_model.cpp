#include "core/detect/skin_model.h"

#include "core/detect/colour.h"

#include <algorithm>
#include <cmath>

namespace mf::detect {
namespace {

constexpr int kCheekSamples = 16;  // per side of the cheek area: 256 samples, enough for a mean and spread

bool isConfident(const Face& face, const AdaptiveSkinConfig& config) {
    return face.eyeSupport >= config.minSupport;
}

}  // namespace

std::vector<cv::Vec2d> cheekColours(const cv::Mat& bgr, const Face& face) {
    // The nose-and-cheeks box of the face check (face_check.cpp), in image pixels: e along the eye
    // line, n across it towards the chin, both one eye distance long.
    const cv::Point2d e = cv::Point2d(face.rightEye - face.leftEye), n(-e.y, e.x);
    std::vector<cv::Vec2d> colours;
    colours.reserve(kCheekSamples * kCheekSamples);
    for (int j = 0; j < kCheekSamples; ++j)
        for (int i = 0; i < kCheekSamples; ++i) {
            const double u = (i + 0.5) / kCheekSamples, v = 0.35 + 0.95 * (j + 0.5) / kCheekSamples;
            const cv::Point2d p = cv::Point2d(face.leftEye) + u * e + v * n;
            const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
            if (x < 0 || y < 0 || x >= bgr.cols || y >= bgr.rows) continue;
            const cv::Vec3b c = bgr.at<cv::Vec3b>(y, x);
            const YCbCr ycc = rgbToYCbCr(c[2], c[1], c[0]);  // eq. 3.2
            colours.emplace_back(ycc.cb, ycc.cr);
        }
    return colours;
}

std::optional<SkinModel> fitSkinModel(const cv::Mat& bgr, const std::vector<Face>& faces,
                                      const AdaptiveSkinConfig& config) {
    std::vector<cv::Vec2d> samples;
    for (const Face& f : faces)
        if (isConfident(f, config))
            for (const cv::Vec2d& c : cheekColours(bgr, f)) samples.push_back(c);
    if (samples.empty() || static_cast<int>(samples.size()) < config.minSamples) return std::nullopt;
    cv::Vec2d mean(0.0, 0.0);
    for (const cv::Vec2d& c : samples) mean += c;
    mean *= 1.0 / static_cast<double>(samples.size());
    cv::Matx22d covariance = cv::Matx22d::zeros();
    for (const cv::Vec2d& c : samples) {
        const cv::Vec2d d = c - mean;
        covariance += cv::Matx22d(d[0] * d[0], d[0] * d[1], d[0] * d[1], d[1] * d[1]);
    }
    covariance *= 1.0 / static_cast<double>(samples.size());
    // One face's cheeks can be nearly uniform; the floor keeps the model from rejecting the same
    // skin a few levels off (JPEG, light).
    const double floor = config.minSpread * config.minSpread;
    covariance(0, 0) += floor;
    covariance(1, 1) += floor;
    return SkinModel{mean, covariance.inv()};
}

double skinDistance2(const SkinModel& model, cv::Vec2d cbcr) {
    const cv::Vec2d d = cbcr - model.mean;
    const cv::Vec2d m = model.inverse * d;
    return d.dot(m);
}

double skinShare(const SkinModel& model, const cv::Mat& bgr, const Face& face, const AdaptiveSkinConfig& config) {
    const std::vector<cv::Vec2d> colours = cheekColours(bgr, face);
    if (colours.empty()) return 0.0;
    const double limit = config.maxDistance * config.maxDistance;
    const auto inside = std::count_if(colours.begin(), colours.end(),
                                      [&](const cv::Vec2d& c) { return skinDistance2(model, c) <= limit; });
    return static_cast<double>(inside) / static_cast<double>(colours.size());
}

std::vector<Face> keepSkinConsistent(std::vector<Face> faces, const cv::Mat& bgr, const AdaptiveSkinConfig& config) {
    const std::optional<SkinModel> model = fitSkinModel(bgr, faces, config);
    if (!model) return faces;
    std::erase_if(faces, [&](const Face& f) {
        return !isConfident(f, config) && skinShare(*model, bgr, f, config) < config.minShare;
    });
    return faces;
}

}  // namespace mf::detect
