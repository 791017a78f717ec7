// NIfTI-1 reader: .nii and .nii.gz (header and data in one file, magic "n+1"), and the
// .hdr + .img pair (magic "ni1"), each part optionally gzip-compressed.
#include <algorithm>
#include <cstring>
#include <filesystem>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/nifti_header.h"
#include "classify/io/nifti_reader.h"
#include "classify/io/text_parse.h"

namespace tfwb {
namespace {

// Gzip is recognised by its magic bytes, not by the file name: a NIfTI-1 file can never start
// with 1f 8b (its first four bytes are sizeof_hdr = 348 in either byte order). A gzip file stays
// compressed here: its header and its voxels are inflated straight to where they go, and inflating
// stops at the declared data, so a stream that holds more costs nothing (the rest is ignored, as
// niftilib and nibabel ignore bytes after the data).
struct FileContent {
  std::vector<std::byte> bytes;  // as stored
  bool was_gzip = false;
};
FileContent read_maybe_gzip(const std::string& path) {
  FileContent content{read_file_bytes(path), false};
  const auto& b = content.bytes;
  content.was_gzip = b.size() >= 2 && b[0] == std::byte{0x1f} && b[1] == std::byte{0x8b};
  return content;
}

// The first kNifti1HeaderBytes of the content (fewer when it holds fewer).
std::vector<std::byte> header_part(const FileContent& content, const std::string& path) {
  if (!content.was_gzip)
    return {content.bytes.begin(), content.bytes.begin() + static_cast<std::ptrdiff_t>(
                                                              std::min(content.bytes.size(), kNifti1HeaderBytes))};
  std::vector<std::byte> head(kNifti1HeaderBytes);
  head.resize(static_cast<std::size_t>(inflate_into(content.bytes, 0, head, path)));
  return head;
}

// `have`: the bytes of (decompressed) data the file holds, or at most holds.
void check_data_length(std::uint64_t have, const Nifti1Layout& layout, const std::string& data_path, bool gzip,
                       bool at_most = false) {
  const std::string what = std::string(at_most ? " bytes at most" : " bytes") + (gzip ? " once decompressed" : "");
  if (layout.data_offset > have)
    throw Error(data_path, "header field vox_offset (byte 108)",
                "vox_offset " + std::to_string(layout.data_offset) + " points past the end of the data (the file holds " +
                    std::to_string(have) + what + ")");
  if (have - layout.data_offset < layout.data_bytes)
    throw Error(data_path, "byte " + std::to_string(layout.data_offset),
                "voxel data is short: the header needs " + std::to_string(layout.data_bytes) + " bytes (" +
                    std::to_string(layout.dims[0]) + " x " + std::to_string(layout.dims[1]) + " x " +
                    std::to_string(layout.dims[2]) + " " + std::string(scalar_name(layout.type)) + ") from vox_offset " +
                    std::to_string(layout.data_offset) + ", the file holds " +
                    std::to_string(have - layout.data_offset) + (at_most ? " at most" : "") + " after it" +
                    (at_most ? " (gzip's deflate inflates 1032:1 at most)" : ""));
}

// The other half of a .hdr/.img pair: same stem, compressed or not.
std::string partner_path(const std::string& path, const char* from, const char* to) {
  const bool gz = iends_with(path, ".gz");
  const std::string stem = path.substr(0, path.size() - std::strlen(from) - (gz ? 3 : 0));
  const std::string same = stem + to + (gz ? ".gz" : "");
  const std::string other = stem + to + (gz ? "" : ".gz");
  std::error_code ec;
  if (!std::filesystem::exists(same, ec) && std::filesystem::exists(other, ec)) return other;
  return same;
}

bool is_pair_name(const std::string& path, const char* ext) {
  return iends_with(path, ext) || iends_with(path, std::string(ext) + ".gz");
}

}  // namespace

Volume read_nifti(const std::string& path) {
  const bool opened_image = is_pair_name(path, ".img");
  const std::string header_path = opened_image ? partner_path(path, ".img", ".hdr") : path;

  FileContent header_file = read_maybe_gzip(header_path);
  const Nifti1Header header = decode_nifti1_header(header_part(header_file, header_path), header_path);

  std::string data_path = header_path;
  FileContent data_file;
  if (header.single_file) {
    if (opened_image)
      throw Error(header_path, "header field magic (byte 344)",
                  "magic \"n+1\" says the data is inside this header file, not in " + path);
    data_file = std::move(header_file);
  } else {
    if (!is_pair_name(header_path, ".hdr"))
      throw Error(header_path, "header field magic (byte 344)",
                  "magic \"ni1\" says the data is in a separate .img file, but this is not a .hdr file");
    data_path = opened_image ? path : partner_path(header_path, ".hdr", ".img");
  }
  const Nifti1Layout layout = nifti1_layout(header, header_path);
  if (!header.single_file) data_file = read_maybe_gzip(data_path);

  // The length is checked before the volume is allocated: exactly for a plain file, within
  // deflate's limit for gzip, and then once more from what inflating found.
  const bool gzip = data_file.was_gzip;
  check_data_length(gzip ? max_inflated_bytes(data_file.bytes.size()) : data_file.bytes.size(), layout, data_path, gzip,
                    gzip);
  Volume volume(layout.dims, layout.type, layout.spacing_mm, layout.origin_mm, path);
  const auto out = volume.mutable_bytes();
  if (gzip)
    check_data_length(inflate_into(data_file.bytes, layout.data_offset, out, data_path), layout, data_path, true);
  else
    std::memcpy(out.data(), data_file.bytes.data() + layout.data_offset, layout.data_bytes);
  if (header.byte_order != host_endian()) swap_byte_order(out, scalar_size(layout.type));
  if (layout.scaled) volume.set_value_mapping(layout.slope, layout.inter);
  volume.mutable_metadata().space = layout.space;
  volume.mutable_metadata().axes = layout.axes;
  return volume;
}

}  // namespace tfwb
