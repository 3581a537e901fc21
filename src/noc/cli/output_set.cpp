#include "noc/cli/output_set.hpp"

#include "noc/runtime/errors.hpp"
#include "noc/runtime/text_checks.hpp"

#include <filesystem>

namespace noc::cli {

namespace fs = std::filesystem;

namespace {

std::string resolved(const std::string& p) {
    std::error_code ec;
    fs::path abs = fs::absolute(fs::u8path(p), ec);
    if (ec) return fs::u8path(p).lexically_normal().string();
    fs::path canon = fs::weakly_canonical(abs, ec);
    return (ec ? abs : canon).lexically_normal().string();
}

} // namespace

bool same_file(const std::string& a, const std::string& b) {
    std::error_code ec;
    if (fs::exists(a, ec) && fs::exists(b, ec)) {
        const bool same = fs::equivalent(a, b, ec);
        if (!ec) return same;
    }
    return resolved(a) == resolved(b);
}

void check_output_set(const std::vector<NamedFile>& outputs, const std::vector<NamedFile>& inputs) {
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        const NamedFile& o = outputs[i];
        if (o.path.empty()) continue;
        for (const NamedFile& in : inputs)
            if (!in.path.empty() && same_file(o.path, in.path))
                throw Error(ErrorKind::Io, o.option + " " + printable(o.path) +
                                               " is also an input of this command (" + in.option +
                                               " " + printable(in.path) +
                                               "): write the output elsewhere");
        for (std::size_t j = 0; j < i; ++j)
            if (!outputs[j].path.empty() && same_file(o.path, outputs[j].path))
                throw Error(ErrorKind::Io, outputs[j].option + " and " + o.option +
                                               " name the same file (" + printable(o.path) +
                                               "): give each output its own path");
    }
}

} // namespace noc::cli
