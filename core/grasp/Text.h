// Messages for people, made in core and shown by the command-line tools (in
// English) and by the window (in the user's language).
//
// A Text is a template, the English source with %1 to %9, and its arguments.
// An argument is verbatim (a number as formatNumber writes it, a field name,
// a path, a message from a library), a number with a fixed count of decimals
// (Text::number: "2.25" in English, "2,25" in a German window) or a Text
// itself. english() fills the templates as written; render() asks a
// translator for each template first, and a number formatter for numbers.
// The window translates with QCoreApplication::translate(context, source);
// lupdate finds the templates because TG_TEXT is its alias of
// QT_TRANSLATE_NOOP (translations/CMakeLists.txt). No Qt here.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace trigrasp {

/// A template and the translation context it is filed under.
struct TextSource {
    const char* context = nullptr;
    const char* text = nullptr;
};

/// Marks a template for translation; the context names the module
/// ("trigrasp::grasp", "trigrasp::scene").
#define TG_TEXT(context, text) (::trigrasp::TextSource{context, text})

class Text {
public:
    /// Translates one template: (context, English source) -> text in UTF-8.
    using Translator = std::function<std::string(const char* context, const char* source)>;
    /// Writes a number in fixed notation with the given decimals, in UTF-8.
    using NumberFormat = std::function<std::string(double value, int decimals)>;

    Text() = default;
    /// A template and its arguments, %1 the first.
    Text(TextSource source, std::vector<Text> args = {});
    /// Verbatim: shown as it is in every language.
    Text(std::string verbatim);  // NOLINT(google-explicit-constructor): arguments read as {name,
                                 // formatNumber(x)}

    /// A number in fixed notation with DECIMALS decimals, in the reader's
    /// notation when rendered with a number format ("." in english()).
    static Text number(double value, int decimals);

    std::string english() const;
    /// Without a number format, numbers are written as english() writes them.
    std::string render(const Translator& translate, const NumberFormat& formatNumber = {}) const;
    bool empty() const { return source_.text == nullptr && verbatim_.empty() && decimals_ < 0; }
    bool verbatim() const { return source_.text == nullptr; }

private:
    TextSource source_;
    std::string verbatim_;
    std::vector<Text> args_;
    double number_ = 0.0;
    int decimals_ = -1;  ///< >= 0: a number
};

/// Base of the core's exceptions whose message is a Text; what() is its
/// English form.
class TextCarrier {
public:
    virtual ~TextCarrier() = default;
    const Text& text() const { return text_; }

protected:
    explicit TextCarrier(Text text) : text_(std::move(text)) {}

private:
    Text text_;
};

/// A failure whose message is a Text, for the places that need no type of
/// their own.
class TextError : public std::runtime_error, public TextCarrier {
public:
    explicit TextError(Text text)
        : std::runtime_error(text.english()), TextCarrier(std::move(text)) {}
};

}  // namespace trigrasp
