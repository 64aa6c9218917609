// PNG reading and writing through OpenImageIO, 8 bits per channel.
//
// Alpha is kept unassociated both ways (OIIO's PNG plugin would otherwise premultiply on read and
// divide on write), so a written RGBA image reads back byte for byte. Reading converts any bit
// depth to 8 bits and keeps the file's channel count. Errors are one line; no exception escapes.
#include <OpenImageIO/imageio.h>

#include <exception>
#include <memory>

#include "../../compute/text.h"
#include "image_io.h"

namespace svgen {

namespace {

// OpenImageIO's error text on one line; its errors can be empty.
std::string errorText(const std::string& text) {
    const std::string line = oneLine(text);
    return line.empty() ? "unknown error" : line;
}

bool validImage(const Image8& image, std::string& error) {
    if (image.width <= 0 || image.height <= 0) {
        error = "empty image (" + std::to_string(image.width) + "x" + std::to_string(image.height) + ")";
        return false;
    }
    if (image.channels != 1 && image.channels != 4) {
        error = "unsupported channel count " + std::to_string(image.channels) + " (expected 1 or 4)";
        return false;
    }
    const size_t expected = size_t(image.width) * size_t(image.height) * size_t(image.channels);
    if (image.pixels.size() != expected) {
        error = "pixel buffer holds " + std::to_string(image.pixels.size()) + " bytes, expected " +
                std::to_string(expected);
        return false;
    }
    return true;
}

bool writeImpl(const std::string& path, const Image8& image, std::string& error) {
    auto out = OIIO::ImageOutput::create("png");
    if (!out) {
        error = errorText(OIIO::geterror());
        return false;
    }
    OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::UINT8, image.pixels.data()) || !out->close()) {
        error = errorText(out->geterror());
        return false;
    }
    return true;
}

bool readImpl(const std::string& path, Image8& image, std::string& error) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) {
        error = errorText(OIIO::geterror());
        return false;
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.depth != 1) {
        error = "unsupported image layout " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + "x" +
                std::to_string(spec.nchannels);
        return false;
    }
    Image8 result;
    result.width = spec.width;
    result.height = spec.height;
    result.channels = spec.nchannels;
    result.pixels.resize(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, result.pixels.data())) {
        error = errorText(in->geterror());
        return false;
    }
    in->close();
    image = std::move(result);
    return true;
}

}  // namespace

bool writePng(const std::string& path, const Image8& image, std::string& error) {
    std::string why;
    if (!validImage(image, why)) {
        error = "writePng " + path + ": " + why;
        return false;
    }
    try {
        if (writeImpl(path, image, why)) return true;
    } catch (const std::exception& e) {
        why = errorText(e.what());
    } catch (...) {
        why = "unknown exception";
    }
    error = "writePng " + path + ": " + why;
    return false;
}

bool readPng(const std::string& path, Image8& image, std::string& error) {
    std::string why;
    try {
        if (readImpl(path, image, why)) return true;
    } catch (const std::exception& e) {
        why = errorText(e.what());
    } catch (...) {
        why = "unknown exception";
    }
    error = "readPng " + path + ": " + why;
    return false;
}

}  // namespace svgen
