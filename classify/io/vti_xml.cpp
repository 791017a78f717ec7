// Parsing a .vti file's XML with pugixml, around the raw bytes of its appended data.
#include "classify/io/vti_xml.h"

#include <algorithm>

#include "classify/error.h"

namespace tfwb {
namespace {
// Attribute values keep their line breaks, so that counting '\n' in the parsed buffer still
// gives line numbers; the reader splits them at any white space anyway.
constexpr unsigned kFlags = pugi::parse_default & ~pugi::parse_wconv_attribute;
}  // namespace

VtiXml::VtiXml(std::vector<std::byte>& file, const std::string& path)
    : path_(path), file_text_(reinterpret_cast<const char*>(file.data()), file.size()) {
  const std::size_t start = file_text_.find("<AppendedData");
  pugi::xml_parse_result result;
  std::size_t parsed_size = file.size();
  std::size_t data_start = 0;
  if (start == std::string_view::npos) {
    result = doc_.load_buffer_inplace(file.data(), file.size(), kFlags, pugi::encoding_utf8);
  } else {
    const std::size_t tag_end = file_text_.find('>', start);
    if (tag_end == std::string_view::npos)
      throw Error(path, line_at(start), "the <AppendedData> start tag is never closed by '>'");
    data_start = file_text_.find('_', tag_end);
    if (data_start == std::string_view::npos ||
        !std::all_of(file_text_.begin() + static_cast<std::ptrdiff_t>(tag_end) + 1,
                     file_text_.begin() + static_cast<std::ptrdiff_t>(data_start),
                     [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }))
      throw Error(path, line_at(tag_end), "<AppendedData> has no '_' before its data, as VTK's format requires");
    ++data_start;
    // The XML up to and with the AppendedData start tag, closed as the file closes it.
    parsed_size = tag_end + 1;
    prefix_.assign(file_text_.substr(0, parsed_size));
    if (prefix_[parsed_size - 2] != '/') prefix_ += "</AppendedData>";
    prefix_ += "</VTKFile>";
    result = doc_.load_buffer_inplace(prefix_.data(), prefix_.size(), kFlags, pugi::encoding_utf8);
  }
  if (!result) {
    const auto offset = static_cast<std::size_t>(std::max<std::ptrdiff_t>(result.offset, 0));
    if (offset >= parsed_size)
      throw Error(path, line_at(start),
                  "not well-formed XML: an element before <AppendedData> is not closed (" +
                      std::string(result.description()) + ")");
    throw Error(path, line_at(offset), "not well-formed XML: " + std::string(result.description()));
  }
  if (start != std::string_view::npos) {
    appended_ = doc_.document_element().child("AppendedData");  // parsed above, closed by </VTKFile>
    std::size_t data_end = file_text_.rfind("</AppendedData>");
    if (data_end == std::string_view::npos || data_end < data_start) data_end = file_text_.size();
    appended_data_ = file_text_.substr(data_start, data_end - data_start);
  }
}

std::string VtiXml::line_at(std::size_t offset) const {
  offset = std::min(offset, file_text_.size());
  return line_position(1 + static_cast<std::size_t>(std::count(
                               file_text_.begin(), file_text_.begin() + static_cast<std::ptrdiff_t>(offset), '\n')));
}

std::string VtiXml::at(pugi::xml_node node) const {
  const std::ptrdiff_t offset = node.offset_debug();
  std::string element = "<";  // appended, not concatenated: GCC 12 warns falsely on "<" + string
  element.append(node.name()).append(">");
  return offset < 0 ? element : line_at(static_cast<std::size_t>(offset)) + ", " + element;
}

}  // namespace tfwb
