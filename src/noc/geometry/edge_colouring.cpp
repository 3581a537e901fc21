#include "noc/geometry/edge_colouring.hpp"

#include "noc/geometry/segment_math.hpp"

#include <cmath>

namespace noc {

namespace {

// The direction of the curve at its start (end) point: the derivative, or where control
// points coincide with the end point the chord to the next distinct one.
Vec2 start_direction(const Segment& s) {
    for (int i = 1; i <= s.degree(); ++i) {
        Vec2 d = s.p[i] - s.p[0];
        if (d.x != 0 || d.y != 0) return d;
    }
    return {0, 0};
}

Vec2 end_direction(const Segment& s) {
    const int n = s.degree();
    for (int i = n - 1; i >= 0; --i) {
        Vec2 d = s.p[n] - s.p[i];
        if (d.x != 0 || d.y != 0) return d;
    }
    return {0, 0};
}

// The next of cyan -> magenta -> yellow -> cyan.
std::uint8_t next_colour(std::uint8_t c) {
    return c == kEdgeCyan ? kEdgeMagenta : c == kEdgeMagenta ? kEdgeYellow : kEdgeCyan;
}

// A colour of {cyan, magenta, yellow} other than a and b.
std::uint8_t other_colour(std::uint8_t a, std::uint8_t b) {
    for (std::uint8_t c : {kEdgeCyan, kEdgeMagenta, kEdgeYellow})
        if (c != a && c != b) return c;
    return kEdgeCyan;
}

// Which third of the run of n edges edge i (0-based) falls in: -1, 0 or 1 (msdfgen's
// symmetrical trichotomy: the middle third white, the outer thirds the corner's colours).
int third_of(int i, int n) {
    if (n <= 1) return 0;
    return static_cast<int>(3 + 2.875 * i / (n - 1) - 1.4375 + 0.5) - 3;
}

void colour_contour(const Contour& in, double angle_threshold, Contour& out,
                    std::vector<std::uint8_t>& colour) {
    const std::vector<Segment>& e = in.segments;
    const int m = static_cast<int>(e.size());
    std::vector<int> corners;
    for (int i = 0; i < m; ++i)
        if (is_corner(end_direction(e[(i + m - 1) % m]), start_direction(e[i]), angle_threshold))
            corners.push_back(i);
    if (corners.empty()) {
        out = in;
        colour.insert(colour.end(), e.size(), kEdgeWhite);
        return;
    }
    const std::uint8_t c0 = kEdgeCyan, c1 = kEdgeMagenta;
    if (corners.size() == 1) {
        const std::uint8_t runs[3] = {c0, kEdgeWhite, c1};
        const int corner = corners[0];
        if (m >= 3) {
            out = in;
            std::vector<std::uint8_t> mine(e.size());
            for (int i = 0; i < m; ++i)
                mine[(corner + i) % m] = runs[1 + third_of(i, m)];
            colour.insert(colour.end(), mine.begin(), mine.end());
            return;
        }
        // One or two edges: cut each in thirds, starting at the corner; the six (three) parts
        // coloured c0 c0 white white c1 c1 (c0 white c1).
        out.segments.clear();
        std::vector<std::uint8_t> part_colour =
            m == 1 ? std::vector<std::uint8_t>{c0, kEdgeWhite, c1}
                   : std::vector<std::uint8_t>{c0, c0, kEdgeWhite, kEdgeWhite, c1, c1};
        int k = 0;
        for (int j = 0; j < m; ++j) {
            const Segment& s = e[(corner + j) % m];
            for (int t = 0; t < 3; ++t)
                out.segments.push_back(segment_subrange(s, t / 3.0, (t + 1) / 3.0));
        }
        // Parts were made from the corner on; the output keeps that order (still closed).
        for (std::size_t p = 0; p < out.segments.size(); ++p)
            colour.push_back(part_colour[k++]);
        return;
    }
    // Several corners: the runs between them cycle, the last differs from the first too.
    out = in;
    std::vector<std::uint8_t> mine(e.size());
    const int n_corners = static_cast<int>(corners.size());
    std::uint8_t c = c0;
    int run = 0;
    for (int i = 0; i < m; ++i) {
        const int index = (corners[0] + i) % m;
        if (run + 1 < n_corners && corners[run + 1] == index) {
            ++run;
            c = run == n_corners - 1 ? other_colour(c, c0) : next_colour(c);
        }
        mine[index] = c;
    }
    colour.insert(colour.end(), mine.begin(), mine.end());
}

} // namespace

bool is_corner(Vec2 a, Vec2 b, double angle_threshold) {
    const double la = std::sqrt(dot(a, a)), lb = std::sqrt(dot(b, b));
    if (!(la > 0) || !(lb > 0)) return false;
    a = (1 / la) * a;
    b = (1 / lb) * b;
    return dot(a, b) <= 0 || std::fabs(cross(a, b)) > std::sin(angle_threshold);
}

ColouredShape colour_edges(const Shape& shape, double angle_threshold) {
    ColouredShape out;
    out.shape.fill_rule = shape.fill_rule;
    for (const Contour& c : shape.contours) {
        out.shape.contours.emplace_back();
        if (c.segments.empty()) continue;
        colour_contour(c, angle_threshold, out.shape.contours.back(), out.colour);
    }
    return out;
}

} // namespace noc
