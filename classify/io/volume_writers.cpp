#include "classify/io/volume_writers.h"

#include "classify/io/nifti_writer.h"
#include "classify/io/nrrd_writer.h"
#include "classify/io/text_parse.h"
#include "classify/io/vti_writer.h"

namespace tfwb {

const std::vector<VolumeWriter>& volume_writers() {
  static const std::vector<VolumeWriter> writers{
      {"NRRD", {".nrrd", ".nhdr"},
       [](const Volume& volume, const std::string& path, const WriteOptions& options) {
         NrrdWriteOptions nrrd;
         nrrd.encoding = options.compress ? NrrdWriteOptions::Encoding::Gzip : NrrdWriteOptions::Encoding::Raw;
         write_nrrd(volume, path, nrrd);
       }},
      {"NIfTI-1", {".nii", ".nii.gz"}, write_nifti},
      {"VTK XML image data", {".vti"}, write_vti},
  };
  return writers;
}

const VolumeWriter* writer_for(std::string_view path) {
  for (const VolumeWriter& writer : volume_writers())
    for (std::string_view suffix : writer.suffixes)
      if (iends_with(path, suffix)) return &writer;
  return nullptr;
}

std::string known_output_suffixes() {
  std::vector<std::string_view> all;
  for (const VolumeWriter& writer : volume_writers()) all.insert(all.end(), writer.suffixes.begin(), writer.suffixes.end());
  return join_list(all, ", ", " or ");
}

}  // namespace tfwb
