#include "core/edit/face_document.h"

#include "core/io/zcm.h"
#include "core/io/zsm.h"
#include "core/nurbs/homogeneous.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <system_error>

namespace mf {
namespace {

using Kind = ControlPointRef::Kind;

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

// The companion of `path` with extension `ext` (".zcm" / ".zsm"): the same stem, lower or upper
// case extension, when such a file exists.
std::optional<std::string> companion(const std::string& path, const std::string& ext) {
    for (const std::string& candidate : {ext, [&] {
                                             std::string upper = ext;
                                             std::transform(upper.begin(), upper.end(), upper.begin(),
                                                            [](unsigned char c) { return std::toupper(c); });
                                             return upper;
                                         }()}) {
        std::filesystem::path p(path);
        p.replace_extension(candidate);
        std::error_code ec;
        if (std::filesystem::is_regular_file(p, ec)) return p.string();
    }
    return std::nullopt;
}

bool finiteWithPositiveWeight(const glm::dvec4& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w) && v.w > 0.0;
}

bool sameShape(const SurfaceModel& a, const SurfaceModel& b) {
    if (a.features.size() != b.features.size()) return false;
    for (size_t i = 0; i < a.features.size(); ++i)
        if (a.features[i].surface.rows != b.features[i].surface.rows ||
            a.features[i].surface.cols != b.features[i].surface.cols)
            return false;
    return true;
}

bool sameShape(const CurveModel& a, const CurveModel& b) {
    if (a.features.size() != b.features.size()) return false;
    for (size_t i = 0; i < a.features.size(); ++i)
        if (a.features[i].curve.numControlPoints() != b.features[i].curve.numControlPoints()) return false;
    return true;
}

}  // namespace

Result<FaceDocument> FaceDocument::open(const std::string& path) {
    const std::string ext = lowerExtension(path);
    std::optional<std::string> surfacePath, curvePath;
    if (ext == ".zsm") {
        surfacePath = path;
        curvePath = companion(path, ".zcm");
    } else if (ext == ".zcm") {
        curvePath = path;
        surfacePath = companion(path, ".zsm");
    } else {
        return Error{path + ": not a face model: open a .zsm (surface model) or .zcm (curve model) file"};
    }
    std::optional<SurfaceModel> surfaces;
    std::optional<CurveModel> curves;
    if (surfacePath) {
        Result<SurfaceModel> read = readZsm(*surfacePath);
        if (!read) return read.error();
        surfaces = std::move(read).value();
    }
    if (curvePath) {
        Result<CurveModel> read = readZcm(*curvePath);
        if (!read) return read.error();
        curves = std::move(read).value();
    }
    return fromModels(std::move(surfaces), std::move(curves), surfacePath.value_or(""), curvePath.value_or(""));
}

Result<FaceDocument> FaceDocument::fromModels(std::optional<SurfaceModel> surfaces, std::optional<CurveModel> curves,
                                              std::string surfacePath, std::string curvePath) {
    if (!surfaces && !curves) return Error{"a face document needs a surface model or a curve model"};
    if (surfaces)
        if (Status s = validateSurfaceModel(*surfaces); !s) return Error{"surface model: " + s.message()};
    if (curves)
        if (Status s = validateCurveModel(*curves); !s) return Error{"curve model: " + s.message()};
    FaceDocument doc;
    doc.surfaces_ = std::move(surfaces);
    doc.curves_ = std::move(curves);
    doc.genericSurfaces_ = doc.surfaces_;
    doc.genericCurves_ = doc.curves_;
    doc.surfacePath_ = std::move(surfacePath);
    doc.curvePath_ = std::move(curvePath);
    doc.shared_ = SharedPoints::find(doc.surfaces(), doc.curves());
    doc.mirror_ = MirrorMap::build(doc.surfaces(), doc.curves(), doc.shared_);
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (int l = 0; l < doc.logicalCount(); ++l) {
        const glm::dvec3 p = doc.position(l);
        lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
    doc.diagonal_ = doc.logicalCount() > 0 ? glm::length(hi - lo) : 0.0;
    return doc;
}

Status FaceDocument::setGenericReference(std::optional<SurfaceModel> surfaces, std::optional<CurveModel> curves) {
    if (surfaces.has_value() != surfaces_.has_value() || curves.has_value() != curves_.has_value())
        return Error{"the generic reference must hold the same kinds of model as the document"};
    if (surfaces && !sameShape(*surfaces, *surfaces_))
        return Error{"the generic surface model has other surfaces or control-net sizes than the document's"};
    if (curves && !sameShape(*curves, *curves_))
        return Error{"the generic curve model has other curves or control-point counts than the document's"};
    if (surfaces)
        if (Status s = validateSurfaceModel(*surfaces); !s) return Error{"generic surface model: " + s.message()};
    if (curves)
        if (Status s = validateCurveModel(*curves); !s) return Error{"generic curve model: " + s.message()};
    genericSurfaces_ = std::move(surfaces);
    genericCurves_ = std::move(curves);
    return {};
}

std::vector<int> FaceDocument::logicalPointsOf(ModelKind kind, int feature) const {
    std::vector<int> out;
    if (kind == ModelKind::Surfaces) {
        if (!surfaces_ || feature < 0 || feature >= static_cast<int>(surfaces_->features.size())) return out;
        const Surface<double>& s = surfaces_->features[static_cast<size_t>(feature)].surface;
        for (int i = 0; i < s.rows; ++i)
            for (int j = 0; j < s.cols; ++j) out.push_back(logicalPoint({Kind::Surface, feature, i, j}));
    } else {
        if (!curves_ || feature < 0 || feature >= static_cast<int>(curves_->features.size())) return out;
        const int n = curves_->features[static_cast<size_t>(feature)].curve.numControlPoints();
        for (int j = 0; j < n; ++j) out.push_back(logicalPoint({Kind::Curve, feature, 0, j}));
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

glm::dvec4 FaceDocument::stored(const ControlPointRef& ref) const {
    return const_cast<FaceDocument*>(this)->storedRef(ref);
}

glm::dvec4 FaceDocument::genericStored(const ControlPointRef& ref) const {
    if (ref.kind == Kind::Surface)
        return genericSurfaces_->features[static_cast<size_t>(ref.feature)].surface.at(ref.row, ref.col);
    return genericCurves_->features[static_cast<size_t>(ref.feature)].curve.controlPoints[static_cast<size_t>(ref.col)];
}

glm::dvec4& FaceDocument::storedRef(const ControlPointRef& ref) {
    if (ref.kind == Kind::Surface)
        return surfaces_->features[static_cast<size_t>(ref.feature)].surface.at(ref.row, ref.col);
    return curves_->features[static_cast<size_t>(ref.feature)].curve.controlPoints[static_cast<size_t>(ref.col)];
}

glm::dvec3 FaceDocument::position(int logical) const {
    return cartesian(homogeneousPoint(logical));
}

std::vector<glm::dvec3> FaceDocument::logicalPositions() const {
    std::vector<glm::dvec3> out(static_cast<size_t>(logicalCount()));
    for (int l = 0; l < logicalCount(); ++l) out[static_cast<size_t>(l)] = position(l);
    return out;
}

std::vector<glm::dvec4> FaceDocument::copyValues(int logical) const {
    std::vector<glm::dvec4> out;
    for (const ControlPointRef& ref : copies(logical)) out.push_back(stored(ref));
    return out;
}

std::vector<glm::dvec4> FaceDocument::genericCopyValues(int logical) const {
    std::vector<glm::dvec4> out;
    for (const ControlPointRef& ref : copies(logical)) out.push_back(genericStored(ref));
    return out;
}

Status FaceDocument::setCopies(int logical, std::span<const glm::dvec4> values, ChangedRanges& changes) {
    const std::span<const ControlPointRef> refs = copies(logical);
    if (refs.empty()) return Error{"no logical control point " + std::to_string(logical)};
    if (values.size() != refs.size())
        return Error{"logical control point " + std::to_string(logical) + " has " + std::to_string(refs.size()) +
                     " copies, not " + std::to_string(values.size())};
    for (const glm::dvec4& v : values)
        if (!finiteWithPositiveWeight(v))
            return Error{"control point value refused: coordinates must be finite and the weight finite and > 0"};
    for (size_t k = 0; k < refs.size(); ++k) {
        const ControlPointRef& ref = refs[k];
        storedRef(ref) = values[k];
        if (ref.kind == Kind::Surface) {
            const int cols = surfaces_->features[static_cast<size_t>(ref.feature)].surface.cols;
            changes.addSurface(ref.feature, ref.row * cols + ref.col);
        } else {
            changes.addCurve(ref.feature, ref.col);
        }
        markDirty(ref.kind);
    }
    return {};
}

Status FaceDocument::setLogical(int logical, const glm::dvec4& homogeneousValue, ChangedRanges& changes) {
    const std::vector<glm::dvec4> values(copies(logical).size(), homogeneousValue);
    return setCopies(logical, values, changes);
}

void FaceDocument::markDirty(ControlPointRef::Kind kind) {
    (kind == Kind::Surface ? surfacesDirty_ : curvesDirty_) = true;
    ++revision_;
}

Status FaceDocument::save(ModelKind kind, const std::string& path) {
    const bool surfaces = kind == ModelKind::Surfaces;
    const char* what = surfaces ? "surface model" : "curve model";
    if (!has(kind)) return Error{std::string("the document has no ") + what + " to save"};
    const std::string& current = surfaces ? surfacePath_ : curvePath_;
    const std::string target = path.empty() ? current : path;
    if (target.empty()) return Error{std::string("the ") + what + " has no file yet: save it with a path (save as)"};
    const std::string ext = lowerExtension(target);
    if (ext == (surfaces ? ".zcm" : ".zsm"))
        return Error{target + ": a " + what + " is saved as " + (surfaces ? ".zsm" : ".zcm") + ", not " + ext};
    const Status written = surfaces ? writeZsm(target, *surfaces_) : writeZcm(target, *curves_);
    if (!written) return written;  // the writer names the file
    (surfaces ? surfacePath_ : curvePath_) = target;
    (surfaces ? surfacesDirty_ : curvesDirty_) = false;
    return {};
}

Status FaceDocument::saveAll() {
    for (ModelKind kind : {ModelKind::Surfaces, ModelKind::Curves})
        if (has(kind))
            if (Status s = save(kind); !s) return s;
    return {};
}

}  // namespace mf
