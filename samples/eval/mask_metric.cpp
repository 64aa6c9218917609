// Mask comparison metric.
//
// The rasterizer and the reference sample the same pixel centres, so away from shadow and
// silhouette edges they must agree exactly; on an edge, a pixel centre within float error of the
// edge can go either way. The 3x3 neighbourhood test on the reference separates the two: interior
// mismatches are real errors, boundary mismatches are reported separately. Grazing pixels (lit,
// nearly edge-on to the light) are excluded because the answer there is precision-dependent.
#include "mask_metric.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include "../../compute/error.h"

namespace svgen {

namespace {

std::string describe(const Image8& img) {
    return std::to_string(img.width) + "x" + std::to_string(img.height) + "x" + std::to_string(img.channels);
}

void requireMask(const Image8& img, const char* what) {
    if (img.channels != 1 || img.width <= 0 || img.height <= 0 ||
        img.pixels.size() != size_t(img.width) * size_t(img.height))
        throw InvalidInput(std::string("mask comparison: ") + what + " is not a 1-channel mask (" +
                                    describe(img) + ", " + std::to_string(img.pixels.size()) + " bytes)");
}

void requireSameSize(const Image8& a, const Image8& ref, const char* what) {
    if (a.width != ref.width || a.height != ref.height)
        throw InvalidInput(std::string("mask comparison: ") + what + " is " + describe(a) +
                                    " but the reference is " + describe(ref));
}

void validate(const Image8& method, const Image8& reference, const Image8* grazing) {
    requireMask(reference, "reference");
    requireMask(method, "method");
    requireSameSize(method, reference, "method");
    if (grazing) {
        requireMask(*grazing, "grazing");
        requireSameSize(*grazing, reference, "grazing");
    }
}

bool isInterior(const Image8& ref, int x, int y) {
    const uint8_t v = ref.at(x, y);
    const int x0 = std::max(x - 1, 0), x1 = std::min(x + 1, ref.width - 1);
    const int y0 = std::max(y - 1, 0), y1 = std::min(y + 1, ref.height - 1);
    for (int yy = y0; yy <= y1; ++yy)
        for (int xx = x0; xx <= x1; ++xx)
            if (ref.at(xx, yy) != v) return false;
    return true;
}

enum class PixelClass { Excluded, InteriorMatch, InteriorMismatch, BoundaryMatch, BoundaryMismatch };

PixelClass classify(const Image8& method, const Image8& reference, const Image8* grazing, int x, int y) {
    if (grazing && grazing->at(x, y) != 0) return PixelClass::Excluded;
    const bool mismatch = method.at(x, y) != reference.at(x, y);
    if (isInterior(reference, x, y)) return mismatch ? PixelClass::InteriorMismatch : PixelClass::InteriorMatch;
    return mismatch ? PixelClass::BoundaryMismatch : PixelClass::BoundaryMatch;
}

double percent(uint64_t part, uint64_t whole) { return whole ? 100.0 * double(part) / double(whole) : 0.0; }

}  // namespace

double MaskComparison::interiorErrorPercent() const { return percent(interiorMismatches, interiorPixels); }
double MaskComparison::boundaryErrorPercent() const { return percent(boundaryMismatches, boundaryPixels); }
double MaskComparison::shadowErrorPercent() const { return percent(interiorMismatches, referenceShadowPixels); }
double MaskComparison::totalErrorPercent() const { return percent(totalMismatches(), geometryPixels); }

MaskComparison& MaskComparison::operator+=(const MaskComparison& o) {
    interiorPixels += o.interiorPixels;
    interiorMismatches += o.interiorMismatches;
    boundaryPixels += o.boundaryPixels;
    boundaryMismatches += o.boundaryMismatches;
    excludedGrazing += o.excludedGrazing;
    referenceShadowPixels += o.referenceShadowPixels;
    referenceLitPixels += o.referenceLitPixels;
    geometryPixels += o.geometryPixels;
    return *this;
}

MaskComparison compareMasks(const Image8& method, const Image8& reference, const Image8* grazing) {
    validate(method, reference, grazing);
    MaskComparison c;
    for (int y = 0; y < reference.height; ++y) {
        for (int x = 0; x < reference.width; ++x) {
            const PixelClass k = classify(method, reference, grazing, x, y);
            if (k == PixelClass::Excluded) {
                ++c.excludedGrazing;
                continue;
            }
            c.referenceShadowPixels += reference.at(x, y) == kMaskShadow;
            c.referenceLitPixels += reference.at(x, y) == kMaskLit;
            c.geometryPixels += reference.at(x, y) != kMaskEmpty || method.at(x, y) != kMaskEmpty;
            const bool interior = k == PixelClass::InteriorMatch || k == PixelClass::InteriorMismatch;
            (interior ? c.interiorPixels : c.boundaryPixels) += 1;
            c.interiorMismatches += k == PixelClass::InteriorMismatch;
            c.boundaryMismatches += k == PixelClass::BoundaryMismatch;
        }
    }
    return c;
}

Image8 diffImage(const Image8& method, const Image8& reference, const Image8* grazing) {
    validate(method, reference, grazing);
    Image8 out;
    out.width = reference.width;
    out.height = reference.height;
    out.channels = 4;
    out.pixels.resize(size_t(out.width) * size_t(out.height) * 4);
    for (int y = 0; y < reference.height; ++y) {
        for (int x = 0; x < reference.width; ++x) {
            const uint8_t g = reference.at(x, y);
            uint8_t rgba[4] = {g, g, g, 255};
            switch (classify(method, reference, grazing, x, y)) {
                case PixelClass::InteriorMismatch: rgba[0] = 255; rgba[1] = 0; rgba[2] = 0; break;
                case PixelClass::BoundaryMismatch: rgba[0] = 255; rgba[1] = 255; rgba[2] = 0; break;
                default: break;
            }
            std::copy(rgba, rgba + 4, &out.pixels[(size_t(y) * out.width + x) * 4]);
        }
    }
    return out;
}

}  // namespace svgen
