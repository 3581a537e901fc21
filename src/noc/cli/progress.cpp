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

ProgressReporter::ProgressReporter(std::string font, double log_every_s)
    : font_(std::move(font)), log_every_s_(log_every_s), tty_(isatty(STDERR_FILENO) != 0) {}

void ProgressReporter::plan(const BakeProgress& b) {
    const std::uint32_t todo = b.glyphs - b.start;
    std::string groups = b.groups == 1 ? "1 group" : std::to_string(b.groups) + " groups";
    if (b.groups > 1) groups += " of " + std::to_string(b.group_size);
    std::string resumed;
    if (b.start > 0) resumed = " (" + std::to_string(b.start) + " done before)";
    std::fprintf(stderr,
                 "bake %s: %u glyphs%s in %s, %d steps each; an estimate after the first step\n",
                 font_.c_str(), todo, resumed.c_str(), groups.c_str(), b.training.iterations);
    std::fflush(stderr);
}

void ProgressReporter::operator()(const BakeProgress& b) {
    const TrainProgress& p = b.training;
    if (p.iteration == 0) return plan(b);
    if (b.first != group_) {
        finish();
        group_ = b.first;
        last_decile_ = -1;
        label_ = "bake " + font_;
        if (b.last - b.first < b.glyphs)
            label_ += " [" + std::to_string(b.first + 1) + "-" + std::to_string(b.last) + "/" +
                      std::to_string(b.glyphs) + "]";
    }
    if (estimates_ < 2 && b.estimate_s > 0) {
        // The first two estimates, on lines of their own: what the whole bake will take, from
        // the first step and then from the steps after it (the first pays for first launches).
        ++estimates_;
        finish();
        const std::string over = b.pace_steps == p.iteration
                                     ? "the first " + std::to_string(p.iteration)
                                     : std::to_string(b.pace_steps) + " more";
        std::fprintf(stderr, "bake %s: estimated %s in all (%s so far; the pace of %s step%s)\n",
                     font_.c_str(), format_duration(b.estimate_s).c_str(),
                     format_duration(b.elapsed_s).c_str(), over.c_str(),
                     b.pace_steps == 1 ? "" : "s");
        last_line_s_ = b.elapsed_s;
    }
    const double frac = p.iterations ? double(p.iteration) / p.iterations : 1.0;
    std::string left;
    if (b.groups > 1 && b.estimate_s > 0)
        left = ", bake " + std::to_string(static_cast<int>(b.fraction() * 100)) + "%, about " +
               format_duration(b.remaining_s()) + " left";
    if (tty_) {
        const int width = 30;
        int filled = static_cast<int>(frac * width);
        std::string bar(static_cast<std::size_t>(filled), '#');
        bar.resize(width, '.');
        std::fprintf(stderr,
                     "\r%s [%s] %d/%d loss %.3e  %.2f glyphs/s  %.2f Msamples/s  ETA %s%s  ",
                     label_.c_str(), bar.c_str(), p.iteration, p.iterations, p.loss, p.glyphs_per_s,
                     p.samples_per_s / 1e6, format_duration(p.eta_s).c_str(), left.c_str());
        std::fflush(stderr);
        drawn_ = true;
        return;
    }
    // A line at each tenth of the group, at its end, and whenever log_every_s have passed.
    const int decile = static_cast<int>(frac * 10);
    if (decile == last_decile_ && p.iteration != p.iterations &&
        b.elapsed_s - last_line_s_ < log_every_s_)
        return;
    last_decile_ = decile;
    last_line_s_ = b.elapsed_s;
    std::fprintf(stderr,
                 "%s: iteration %d/%d, loss %.3e, %.2f glyphs/s, %.2f Msamples/s, ETA %s%s\n",
                 label_.c_str(), p.iteration, p.iterations, p.loss, p.glyphs_per_s,
                 p.samples_per_s / 1e6, format_duration(p.eta_s).c_str(), left.c_str());
    std::fflush(stderr);
}

void ProgressReporter::finish() {
    if (tty_ && drawn_) std::fprintf(stderr, "\n");
    drawn_ = false;
}

} // namespace noc::cli
