// trigrasp::Text, the core's messages: English as written, each template
// translated by the translator given, arguments filled in one pass.
#include "grasp/GraspModel.h"
#include "grasp/Text.h"

#include <QTest>
#include <algorithm>
#include <cctype>

using trigrasp::Text;

namespace {

/// A stand-in translation: the template in upper case, marked with its context.
std::string shout(const char* context, const char* source) {
    std::string s(source);
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::toupper(c)); });
    return std::string(context) + ":" + s;
}

}  // namespace

class TestText : public QObject {
    Q_OBJECT
private slots:
    void englishFillsTheTemplates() {
        const Text inner(TG_TEXT("ctx", "%1 numbers"), {std::string("2")});
        const Text t(TG_TEXT("ctx", "%1: expected %2, got %3"), {std::string("contacts[0]"), std::string("3"), inner});
        QCOMPARE(t.english(), std::string("contacts[0]: expected 3, got 2 numbers"));
        QVERIFY(!t.verbatim());
        QVERIFY(Text(std::string("as is")).verbatim());
        QVERIFY(Text().empty());
    }

    void everyTemplateIsTranslatedAndVerbatimIsNot() {
        const Text inner(TG_TEXT("inner", "an %1"), {std::string("object")});
        const Text t(TG_TEXT("outer", "%1: got %2"), {std::string("format"), inner});
        QCOMPARE(t.render(shout), std::string("outer:format: GOT inner:AN object"));
    }

    void placesMayMoveAndArgumentsAreNotRescanned() {
        // A translation may put the arguments in another order; an argument
        // that itself reads "%2" is left as it is.
        const Text t(TG_TEXT("ctx", "%1 then %2"), {std::string("%2"), std::string("b")});
        QCOMPARE(t.english(), std::string("%2 then b"));
        const auto reversed = [](const char*, const char*) { return std::string("%2 before %1"); };
        QCOMPARE(t.render(reversed), std::string("b before %2"));
        // A placeholder with no argument, and a percent sign, stay.
        QCOMPARE(Text(TG_TEXT("ctx", "%1% of %3"), {std::string("5")}).english(), std::string("5% of %3"));
    }

    void errorsCarryTheirText() {
        try {
            trigrasp::grasp::checkNonCollinear({trigrasp::grasp::Vec3(0, 0, 0), trigrasp::grasp::Vec3(1, 0, 0),
                                                trigrasp::grasp::Vec3(2, 0, 0)},
                                               "contacts");
            QFAIL("collinear points accepted");
        } catch (const std::exception& e) {
            const auto* carrier = dynamic_cast<const trigrasp::TextCarrier*>(&e);
            QVERIFY(carrier);
            QCOMPARE(std::string(e.what()), carrier->text().english());
            QVERIFY(!carrier->text().verbatim());  // a template, so the window can translate it
            const std::string shouted = carrier->text().render(shout);
            QVERIFY2(shouted.rfind("trigrasp::grasp:contacts: EXPECTED THREE NON-COLLINEAR", 0) == 0, shouted.c_str());
        }
    }
};

QTEST_APPLESS_MAIN(TestText)
#include "tst_grasp_text.moc"
