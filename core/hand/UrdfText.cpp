// urdfdom parses; TinyXML (the XML reader urdfdom itself uses) gives the
// reason for malformed XML with its line, and the joints' file order.
#include "hand/UrdfText.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <mutex>
#include <sstream>

#include "hand/HandTypes.h"

namespace trigrasp::hand {

namespace {

[[noreturn]] void refuse(const std::string& source, const std::string& reason) {
    throw HandError(Text(TG_TEXT("trigrasp::hand", "%1: the URDF does not parse: %2"),
                         {source, oneLine(reason)}));
}

/// Collects urdfdom's error messages instead of printing them.
class CapturingHandler : public console_bridge::OutputHandler {
public:
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first.empty()) first = text;
    }
    std::string first;
};

std::vector<std::string> jointOrder(const TiXmlDocument& doc) {
    std::vector<std::string> names;
    const TiXmlElement* robot = doc.FirstChildElement("robot");
    if (!robot) return names;
    for (const TiXmlElement* j = robot->FirstChildElement("joint"); j;
         j = j->NextSiblingElement("joint"))
        if (const char* name = j->Attribute("name")) names.emplace_back(name);
    return names;
}

}  // namespace

ParsedUrdf parseUrdf(const std::string& xml, const std::string& sourceName) {
    TiXmlDocument doc;
    doc.Parse(xml.c_str());
    if (doc.Error()) {
        std::ostringstream reason;
        if (doc.ErrorRow() > 0) reason << "line " << doc.ErrorRow() << ": ";
        reason << (doc.ErrorDesc() ? doc.ErrorDesc() : "malformed XML");
        refuse(sourceName, reason.str());
    }
    if (!doc.FirstChildElement("robot"))
        refuse(sourceName, "expected a <robot> element at the top");
    ParsedUrdf parsed;
    parsed.jointOrder = jointOrder(doc);
    // console_bridge's handler is global: one parse at a time swaps it.
    static std::mutex mutex;
    const std::lock_guard<std::mutex> lock(mutex);
    CapturingHandler handler;
    console_bridge::useOutputHandler(&handler);
    try {
        parsed.model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
        if (handler.first.empty()) handler.first = e.what();
    }
    console_bridge::restorePreviousOutputHandler();
    if (!parsed.model)
        refuse(sourceName,
               handler.first.empty() ? std::string("urdfdom refused it") : handler.first);
    return parsed;
}

std::string readTextFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw HandError(Text(TG_TEXT("trigrasp::hand", "%1: cannot open the file"), {path}));
    std::ostringstream s;
    s << in.rdbuf();
    if (in.bad())
        throw HandError(Text(TG_TEXT("trigrasp::hand", "%1: cannot read the file"), {path}));
    return s.str();
}

std::string oneLine(const std::string& text) {
    static const char* const kHex = "0123456789abcdef";
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '\n') {
            out += "\\n";
        } else if (u < 0x20 || u == 0x7f) {
            out += "\\x";
            out += kHex[u >> 4];
            out += kHex[u & 0xf];
        } else {
            out += c;
        }
    }
    return out;
}

}  // namespace trigrasp::hand
