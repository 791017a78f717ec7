#pragma once
// A widget's shape in a tfwb preset (presets/README.md): {"kind": its registered name, then
// its fields under their keys, in the order ShapeTraits<T>::fields lists them}. Internal to
// preset_json.cpp (and anything else that writes shapes in that form).
#include <nlohmann/json.hpp>

#include "widgets/strict_json.h"
#include "widgets/widget.h"

namespace tfwb {

nlohmann::ordered_json shape_to_json(const WidgetShape& shape);
// Throws Error(source, path, message) for an unknown kind, a missing, extra or mistyped field.
// Ranges are not checked here (widget_problem does).
WidgetShape shape_from_json(const JsonNode& node);

}  // namespace tfwb
