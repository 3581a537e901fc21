#include "noc/style/style_json.hpp"

#include "noc/runtime/errors.hpp"
#include "noc/runtime/text_checks.hpp"

#include <set>
#include <utility>
#include <vector>

namespace noc {

namespace {

using json = nlohmann::json;

// Parses JSON, refusing nesting past kMaxJsonDepth and duplicate keys (the last would silently
// win otherwise) as the parser meets them.
class JsonParser {
  public:
    explicit JsonParser(std::string name) : name_(std::move(name)) {}

    json parse(const std::string& text) {
        json::parser_callback_t check = [this](int depth, json::parse_event_t event, json& parsed) {
            return on_event(depth, event, parsed);
        };
        try {
            return json::parse(text, check, /*allow_exceptions=*/true);
        } catch (const json::parse_error& e) {
            throw Error(ErrorKind::InvalidArgument, name_ + ": invalid JSON (byte " +
                                                        std::to_string(e.byte) +
                                                        "): " + without_id(e.what()));
        } catch (const json::exception& e) { // a number too large for a double
            throw Error(ErrorKind::InvalidArgument,
                        name_ + ": invalid JSON: " + without_id(e.what()));
        }
    }

  private:
    // nlohmann's messages start with "[json.exception.parse_error.101] ".
    static std::string without_id(const std::string& what) {
        const std::size_t end = what.find("] ");
        return what.rfind("[json.exception.", 0) == 0 && end != std::string::npos
                   ? what.substr(end + 2)
                   : what;
    }

    bool on_event(int depth, json::parse_event_t event, const json& parsed) {
        using E = json::parse_event_t;
        switch (event) {
        case E::object_start:
        case E::array_start:
            if (depth >= kMaxJsonDepth)
                throw Error(ErrorKind::InvalidArgument, name_ + ": JSON nested deeper than " +
                                                            std::to_string(kMaxJsonDepth) +
                                                            " levels");
            keys_.emplace_back();
            objects_.push_back(event == E::object_start);
            break;
        case E::object_end:
        case E::array_end:
            keys_.pop_back();
            objects_.pop_back();
            break;
        case E::key:
            if (!objects_.empty() && objects_.back() &&
                !keys_.back().insert(parsed.get_ref<const std::string&>()).second)
                throw Error(ErrorKind::InvalidArgument,
                            name_ + ": duplicate key " + "'" +
                                printable(parsed.get_ref<const std::string&>()) + "'");
            break;
        case E::value:
            break;
        }
        return true;
    }

    std::string name_;
    std::vector<std::set<std::string>> keys_; // of each open container (empty for arrays)
    std::vector<bool> objects_;
};

} // namespace

json parse_bounded_json(const std::string& text, const std::string& name) {
    return JsonParser(name).parse(text);
}

} // namespace noc
