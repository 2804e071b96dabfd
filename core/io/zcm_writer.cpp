#include "core/io/zcm_writer.h"

#include "core/io/atomic_file.h"

#include <algorithm>
#include <sstream>

namespace mf {

std::string formatZcm(std::span<const CurveFeatureRecord> curves, int featureCount, const std::string& comment) {
    std::ostringstream out;
    std::istringstream commentLines(comment);
    for (std::string line; std::getline(commentLines, line);) out << "# " << line << "\n";
    out << "h " << featureCount << "\n";
    for (const CurveFeatureRecord& record : curves) {
        const Curve<double>& c = record.curve;
        const int id = record.id;
        const bool rational = std::any_of(c.controlPoints.begin(), c.controlPoints.end(), [](const Vec4<double>& p) { return p.w != 1.0; });
        out << "f " << id << " " << record.description << "\n";
        out << "- " << id << " " << c.numControlPoints() << "\n";
        out << "= " << id << " " << c.knots.size() << "\n";
        for (int i = 0; i < c.numControlPoints(); ++i) {
            const Vec4<double>& pw = c.controlPoints[static_cast<size_t>(i)];
            const Vec3<double> p = cartesian(pw);
            out << "c " << id << " " << i << " " << formatNumber(p.x) << " " << formatNumber(p.y) << " " << formatNumber(p.z);
            if (rational) out << " " << formatNumber(pw.w);
            out << "\n";
        }
        for (size_t i = 0; i < c.knots.size(); ++i) out << "u " << id << " " << i << " " << formatNumber(c.knots[i]) << "\n";
    }
    return out.str();
}

Status writeZcm(const std::string& path, std::span<const CurveFeatureRecord> curves, int featureCount,
                const std::string& comment) {
    for (const CurveFeatureRecord& record : curves)
        if (Status s = validateCurve(record.curve); !s)
            return Error{path + ": curve " + std::to_string(record.id) + " is invalid, nothing written: " + s.message()};
    return writeFileAtomically(path, formatZcm(curves, featureCount, comment));
}

}  // namespace mf
