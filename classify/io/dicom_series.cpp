#include "classify/io/dicom_series.h"

#include <gdcmMediaStorage.h>
#include <gdcmReader.h>
#include <gdcmSequenceOfItems.h>
#include <gdcmStringFilter.h>
#include <gdcmTrace.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <map>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/contained_process.h"
#include "classify/io/text_parse.h"

namespace fs = std::filesystem;

namespace tfwb {
namespace {

constexpr std::size_t kMaxFilesInFolder = 100000;  // a folder tree larger than any scan

void quiet_gdcm() {
  static const bool once = [] {
    gdcm::Trace::DebugOff();
    gdcm::Trace::WarningOff();
    gdcm::Trace::ErrorOff();
    return true;
  }();
  (void)once;
}

// The values of a backslash-separated DICOM string, trimmed of spaces and NULs.
std::vector<std::string> values_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\\', start), text.size());
    std::string_view item(text.data() + start, end - start);
    while (!item.empty() && (item.back() == ' ' || item.back() == '\0')) item.remove_suffix(1);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    out.emplace_back(item);
    start = end + 1;
  }
  return out;
}

std::optional<std::vector<double>> numbers_of(const std::string& text, std::size_t count) {
  const std::vector<std::string> items = values_of(text);
  if (items.size() < count) return std::nullopt;
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) {
    const std::optional<double> v = parse_double(items[i]);
    if (!v) return std::nullopt;
    out.push_back(*v);
  }
  return out;
}

class Header {
 public:
  explicit Header(const gdcm::File& file) { filter_.SetFile(file); }
  std::string text(std::uint16_t group, std::uint16_t element) {
    const std::vector<std::string> items = values_of(filter_.ToString(gdcm::Tag(group, element)));
    return items.empty() ? std::string() : items[0];
  }
  std::string all(std::uint16_t group, std::uint16_t element) { return filter_.ToString(gdcm::Tag(group, element)); }
  std::optional<double> number(std::uint16_t group, std::uint16_t element) {
    const auto v = numbers_of(all(group, element), 1);
    return v ? std::optional<double>((*v)[0]) : std::nullopt;
  }
  std::size_t count(std::uint16_t group, std::uint16_t element, std::size_t fallback) {
    const std::optional<double> v = number(group, element);
    return v && *v >= 0 && *v < 1e9 ? static_cast<std::size_t>(*v) : fallback;
  }

 private:
  gdcm::StringFilter filter_;
};

std::optional<DicomSliceGeometry> geometry_of(Header& h) {
  const auto position = numbers_of(h.all(0x0020, 0x0032), 3);
  const auto orientation = numbers_of(h.all(0x0020, 0x0037), 6);
  const auto spacing = numbers_of(h.all(0x0028, 0x0030), 2);
  if (!position || !orientation || !spacing) return std::nullopt;
  DicomSliceGeometry g;
  g.position = {(*position)[0], (*position)[1], (*position)[2]};
  g.row = {(*orientation)[0], (*orientation)[1], (*orientation)[2]};
  g.column = {(*orientation)[3], (*orientation)[4], (*orientation)[5]};
  g.spacing_y = (*spacing)[0];
  g.spacing_x = (*spacing)[1];
  return g;
}

DicomFileHeader header_of(const gdcm::File& file, const fs::path& path) {
  Header h(file);
  DicomFileHeader out;
  out.path = path.string();
  out.name = path.filename().string();
  out.series_uid = h.text(0x0020, 0x000e);
  out.series_number = h.text(0x0020, 0x0011);
  out.modality = h.text(0x0008, 0x0060);
  out.description = h.text(0x0008, 0x103e);
  out.rescale_type = h.text(0x0028, 0x1054);
  out.photometric = h.text(0x0028, 0x0004);
  out.transfer_syntax = h.text(0x0002, 0x0010);
  out.rows = h.count(0x0028, 0x0010, 0);
  out.columns = h.count(0x0028, 0x0011, 0);
  out.frames = h.count(0x0028, 0x0008, 1);
  out.samples_per_pixel = h.count(0x0028, 0x0002, 1);
  out.bits_allocated = static_cast<unsigned>(h.count(0x0028, 0x0100, 0));
  out.bits_stored = static_cast<unsigned>(h.count(0x0028, 0x0101, out.bits_allocated));
  out.high_bit = static_cast<unsigned>(h.count(0x0028, 0x0102, out.bits_stored ? out.bits_stored - 1 : 0));
  out.pixel_representation = static_cast<unsigned>(h.count(0x0028, 0x0103, 0));
  out.geometry = geometry_of(h);
  out.slope = h.number(0x0028, 0x1053).value_or(1.0);
  out.intercept = h.number(0x0028, 0x1052).value_or(0.0);
  out.window_center = h.number(0x0028, 0x1050);
  out.window_width = h.number(0x0028, 0x1051);
  out.padding_value = h.number(0x0028, 0x0120);
  return out;
}

// The files a DICOMDIR's records name, resolved beside it (as written, else by their last
// component in the DICOMDIR's own folder, where copied series often end up flattened).
std::vector<fs::path> dicomdir_files(const gdcm::File& file, const fs::path& dicomdir) {
  std::vector<fs::path> out;
  const gdcm::DataSet& ds = file.GetDataSet();
  const gdcm::Tag records(0x0004, 0x1220);
  if (!ds.FindDataElement(records)) return out;
  gdcm::SmartPointer<gdcm::SequenceOfItems> items = ds.GetDataElement(records).GetValueAsSQ();
  if (!items) return out;
  const fs::path folder = dicomdir.parent_path();
  for (gdcm::SequenceOfItems::SizeType i = 1; i <= items->GetNumberOfItems(); ++i) {
    const gdcm::DataSet& record = items->GetItem(i).GetNestedDataSet();
    const gdcm::Tag id(0x0004, 0x1500);
    if (!record.FindDataElement(id)) continue;
    const gdcm::ByteValue* value = record.GetDataElement(id).GetByteValue();
    if (!value) continue;
    fs::path relative;
    for (const std::string& part : values_of(std::string(value->GetPointer(), value->GetLength())))
      if (!part.empty()) relative /= part;
    if (relative.empty()) continue;
    if (fs::is_regular_file(folder / relative)) out.push_back(folder / relative);
    else if (fs::is_regular_file(folder / relative.filename())) out.push_back(folder / relative.filename());
    else throw Error(dicomdir.string(), "", "the DICOMDIR names " + relative.string() + ", which is not there");
  }
  return out;
}

struct Reading {
  std::vector<DicomFileHeader> images;
  std::vector<std::string> not_dicom, not_images, dicomdirs;
};

enum class FileKind { not_dicom, dicomdir, not_image, image };

struct FileRead {
  FileKind kind = FileKind::not_dicom;
  DicomFileHeader header;          // for not_image and image
  std::vector<fs::path> targets;   // the files a DICOMDIR names, when asked for
};

// GDCM's reading of one file up to its pixel data, and what tfwb takes from it.
FileRead read_file_header(const fs::path& path, bool want_targets) {
  FileRead out;
  gdcm::Reader reader;
  reader.SetFileName(path.string().c_str());
  if (!reader.ReadUpToTag(gdcm::Tag(0x7fe0, 0x0010))) return out;
  gdcm::MediaStorage storage;
  storage.SetFromFile(reader.GetFile());
  if (storage == gdcm::MediaStorage::MediaStorageDirectoryStorage) {
    out.kind = FileKind::dicomdir;
    if (want_targets) out.targets = dicomdir_files(reader.GetFile(), path);
    return out;
  }
  out.header = header_of(reader.GetFile(), path);
  out.kind = out.header.rows == 0 || out.header.columns == 0 ? FileKind::not_image : FileKind::image;
  return out;
}

// Reads the files' headers; sorts each into images, not DICOM, DICOM without an image. GDCM
// reads them all in one contained child first (contained_process.h), so that a file GDCM aborts
// on is an Error naming it rather than the end of tfwb. `dicomdir_targets`: where a DICOMDIR's
// records go (one file given), or nullptr.
void read_headers(const std::vector<fs::path>& files, Reading& reading, std::vector<fs::path>* dicomdir_targets) {
  std::vector<fs::path> dicom;
  for (const fs::path& path : files) {
    if (looks_like_dicom(path.string())) dicom.push_back(path);
    else reading.not_dicom.push_back(path.filename().string());
  }
  const bool want_targets = dicomdir_targets != nullptr;
  // A header takes a few times its file's bytes at most; an element that declares more than the
  // file holds would make GDCM allocate all it declares (up to 4 GiB) before finding it short.
  std::uintmax_t largest = 0;
  for (const fs::path& path : dicom) {
    std::error_code ec;
    largest = std::max(largest, fs::file_size(path, ec));
  }
  const std::size_t allowance = (std::size_t{32} << 20) + 4 * static_cast<std::size_t>(largest);
  require_contained_reads(
      dicom.size(), [&](std::size_t i) { return dicom[i].string(); }, "GDCM", "its header", allowance,
      [&](std::size_t i) { (void)read_file_header(dicom[i], want_targets); });
  for (const fs::path& path : dicom) {
    FileRead read = read_file_header(path, want_targets);
    switch (read.kind) {
      case FileKind::not_dicom: reading.not_dicom.push_back(path.filename().string()); break;
      case FileKind::dicomdir:
        if (dicomdir_targets) *dicomdir_targets = std::move(read.targets);
        reading.dicomdirs.push_back(path.filename().string());
        break;
      case FileKind::not_image: reading.not_images.push_back(read.header.name); break;
      case FileKind::image: reading.images.push_back(std::move(read.header)); break;
    }
  }
}

std::string some_names(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < 5; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > 5) out += " and " + std::to_string(names.size() - 5) + " more";
  return out;
}

std::vector<std::string> skipped_notes(const Reading& reading) {
  std::vector<std::string> notes;
  if (!reading.not_dicom.empty())
    notes.push_back("skipped " + std::to_string(reading.not_dicom.size()) + " file(s) that are not DICOM: " +
                    some_names(reading.not_dicom));
  if (!reading.dicomdirs.empty())
    notes.push_back("skipped the DICOMDIR " + some_names(reading.dicomdirs) + " (a media directory, no image)");
  if (!reading.not_images.empty())
    notes.push_back("skipped " + std::to_string(reading.not_images.size()) + " DICOM file(s) without an image: " +
                    some_names(reading.not_images));
  return notes;
}

std::vector<DicomSeries> group(std::vector<DicomFileHeader> images) {
  std::map<std::pair<std::string, std::string>, DicomSeries> by_key;
  for (DicomFileHeader& image : images) {
    DicomSeries& s = by_key[{image.series_uid, image.series_number}];
    if (s.files.empty()) {
      s.uid = image.series_uid, s.number = image.series_number, s.modality = image.modality;
      s.description = image.description, s.rows = image.rows, s.columns = image.columns;
    }
    s.files.push_back(std::move(image));
  }
  std::vector<DicomSeries> out;
  for (auto& [key, s] : by_key) {
    std::sort(s.files.begin(), s.files.end(), [](const DicomFileHeader& a, const DicomFileHeader& b) { return a.path < b.path; });
    out.push_back(std::move(s));
  }
  std::stable_sort(out.begin(), out.end(), [](const DicomSeries& a, const DicomSeries& b) {
    const double na = parse_double(a.number).value_or(1e300), nb = parse_double(b.number).value_or(1e300);
    return na != nb ? na < nb : a.uid < b.uid;
  });
  return out;
}

std::vector<fs::path> folder_files(const fs::path& folder, bool recursive) {
  std::vector<fs::path> files;
  const auto take = [&](const fs::directory_entry& entry) {
    std::error_code ec;
    if (!entry.is_regular_file(ec)) return;
    if (files.size() == kMaxFilesInFolder)
      throw Error(folder.string(), "", "the folder holds more than " + std::to_string(kMaxFilesInFolder) + " files; open a folder of one series");
    files.push_back(entry.path());
  };
  std::error_code ec;
  if (recursive)
    for (const auto& entry : fs::recursive_directory_iterator(folder, fs::directory_options::skip_permission_denied, ec)) take(entry);
  else
    for (const auto& entry : fs::directory_iterator(folder, ec)) take(entry);
  if (ec) throw Error(folder.string(), "", "cannot list the folder: " + ec.message());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

bool looks_like_dicom(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return true;
  if (!fs::is_regular_file(path, ec)) return false;
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 132> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  const std::streamsize got = in.gcount();
  if (got == 132 && head[128] == 'D' && head[129] == 'I' && head[130] == 'C' && head[131] == 'M') return true;
  if (got < 8) return false;
  // A raw dataset: its first tag is in group 0x0002 or 0x0008, little-endian, a small element.
  const unsigned group = head[0] | (head[1] << 8), element = head[2] | (head[3] << 8);
  return (group == 0x0002 || group == 0x0008) && element < 0x0200;
}

DicomScan scan_dicom(const std::string& path) {
  quiet_gdcm();
  const fs::path given(path);
  std::error_code ec;
  if (!fs::exists(given, ec)) throw Error(path, "", "no such file or folder");
  Reading reading;
  std::optional<std::string> only_file;  // a file of a series was given: keep its series
  if (fs::is_directory(given, ec)) {
    read_headers(folder_files(given, true), reading, nullptr);
  } else {
    require_regular_file(given);
    std::vector<fs::path> targets;
    read_headers({given}, reading, &targets);
    if (!reading.dicomdirs.empty()) {
      reading = {};
      read_headers(targets, reading, nullptr);
    } else if (reading.images.empty()) {
      throw Error(path, "", reading.not_dicom.empty() ? "a DICOM file without an image (no Rows/Columns)" : "not a DICOM file");
    } else {
      only_file = reading.images[0].path;
      reading = {};
      read_headers(folder_files(given.parent_path().empty() ? fs::path(".") : given.parent_path(), false), reading, nullptr);
    }
  }
  DicomScan scan;
  scan.notes = skipped_notes(reading);
  if (reading.images.empty())
    throw Error(path, "", fs::is_directory(given, ec)
                              ? (reading.not_dicom.empty() && reading.dicomdirs.empty() && reading.not_images.empty()
                                     ? std::string("the folder is empty")
                                     : "the folder holds no DICOM image (" + some_names(reading.not_dicom) + ")")
                              : std::string("the DICOMDIR names no image"));
  scan.series = group(std::move(reading.images));
  if (only_file) {
    std::erase_if(scan.series, [&](const DicomSeries& s) {
      return std::none_of(s.files.begin(), s.files.end(), [&](const DicomFileHeader& f) {
        return fs::equivalent(f.path, *only_file, ec);
      });
    });
    scan.notes.clear();  // the other files of the folder are not what was asked for
  }
  return scan;
}

std::string describe_series(const DicomSeries& s) {
  std::string line = s.uid.empty() ? std::string("(no SeriesInstanceUID)") : s.uid;
  if (!s.number.empty()) line += " (number " + s.number + ")";
  line += ": " + (s.modality.empty() ? std::string("?") : s.modality);
  if (!s.description.empty()) line += " '" + s.description + "'";
  line += ", " + std::to_string(s.columns) + " x " + std::to_string(s.rows) + ", " + std::to_string(s.files.size()) +
          (s.files.size() == 1 ? " slice" : " slices");
  return line;
}

const DicomSeries& choose_series(const DicomScan& scan, const std::string& choice, const std::string& source) {
  if (choice.empty()) {
    if (scan.series.size() == 1) return scan.series[0];
    std::string list;
    for (std::size_t i = 0; i < scan.series.size(); ++i)
      list += "\n  " + std::to_string(i + 1) + ". " + describe_series(scan.series[i]);
    throw Error(source, "", "holds " + std::to_string(scan.series.size()) +
                                " series; choose one with --series N or --series UID (tfwb info lists them):" + list);
  }
  for (const DicomSeries& s : scan.series)
    if (s.uid == choice) return s;
  const std::optional<std::int64_t> n = parse_int64(choice);
  if (n && *n >= 1 && static_cast<std::uint64_t>(*n) <= scan.series.size()) return scan.series[static_cast<std::size_t>(*n - 1)];
  throw Error(source, "--series", "no series '" + choice + "' here: give a number from 1 to " +
                                      std::to_string(scan.series.size()) + " or one of the UIDs tfwb info lists");
}

}  // namespace tfwb
