#include "noc/cli/help.hpp"

#include <algorithm>

namespace noc::cli {

namespace {

// Synopsis lines fit 99 columns with the help's "usage: " before them.
constexpr std::size_t kWidth = 92;

// The options as the synopsis and the table show them, help itself left out.
std::vector<const CLI::Option*> listed(const CLI::App& app) {
    std::vector<const CLI::Option*> out;
    for (const CLI::Option* o : app.get_options())
        if (o != app.get_help_ptr()) out.push_back(o);
    // Positionals first, as they are typed.
    std::stable_partition(out.begin(), out.end(),
                          [](const CLI::Option* o) { return o->get_positional(); });
    return out;
}

bool is_list(const CLI::Option* o) {
    return o->get_items_expected_max() > 1;
}

// "-o" for -o/--out (as typed most), else the long name.
std::string key(const CLI::Option* o) {
    if (!o->get_snames().empty()) return "-" + o->get_snames()[0];
    return "--" + o->get_lnames()[0];
}

// The value an option is shown with: its default, else its placeholder.
std::string shown_value(const CLI::Option* o) {
    std::string v = o->get_default_str().empty() ? o->get_type_name() : o->get_default_str();
    return is_list(o) ? v + "..." : v;
}

std::string item(const CLI::Option* o) {
    std::string text;
    if (o->get_positional())
        text = o->get_name() + (is_list(o) ? "..." : "");
    else if (o->get_items_expected_max() == 0)
        text = key(o);
    else
        text = key(o) + " " + shown_value(o);
    return o->get_required() ? text : "[" + text + "]";
}

// Words wrapped to kWidth, continuation lines starting with `indent`.
std::string wrap(const std::vector<std::string>& words, const std::string& first,
                 const std::string& indent) {
    std::string out, line = first;
    for (const std::string& w : words) {
        if (line.size() + 1 + w.size() > kWidth && line.size() > indent.size()) {
            out += line + "\n";
            line = indent + w;
        } else {
            line += (line.empty() ? "" : " ") + w;
        }
    }
    return out + line + "\n";
}

std::vector<std::string> split_words(const std::string& s) {
    std::vector<std::string> words;
    std::string w;
    for (char c : s) {
        if (c == ' ') {
            if (!w.empty()) words.push_back(w);
            w.clear();
        } else {
            w += c;
        }
    }
    if (!w.empty()) words.push_back(w);
    return words;
}

} // namespace

std::string synopsis(const CLI::App& app, const std::string& command) {
    std::vector<std::string> items;
    for (const CLI::Option* o : listed(app))
        items.push_back(item(o));
    return wrap(items, "noc " + command, "    ");
}

std::string command_help(const CLI::App& app, const Command& command) {
    std::string syn = synopsis(app, command.name), out;
    // "usage: " before the first line; the others indented as far.
    for (std::size_t at = 0; at < syn.size();) {
        std::size_t end = syn.find('\n', at);
        out += (at == 0 ? "usage: " : "       ") + syn.substr(at, end + 1 - at);
        at = end + 1;
    }
    out += "\n" + command.summary + "\n\n";
    std::vector<const CLI::Option*> options = listed(app);
    if (!options.empty()) out += "arguments and options:\n";
    for (const CLI::Option* o : options) {
        std::string name;
        if (o->get_positional()) {
            name = o->get_name() + (is_list(o) ? "..." : "");
        } else {
            for (const std::string& s : o->get_snames())
                name += "-" + s + ", ";
            for (const std::string& l : o->get_lnames())
                name += "--" + l + ", ";
            name.resize(name.size() - 2);
            if (o->get_items_expected_max() > 0)
                name += " " + o->get_type_name() + (is_list(o) ? "..." : "");
        }
        std::string text = o->get_description();
        if (o->get_required())
            text += " (required)";
        else if (!o->get_default_str().empty())
            text += " (default: " + o->get_default_str() + ")";
        std::string first = "  " + name;
        const std::string indent(30, ' ');
        if (first.size() + 2 > indent.size()) {
            out += first + "\n";
            first = indent.substr(0, indent.size() - 1);
        } else {
            first.resize(indent.size() - 1, ' ');
        }
        out += wrap(split_words(text), first, indent);
    }
    if (!command.notes.empty()) out += "\n" + command.notes;
    return out;
}

std::string main_help(const std::vector<Command>& commands) {
    std::string out = "usage: noc <command> [options]\n       noc --version\n\ncommands:\n";
    for (const Command& c : commands) {
        std::string name = "  " + c.name;
        name.resize(12, ' ');
        out += name + c.summary + "\n";
    }
    out += "\n`noc <command> --help` lists the command's options and their defaults.\n";
    return out;
}

} // namespace noc::cli
