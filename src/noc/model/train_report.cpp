#include "noc/model/train_report.hpp"

#include "noc/runtime/errors.hpp"
#include "noc/runtime/kernel_contract.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace noc {

double gather_chunk_losses(const std::vector<float>& losses, const std::vector<std::uint32_t>& keys,
                           int iteration, std::vector<double>& last_loss) {
    const std::size_t G = keys.size();
    if (losses.size() != G * NOC_CHUNKS || last_loss.size() != G)
        throw Error(ErrorKind::InvalidArgument, "gather_chunk_losses: sizes do not match");
    double mean = 0;
    for (std::size_t g = 0; g < G; ++g) {
        double l = 0;
        for (int c = 0; c < NOC_CHUNKS; ++c)
            l += losses[g * NOC_CHUNKS + c];
        last_loss[g] = l;
        mean += l / double(G);
        if (!std::isfinite(l)) {
            char key[16];
            std::snprintf(key, sizeof key, "U+%04X", static_cast<unsigned>(keys[g]));
            throw Error(ErrorKind::InvalidArgument,
                        "training diverged at iteration " + std::to_string(iteration) +
                            ": the loss of glyph " + key + " is " + std::to_string(l) +
                            " (lower the learning rate)");
        }
    }
    return mean;
}

TrainProgress train_progress(int done, int iterations, double loss, double elapsed_s, int batch,
                             std::uint32_t glyphs) {
    TrainProgress p;
    p.iteration = done;
    p.iterations = iterations;
    p.loss = loss;
    p.elapsed_s = elapsed_s;
    const double per_step = elapsed_s / done;
    p.samples_per_s = double(batch) * glyphs / per_step;
    p.glyphs_per_s = glyphs / (per_step * iterations);
    p.eta_s = per_step * (iterations - done);
    return p;
}

} // namespace noc
