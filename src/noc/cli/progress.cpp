#include "noc/cli/progress.hpp"

#include <cstdio>
#include <unistd.h>

namespace noc::cli {

std::string format_duration(double s) {
    char buf[32];
    int t = static_cast<int>(s + 0.5);
    if (t >= 3600)
        std::snprintf(buf, sizeof buf, "%dh%02dm", t / 3600, (t / 60) % 60);
    else if (t >= 60)
        std::snprintf(buf, sizeof buf, "%dm%02ds", t / 60, t % 60);
    else
        std::snprintf(buf, sizeof buf, "%ds", t);
    return buf;
}

ProgressReporter::ProgressReporter(std::string font)
    : font_(std::move(font)), tty_(isatty(STDERR_FILENO) != 0) {}

void ProgressReporter::operator()(const BakeProgress& b) {
    if (b.first != group_) {
        finish();
        group_ = b.first;
        last_decile_ = -1;
        label_ = "bake " + font_;
        if (b.last - b.first < b.glyphs)
            label_ += " [" + std::to_string(b.first + 1) + "-" + std::to_string(b.last) + "/" +
                      std::to_string(b.glyphs) + "]";
    }
    const TrainProgress& p = b.training;
    double frac = p.iterations ? double(p.iteration) / p.iterations : 1.0;
    if (tty_) {
        const int width = 30;
        int filled = static_cast<int>(frac * width);
        std::string bar(static_cast<std::size_t>(filled), '#');
        bar.resize(width, '.');
        std::fprintf(stderr, "\r%s [%s] %d/%d loss %.3e  %.2f glyphs/s  %.2f Msamples/s  ETA %s  ",
                     label_.c_str(), bar.c_str(), p.iteration, p.iterations, p.loss, p.glyphs_per_s,
                     p.samples_per_s / 1e6, format_duration(p.eta_s).c_str());
        std::fflush(stderr);
        drawn_ = true;
        return;
    }
    int decile = static_cast<int>(frac * 10);
    if (decile == last_decile_ && p.iteration != p.iterations) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s: iteration %d/%d, loss %.3e, %.2f glyphs/s, %.2f Msamples/s, ETA %s\n",
                 label_.c_str(), p.iteration, p.iterations, p.loss, p.glyphs_per_s,
                 p.samples_per_s / 1e6, format_duration(p.eta_s).c_str());
}

void ProgressReporter::finish() {
    if (tty_ && drawn_) std::fprintf(stderr, "\n");
    drawn_ = false;
}

} // namespace noc::cli
