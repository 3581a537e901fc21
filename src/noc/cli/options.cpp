#include "noc/cli/options.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace noc::cli {

namespace {

// Numbers in messages as typed in the usage: 1e-12, 0.5, 1000000.
std::string number_text(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

// A validator with no description: CLI11 would append it to the placeholder in the usage.
CLI::Validator check(std::function<std::string(std::string&)> f) {
    return CLI::Validator(std::move(f), "");
}

CLI::Validator integer_in(long lo, long hi) {
    return check([lo, hi](std::string& v) -> std::string {
        char* end = nullptr;
        errno = 0;
        long x = std::strtol(v.c_str(), &end, 10);
        if (v.empty() || *end != '\0' || errno == ERANGE)
            return "expects an integer, got '" + v + "'";
        if (x < lo || x > hi)
            return "must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + v;
        return {};
    });
}

CLI::Validator number_in(double lo, double hi) {
    return check([lo, hi](std::string& v) -> std::string {
        char* end = nullptr;
        double x = std::strtod(v.c_str(), &end);
        if (v.empty() || *end != '\0' || !std::isfinite(x))
            return "expects a number, got '" + v + "'";
        if (x < lo || x > hi)
            return "must be in " + number_text(lo) + ".." + number_text(hi) + ", got " + v;
        return {};
    });
}

} // namespace

void fail(const std::string& message) {
    throw Error(ErrorKind::InvalidArgument, message);
}

CLI::Option* add_int(CLI::App& app, const std::string& name, int& target, long lo, long hi,
                     const std::string& description, const std::string& placeholder) {
    return app.add_option(name, target, description)
        ->check(integer_in(lo, hi))
        ->type_name(placeholder)
        ->capture_default_str();
}

CLI::Option* add_long(CLI::App& app, const std::string& name, long& target, long lo, long hi,
                      const std::string& description, const std::string& placeholder) {
    return app.add_option(name, target, description)
        ->check(integer_in(lo, hi))
        ->type_name(placeholder)
        ->capture_default_str();
}

CLI::Option* add_number(CLI::App& app, const std::string& name, double& target, double lo,
                        double hi, const std::string& description, const std::string& placeholder) {
    CLI::Option* o =
        app.add_option(name, target, description)->check(number_in(lo, hi))->type_name(placeholder);
    o->default_str(number_text(target)); // 0.01, not CLI11's 0.010000
    return o;
}

CLI::Option* add_text(CLI::App& app, const std::string& name, std::string& target,
                      const std::string& description, const std::string& placeholder) {
    CLI::Option* o = app.add_option(name, target, description)->type_name(placeholder);
    if (!target.empty()) o->default_str(target);
    return o;
}

CLI::Option* add_choice(CLI::App& app, const std::string& name, std::string& target,
                        const std::vector<std::string>& choices, const std::string& description) {
    std::string list;
    for (std::size_t i = 0; i < choices.size(); ++i)
        list += (i ? i + 1 == choices.size() ? " or " : ", " : "") + choices[i];
    std::string bar;
    for (const std::string& c : choices)
        bar += (bar.empty() ? "" : "|") + c;
    CLI::Option* o = add_text(app, name, target, description, bar);
    o->check(check([choices, list](std::string& v) -> std::string {
        if (std::find(choices.begin(), choices.end(), v) != choices.end()) return {};
        return "takes " + list + ", not '" + v + "'";
    }));
    return o;
}

CLI::Option* add_out(CLI::App& app, std::string& target, const std::string& placeholder,
                     const std::string& description) {
    return app.add_option("-o,--out", target, description)->type_name(placeholder)->required();
}

CLI::Option* add_device(CLI::App& app, std::string& target) {
    return app
        .add_option("--device", target,
                    "the OpenCL device: an index or a name substring (default: $NOC_DEVICE, else "
                    "the first GPU, else the first CPU device)")
        ->type_name("D");
}

CLI::Option* add_face(CLI::App& app, int& target) {
    return add_int(app, "--face", target, 0, 65535, "the face of a font collection (.ttc)");
}

CLI::Option* add_backend(CLI::App& app, std::string& target) {
    CLI::Option* o =
        add_choice(app, "--backend", target, {"auto", "image", "buffer"},
                   "the texture pool's storage: OpenCL images or buffers (auto: the device's)");
    o->default_str(""); // "auto" reads as a default already
    return o;
}

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = up;
        }
    }
    return row[b.size()];
}

} // namespace

std::string closest_name(const std::string& typed, const std::vector<std::string>& names) {
    // A third of the name may be wrong (at least 2 edits): "--iteratons", "rendr", "--lr-rate"
    // are typos; "--x" is not a typo of "--size".
    std::string best;
    std::size_t best_d = std::max<std::size_t>(2, typed.size() / 3) + 1;
    for (const std::string& n : names) {
        std::size_t d = edit_distance(typed, n);
        if (d < best_d) best_d = d, best = n;
    }
    return best;
}

} // namespace noc::cli
