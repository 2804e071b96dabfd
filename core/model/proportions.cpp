#include "core/model/proportions.h"

#include <glm/geometric.hpp>

namespace mf {
namespace {

glm::dvec3 meanOf(std::span<const int> indices, std::span<const glm::dvec3> points) {
    glm::dvec3 sum(0.0);
    for (int i : indices) sum += points[static_cast<size_t>(i)];
    return sum / static_cast<double>(indices.size());
}

}  // namespace

int Proportions::findMeasurement(const std::string& name) const {
    for (size_t k = 0; k < measurements.size(); ++k)
        if (measurements[k].name == name) return static_cast<int>(k);
    return -1;
}

double measure(const Measurement& m, std::span<const glm::dvec3> landmarks) {
    double sum = 0;
    for (const LandmarkDistance& d : m.distances) sum += glm::distance(meanOf(d.from, landmarks), meanOf(d.to, landmarks));
    return sum / static_cast<double>(m.distances.size());
}

double measureDerivative(const Measurement& m, std::span<const glm::dvec3> landmarks,
                         std::span<const glm::dvec3> velocity) {
    double sum = 0;
    for (const LandmarkDistance& d : m.distances) {
        const glm::dvec3 span = meanOf(d.from, landmarks) - meanOf(d.to, landmarks);
        const double length = glm::length(span);
        if (length > 0) sum += glm::dot(span / length, meanOf(d.from, velocity) - meanOf(d.to, velocity));
    }
    return sum / static_cast<double>(m.distances.size());
}

std::vector<double> measureAll(const Proportions& p, std::span<const glm::dvec3> landmarks) {
    std::vector<double> out;
    for (const Measurement& m : p.measurements) out.push_back(measure(m, landmarks));
    return out;
}

std::vector<double> ratiosOf(const Proportions& p, std::span<const double> measurements) {
    std::vector<double> out;
    for (const ProportionRatio& r : p.ratios) {
        const int a = p.findMeasurement(r.numerator), b = p.findMeasurement(r.denominator);
        out.push_back(a >= 0 && b >= 0 ? measurements[static_cast<size_t>(a)] / measurements[static_cast<size_t>(b)]
                                       : 0.0);
    }
    return out;
}

}  // namespace mf
