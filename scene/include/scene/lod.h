// Levels of detail: a chain of ever coarser copies of a mesh made by OpenMesh's quadric
// decimater (Garland & Heckbert 1997), each carrying its measured geometric error, and a
// selector that picks a level from the error it would show on screen. The error is
// measured, not assumed: distances between point samples of the level and the full
// mesh's surface, both ways, so a level that has lost a fin shows it. The selector is a
// pure function with hysteresis, so an object at a level boundary does not flicker.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "scene/mesh.h"

namespace skylit::scene {

struct LodOptions {
    int levels = 4;                    // including the full mesh; >= 1
    double keepFraction = 0.25;        // each level aims at this share of the previous one's triangles, in (0, 1)
    std::size_t minTriangles = 8;      // no level is made below this
    double creaseAngleDeg = 35.0;      // normals of every level are split as loadMesh does
    std::size_t errorSamples = 20000;  // area-uniform surface samples per direction, plus all vertices
    std::uint64_t seed = 1;            // for the samples, so figures are reproducible
};

struct LodLevel {
    TriangleMesh mesh;
    std::size_t triangles = 0;
    // Distances in mesh units (metres for the aircraft). From this level's vertices and
    // samples to the full mesh's surface: the largest and the RMS; and the largest from
    // the full mesh's vertices and samples to this level (catches lost parts). Sampled,
    // so they are lower bounds of the true one-sided Hausdorff distances; with the
    // default samples they are within a few per cent of them for the shipped models.
    double maxToFull = 0.0;
    double rmsToFull = 0.0;
    double maxFromFull = 0.0;
    // The error the selector uses: max(maxToFull, maxFromFull), an estimate of the
    // symmetric Hausdorff distance. Zero for level 0.
    double errorM() const { return maxToFull > maxFromFull ? maxToFull : maxFromFull; }
};

struct LodChain {
    // levels[0] is the full mesh, a copy with its id; every coarser level has an id of its
    // own (assignMeshId), so the caches of render and the GL backend keep each one.
    std::vector<LodLevel> levels;
    // For selectLod: the running maximum of errorM() over levels 0..i, so non-decreasing
    // even where sampling makes a coarser level measure a hair better than a finer one.
    std::vector<double> errors() const;
};

// Builds the chain. The input is first welded where positions are equal (so the
// decimater sees the surface, not the crease splits), then decimated incrementally with a
// quadric priority and a normal-flip guard (no face turns by more than 60 degrees in one
// collapse). A level that would not have at least 10 % fewer triangles than the one
// before ends the chain, so the chain may be shorter than options.levels; triangle
// counts strictly fall. Throws InputError for options out of their domain.
// Cost: O(n log n) in triangles for the decimation and the error BVHs.
LodChain buildLodChain(const TriangleMesh& full, const LodOptions& options = {});

// Screen-space size of a geometric error: errorM seen at distanceM with a perspective
// camera of vertical field of view fovYDeg over viewportHeightPx pixels, in pixels.
// Exact for an error perpendicular to the view ray at the image centre; toward the edge
// of the image it underestimates by up to 1/cos^2 of the off-axis angle. Domain:
// distanceM > 0, 0 < fovYDeg < 180; returns +inf for distanceM <= 0 (the eye is inside).
double projectedErrorPx(double errorM, double distanceM, double fovYDeg, double viewportHeightPx);

// Chooses the level for the next frame. levelErrorsM: LodChain::errors() (non-decreasing,
// errors[0] usually 0). distanceM: from the eye to the nearest point of the object's
// bounding sphere (clamp it to the near plane; <= 0 selects level 0). Rule:
//  - if the current level shows more than thresholdPx, refine to the coarsest level that
//    shows at most thresholdPx (level 0 if none does);
//  - otherwise coarsen only to a level that shows at most (1 - hysteresis) * thresholdPx.
// So the shown error never exceeds thresholdPx (when level 0 is exact), and between the
// distance where a level is entered and where it is left again lies a factor of
// 1/(1 - hysteresis) in distance: a 0.2 hysteresis lets an object sway 25 % in distance
// at a boundary without a change. Domain: hysteresis in [0, 1), thresholdPx > 0; current
// is clamped into range.
int selectLod(std::span<const double> levelErrorsM, int current, double distanceM, double fovYDeg,
              double viewportHeightPx, double thresholdPx, double hysteresis = 0.2);
// The same choice from the levels' shown errors, shownPx[k] = projectedErrorPx(level k's
// error, ...) at the object's distance: a caller choosing for several thresholds at one
// distance forms them once. Equal to selectLod for equal shownPx.
int selectLodFromShown(std::span<const double> shownPx, int current, double thresholdPx, double hysteresis = 0.2);

}  // namespace skylit::scene
