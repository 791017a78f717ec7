#include "classify/io/volume_readers.h"

#include "classify/io/dicom_reader.h"
#include "classify/io/dicom_series.h"
#include "classify/io/metaimage_reader.h"
#include "classify/io/nifti_reader.h"
#include "classify/io/nrrd_reader.h"
#include "classify/io/slc_reader.h"
#include "classify/io/text_parse.h"
#include "classify/io/vti_reader.h"
#include "classify/io/vtk_legacy_reader.h"

namespace tfwb {

const std::vector<VolumeReader>& volume_readers() {
  static const std::vector<VolumeReader> readers{
      {"NRRD", {".nrrd", ".nhdr"}, [](const std::string& path, const ReadOptions&) { return read_nrrd(path); }},
      {"NIfTI-1", {".nii", ".nii.gz", ".hdr", ".hdr.gz", ".img", ".img.gz"},
       [](const std::string& path, const ReadOptions&) { return read_nifti(path); }},
      {"MetaImage", {".mhd", ".mha"}, [](const std::string& path, const ReadOptions&) { return read_metaimage(path); }},
      {"VTK legacy", {".vtk"}, read_vtk_legacy},
      {"VolVis SLC", {".slc"}, [](const std::string& path, const ReadOptions&) { return read_slc(path); }},
      {"VTK XML image data", {".vti"}, read_vti},
      // A folder, a DICOMDIR, or files of any name (I10, IM-0001-0001) that start like DICOM.
      {"DICOM", {".dcm", ".dicom", ".ima"}, read_dicom, looks_like_dicom},
  };
  return readers;
}

const VolumeReader* reader_for(std::string_view path) {
  for (const VolumeReader& reader : volume_readers())
    for (std::string_view suffix : reader.suffixes)
      if (iends_with(path, suffix)) return &reader;
  return nullptr;
}

const VolumeReader* reader_recognising(const std::string& path) {
  if (const VolumeReader* reader = reader_for(path)) return reader;
  for (const VolumeReader& reader : volume_readers())
    if (reader.recognises && reader.recognises(path)) return &reader;
  return nullptr;
}

std::string known_suffixes() {
  std::vector<std::string_view> all;
  for (const VolumeReader& reader : volume_readers()) all.insert(all.end(), reader.suffixes.begin(), reader.suffixes.end());
  return join_list(all, ", ", " or ");
}

}  // namespace tfwb
