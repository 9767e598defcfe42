#include "CliOptions.h"

#include <cmath>

namespace trigrasp::cli {

OptionReader::OptionReader(const QStringList& args, std::set<QString> valued,
                           std::set<QString> flags) {
    for (qsizetype i = 0; i < args.size(); ++i) {
        const QString& a = args[i];
        if (has(a)) throw BadOption{a.toStdString() + ": given twice; expected it once"};
        if (valued.count(a)) {
            if (i + 1 >= args.size())
                throw BadOption{a.toStdString() + ": expected a value after it, got none"};
            values_[a] = args[++i];
        } else if (flags.count(a))
            flags_.insert(a);
        else if (a.startsWith("--"))
            throw BadOption{"unknown option '" + a.toStdString() + "'"};
        else
            positional_.append(a);
    }
}

std::optional<QString> OptionReader::text(const QString& name) const {
    const auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    return it->second;
}

double OptionReader::number(const QString& name, double fallback, double lo, double hi,
                            bool loOpen) const {
    const auto t = text(name);
    if (!t) return fallback;
    bool ok = false;
    const double v = t->toDouble(&ok);
    if (!ok || !std::isfinite(v) || v < lo || v > hi || (loOpen && v == lo))
        throw BadOption{name.toStdString() + ": expected a number " +
                        (loOpen ? "above " : "from ") + QString::number(lo).toStdString() +
                        (loOpen ? " up to " : " to ") + QString::number(hi).toStdString() +
                        ", got '" + t->toStdString() + "'"};
    return v;
}

long long OptionReader::integer(const QString& name, long long fallback, long long lo,
                                long long hi) const {
    const auto t = text(name);
    if (!t) return fallback;
    bool ok = false;
    const long long v = t->toLongLong(&ok);
    if (!ok || v < lo || v > hi)
        throw BadOption{name.toStdString() + ": expected an integer from " + std::to_string(lo) +
                        " to " + std::to_string(hi) + ", got '" + t->toStdString() + "'"};
    return v;
}

std::uint64_t OptionReader::seed(const QString& name, std::uint64_t fallback) const {
    const auto t = text(name);
    if (!t) return fallback;
    bool ok = false;
    const qulonglong v = t->toULongLong(&ok);
    if (!ok || t->startsWith('-') || t->startsWith('+'))
        throw BadOption{name.toStdString() +
                        ": expected an integer from 0 to 18446744073709551615, got '" +
                        t->toStdString() + "'"};
    return v;
}

}  // namespace trigrasp::cli
