// Preetham's daylight model and the per-frame sky table (render/sky.h). The coefficients
// are the paper's appendix A.2 (distribution coefficients linear in turbidity T, zenith
// chromaticity cubic in the sun's zenith angle and quadratic in T, zenith luminance from
// its equation in chi).
#include "render/sky.h"

#include <algorithm>
#include <cmath>

namespace skylit::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Kept from the formatter: the paper's tables, row by row.
// clang-format off
// Perez A..E = slope * T + intercept, for Y, x and y.
constexpr double kPerezY[5][2] = {{ 0.1787, -1.4630}, {-0.3554,  0.4275}, {-0.0227,  5.3251},
                                  { 0.1206, -2.5771}, {-0.0670,  0.3703}};
constexpr double kPerezX[5][2] = {{-0.0193, -0.2592}, {-0.0665,  0.0008}, {-0.0004,  0.2125},
                                  {-0.0641, -0.8989}, {-0.0033,  0.0452}};
constexpr double kPerezYc[5][2] = {{-0.0167, -0.2608}, {-0.0950,  0.0092}, {-0.0079,  0.2102},
                                   {-0.0441, -1.6537}, {-0.0109,  0.0529}};
// Zenith chromaticity: [T^2, T, 1] * M * [theta^3, theta^2, theta, 1].
constexpr double kZenithX[3][4] = {{ 0.00166, -0.00375,  0.00209, 0.0    },
                                   {-0.02903,  0.06377, -0.03202, 0.00394},
                                   { 0.11693, -0.21196,  0.06052, 0.25886}};
constexpr double kZenithY[3][4] = {{ 0.00275, -0.00610,  0.00317, 0.0    },
                                   {-0.04214,  0.08970, -0.04153, 0.00516},
                                   { 0.15346, -0.26756,  0.06670, 0.26688}};
// clang-format on

double zenithChromaticity(const double m[3][4], double t, double theta) {
    const double tv[3] = {t * t, t, 1.0};
    const double th[4] = {theta * theta * theta, theta * theta, theta, 1.0};
    double sum = 0.0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) sum += tv[i] * m[i][j] * th[j];
    return sum;
}

}  // namespace

SkyModel::SkyModel(double sunCosZenith, double turbidity) {
    const double cz = std::clamp(sunCosZenith, -1.0, 1.0);
    sunElevationDeg_ = 90.0 - std::acos(cz) * 180.0 / kPi;
    thetaSun_ = std::acos(std::max(cz, 0.0));
    twilight_ = sunElevationDeg_ >= 0.0 ? 1.0 : std::pow(10.0, sunElevationDeg_ / 3.0);
    const double t = std::clamp(turbidity, 1.7, 10.0);
    for (int i = 0; i < 5; ++i) {
        coefY_[i] = kPerezY[i][0] * t + kPerezY[i][1];
        coefX_[i] = kPerezX[i][0] * t + kPerezX[i][1];
        coefYc_[i] = kPerezYc[i][0] * t + kPerezYc[i][1];
    }
    const double chi = (4.0 / 9.0 - t / 120.0) * (kPi - 2.0 * thetaSun_);
    zenith_[0] = zenithChromaticity(kZenithX, t, thetaSun_);
    zenith_[1] = zenithChromaticity(kZenithY, t, thetaSun_);
    zenith_[2] = (4.0453 * t - 4.9710) * std::tan(chi) - 0.2155 * t + 2.4192;
    norm_[0] = perez(coefX_, 1.0, thetaSun_);
    norm_[1] = perez(coefYc_, 1.0, thetaSun_);
    norm_[2] = perez(coefY_, 1.0, thetaSun_);
}

double SkyModel::perez(const double c[5], double cosTheta, double gamma) const {
    const double cg = std::cos(gamma);
    return (1.0 + c[0] * std::exp(c[1] / cosTheta)) * (1.0 + c[2] * std::exp(c[3] * gamma) + c[4] * cg * cg);
}

glm::dvec3 SkyModel::luminanceXyY(double cosTheta, double cosGamma) const {
    // At the horizon B/cos(theta) goes to -inf and the exponential to 0; a floor of 1e-3
    // keeps the division finite and changes the value by less than 1e-280.
    const double ct = std::clamp(cosTheta, 1e-3, 1.0);
    const double gamma = std::acos(std::clamp(cosGamma, -1.0, 1.0));
    return {zenith_[0] * perez(coefX_, ct, gamma) / norm_[0], zenith_[1] * perez(coefYc_, ct, gamma) / norm_[1],
            zenith_[2] * perez(coefY_, ct, gamma) / norm_[2]};
}

glm::dvec3 SkyModel::displayRgb(double cosTheta, double cosGamma) const {
    const glm::dvec3 xyY = luminanceXyY(cosTheta, cosGamma);
    const double y = std::max(xyY.y, 1e-6);
    const double bigY = std::max(xyY.z, 0.0);
    const double bigX = xyY.x * bigY / y;
    const double bigZ = (1.0 - xyY.x - xyY.y) * bigY / y;
    // XYZ to linear sRGB (IEC 61966-2-1, D65).
    const double lin[3] = {3.2406 * bigX - 1.5372 * bigY - 0.4986 * bigZ,
                           -0.9689 * bigX + 1.8758 * bigY + 0.0415 * bigZ,
                           0.0557 * bigX - 0.2040 * bigY + 1.0570 * bigZ};
    glm::dvec3 out;
    for (int i = 0; i < 3; ++i) {
        const double exposed = std::max(lin[i], 0.0) * kExposurePerKcd * twilight_;
        const double mapped = 1.0 - std::exp(-exposed) + kNightFloor[i];
        out[i] = std::pow(std::min(mapped, 1.0), 1.0 / 2.2);
    }
    return out;
}

SkyTable::SkyTable(const SkyModel& model) {
    for (int r = 0; r < kRows; ++r) {
        const double rootCos = static_cast<double>(r) / (kRows - 1);
        const double cosTheta = rootCos * rootCos;
        for (int c = 0; c < kColumns; ++c) {
            const double s = static_cast<double>(c) / (kColumns - 1);  // sin(gamma / 2)
            const double cosGamma = 1.0 - 2.0 * s * s;
            const glm::dvec3 rgb = model.displayRgb(cosTheta, cosGamma);
            float* p = &rgb_[(static_cast<std::size_t>(r) * kColumns + static_cast<std::size_t>(c)) * 3];
            float* q = rgba_[static_cast<std::size_t>(r) * kColumns + static_cast<std::size_t>(c)].v;
            for (int k = 0; k < 3; ++k) p[k] = q[k] = static_cast<float>(rgb[k]);
        }
    }
}

}  // namespace skylit::render
