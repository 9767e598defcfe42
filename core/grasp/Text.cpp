#include "grasp/Text.h"

namespace trigrasp {

Text::Text(TextSource source, std::vector<Text> args) : source_(source), args_(std::move(args)) {}

Text::Text(std::string verbatim) : verbatim_(std::move(verbatim)) {}

std::string Text::english() const {
    return render([](const char*, const char* source) { return std::string(source); });
}

std::string Text::render(const Translator& translate) const {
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
                out += args_[n].render(translate);
                ++i;
                continue;
            }
        }
        out += c;
    }
    return out;
}

}  // namespace trigrasp
