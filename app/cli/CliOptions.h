// Option reading shared by the subcommands that take "--name VALUE" pairs,
// flags and positional arguments: each option at most once, numbers finite
// and in range, every refusal a BadOption naming the option, what was
// expected and what came.
#pragma once

#include <QStringList>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>

namespace trigrasp::cli {

struct BadOption {
    std::string why;
};

class OptionReader {
public:
    /// VALUED take a value, FLAGS none; anything else starting with "--" is
    /// refused; the rest are positional.
    OptionReader(const QStringList& args, std::set<QString> valued, std::set<QString> flags);

    bool has(const QString& name) const { return values_.count(name) || flags_.count(name); }
    std::optional<QString> text(const QString& name) const;
    /// A finite number in [LO, HI] (LO excluded when LOOPEN), or FALLBACK when absent.
    double number(const QString& name, double fallback, double lo, double hi,
                  bool loOpen = false) const;
    /// An integer in [LO, HI], or FALLBACK when absent.
    long long integer(const QString& name, long long fallback, long long lo, long long hi) const;
    /// A seed: an integer from 0 to 2^64 - 1.
    std::uint64_t seed(const QString& name, std::uint64_t fallback) const;
    const QStringList& positional() const { return positional_; }

private:
    std::map<QString, QString> values_;
    std::set<QString> flags_;
    QStringList positional_;
};

}  // namespace trigrasp::cli
