// Length units of mesh files. Files carry no reliable unit, so the scene
// stores a scale; on first import the unit is guessed from the object size.
#pragma once

#include <optional>
#include <string>

namespace trigrasp::scene {

enum class Units { Auto, Millimetre, Centimetre, Metre };

/// File units to metres: 0.001, 0.01 or 1 (Auto has no scale: 1).
double unitScale(Units u);
/// "auto", "mm", "cm", "m".
std::string unitName(Units u);
/// Inverse of unitName; nullopt for anything else.
std::optional<Units> parseUnits(const std::string& name);

/// The unit that makes an object of this size (largest bounding-box side, in
/// file units) a graspable object of 5 mm .. 5 m: above 5 units across the
/// file is in millimetres (a 120-unit can is 120 mm, not 120 m), between 0.5
/// and 5 in centimetres, up to 0.5 in metres.
Units guessUnits(double largestExtentFileUnits);

}  // namespace trigrasp::scene
