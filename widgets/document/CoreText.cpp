#include "document/CoreText.h"

#include <QCoreApplication>

namespace trigrasp::widgets {

QString toQt(const Text& text) {
    return QString::fromStdString(text.render([](const char* context, const char* source) {
        return QCoreApplication::translate(context, source).toStdString();
    }));
}

QStringList toQt(const std::vector<Text>& texts) {
    QStringList out;
    out.reserve(static_cast<qsizetype>(texts.size()));
    for (const Text& t : texts) out << toQt(t);
    return out;
}

QString errorText(const std::exception& e) {
    if (const auto* carrier = dynamic_cast<const TextCarrier*>(&e)) return toQt(carrier->text());
    return QString::fromStdString(e.what());
}

}  // namespace trigrasp::widgets
