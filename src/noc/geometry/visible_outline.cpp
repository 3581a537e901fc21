#include "noc/geometry/visible_outline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace noc {

namespace {

struct Piece {
    Vec2 a, c, b; // start, control, end, fill on the left
    bool quadratic = false;
};

} // namespace

std::optional<Shape> visible_outline(const PreparedShape& shape, double tolerance) {
    if (!(tolerance > 0)) return std::nullopt;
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
    // Starts hashed by cells of twice the tolerance: an end's candidates lie in the 3×3 cells
    // about it. A lookup that meets more than kMaxCandidates starts there (many pieces at one
    // point: degenerate or hostile outlines) gives up, so the work stays linear.
    constexpr int kMaxCandidates = 64;
    const double cell = 2 * tolerance;
    auto key = [](long long cx, long long cy) {
        return (std::uint64_t(cx) * 0x9E3779B97F4A7C15ull) ^ std::uint64_t(cy);
    };
    // Clamped so that no coordinate overflows the conversion (NaN goes to one end).
    auto cell_of = [&](double v) {
        const double c = std::floor(v / cell);
        return static_cast<long long>(c >= -1e15 && c <= 1e15 ? c : (c > 0 ? 1e15 : -1e15));
    };
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> starts;
    for (std::uint32_t i = 0; i < pieces.size(); ++i)
        starts[key(cell_of(pieces[i].a.x), cell_of(pieces[i].a.y))].push_back(i);
    std::vector<bool> used(pieces.size(), false);
    bool gave_up = false;
    auto next_of = [&](Vec2 end) -> long {
        long best = -1;
        double best_d = tolerance;
        int seen = 0;
        const long long cx = cell_of(end.x), cy = cell_of(end.y);
        for (long long dx = -1; dx <= 1; ++dx)
            for (long long dy = -1; dy <= 1; ++dy) {
                auto it = starts.find(key(cx + dx, cy + dy));
                if (it == starts.end()) continue;
                for (std::uint32_t j : it->second) {
                    if (++seen > kMaxCandidates) {
                        gave_up = true;
                        return -1;
                    }
                    if (used[j]) continue;
                    const double d = std::hypot(pieces[j].a.x - end.x, pieces[j].a.y - end.y);
                    if (d <= best_d) best = j, best_d = d;
                }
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
            if (gave_up) return std::nullopt;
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
