// The rasterizer's fill rule (render/src/fill_rule.h), which the tile kernels and the
// geometry stage's small-triangle reject both read: the pixel-centre range of a
// fixed-point interval against a double reference, and the top-left rule's promise that
// a pixel centre on an edge shared by two triangles is covered by exactly one of them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <utility>

#include "../../render/src/fill_rule.h"

using namespace skylit::render;
using namespace skylit::render::detail;

namespace {

struct P {
    std::int64_t x, y;  // fixed point, 1/kSubpixelOne px
};

// Whether the triangle covers the pixel centre (px + 1/2, py + 1/2), by the rule as the
// kernels apply it: interior made positive by the orientation, then E >= 0 on all edges.
bool covers(P a, P b, P c, std::int64_t px, std::int64_t py) {
    const std::int64_t area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (area == 0) return false;
    if (area < 0) std::swap(b, c);
    const P v[3] = {a, b, c};
    const std::int64_t cx = px * kSubpixelOne + kSubpixelOne / 2, cy = py * kSubpixelOne + kSubpixelOne / 2;
    for (int k = 0; k < 3; ++k) {
        const P& p0 = v[k];
        const P& p1 = v[(k + 1) % 3];
        const std::int64_t dx = p1.x - p0.x, dy = p1.y - p0.y;
        if (-dy * cx + dx * cy + edgeConstant(p0.x, p0.y, dx, dy) < 0) return false;
    }
    return true;
}

}  // namespace

TEST(FillRule, PixelCentreRangeMatchesDoubleReference) {
    // Every fixed-point coordinate over +-16 px, exact in double: the first centre
    // i + 1/2 >= v and the last <= v.
    for (std::int64_t v = -16 * kSubpixelOne; v <= 16 * kSubpixelOne; ++v) {
        const double px = static_cast<double>(v) / static_cast<double>(kSubpixelOne);
        EXPECT_EQ(firstCentreAtOrAfter(v), static_cast<std::int64_t>(std::ceil(px - 0.5))) << v;
        EXPECT_EQ(lastCentreAtOrBefore(v), static_cast<std::int64_t>(std::floor(px - 0.5))) << v;
    }
}

TEST(FillRule, FanAroundAPixelCentreCoversEachInteriorCentreOnce) {
    // Eight triangles around a vertex exactly on the centre of pixel (10, 10), their outer
    // vertices on pixel centres 4 px away: the spokes pass through pixel centres, which the
    // top-left rule gives to exactly one triangle each. Both windings.
    const std::int64_t one = kSubpixelOne, half = kSubpixelOne / 2;
    const P centre{10 * one + half, 10 * one + half};
    const int ring[8][2] = {{-4, -4}, {0, -4}, {4, -4}, {4, 0}, {4, 4}, {0, 4}, {-4, 4}, {-4, 0}};
    for (int winding = 0; winding < 2; ++winding) {
        for (std::int64_t py = 6; py <= 14; ++py) {
            for (std::int64_t px = 6; px <= 14; ++px) {
                int count = 0;
                for (int k = 0; k < 8; ++k) {
                    const int k1 = (k + 1) % 8;
                    const P a{centre.x + ring[k][0] * one, centre.y + ring[k][1] * one};
                    const P b{centre.x + ring[k1][0] * one, centre.y + ring[k1][1] * one};
                    count += winding == 0 ? covers(centre, a, b, px, py) : covers(centre, b, a, px, py);
                }
                const bool interior = px > 6 && px < 14 && py > 6 && py < 14;
                if (interior) EXPECT_EQ(count, 1) << px << "," << py << " winding " << winding;
                else EXPECT_LE(count, 1) << px << "," << py << " winding " << winding;
            }
        }
    }
}

TEST(FillRule, SharedEdgeCentresBelongToExactlyOneTriangle) {
    // Seeded random pairs of triangles on either side of a shared edge, with vertices on a
    // half-pixel grid so that many pixel centres lie exactly on the shared edge.
    std::mt19937 rng(15);
    std::uniform_int_distribution<int> coord(-40, 40);  // half pixels
    const std::int64_t h = kSubpixelOne / 2;
    int onEdge = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        const P a{coord(rng) * h, coord(rng) * h}, c{coord(rng) * h, coord(rng) * h};
        const P b{coord(rng) * h, coord(rng) * h}, d{coord(rng) * h, coord(rng) * h};
        auto side = [&](const P& p) { return (c.x - a.x) * (p.y - a.y) - (c.y - a.y) * (p.x - a.x); };
        if (!((side(b) > 0 && side(d) < 0) || (side(b) < 0 && side(d) > 0))) continue;
        const std::int64_t x0 = std::min(a.x, c.x), x1 = std::max(a.x, c.x);
        const std::int64_t y0 = std::min(a.y, c.y), y1 = std::max(a.y, c.y);
        for (std::int64_t py = firstCentreAtOrAfter(y0); py <= lastCentreAtOrBefore(y1); ++py) {
            for (std::int64_t px = firstCentreAtOrAfter(x0); px <= lastCentreAtOrBefore(x1); ++px) {
                const P q{px * kSubpixelOne + h, py * kSubpixelOne + h};
                if (side(q) != 0 || (q.x == a.x && q.y == a.y) || (q.x == c.x && q.y == c.y)) continue;
                ++onEdge;  // strictly inside the shared segment
                EXPECT_EQ(covers(a, b, c, px, py) + covers(a, c, d, px, py), 1) << "trial " << trial;
            }
        }
    }
    EXPECT_GT(onEdge, 100);  // the grid puts centres on the edges often enough to test
}
