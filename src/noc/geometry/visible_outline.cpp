#include "noc/geometry/visible_outline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace noc {

namespace {

struct Piece {
    Vec2 a, c, b; // start, control, end, fill on the left
    bool quadratic = false;
};

} // namespace

std::optional<Shape> visible_outline(const PreparedShape& shape, double tolerance) {
    std::vector<Piece> pieces;
    for (const PreparedSegment& s : shape.segments) {
        if (!s.visible) continue;
        Piece p;
        p.quadratic = s.quadratic;
        p.c = s.p1;
        if (s.fill_left) {
            p.a = s.p0, p.b = s.p2;
        } else {
            p.a = s.p2, p.b = s.p0;
        }
        pieces.push_back(p);
    }
    Shape out;
    out.fill_rule = FillRule::NonZero;
    if (pieces.empty()) return out;
    // Starts sorted by x: an end's candidates lie within the tolerance of its x.
    std::vector<std::uint32_t> by_x(pieces.size());
    for (std::uint32_t i = 0; i < by_x.size(); ++i)
        by_x[i] = i;
    std::sort(by_x.begin(), by_x.end(),
              [&](std::uint32_t i, std::uint32_t j) { return pieces[i].a.x < pieces[j].a.x; });
    std::vector<bool> used(pieces.size(), false);
    auto next_of = [&](Vec2 end) -> long {
        auto lo = std::lower_bound(by_x.begin(), by_x.end(), end.x - tolerance,
                                   [&](std::uint32_t i, double x) { return pieces[i].a.x < x; });
        long best = -1;
        double best_d = tolerance;
        for (auto it = lo; it != by_x.end() && pieces[*it].a.x <= end.x + tolerance; ++it) {
            if (used[*it]) continue;
            const double d = std::hypot(pieces[*it].a.x - end.x, pieces[*it].a.y - end.y);
            if (d <= best_d) best = *it, best_d = d;
        }
        return best;
    };
    auto segment = [](const Piece& p, Vec2 start) {
        return p.quadratic ? make_quadratic(start, p.c, p.b) : make_line(start, p.b);
    };
    for (std::size_t first = 0; first < pieces.size(); ++first) {
        if (used[first]) continue;
        used[first] = true;
        Contour c;
        c.segments.push_back(segment(pieces[first], pieces[first].a));
        std::size_t at = first;
        for (;;) {
            const Vec2 end = pieces[at].b;
            // Back at the first piece's start: the contour is closed (its start is the snap).
            if (std::hypot(end.x - pieces[first].a.x, end.y - pieces[first].a.y) <= tolerance &&
                c.segments.size() > 1) {
                Segment& last = c.segments.back();
                last.p[last.degree()] = pieces[first].a;
                break;
            }
            const long next = next_of(end);
            if (next < 0) {
                // A one-piece loop closes on itself; anything else failed to chain.
                if (c.segments.size() == 1 &&
                    std::hypot(end.x - pieces[first].a.x, end.y - pieces[first].a.y) <= tolerance) {
                    Segment& last = c.segments.back();
                    last.p[last.degree()] = pieces[first].a;
                    break;
                }
                return std::nullopt;
            }
            used[std::size_t(next)] = true;
            at = std::size_t(next);
            c.segments.push_back(segment(pieces[at], end));
        }
        out.contours.push_back(std::move(c));
    }
    // Run as most of the source's visible pieces ran: every contour reversed (fill on the
    // right, still a consistent nonzero fill) and turned to start at its first piece again.
    std::size_t left = 0;
    for (const PreparedSegment& s : shape.segments)
        left += s.visible && s.fill_left;
    if (2 * left < pieces.size())
        for (Contour& c : out.contours) {
            std::vector<Segment> rev;
            const std::size_t n = c.segments.size();
            for (std::size_t k = 0; k < n; ++k) {
                Segment seg = c.segments[(n - k) % n];
                std::reverse(seg.p, seg.p + seg.degree() + 1);
                rev.push_back(seg);
            }
            c.segments = std::move(rev);
        }
    return out;
}

} // namespace noc
