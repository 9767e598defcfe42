// The environment of a trigrasp process a test starts: this test's own
// (fonts, display), with HOME and the XDG directories inside HOME_DIR and the
// C.UTF-8 locale, so that no user setting, recovery file or language leaks in.
#pragma once

#include <QProcessEnvironment>
#include <QString>

namespace trigrasp::test {

inline QProcessEnvironment childEnvironment(const QString& homeDir) {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("HOME", homeDir);
    env.insert("XDG_CONFIG_HOME", homeDir + "/config");
    env.insert("XDG_DATA_HOME", homeDir + "/data");
    env.insert("XDG_CACHE_HOME", homeDir + "/cache");
    env.insert("LANG", "C.UTF-8");
    env.insert("LC_ALL", "C.UTF-8");
    return env;
}

}  // namespace trigrasp::test
