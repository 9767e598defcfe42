// The data rows of a test run once in every language the application ships:
// English and its four translations, in a column "language".
#pragma once

#include <QString>
#include <QtTest>

namespace trigrasp::test {

inline void languageRows() {
    QTest::addColumn<QString>("language");
    for (const char* l : {"en", "de", "es", "fr", "zh_CN"})
        QTest::newRow(l) << QString::fromLatin1(l);
}

}  // namespace trigrasp::test
