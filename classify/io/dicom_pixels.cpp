#include "classify/io/dicom_pixels.h"

#include <gdcmImageReader.h>

#include <cstring>
#include <filesystem>
#include <new>
#include <vector>

#include "classify/error.h"
#include "classify/io/contained_process.h"

namespace tfwb {
namespace {

template <class Raw, class Stored>
void unpack(std::span<const std::byte> buffer, std::span<std::byte> out, const DicomFileHeader& h, bool invert) {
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

namespace {

// What GDCM's reading of a file says, written by the contained child (contained_process.h) into
// the shared buffer ahead of the decoded pixels; `started` is set before GDCM reads it, so a file
// still `started` when the child died is the one GDCM stopped on.
struct DecodedImage {
  enum class Stage : std::uint32_t { pending, started, not_read, read, decoded, not_decoded };
  Stage stage = Stage::pending;
  std::uint32_t columns = 0, rows = 0, bits_allocated = 0, samples = 0;
  std::uint64_t buffer_length = 0;
};
// Files decoded by one child: as many as fit this many bytes of raw pixels (one at least).
constexpr std::size_t kChildBytes = std::size_t{64} << 20;

// GDCM's part: read the file, and when the image is what the header says, decode it into `pixels`.
void decode_with_gdcm(const DicomFileHeader& h, DecodedImage& info, std::span<std::byte> pixels) {
  gdcm::ImageReader reader;
  reader.SetFileName(h.path.c_str());
  info.stage = DecodedImage::Stage::not_read;
  if (!reader.Read()) return;
  const gdcm::Image& image = reader.GetImage();
  const gdcm::PixelFormat& format = image.GetPixelFormat();
  info.columns = image.GetColumns(), info.rows = image.GetRows();
  info.bits_allocated = format.GetBitsAllocated(), info.samples = format.GetSamplesPerPixel();
  info.buffer_length = image.GetBufferLength();
  info.stage = DecodedImage::Stage::read;
  if (info.columns != h.columns || info.rows != h.rows || info.bits_allocated != h.bits_allocated || info.samples != 1 ||
      info.buffer_length != pixels.size())
    return;
  const gdcm::TransferSyntax& syntax = reader.GetFile().GetHeader().GetDataSetTransferSyntax();
  const gdcm::DataElement& element = reader.GetFile().GetDataSet().GetDataElement(gdcm::Tag(0x7fe0, 0x0010));
  const gdcm::ByteValue* raw = element.GetByteValue();
  const bool little_endian = syntax.GetSwapCode() == gdcm::SwapCode::LittleEndian;
  if (!syntax.IsEncapsulated() && little_endian && raw && raw->GetLength() >= pixels.size()) {
    // Uncompressed little-endian: the element's bytes are the pixels. GetBuffer would copy them
    // through its raw codec at about 8 ms a slice. Big-endian files go through GetBuffer.
    std::memcpy(pixels.data(), raw->GetPointer(), pixels.size());
    info.stage = DecodedImage::Stage::decoded;
  } else {
    info.stage = image.GetBuffer(reinterpret_cast<char*>(pixels.data())) ? DecodedImage::Stage::decoded
                                                                          : DecodedImage::Stage::not_decoded;
  }
}

std::size_t raw_bytes(const DicomFileHeader& h) { return h.rows * h.columns * h.frames * (h.bits_allocated / 8); }

// The errors GDCM's reading of `h` gave, as `info` holds them, then its stored values into `out`.
void unpack_decoded(const DicomFileHeader& h, const DecodedImage& info, std::span<const std::byte> buffer,
                    std::span<std::byte> out) {
  const ScalarType stored = dicom_stored_type(h);
  const std::size_t expected = raw_bytes(h);
  if (info.stage == DecodedImage::Stage::not_read)
    throw Error(h.path, "", "GDCM cannot read the image (a damaged file or an unknown encoding)");
  if (info.columns != h.columns || info.rows != h.rows || info.bits_allocated != h.bits_allocated || info.samples != 1)
    throw Error(h.path, "", "the decoded image is " + std::to_string(info.columns) + " x " + std::to_string(info.rows) +
                                " of " + std::to_string(info.bits_allocated) + " bits, not what its header says");
  if (info.buffer_length != expected || out.size() != h.rows * h.columns * h.frames * scalar_size(stored))
    throw Error(h.path, "PixelData", "the pixel data hold " + std::to_string(info.buffer_length) + " bytes, not the " +
                                         std::to_string(expected) + " its header declares");
  if (info.stage != DecodedImage::Stage::decoded)
    throw Error(h.path, "PixelData", "GDCM cannot decode the pixel data (" + h.transfer_syntax + "): the stream is corrupt");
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

// Files [first, last) decoded by one contained child into a shared buffer (their DecodedImage
// records, then their raw pixels one after the other), then unpacked into `out` (theirs only).
void decode_in_one_child(std::span<const DicomFileHeader> files, std::size_t first, std::size_t last,
                         std::span<std::byte> out, std::size_t out_bytes_each) {
  const std::size_t n = last - first;
  std::vector<std::size_t> at(n + 1, n * sizeof(DecodedImage));
  for (std::size_t i = 0; i < n; ++i) at[i + 1] = at[i] + raw_bytes(files[first + i]);
  SharedBuffer shared(at[n]);
  DecodedImage* infos = new (shared.bytes().data()) DecodedImage[n];
  const auto pixels = [&](std::size_t i) { return shared.bytes().subspan(at[i], at[i + 1] - at[i]); };
  // GDCM holds a file's bytes and a decoded copy at a time: a few times both, and some room.
  std::size_t allowance = std::size_t{256} << 20;
  for (std::size_t i = 0; i < n; ++i) {
    std::error_code ec;
    allowance += 4 * (static_cast<std::size_t>(std::filesystem::file_size(files[first + i].path, ec)) + raw_bytes(files[first + i]));
  }
  const ContainedEnd end = run_contained([&] {
    for (std::size_t i = 0; i < n; ++i) {
      infos[i].stage = DecodedImage::Stage::started;
      decode_with_gdcm(files[first + i], infos[i], pixels(i));
    }
  }, allowance);
  for (std::size_t i = 0; i < n; ++i) {
    const DicomFileHeader& h = files[first + i];
    if (infos[i].stage == DecodedImage::Stage::started || (!end.completed && infos[i].stage == DecodedImage::Stage::pending))
      throw Error(h.path, "PixelData", "GDCM stopped while decoding the image (" + end.how_it_ended() + "): the file is damaged");
    unpack_decoded(h, infos[i], pixels(i), out.subspan((first + i) * out_bytes_each, out_bytes_each));
  }
}

}  // namespace

void decode_dicom_pixels(std::span<const DicomFileHeader> files, std::span<std::byte> out,
                         const std::function<void(std::size_t)>& progress) {
  if (files.empty()) return;
  const std::size_t each = out.size() / files.size();
  std::size_t first = 0;
  while (first < files.size()) {
    std::size_t last = first + 1, bytes = raw_bytes(files[first]);
    while (last < files.size() && bytes + raw_bytes(files[last]) <= kChildBytes) bytes += raw_bytes(files[last++]);
    decode_in_one_child(files, first, last, out, each);
    first = last;
    if (progress) progress(first);
  }
}

}  // namespace tfwb
