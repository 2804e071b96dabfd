#include "core/model/face_model.h"

namespace mf {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }

// Text that a ZCM/ZSM line carries unchanged: no line breaks, and (for descriptions, which readers
// trim) no blanks at either end.
Status checkLineText(const std::string& text, bool trimmed, const std::string& what) {
    if (text.find_first_of("\n\r") != std::string::npos) return Error{what + " spans more than one line"};
    if (trimmed && !text.empty() && (isBlank(text.front()) || isBlank(text.back())))
        return Error{what + " \"" + text + "\" starts or ends with a blank"};
    return {};
}

template <class Model, class Check>
Status validateModel(const Model& model, const char* kind, Check checkGeometry) {
    for (size_t i = 0; i < model.comments.size(); ++i)
        if (Status s = checkLineText(model.comments[i], false, "comment " + std::to_string(i)); !s) return s;
    for (size_t i = 0; i < model.features.size(); ++i) {
        const auto& feature = model.features[i];
        const std::string what = std::string(kind) + " " + std::to_string(i);
        if (static_cast<size_t>(feature.id) != i)
            return Error{what + " has id " + std::to_string(feature.id) + ": feature i must have id i"};
        if (Status s = checkLineText(feature.description, true, what + " description"); !s) return s;
        if (Status s = checkGeometry(feature); !s) return Error{what + ": " + s.message()};
    }
    return {};
}

}  // namespace

Status validateCurveModel(const CurveModel& model) {
    return validateModel(model, "curve", [](const CurveFeature& f) { return validateCurve(f.curve); });
}

Status validateSurfaceModel(const SurfaceModel& model) {
    if (Status s = checkLineText(model.countDescription, true, "the feature count description"); !s) return s;
    return validateModel(model, "surface", [](const SurfaceFeature& f) { return validateSurface(f.surface); });
}

std::vector<Surface<double>> surfacesOf(const SurfaceModel& model) {
    std::vector<Surface<double>> out;
    for (const SurfaceFeature& f : model.features) out.push_back(f.surface);
    return out;
}

}  // namespace mf
