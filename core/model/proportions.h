#pragma once
// Named proportions of a face, measured between its iBUG landmarks (core/model/surface_landmarks.h),
// in cm: what the shape panel's sliders change and show, and the aesthetic ratios the source
// document's conclusion (3) names. Defined as data (assets/proportions.txt, core/io/proportions_file.h).
//
// A measurement is the mean of one or more distances, each between two points, each point the mean
// of one or more landmarks: nose_width is |L31 - L35|; brow_height is the mean over both sides of
// the brow's height above the upper lid. A ratio divides one measurement by another.

#include <glm/vec3.hpp>

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace mf {

struct LandmarkDistance {
    std::vector<int> from, to;  // landmark indices; a point is the mean of its landmarks
};

struct Measurement {
    std::string name;         // e.g. "nose_width"
    std::string description;  // e.g. "the nostril wings (iBUG 31 to 35)"
    std::vector<LandmarkDistance> distances;
};

struct ProportionRatio {
    std::string name, numerator, denominator;  // measurement names
    std::optional<double> ideal;               // a canon's value, when one is known
    std::string description;                   // where the canon comes from
};

struct Proportions {
    std::vector<std::string> comments;
    std::vector<Measurement> measurements;
    std::vector<ProportionRatio> ratios;
    int findMeasurement(const std::string& name) const;  // -1 if none
};

// The measurement's value (cm) for landmark positions `landmarks` (one per landmark index used).
double measure(const Measurement& m, std::span<const glm::dvec3> landmarks);

// Its derivative along landmark displacements: d/dt measure(landmarks + t * velocity) at t = 0.
double measureDerivative(const Measurement& m, std::span<const glm::dvec3> landmarks,
                         std::span<const glm::dvec3> velocity);

// Every measurement's value, in order, and every ratio's.
std::vector<double> measureAll(const Proportions& p, std::span<const glm::dvec3> landmarks);
std::vector<double> ratiosOf(const Proportions& p, std::span<const double> measurements);

}  // namespace mf
