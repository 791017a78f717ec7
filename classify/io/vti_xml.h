#pragma once
// The XML part of a .vti file, parsed with pugixml: the whole file in place when its data is
// inline, or, when it has <AppendedData>, only the text before that element's data (the raw
// bytes after its '_' are not XML), closed by the reader. Positions for messages come from
// the node's offset in the file.
#include <pugixml.hpp>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace tfwb {

class VtiXml {
 public:
  // Parses `file` (the file's bytes; inline data stays in them, parsed in place).
  VtiXml(std::vector<std::byte>& file, const std::string& path);

  pugi::xml_node root() const { return doc_.document_element(); }
  // The AppendedData element (empty when the file has none) and the data after its '_':
  // up to its closing tag, or to the end of the file when that is missing.
  pugi::xml_node appended() const { return appended_; }
  std::string_view appended_data() const { return appended_data_; }

  // "line 4, <Piece>": where `node` starts, for Error positions.
  std::string at(pugi::xml_node node) const;
  const std::string& path() const { return path_; }

 private:
  std::string line_at(std::size_t offset) const;

  std::string path_;
  std::string_view file_text_;
  std::string prefix_;  // the copied XML before the appended data, when there is some
  pugi::xml_document doc_;
  pugi::xml_node appended_;
  std::string_view appended_data_;
};

}  // namespace tfwb
