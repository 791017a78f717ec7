#include "classify/io/dicom_pixels.h"

#include <gdcmImageReader.h>

#include <cstring>
#include <vector>

#include "classify/error.h"

namespace tfwb {
namespace {

template <class Raw, class Stored>
void unpack(const std::vector<char>& buffer, std::span<std::byte> out, const DicomFileHeader& h, bool invert) {
  const std::size_t n = out.size() / sizeof(Stored);
  const unsigned shift = h.high_bit + 1 - h.bits_stored;
  const std::uint64_t mask = h.bits_stored >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << h.bits_stored) - 1;
  const bool is_signed = h.pixel_representation == 1;
  const std::int64_t lo = dicom_stored_min(h), hi = dicom_stored_max(h);
  Stored* dst = reinterpret_cast<Stored*>(out.data());
  for (std::size_t i = 0; i < n; ++i) {
    Raw raw;
    std::memcpy(&raw, buffer.data() + i * sizeof(Raw), sizeof(Raw));
    const std::uint64_t bits = (static_cast<std::uint64_t>(raw) >> shift) & mask;
    std::int64_t v = static_cast<std::int64_t>(bits);
    if (is_signed && (bits >> (h.bits_stored - 1)) & 1u) v -= static_cast<std::int64_t>(mask) + 1;
    if (invert) v = hi + lo - v;
    dst[i] = static_cast<Stored>(v);
  }
}

}  // namespace

ScalarType dicom_stored_type(const DicomFileHeader& h) {
  if (h.samples_per_pixel != 1 || (h.photometric != "MONOCHROME1" && h.photometric != "MONOCHROME2"))
    throw Error(h.path, "PhotometricInterpretation",
                "a " + (h.photometric.empty() ? std::string("colour") : h.photometric) +
                    " image; tfwb reads grey-scale (MONOCHROME1/2) volumes");
  if ((h.bits_allocated != 8 && h.bits_allocated != 16 && h.bits_allocated != 32) || h.bits_stored == 0 ||
      h.bits_stored > h.bits_allocated || h.high_bit + 1 < h.bits_stored || h.high_bit >= h.bits_allocated)
    throw Error(h.path, "BitsAllocated",
                "unsupported pixel layout: BitsAllocated " + std::to_string(h.bits_allocated) + ", BitsStored " +
                    std::to_string(h.bits_stored) + ", HighBit " + std::to_string(h.high_bit));
  const bool is_signed = h.pixel_representation == 1;
  if (h.bits_stored <= 8) return is_signed ? ScalarType::I8 : ScalarType::U8;
  if (h.bits_stored <= 16) return is_signed ? ScalarType::I16 : ScalarType::U16;
  return is_signed ? ScalarType::I32 : ScalarType::U32;
}

std::int64_t dicom_stored_min(const DicomFileHeader& h) {
  return h.pixel_representation == 1 ? -(std::int64_t{1} << (h.bits_stored - 1)) : 0;
}

std::int64_t dicom_stored_max(const DicomFileHeader& h) {
  return h.pixel_representation == 1 ? (std::int64_t{1} << (h.bits_stored - 1)) - 1 : (std::int64_t{1} << h.bits_stored) - 1;
}

void decode_dicom_pixels(const DicomFileHeader& h, std::span<std::byte> out) {
  const ScalarType stored = dicom_stored_type(h);
  gdcm::ImageReader reader;
  reader.SetFileName(h.path.c_str());
  if (!reader.Read()) throw Error(h.path, "", "GDCM cannot read the image (a damaged file or an unknown encoding)");
  const gdcm::Image& image = reader.GetImage();
  const gdcm::PixelFormat& format = image.GetPixelFormat();
  if (image.GetColumns() != h.columns || image.GetRows() != h.rows || format.GetBitsAllocated() != h.bits_allocated ||
      format.GetSamplesPerPixel() != 1)
    throw Error(h.path, "", "the decoded image is " + std::to_string(image.GetColumns()) + " x " +
                                std::to_string(image.GetRows()) + " of " + std::to_string(format.GetBitsAllocated()) +
                                " bits, not what its header says");
  const std::size_t expected = h.rows * h.columns * h.frames * (h.bits_allocated / 8);
  if (image.GetBufferLength() != expected || out.size() != h.rows * h.columns * h.frames * scalar_size(stored))
    throw Error(h.path, "PixelData", "the pixel data hold " + std::to_string(image.GetBufferLength()) + " bytes, not the " +
                                         std::to_string(expected) + " its header declares");
  std::vector<char> buffer(expected);
  const gdcm::TransferSyntax& syntax = reader.GetFile().GetHeader().GetDataSetTransferSyntax();
  const gdcm::DataElement& pixels = reader.GetFile().GetDataSet().GetDataElement(gdcm::Tag(0x7fe0, 0x0010));
  const gdcm::ByteValue* raw = pixels.GetByteValue();
  const bool little_endian = syntax.GetSwapCode() == gdcm::SwapCode::LittleEndian;
  if (!syntax.IsEncapsulated() && little_endian && raw && raw->GetLength() >= expected) {
    // Uncompressed little-endian: the element's bytes are the pixels. GetBuffer would copy them
    // through its raw codec at about 8 ms a slice. Big-endian files go through GetBuffer.
    std::memcpy(buffer.data(), raw->GetPointer(), expected);
  } else if (!image.GetBuffer(buffer.data())) {
    throw Error(h.path, "PixelData", "GDCM cannot decode the pixel data (" + h.transfer_syntax + "): the stream is corrupt");
  }
  const bool invert = h.photometric == "MONOCHROME1";
  // Stored types follow BitsStored; the raw container follows BitsAllocated.
  const bool s = h.pixel_representation == 1;
  if (h.bits_allocated == 8) {
    s ? unpack<std::uint8_t, std::int8_t>(buffer, out, h, invert) : unpack<std::uint8_t, std::uint8_t>(buffer, out, h, invert);
  } else if (h.bits_allocated == 16) {
    if (h.bits_stored <= 8) s ? unpack<std::uint16_t, std::int8_t>(buffer, out, h, invert) : unpack<std::uint16_t, std::uint8_t>(buffer, out, h, invert);
    else s ? unpack<std::uint16_t, std::int16_t>(buffer, out, h, invert) : unpack<std::uint16_t, std::uint16_t>(buffer, out, h, invert);
  } else if (h.bits_allocated == 32) {
    if (h.bits_stored <= 8) s ? unpack<std::uint32_t, std::int8_t>(buffer, out, h, invert) : unpack<std::uint32_t, std::uint8_t>(buffer, out, h, invert);
    else if (h.bits_stored <= 16) s ? unpack<std::uint32_t, std::int16_t>(buffer, out, h, invert) : unpack<std::uint32_t, std::uint16_t>(buffer, out, h, invert);
    else s ? unpack<std::uint32_t, std::int32_t>(buffer, out, h, invert) : unpack<std::uint32_t, std::uint32_t>(buffer, out, h, invert);
  }
}

}  // namespace tfwb
