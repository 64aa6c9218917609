// Accuracy of a shadow mask against the ray-traced reference: the one metric tests and charts share.
//
// A reference pixel is interior when every existing pixel of its 3x3 neighbourhood (clamped at the
// image border) has its reference value; otherwise it is in the boundary band, where one pixel of
// sampling disagreement is expected. Pixels flagged in the grazing image are excluded from both.
#pragma once
#include <cstdint>

#include "image.h"
#include "../../compute/error.h"

namespace svgen {

struct MaskComparison {
    uint64_t interiorPixels = 0;
    uint64_t interiorMismatches = 0;
    uint64_t boundaryPixels = 0;
    uint64_t boundaryMismatches = 0;
    uint64_t excludedGrazing = 0;
    uint64_t referenceShadowPixels = 0;  // over non-excluded pixels
    uint64_t referenceLitPixels = 0;     // over non-excluded pixels
    uint64_t geometryPixels = 0;         // non-excluded pixels where either mask is not kMaskEmpty

    uint64_t totalMismatches() const { return interiorMismatches + boundaryMismatches; }

    double interiorErrorPercent() const;  // interiorMismatches / interiorPixels * 100 (0 if none)
    double boundaryErrorPercent() const;  // boundaryMismatches / boundaryPixels * 100 (0 if none)
    double shadowErrorPercent() const;    // interiorMismatches / referenceShadowPixels * 100 (0 if none)
    double totalErrorPercent() const;     // totalMismatches / geometryPixels * 100 (0 if none)

    MaskComparison& operator+=(const MaskComparison& other);  // pools the counts (e.g. over lights)
};

// method and reference: 1-channel masks of equal size; grazing: null or a 1-channel image of the
// same size (non-zero = excluded). Throws std::invalid_argument on any size or channel mismatch.
MaskComparison compareMasks(const Image8& method, const Image8& reference, const Image8* grazing);

// RGBA visualisation, same validation: interior mismatches red, boundary mismatches yellow,
// everything else (agreement, excluded) the reference value as grey.
Image8 diffImage(const Image8& method, const Image8& reference, const Image8* grazing);

}  // namespace svgen
