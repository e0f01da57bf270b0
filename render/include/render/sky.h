// The daylight sky: the analytic model of Preetham, Shirley and Smits, "A Practical
// Analytic Model for Daylight" (SIGGRAPH 1999), written from the paper's appendix A.2,
// extended below the horizon by a twilight fall-off and a night floor, and turned into the
// display values the renderer writes. `SkyModel` is the slow, exact evaluation (double);
// `SkyTable` is the per-frame table that the background pass and the haze read (float,
// bilinear), tested against SkyModel. Frame: directions are unit vectors in any one frame,
// given with that frame's local up.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace skylit::render {

// Preetham's model for one sun position and turbidity.
// - Domain: sun zenith angle in [0, 90°] (the fit's domain; a lower sun is evaluated at 90°
//   and dimmed by the twilight factor), turbidity in [1.7, 10] (the fit's, clamped), view
//   directions on or above the horizon (a lower one is evaluated at the horizon).
// - Output of luminanceXyY: CIE chromaticity x, y and luminance Y in kcd/m² as the paper
//   fits them; its stated fit error against the Nishita-type simulation is a few percent.
// - displayRgb: the colour the renderer writes (each channel 0..1, display-referred as the
//   shading modes' colours are): linear sRGB from XYZ, times a fixed exposure (no eye
//   adaptation: dusk is darker than noon, as a visual system shows it), through
//   1 - exp(-x) so the bright horizon near the sun saturates smoothly, then gamma 1/2.2.
class SkyModel {
public:
    // sunCosZenith: cos of the sun's zenith angle (may be negative: the sun below the
    // horizon). turbidity: haze, 2 = very clear, 3 = clear, 6 = hazy.
    SkyModel(double sunCosZenith, double turbidity);

    // cosTheta: cos of the view direction's zenith angle; cosGamma: cos of its angle to the sun.
    glm::dvec3 luminanceXyY(double cosTheta, double cosGamma) const;
    glm::dvec3 displayRgb(double cosTheta, double cosGamma) const;

    // The factor, 1 with the sun at or above the horizon, by which a sun below it dims the
    // sky: 10^(elevation / 3°), so -6° (civil twilight's end) is 1 %, -12° is 0.01 %; the
    // sky then reaches the night floor. A fit to the look of twilight, not a physical model.
    double twilightFactor() const { return twilight_; }
    double sunElevationDeg() const { return sunElevationDeg_; }

    // The dark sky that remains at night (display value, linear before the gamma step).
    static constexpr double kNightFloor[3] = {0.0012, 0.0018, 0.0045};
    // Exposure: display linear value per kcd/m² of luminance, before 1 - exp(-x). Picked so a
    // clear noon zenith (about 7 kcd/m² at turbidity 3) reads as a mid blue.
    static constexpr double kExposurePerKcd = 0.085;

private:
    double perez(const double c[5], double cosTheta, double gamma) const;
    double sunElevationDeg_ = 0.0, thetaSun_ = 0.0, twilight_ = 1.0;
    double coefY_[5] = {}, coefX_[5] = {}, coefYc_[5] = {};  // Perez A..E for Y, x, y
    double zenith_[3] = {};                                  // x, y, Y at the zenith
    double norm_[3] = {};                                    // F(0, thetaSun) for x, y, Y
};

// The sky of one frame as a table of display colours, indexed by the view direction's
// elevation and its angle to the sun, for the per-pixel background and the haze colour.
// - Rows: sqrt(cos(theta)) from 0 (horizon) to 1 (zenith), kRows evenly spaced, which spends
//   the rows near the horizon, where the sky changes fastest with elevation.
// - Columns: sin(gamma / 2) from 0 (at the sun) to 1 (opposite it), kColumns evenly spaced,
//   which spends the columns near the sun, where the sky changes fastest.
// - Lookup: bilinear, float. Error against SkyModel::displayRgb: at most 2/255 per channel
//   over the sky outside the sun disc (tests/render/test_sky.cpp, "TableMatchesTheModel").
class SkyTable {
public:
    static constexpr int kRows = 49, kColumns = 97;
    SkyTable() = default;
    explicit SkyTable(const SkyModel& model);

    // cosTheta: the view direction's cosine to the vertical (clamped to [0, 1]); cosGamma:
    // its cosine to the sun.
    glm::vec3 colour(float cosTheta, float cosGamma) const;
    const float* data() const { return rgb_.data(); }  // kRows x kColumns x 3, row-major
    // The same entries with a fourth float of 0 each (kRows x kColumns x 4, 16-byte
    // aligned), so that the background pass loads an entry as one SSE register.
    const float* rgbaData() const { return rgba_.front().v; }

private:
    std::vector<float> rgb_ = std::vector<float>(static_cast<std::size_t>(kRows) * kColumns * 3, 0.0f);
    struct alignas(16) Entry {
        float v[4];
    };
    std::vector<Entry> rgba_ = std::vector<Entry>(static_cast<std::size_t>(kRows) * kColumns, Entry{});
};

// Inline: the background pass looks it up for every cell corner.
inline glm::vec3 SkyTable::colour(float cosTheta, float cosGamma) const {
    const float fr = std::sqrt(std::clamp(cosTheta, 0.0f, 1.0f)) * static_cast<float>(kRows - 1);
    const float fc = std::sqrt(std::clamp(0.5f - 0.5f * cosGamma, 0.0f, 1.0f)) * static_cast<float>(kColumns - 1);
    const int r0 = std::min(static_cast<int>(fr), kRows - 2), c0 = std::min(static_cast<int>(fc), kColumns - 2);
    const float wr = fr - static_cast<float>(r0), wc = fc - static_cast<float>(c0);
    const float* p00 = &rgb_[(static_cast<std::size_t>(r0) * kColumns + static_cast<std::size_t>(c0)) * 3];
    const float* p10 = p00 + static_cast<std::size_t>(kColumns) * 3;
    glm::vec3 out;
    for (int k = 0; k < 3; ++k) {
        const float top = p00[k] + (p00[k + 3] - p00[k]) * wc;
        const float bottom = p10[k] + (p10[k + 3] - p10[k]) * wc;
        out[k] = top + (bottom - top) * wr;
    }
    return out;
}

}  // namespace skylit::render
