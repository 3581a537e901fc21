// make_edit_target FONT CHAR KIND OUT.png: an edit target in the frame `noc eval` renders a glyph
// in (512×512, the glyph fitted to 64 texels with a margin of 4, k = 8 pixels per texel), 16-bit
// grayscale, 1 = ink. KIND:
//   plain       the glyph itself (its exact signed distance alpha-tested);
//   bold:T      emboldened by T texels (the exact signed distance, positive inside, plus T);
//   disc:X,Y,R  the glyph and a filled disc of radius R pixels centred at pixel (X, Y);
//   disc:auto,R the same beside the glyph: centred at the point nearest the frame's centre that
//               lies more than R + 10 pixels outside the glyph and R + 4 inside the frame.
// It also prints the PSNR of the plain glyph against the target (what "before" starts from).
#include "noc/eval/metrics.hpp"
#include "noc/font/prepared_glyph.hpp"
#include "noc/image/image_io.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/sdf/sdf_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    using namespace noc;
    if (argc != 5) {
        std::cerr << "usage: make_edit_target FONT CHAR plain|bold:T|disc:X,Y,R OUT.png\n";
        return 2;
    }
    try {
        const int S = 64, R = 512;
        const double k = double(R) / S, r = kDefaultSpread;
        FontFace font(argv[1]);
        std::u32string chars;
        for (const char* p = argv[2]; *p; ++p)
            chars += static_cast<unsigned char>(*p);
        if (chars.size() != 1) throw Error(ErrorKind::InvalidArgument, "CHAR: one ASCII character");
        PreparedGlyph g = prepare_glyph(font, chars[0], S);
        PreparedShape scaled = g.shape;
        for (PreparedSegment& seg : scaled.segments)
            seg.p0 = k * seg.p0, seg.p1 = k * seg.p1, seg.p2 = k * seg.p2;
        Runtime rt("");
        SdfSampler sampler(rt);
        // The signed distance in pixels at every pixel centre (valid within the spread, 32 px).
        SdfGrid grid = sampler.sample_grids(sampler.upload({&scaled}), R, r * k)[0];
        std::vector<float> plain(std::size_t(R) * R), out(plain.size());
        const std::string kind = argv[3];
        double bold = 0, cx = 0, cy = 0, cr = -1;
        if (kind.rfind("bold:", 0) == 0)
            bold = std::stod(kind.substr(5));
        else if (kind.rfind("disc:auto,", 0) == 0) {
            cr = std::stod(kind.substr(10));
            if (!(cr > 0 && cr < 40))
                throw Error(ErrorKind::InvalidArgument, "disc:auto,R: 0 < R < 40");
            double best = 1e30;
            for (int y = 0; y < R; ++y)
                for (int x = 0; x < R; ++x) {
                    double d = (grid.sdf[std::size_t(y) * R + x] - 0.5) * 2 * r * k;
                    double border = std::min({x + 0.5, y + 0.5, R - x - 0.5, R - y - 0.5});
                    // The field saturates at r k = 32 px: "far enough" is d <= -min(R + 10, 31).
                    if (d > -std::min(cr + 10, 31.0) || border < cr + 4) continue;
                    double c = std::hypot(x + 0.5 - R / 2.0, y + 0.5 - R / 2.0);
                    if (c < best) best = c, cx = x + 0.5, cy = y + 0.5;
                }
            if (best == 1e30)
                throw Error(ErrorKind::InvalidArgument, "no room for a disc beside the glyph");
            std::printf("disc of radius %g at (%g, %g)\n", cr, cx, cy);
        } else if (kind.rfind("disc:", 0) == 0) {
            if (std::sscanf(kind.c_str() + 5, "%lf,%lf,%lf", &cx, &cy, &cr) != 3 || cr <= 0)
                throw Error(ErrorKind::InvalidArgument, "disc:X,Y,R wants three numbers");
        } else if (kind != "plain")
            throw Error(ErrorKind::InvalidArgument, "KIND: plain, bold:T or disc:X,Y,R");
        for (int y = 0; y < R; ++y)
            for (int x = 0; x < R; ++x) {
                std::size_t i = std::size_t(y) * R + x;
                double d = (grid.sdf[i] - 0.5) * 2 * r * k; // pixels
                plain[i] = static_cast<float>(std::clamp(d + 0.5, 0.0, 1.0));
                double o = std::clamp(d + bold * k + 0.5, 0.0, 1.0);
                if (cr > 0)
                    o = std::max(
                        o, std::clamp(cr - std::hypot(x + 0.5 - cx, y + 0.5 - cy) + 0.5, 0.0, 1.0));
                out[i] = static_cast<float>(o);
            }
        write_png(argv[4], out.data(), R, R, 1);
        std::printf("%s: PSNR of the glyph against it %.2f dB\n", argv[4], psnr(plain, out));
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "make_edit_target: " << e.what() << "\n";
        return 1;
    }
}
