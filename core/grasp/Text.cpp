#include "grasp/Text.h"

#include <cstdio>

namespace trigrasp {

Text::Text(TextSource source, std::vector<Text> args) : source_(source), args_(std::move(args)) {}

Text::Text(std::string verbatim) : verbatim_(std::move(verbatim)) {}

Text Text::number(double value, int decimals) {
    Text t;
    t.number_ = value;
    t.decimals_ = decimals < 0 ? 0 : decimals;
    return t;
}

namespace {

std::string fixedC(double value, int decimals) {
    char buf[64];
    const int n = std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
    if (n < 0) return {};
    if (static_cast<std::size_t>(n) < sizeof buf)
        return std::string(buf, static_cast<std::size_t>(n));
    std::string big(static_cast<std::size_t>(n) + 1, '\0');  // a number past 1e60
    std::snprintf(big.data(), big.size(), "%.*f", decimals, value);
    big.resize(static_cast<std::size_t>(n));
    return big;
}

}  // namespace

std::string Text::english() const {
    return render([](const char*, const char* source) { return std::string(source); });
}

std::string Text::render(const Translator& translate, const NumberFormat& formatNumber) const {
    if (decimals_ >= 0)
        return formatNumber ? formatNumber(number_, decimals_) : fixedC(number_, decimals_);
    if (verbatim()) return verbatim_;
    const std::string pattern = translate(source_.context, source_.text);
    // One pass, so that an argument's own "%2" is never taken for a placeholder.
    std::string out;
    out.reserve(pattern.size() + 16 * args_.size());
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        const char c = pattern[i];
        if (c == '%' && i + 1 < pattern.size() && pattern[i + 1] >= '1' && pattern[i + 1] <= '9') {
            const auto n = static_cast<std::size_t>(pattern[i + 1] - '1');
            if (n < args_.size()) {
                out += args_[n].render(translate, formatNumber);
                ++i;
                continue;
            }
        }
        out += c;
    }
    return out;
}

}  // namespace trigrasp
