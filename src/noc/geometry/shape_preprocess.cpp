#include "noc/geometry/shape_preprocess.hpp"

#include "noc/geometry/segment_math.hpp"
#include "noc/geometry/winding.hpp"

#include "noc/runtime/errors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

namespace noc {

namespace {

// Below this the curvature of a quadratic is treated as rounding noise.
constexpr double kCollinear = 1e-12;
// Split parameters closer than this (and closer to an end) are merged.
constexpr double kParamEps = 1e-9;
// A pair of segments whose recursive intersection search grows beyond this many calls is
// (near-)coincident; stop refining it, the classification still sees both sides.
constexpr int kMaxCallsPerPair = 4096;

struct Piece {
    Segment seg; // Line or Quadratic
    std::uint32_t source = 0;
};

double length2(Vec2 v) {
    return dot(v, v);
}

bool degenerate_quadratic_is_line(const Segment& q) {
    Vec2 chord = q.p[2] - q.p[0];
    double c2 = length2(chord);
    if (c2 == 0) return false;
    double area = std::fabs(cross(q.p[1] - q.p[0], chord));
    if (area > kCollinear * c2) return false;
    double t = dot(q.p[1] - q.p[0], chord) / c2;
    return t >= 0 && t <= 1; // control point between the ends: the curve is the chord
}

void push_piece(std::vector<Piece>& out, const Segment& s, std::uint32_t source) {
    if (s.kind == SegmentKind::Line) {
        if (s.p[0].x == s.p[1].x && s.p[0].y == s.p[1].y) return; // zero length
        out.push_back({s, source});
        return;
    }
    // Quadratic
    if (s.p[0].x == s.p[2].x && s.p[0].y == s.p[2].y && s.p[1].x == s.p[0].x &&
        s.p[1].y == s.p[0].y)
        return;
    if (degenerate_quadratic_is_line(s)) {
        push_piece(out, make_line(s.p[0], s.p[2]), source);
        return;
    }
    // Split at the y extremum so every piece is monotone in y.
    double den = s.p[0].y - 2 * s.p[1].y + s.p[2].y;
    if (den != 0) {
        double t = (s.p[0].y - s.p[1].y) / den;
        if (t > kParamEps && t < 1 - kParamEps) {
            Segment a = segment_subrange(s, 0, t);
            Segment b = segment_subrange(s, t, 1);
            // The tangent is horizontal at the split: make the control points' y exact.
            a.p[1].y = a.p[2].y;
            b.p[1].y = b.p[0].y;
            out.push_back({a, source});
            out.push_back({b, source});
            return;
        }
    }
    out.push_back({s, source});
}

Bounds hull(const Segment& s) {
    Bounds b;
    for (int i = 0; i <= s.degree(); ++i)
        b.add(s.p[i]);
    return b;
}

bool overlaps(const Bounds& a, const Bounds& b, double pad) {
    return a.x0 <= b.x1 + pad && b.x0 <= a.x1 + pad && a.y0 <= b.y1 + pad && b.y0 <= a.y1 + pad;
}

double flatness(const Segment& s) {
    if (s.kind != SegmentKind::Quadratic) return 0;
    Vec2 d = s.p[0] - 2.0 * s.p[1] + s.p[2];
    return 0.25 * std::sqrt(length2(d)); // max distance of the curve from its chord
}

struct Hit {
    double ta, tb;
};

// Intersections of the chords of two (flat) pieces, including collinear overlaps.
void chord_hits(Vec2 a, Vec2 b, Vec2 c, Vec2 d, std::vector<std::pair<double, double>>& out) {
    Vec2 r = b - a, s = d - c;
    double rr = length2(r), ss = length2(s);
    if (rr == 0 || ss == 0) return;
    double den = cross(r, s);
    if (std::fabs(den) <= 1e-12 * std::sqrt(rr * ss)) {
        // Parallel: only collinear overlaps matter; split at the ends of the overlap.
        if (std::fabs(cross(c - a, r)) > 1e-9 * rr) return;
        auto on = [](double t) { return t >= -kParamEps && t <= 1 + kParamEps; };
        double sc = dot(c - a, r) / rr, sd = dot(d - a, r) / rr;
        double ua = dot(a - c, s) / ss, ub = dot(b - c, s) / ss;
        if (on(sc)) out.push_back({sc, 0.0});
        if (on(sd)) out.push_back({sd, 1.0});
        if (on(ua)) out.push_back({0.0, ua});
        if (on(ub)) out.push_back({1.0, ub});
        return;
    }
    double t = cross(c - a, s) / den;
    double u = cross(c - a, r) / den;
    if (t >= -kParamEps && t <= 1 + kParamEps && u >= -kParamEps && u <= 1 + kParamEps)
        out.push_back({t, u});
}

struct Search {
    const Segment* A;
    const Segment* B;
    double tol;
    int calls = 0;
    std::vector<Hit> hits;

    // Searches the whole pair afresh (its calls counted from zero).
    void start() {
        calls = 0;
        hits.clear();
        run(0, 1, 0, 1, 0);
    }
    void run(double a0, double a1, double b0, double b1, int depth) {
        if (++calls > kMaxCallsPerPair) return;
        Segment sa = segment_subrange(*A, a0, a1);
        Segment sb = segment_subrange(*B, b0, b1);
        if (!overlaps(hull(sa), hull(sb), tol)) return;
        double fa = flatness(sa), fb = flatness(sb);
        if ((fa <= tol && fb <= tol) || depth >= 60) {
            std::vector<std::pair<double, double>> local;
            chord_hits(sa.start(), sa.end(), sb.start(), sb.end(), local);
            for (auto& h : local)
                hits.push_back({a0 + std::clamp(h.first, 0.0, 1.0) * (a1 - a0),
                                b0 + std::clamp(h.second, 0.0, 1.0) * (b1 - b0)});
            return;
        }
        if (fa >= fb) {
            double m = 0.5 * (a0 + a1);
            run(a0, m, b0, b1, depth + 1);
            run(m, a1, b0, b1, depth + 1);
        } else {
            double m = 0.5 * (b0 + b1);
            run(a0, a1, b0, m, depth + 1);
            run(a0, a1, m, b1, depth + 1);
        }
    }
};

Vec2 normal_at(const Segment& s, double t) {
    Vec2 d = segment_derivative(s, t);
    double len = std::sqrt(length2(d));
    if (len == 0) return {0, 0};
    return {-d.y / len, d.x / len};
}

PreparedSegment to_prepared(const Segment& s) {
    PreparedSegment p;
    p.p0 = s.p[0];
    if (s.kind == SegmentKind::Quadratic) {
        p.p1 = s.p[1];
        p.p2 = s.p[2];
        p.quadratic = true;
    } else {
        p.p2 = s.p[1];
        p.p1 = 0.5 * (s.p[0] + s.p[1]);
        p.quadratic = false;
    }
    return p;
}

} // namespace

namespace {

[[noreturn]] void too_complex(const std::string& what, std::size_t count, std::size_t limit) {
    throw Error(ErrorKind::FontData, "glyph too complex: " + std::to_string(count) + " " + what +
                                         " (the limit is " + std::to_string(limit) + ")");
}

// Winding numbers of many points against one prepared shape: pieces bucketed into horizontal
// bands by their y-range, so a ray tests only the pieces of its band. The sum is the one
// winding_number() computes (a piece whose [low, high) holds y is in y's band).
class BandedWinding {
  public:
    // Throws "glyph too complex" when the band lists would hold more than max_members entries
    // (long pieces spanning many bands), before allocating them.
    BandedWinding(const PreparedShape& shape, std::size_t max_members) : shape_(&shape) {
        const std::vector<PreparedSegment>& s = shape.segments;
        y0_ = std::numeric_limits<double>::infinity();
        double y1 = -y0_;
        for (const PreparedSegment& p : s) {
            y0_ = std::min({y0_, p.p0.y, p.p2.y});
            y1 = std::max({y1, p.p0.y, p.p2.y});
        }
        bands_ = std::clamp<std::size_t>(s.size() / 4, 1, 4096);
        height_ = (y1 - y0_) / double(bands_);
        std::size_t members = 0;
        for (const PreparedSegment& p : s)
            if (p.p0.y != p.p2.y)
                members += band(std::max(p.p0.y, p.p2.y)) - band(std::min(p.p0.y, p.p2.y)) + 1;
        if (members > max_members)
            too_complex("band entries to find the visible outline", members, max_members);
        members_.resize(bands_);
        for (std::uint32_t i = 0; i < s.size(); ++i) {
            double lo = std::min(s[i].p0.y, s[i].p2.y), hi = std::max(s[i].p0.y, s[i].p2.y);
            if (lo == hi) continue; // horizontal: never crossed by a horizontal ray
            for (std::size_t b = band(lo); b <= band(hi); ++b)
                members_[b].push_back(i);
        }
    }
    // Pieces a winding test at p looks at.
    std::size_t cost(Vec2 p) const { return members_[band(p.y)].size(); }
    int winding(Vec2 p) const {
        int w = 0;
        for (std::uint32_t i : members_[band(p.y)]) {
            double x;
            int dir;
            if (ray_crossing(shape_->segments[i], p.y, x, dir) && x > p.x) w += dir;
        }
        return w;
    }

  private:
    std::size_t band(double y) const {
        if (!(height_ > 0)) return 0;
        double b = std::floor((y - y0_) / height_);
        return static_cast<std::size_t>(std::clamp(b, 0.0, double(bands_ - 1)));
    }
    const PreparedShape* shape_;
    double y0_ = 0, height_ = 0;
    std::size_t bands_ = 1;
    std::vector<std::vector<std::uint32_t>> members_;
};

} // namespace

PreparedShape prepare_shape(const Shape& shape, const PrepareOptions& options,
                            PrepareStats* stats_out) {
    PrepareStats local_stats;
    PrepareStats& stats = stats_out ? *stats_out : local_stats;
    stats = PrepareStats{};
    PreparedShape out;
    out.fill_rule = shape.fill_rule;
    const std::size_t segments = shape.segment_count();
    if (segments > options.max_segments)
        too_complex("outline segments", segments, options.max_segments);

    // 1. Lines and y-monotone quadratics.
    std::vector<Piece> pieces;
    std::uint32_t source = 0;
    for (const Contour& c : shape.contours)
        for (const Segment& s : c.segments) {
            if (s.kind == SegmentKind::Cubic) {
                for (const Segment& q : cubic_to_quadratics(s, options.cubic_tolerance))
                    push_piece(pieces, q, source);
            } else {
                push_piece(pieces, s, source);
            }
            ++source;
            if (pieces.size() > options.max_pieces)
                too_complex("curve pieces", pieces.size(), options.max_pieces);
        }
    if (pieces.empty()) return out;

    Bounds all;
    for (const Piece& p : pieces) {
        Bounds h = hull(p.seg);
        all.add({h.x0, h.y0});
        all.add({h.x1, h.y1});
    }
    double size = std::max({all.width(), all.height(), 1e-300});
    double tol = 1e-10 * size;

    // 2. Where pieces cross (or touch, or overlap), collect the parameters to split at. A sweep
    // in y visits only the pairs whose boxes overlap in y; each pair is searched with the lower
    // index first, as a full double loop would, so the cuts do not depend on the sweep. Every
    // pair visited and every step of a pair's search counts against max_crossing_search, checked
    // after each pair: one pair adds at most kMaxCallsPerPair + 1 to the count.
    std::vector<std::vector<double>> cuts(pieces.size());
    std::vector<Bounds> hulls(pieces.size());
    for (std::size_t i = 0; i < pieces.size(); ++i)
        hulls[i] = hull(pieces[i].seg);
    std::vector<std::size_t> by_y(pieces.size());
    for (std::size_t i = 0; i < by_y.size(); ++i)
        by_y[i] = i;
    std::sort(by_y.begin(), by_y.end(), [&](std::size_t a, std::size_t b) {
        return hulls[a].y0 < hulls[b].y0 || (hulls[a].y0 == hulls[b].y0 && a < b);
    });
    std::size_t crossings = 0;
    std::size_t& work = stats.crossing_search;
    Search search{nullptr, nullptr, tol, 0, {}};
    for (std::size_t k = 0; k < by_y.size(); ++k)
        for (std::size_t l = k + 1; l < by_y.size() && hulls[by_y[l]].y0 <= hulls[by_y[k]].y1 + tol;
             ++l) {
            if (++work > options.max_crossing_search)
                too_complex("steps of the search for crossing contours", work,
                            options.max_crossing_search);
            std::size_t i = std::min(by_y[k], by_y[l]), j = std::max(by_y[k], by_y[l]);
            if (!overlaps(hulls[i], hulls[j], tol)) continue;
            search.A = &pieces[i].seg;
            search.B = &pieces[j].seg;
            search.start();
            work += static_cast<std::size_t>(std::min(search.calls, kMaxCallsPerPair));
            for (const Hit& h : search.hits) {
                if (h.ta > kParamEps && h.ta < 1 - kParamEps) cuts[i].push_back(h.ta), ++crossings;
                if (h.tb > kParamEps && h.tb < 1 - kParamEps) cuts[j].push_back(h.tb), ++crossings;
            }
            if (crossings > options.max_crossings)
                too_complex("split points where contours cross", crossings, options.max_crossings);
            if (work > options.max_crossing_search)
                too_complex("steps of the search for crossing contours", work,
                            options.max_crossing_search);
        }

    // 3. Split.
    std::vector<Segment> split;
    std::vector<std::uint32_t> split_source;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        std::vector<double>& c = cuts[i];
        std::sort(c.begin(), c.end());
        double prev = 0;
        for (double t : c) {
            if (t - prev <= kParamEps) continue;
            split.push_back(segment_subrange(pieces[i].seg, prev, t));
            split_source.push_back(pieces[i].source);
            prev = t;
        }
        split.push_back(segment_subrange(pieces[i].seg, prev, 1));
        split_source.push_back(pieces[i].source);
    }
    out.segments.reserve(split.size());
    for (std::size_t i = 0; i < split.size(); ++i) {
        out.segments.push_back(to_prepared(split[i]));
        out.segments.back().source = split_source[i];
    }

    // 4. A piece is on the filled region's boundary when the fill differs on its two sides.
    double eps = 1e-7 * size;
    BandedWinding winding(out, options.max_winding_tests / 4);
    std::size_t tests = 0;
    for (const Segment& sp : split)
        tests += 2 * winding.cost(segment_point(sp, 0.5));
    if (tests > options.max_winding_tests)
        too_complex("piece tests to find the visible outline", tests, options.max_winding_tests);
    for (std::size_t i = 0; i < split.size(); ++i) {
        Vec2 m = segment_point(split[i], 0.5);
        Vec2 n = normal_at(split[i], 0.5);
        int wl = winding.winding(m + eps * n);
        int wr = winding.winding(m - eps * n);
        stats.winding_tests += winding.cost(m + eps * n) + winding.cost(m - eps * n);
        out.segments[i].visible = is_filled(wl, out.fill_rule) != is_filled(wr, out.fill_rule);
        out.segments[i].fill_left = is_filled(wl, out.fill_rule);
    }
    return out;
}

} // namespace noc
