#pragma once
// The options `noc edit` and `noc refine` share: --iterations, --image-weight, --rec-weight,
// --anchor-weight, --lr, --grid (the names a command accepts are listed in with_value).
#include "noc/cli/args.hpp"
#include "noc/feedback/glyph_edit.hpp"

namespace noc::cli {

inline const std::set<std::string>& edit_option_names() {
    static const std::set<std::string> names = {"--iterations",    "--image-weight", "--rec-weight",
                                                "--anchor-weight", "--lr",           "--grid"};
    return names;
}

EditSettings edit_options(const Args& args);

} // namespace noc::cli
