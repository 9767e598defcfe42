// Length units of mesh files. Files carry no reliable unit, so the scene
// stores a scale; on first import the unit is guessed from the object size.
#pragma once

#include <array>
#include <optional>
#include <string>

namespace trigrasp::scene {

enum class Units { Auto, Millimetre, Centimetre, Metre, Inch };

/// The named units (every one but Auto), largest first.
inline constexpr std::array<Units, 4> kNamedUnits = {Units::Metre, Units::Inch, Units::Centimetre,
                                                     Units::Millimetre};

/// File units to metres: 0.001, 0.01, 1 or 0.0254 (Auto has no scale: 1).
double unitScale(Units u);
/// "auto", "mm", "cm", "m", "in".
std::string unitName(Units u);
/// Inverse of unitName; nullopt for anything else.
std::optional<Units> parseUnits(const std::string& name);
/// The named unit whose scale is exactly SCALE; nullopt for any other
/// (a custom scale, such as a scene's 0.005).
std::optional<Units> unitsOfScale(double scale);

/// The unit that makes an object of this size (largest bounding-box side, in
/// file units) a graspable object of 5 mm .. 5 m: above 5 units across the
/// file is in millimetres (a 120-unit can is 120 mm, not 120 m), between 0.5
/// and 5 in centimetres, up to 0.5 in metres. Never inches: a size cannot
/// tell them from millimetres or centimetres.
Units guessUnits(double largestExtentFileUnits);

}  // namespace trigrasp::scene
