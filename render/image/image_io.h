#pragma once
// Image files: PNG (8 or 16 bits per channel, for people and for measurement) and PFM (32-bit
// float, for measurement). Writes go through write_file_atomic: a failure never leaves a
// half-written file. Values are linear, written without gamma.
#include <filesystem>

#include "render/image/image.h"

namespace tfwb {

enum class PngDepth { Bits8 = 8, Bits16 = 16 };

// RGBA PNG with straight (non-associated) alpha, as PNG specifies: colour = C / alpha where
// alpha > 0, else 0. Values are clamped to [0, 1] and rounded to the nearest code.
void write_png(const std::filesystem::path& path, const RgbaImage& image, PngDepth depth = PngDepth::Bits8);
// Reads a PNG (8 or 16 bits, grey, RGB or RGBA) into premultiplied RGBA. Throws tfwb::Error.
RgbaImage read_png(const std::filesystem::path& path);

// Colour PFM ("PF", little-endian, rows bottom to top) of the premultiplied RGB channels; alpha
// is not stored (write an image composited over its background to keep what people see).
void write_pfm(const std::filesystem::path& path, const RgbaImage& image);
// Grey PFM ("Pf", same layout) of the alpha channel: with write_pfm, the whole premultiplied image.
void write_pfm_alpha(const std::filesystem::path& path, const RgbaImage& image);
// Reads a colour ("PF") or grey ("Pf") PFM of either byte order; alpha is 1. Throws tfwb::Error.
RgbaImage read_pfm(const std::filesystem::path& path);

}  // namespace tfwb
