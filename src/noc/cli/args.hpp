#pragma once
// A small command-line parser: positional arguments plus --name value / --name=value options
// and boolean --flags, with errors that name the offending option.
#include "noc/runtime/errors.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace noc::cli {

class Args {
  public:
    // `with_value`: options that take a value; `flags`: options that do not; `lists`: options
    // of `with_value` that also take the arguments after their value up to the next option,
    // so shell globs work (`--packs out/*.nocpack`).
    Args(int argc, char** argv, int first, const std::set<std::string>& with_value,
         const std::set<std::string>& flags, const std::set<std::string>& lists = {}) {
        auto is_option = [](const std::string& a) {
            return a.size() > 1 && a[0] == '-' && !std::isdigit((unsigned char)a[1]);
        };
        for (int i = first; i < argc; ++i) {
            std::string a = argv[i];
            if (is_option(a)) {
                std::string name = a, value;
                bool has_value = false;
                auto eq = a.find('=');
                if (eq != std::string::npos) {
                    name = a.substr(0, eq);
                    value = a.substr(eq + 1);
                    has_value = true;
                }
                if (flags.count(name)) {
                    if (has_value) fail("option " + name + " takes no value");
                    flags_.insert(name);
                } else if (with_value.count(name)) {
                    if (!has_value) {
                        if (i + 1 >= argc) fail("option " + name + " needs a value");
                        value = argv[++i];
                    }
                    values_[name].push_back(value);
                    if (lists.count(name))
                        while (i + 1 < argc && !is_option(argv[i + 1]))
                            values_[name].push_back(argv[++i]);
                } else {
                    fail("unknown option " + name);
                }
            } else {
                positional_.push_back(a);
            }
        }
    }
    const std::vector<std::string>& positional() const { return positional_; }
    bool flag(const std::string& name) const { return flags_.count(name) != 0; }
    bool has(const std::string& name) const { return values_.count(name) != 0; }
    std::string get(const std::string& name, const std::string& fallback = {}) const {
        auto it = values_.find(name);
        return it == values_.end() ? fallback : it->second.back();
    }
    std::vector<std::string> all(const std::string& name) const {
        auto it = values_.find(name);
        return it == values_.end() ? std::vector<std::string>{} : it->second;
    }
    long get_int(const std::string& name, long fallback, long lo, long hi) const {
        if (!has(name)) return fallback;
        std::string v = get(name);
        char* end = nullptr;
        long x = std::strtol(v.c_str(), &end, 10);
        if (v.empty() || *end != '\0')
            fail("option " + name + " expects an integer, got '" + v + "'");
        if (x < lo || x > hi)
            fail("option " + name + " must be in " + std::to_string(lo) + ".." +
                 std::to_string(hi));
        return x;
    }
    // A finite number in [lo, hi], taken whole ("0.02x" is refused).
    double get_double(const std::string& name, double fallback, double lo, double hi) const {
        if (!has(name)) return fallback;
        std::string v = get(name);
        char* end = nullptr;
        double x = std::strtod(v.c_str(), &end);
        if (v.empty() || *end != '\0' || !std::isfinite(x))
            fail("option " + name + " expects a number, got '" + v + "'");
        if (x < lo || x > hi)
            fail("option " + name + " must be in " + std::to_string(lo) + ".." +
                 std::to_string(hi));
        return x;
    }
    [[noreturn]] static void fail(const std::string& msg) {
        throw Error(ErrorKind::InvalidArgument, msg);
    }

  private:
    std::vector<std::string> positional_;
    std::set<std::string> flags_;
    std::map<std::string, std::vector<std::string>> values_;
};

} // namespace noc::cli
