#include "document/NumberText.h"

#include <QLocale>

namespace trigrasp::widgets {

std::pair<QString, QString> distinctNumbers(double a, double b, int decimals) {
    const QLocale loc;
    for (int d = decimals;; ++d) {
        QString ta = loc.toString(a, 'f', d), tb = loc.toString(b, 'f', d);
        if (ta != tb || a == b || d >= 9) return {std::move(ta), std::move(tb)};
    }
}

}  // namespace trigrasp::widgets
