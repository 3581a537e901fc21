// The baselines in the evaluation (eval_methods.hpp, render_baseline in evaluation.hpp).
#include "noc/baseline/gaussian_trainer.hpp"
#include "noc/baseline/nerf_render.hpp"
#include "noc/baseline/nerf_trainer.hpp"
#include "noc/eval/evaluation.hpp"
#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <chrono>

namespace noc {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

} // namespace

const char* eval_method_name(EvalMethod m) {
    switch (m) {
    case EvalMethod::Noc:
        return "noc";
    case EvalMethod::Nerf:
        return "nerf";
    case EvalMethod::Gauss:
        return "gauss";
    }
    return "?";
}

const char* eval_method_title(EvalMethod m) {
    switch (m) {
    case EvalMethod::Noc:
        return "NOC";
    case EvalMethod::Nerf:
        return "NeRF-MLP";
    case EvalMethod::Gauss:
        return "2D GS";
    }
    return "?";
}

std::vector<EvalMethod> parse_eval_methods(const std::string& list) {
    if (list.size() > 256) throw Error(ErrorKind::InvalidArgument, "--method: list too long");
    std::vector<EvalMethod> out;
    std::size_t at = 0;
    while (at <= list.size()) {
        std::size_t end = std::min(list.find(',', at), list.size());
        std::string name = list.substr(at, end - at);
        bool found = false;
        for (EvalMethod m : {EvalMethod::Noc, EvalMethod::Nerf, EvalMethod::Gauss})
            if (name == eval_method_name(m)) {
                if (std::find(out.begin(), out.end(), m) != out.end())
                    throw Error(ErrorKind::InvalidArgument,
                                "--method: '" + name + "' is named twice");
                out.push_back(m);
                found = true;
            }
        if (!found)
            throw Error(ErrorKind::InvalidArgument,
                        "--method: unknown method '" + name + "' (known: noc, nerf, gauss)");
        at = end + 1;
    }
    return out;
}

MethodResult render_baseline(Runtime& rt, const std::vector<EvalFont>& fonts,
                             const std::vector<EvalGlyph>& glyphs, EvalMethod method,
                             const BaselineOptions& options, const EvalSettings& settings) {
    if (method == EvalMethod::Noc)
        throw Error(ErrorKind::InvalidArgument, "render_baseline: the NOC is not a baseline");
    MethodResult r;
    r.method = method;
    const int R = settings.render_size;
    r.candidate.resize(glyphs.size());
    if (method == EvalMethod::Nerf) {
        r.model = options.nerf.describe();
        r.params_per_glyph = options.nerf.total_params();
    } else {
        r.model = options.gauss.describe();
        r.params_per_glyph = options.gauss.total_params();
    }
    // One training run per font over the glyphs evaluated from it.
    for (std::size_t f = 0; f < fonts.size(); ++f) {
        std::vector<std::size_t> which;
        std::vector<const PreparedShape*> shapes;
        std::vector<std::uint32_t> keys;
        for (std::size_t i = 0; i < glyphs.size(); ++i)
            if (glyphs[i].font == f) {
                const PreparedGlyph& g = fonts[f].glyphs[glyphs[i].glyph];
                which.push_back(i);
                shapes.push_back(&g.shape);
                keys.push_back(static_cast<std::uint32_t>(g.outline.codepoint));
            }
        if (which.empty()) continue;
        const int S = fonts[f].glyphs[glyphs[which[0]].glyph].fit.size;
        std::vector<std::vector<float>> images;
        if (method == EvalMethod::Nerf) {
            NerfModels m =
                NerfTrainer(rt, options.nerf, options.nerf_training).train(shapes, keys, S);
            r.train_seconds += m.seconds;
            RenderSettings rs;
            rs.pixels_per_texel = float(R) / float(S); // as the NOC's renders
            const auto t0 = Clock::now();
            images = render_nerf(rt, m, R, R, rs);
            r.render_seconds += seconds_since(t0);
        } else {
            // In runs of what one training run holds (2^24 training pixels); a glyph's splats
            // do not depend on the glyphs beside it.
            const std::size_t side = static_cast<std::size_t>(options.gauss_training.train_size);
            const std::size_t per_run =
                std::max<std::size_t>(1, (std::size_t(1) << 24) / (side * side));
            GaussianTrainer trainer(rt, options.gauss, options.gauss_training);
            for (std::size_t b = 0; b < shapes.size(); b += per_run) {
                const auto from = std::ptrdiff_t(b),
                           to = std::ptrdiff_t(std::min(shapes.size(), b + per_run));
                GaussianModels m = trainer.train(
                    std::vector<const PreparedShape*>(shapes.begin() + from, shapes.begin() + to),
                    std::vector<std::uint32_t>(keys.begin() + from, keys.begin() + to), S);
                r.train_seconds += m.seconds;
                const auto t0 = Clock::now();
                for (std::vector<float>& img : render_gaussians(rt, m, R, R))
                    images.push_back(std::move(img));
                r.render_seconds += seconds_since(t0);
            }
        }
        for (std::size_t k = 0; k < which.size(); ++k)
            r.candidate[which[k]] = std::move(images[k]);
    }
    return r;
}

} // namespace noc
