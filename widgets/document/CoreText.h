// The core's messages (grasp::InputError, scene::SceneError, warnings) in the
// user's language: each template through QCoreApplication::translate with
// the context it was marked with (TG_TEXT), its arguments filled after.
// Rendered when shown, so a language switch applies to what is shown next.
#pragma once

#include "grasp/Text.h"

#include <QString>
#include <QStringList>
#include <exception>
#include <vector>

namespace trigrasp::widgets {

QString toQt(const Text& text);
QStringList toQt(const std::vector<Text>& texts);
/// The translated text() of the core's exceptions, what() of any other.
QString errorText(const std::exception& e);

}  // namespace trigrasp::widgets
