// Interoperability with teem, the reference implementation of NRRD (its "unu" tool, which nobody
// here wrote): files teem makes are read by tfwb with the same values and geometry, and files tfwb
// writes are read by teem with the same values, sizes, spacing and origin.
#include <gtest/gtest.h>

#include <charconv>
#include <sstream>

#include "classify/io/nrrd_reader.h"
#include "classify/io/nrrd_writer.h"
#include "classify/io/volume_io.h"
#include "support/test_nrrd_support.h"
#include "support/test_support.h"

using namespace tfwb;
using namespace tfwb::test;
namespace fs = std::filesystem;

#define TFWB_REQUIRE_TEEM()                                                        \
  do {                                                                             \
    if (teem_unu().empty()) GTEST_SKIP() << "teem-unu not installed (apt install teem-apps)"; \
  } while (0)

namespace {

std::string sh(const fs::path& path) { return "'" + path.string() + "'"; }

// Runs "unu <arguments>" and returns its output; a failure of unu fails the test.
std::string unu(const std::string& arguments) {
  const CommandResult r = run_command(teem_unu() + " " + arguments);
  EXPECT_EQ(r.exit_code, 0) << "unu " << arguments << "\n" << r.output;
  return r.output;
}

const char* teem_type(ScalarType type) {
  switch (type) {
    case ScalarType::U8: return "uchar";
    case ScalarType::I8: return "'signed char'";
    case ScalarType::U16: return "ushort";
    case ScalarType::I16: return "short";
    case ScalarType::U32: return "uint";
    case ScalarType::I32: return "int";
    case ScalarType::F32: return "float";
    case ScalarType::F64: break;
  }
  return "double";
}

// The header lines and the values of an ascii NRRD as teem prints it ("unu save -e ascii -o -"),
// split by the test itself: the header up to the blank line, then whitespace-separated numbers.
struct AsciiNrrd {
  std::vector<std::string> header;
  std::vector<std::string> values;
  std::string field(const std::string& name) const {
    for (const std::string& line : header)
      if (line.rfind(name + ": ", 0) == 0) return line.substr(name.size() + 2);
    return {};
  }
};

AsciiNrrd split_ascii_nrrd(const std::string& text) {
  AsciiNrrd out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line) && !line.empty()) out.header.push_back(line);
  for (std::string word; in >> word;) out.values.push_back(word);
  return out;
}

template <class T>
T number_as(const std::string& word) {
  T value{};
  const auto r = std::from_chars(word.data(), word.data() + word.size(), value);
  EXPECT_TRUE(r.ec == std::errc() && r.ptr == word.data() + word.size()) << word;
  return value;
}

// Finite values covering each type's range (teem's minmax has no NaN to report).
template <class T>
std::vector<T> finite_values(std::size_t count) {
  std::vector<T> values = telling_values<T>(count);
  for (T& v : values)
    if constexpr (std::is_floating_point_v<T>)
      if (!std::isfinite(v)) v = T(0.5);
  return values;
}

std::vector<double> parse_vector(const std::string& text) {  // "(a,b,c)"
  std::vector<double> out;
  std::string inside = text.substr(text.find('(') + 1);
  inside = inside.substr(0, inside.find(')'));
  std::istringstream in(inside);
  for (std::string part; std::getline(in, part, ',');) out.push_back(std::stod(part));
  return out;
}

// teem prints floats in ascii with 8 significant digits, which does not always read back as the
// same float: the print is within half a unit of the 8th digit (5e-8 relative) of the float, and
// the float read back from the print within another half float ulp (6e-8) of the print.
void expect_float_matches_print(float value, double printed, const std::string& what, double relative = 5e-8) {
  if (std::isnan(printed) || std::isinf(printed)) {
    EXPECT_TRUE(std::isnan(value) == std::isnan(printed) && (std::isnan(printed) || value == printed)) << what;
    return;
  }
  EXPECT_LE(std::fabs(static_cast<double>(value) - printed), relative * std::fabs(printed) + 1e-45)
      << what << ": " << value << " vs " << printed;
}

const ScalarType kAllTypes[] = {ScalarType::U8,  ScalarType::I8,  ScalarType::U16, ScalarType::I16,
                                ScalarType::U32, ScalarType::I32, ScalarType::F32, ScalarType::F64};

}  // namespace

// ---------------------------------------------------------------- teem writes, tfwb reads

TEST(NrrdTeem, ReadsWhatUnuMakeAndSaveWriteInEveryTypeEncodingAndByteOrder) {
  TFWB_REQUIRE_TEEM();
  TempDir dir;
  const Dims dims{5, 6, 7};
  for (ScalarType type : kAllTypes) {
    visit_scalar(type, [&](auto tag) {
      using T = decltype(tag);
      const std::vector<T> values = telling_values<T>(5 * 6 * 7);
      write_bytes(dir / "in.raw", bytes_of(values));  // little-endian, this host's order
      unu(std::string("make -i ") + sh(dir / "in.raw") + " -t " + teem_type(type) +
          " -s 5 6 7 -sp 0.5 1 2 -en little -o " + sh(dir / "made.nrrd"));
      for (const char* encoding : {"raw", "gzip", "ascii", "hex"}) {
        for (const char* endian : {"little", "big"}) {
          // Byte order means nothing to ascii text, yet "unu save -e ascii -en big" prints the
          // byte-swapped values; that combination writes different numbers, not another form.
          if (std::string(encoding) == "ascii" && std::string(endian) == "big") continue;
          const fs::path file = dir / (std::string("x_") + encoding + "_" + endian + ".nrrd");
          unu("save -i " + sh(dir / "made.nrrd") + " -f nrrd -e " + encoding + " -en " + endian + " -o " + sh(file));
          const Volume v = read_nrrd(file.string());
          const std::string what = std::string(scalar_name(type)) + " " + encoding + " " + endian;
          EXPECT_EQ(v.type(), type) << what;
          EXPECT_EQ(v.dims(), dims) << what;
          EXPECT_EQ(v.spacing_mm(), (Vec3d{0.5, 1.0, 2.0})) << what;
          if (std::is_same_v<T, float> && std::string(encoding) == "ascii") {
            for (std::size_t i = 0; i < values.size(); ++i)
              expect_float_matches_print(v.voxels<float>()[i], static_cast<double>(values[i]), what, 5e-8 + 6e-8);
          } else {
            EXPECT_TRUE(same_bytes(v, volume_of<T>(dims, values))) << what;
          }
        }
      }
    });
  }
}

TEST(NrrdTeem, ReadsTeemDetachedHeadersNumberedSlicesAndLists) {
  TFWB_REQUIRE_TEEM();
  TempDir dir;
  const std::vector<std::int16_t> values = telling_values<std::int16_t>(5 * 6 * 7);
  const std::string big = swapped_bytes_of(values);
  const std::size_t slice = 5 * 6 * 2;
  for (int z = 0; z < 7; ++z) {
    char name[32];
    std::snprintf(name, sizeof name, "s.%03d", z + 1);
    write_bytes(dir / name, big.substr(z * slice, slice));
  }
  // unu make -h writes a detached header with "data file: s.%03d 1 7 1".
  unu("make -h -i " + sh(dir / "s.%03d") + " 1 7 1 -t short -s 5 6 7 -sp 3.2 3.2 1.5 -en big -o " + sh(dir / "f.nhdr"));
  EXPECT_TRUE(contains(read_text(dir / "f.nhdr"), "s.%03d 1 7 1")) << read_text(dir / "f.nhdr");
  const Volume f = read_nrrd((dir / "f.nhdr").string());
  EXPECT_EQ(f.spacing_mm(), (Vec3d{3.2, 3.2, 1.5}));
  EXPECT_TRUE(same_bytes(f, volume_of<std::int16_t>({5, 6, 7}, values)));
  // Several input files: teem writes "data file: LIST".
  std::string files;
  for (int z = 0; z < 7; ++z) files += " " + sh(dir / ("s.00" + std::to_string(z + 1)));
  unu("make -h -i" + files + " -t short -s 5 6 7 -en big -o " + sh(dir / "l.nhdr"));
  EXPECT_TRUE(contains(read_text(dir / "l.nhdr"), "data file: LIST\n"));
  EXPECT_TRUE(same_bytes(read_nrrd((dir / "l.nhdr").string()), f));
  // unu save to a .nhdr detaches the data (gzip here).
  unu("save -i " + sh(dir / "f.nhdr") + " -f nrrd -e gzip -o " + sh(dir / "g.nhdr"));
  EXPECT_TRUE(same_bytes(read_nrrd((dir / "g.nhdr").string()), f));
}

TEST(NrrdTeem, ReadsOrientedFilesSpacingIsDirectionLength) {
  TFWB_REQUIRE_TEEM();
  TempDir dir;
  const std::vector<std::uint8_t> values = telling_values<std::uint8_t>(24);
  write_bytes(dir / "in.raw", bytes_of(values));
  unu("make -i " + sh(dir / "in.raw") + " -t uchar -s 2 3 4 -spc LPS -orig '(1.5,-2,3)' "
      "-dirs '(0.6,0.8,0) (0,0,-2) (1,2,2)' -o " + sh(dir / "o.nrrd"));
  const Volume v = read_nrrd((dir / "o.nrrd").string());
  EXPECT_DOUBLE_EQ(v.spacing_mm()[0], 1.0);
  EXPECT_DOUBLE_EQ(v.spacing_mm()[1], 2.0);
  EXPECT_DOUBLE_EQ(v.spacing_mm()[2], 3.0);
  EXPECT_EQ(v.origin_mm(), (Vec3d{1.5, -2.0, 3.0}));
  EXPECT_TRUE(same_bytes(v, volume_of<std::uint8_t>({2, 3, 4}, values)));
}

TEST(NrrdTeem, ReadsTheResultsOfTeemProcessing) {
  TFWB_REQUIRE_TEEM();
  TempDir dir;
  const std::vector<std::uint16_t> values = telling_values<std::uint16_t>(5 * 6 * 7);
  write_bytes(dir / "in.raw", bytes_of(values));
  unu("make -i " + sh(dir / "in.raw") + " -t ushort -s 5 6 7 -sp 0.5 1 2 -en little -o " + sh(dir / "x.nrrd"));
  // Resampling to float: compare with teem's own ascii print of the result.
  unu("resample -i " + sh(dir / "x.nrrd") + " -s x2 x2 = -k tent -t float -o " + sh(dir / "r.nrrd"));
  const Volume r = read_nrrd((dir / "r.nrrd").string());
  EXPECT_EQ(r.dims(), (Dims{10, 12, 7}));
  EXPECT_EQ(r.spacing_mm(), (Vec3d{0.25, 0.5, 2.0}));
  const AsciiNrrd printed = split_ascii_nrrd(unu("save -i " + sh(dir / "r.nrrd") + " -f nrrd -e ascii -o -"));
  ASSERT_EQ(printed.values.size(), r.voxel_count());
  for (std::size_t i = 0; i < r.voxel_count(); ++i)
    expect_float_matches_print(r.voxels<float>()[i], number_as<double>(printed.values[i]), "resampled");
  // Arithmetic into another type: "2op +" to int.
  unu("2op + " + sh(dir / "x.nrrd") + " -70000 -t int -o " + sh(dir / "p.nrrd"));
  const Volume p = read_nrrd((dir / "p.nrrd").string());
  ASSERT_EQ(p.type(), ScalarType::I32);
  for (std::size_t i = 0; i < values.size(); ++i) ASSERT_EQ(p.voxels<std::int32_t>()[i], values[i] - 70000) << i;
  // A stub axis inserted in front (4-D, kinds "stub ...") and at the end: both are dropped.
  for (const char* axis : {"0", "3"}) {
    unu(std::string("axinsert -i ") + sh(dir / "x.nrrd") + " -a " + axis + " -o " + sh(dir / "a.nrrd"));
    const Volume a = read_nrrd((dir / "a.nrrd").string());
    EXPECT_EQ(a.dims(), (Dims{5, 6, 7})) << axis;
    EXPECT_EQ(a.spacing_mm(), (Vec3d{0.5, 1.0, 2.0})) << axis;
    EXPECT_TRUE(same_bytes(a, volume_of<std::uint16_t>({5, 6, 7}, values))) << axis;
  }
  // A 2-D slice.
  unu("slice -i " + sh(dir / "x.nrrd") + " -a 2 -p 3 -o " + sh(dir / "s.nrrd"));
  const Volume s = read_nrrd((dir / "s.nrrd").string());
  EXPECT_EQ(s.dims(), (Dims{5, 6, 1}));
  EXPECT_EQ(std::memcmp(s.bytes().data(), values.data() + 3 * 30, 30 * sizeof(std::uint16_t)), 0);
}

// ---------------------------------------------------------------- tfwb writes, teem reads

TEST(NrrdTeem, TeemReadsWhatTfwbWritesWithTheSameValuesAndGeometry) {
  TFWB_REQUIRE_TEEM();
  TempDir dir;
  const Dims dims{5, 4, 3};
  const Vec3d spacing{0.3, 1.0 / 3.0, 2.5};
  const Vec3d origin{-12.25, 0.1, 7.0};
  for (ScalarType type : kAllTypes) {
    visit_scalar(type, [&](auto tag) {
      using T = decltype(tag);
      const std::vector<T> values = finite_values<T>(60);
      const Volume v = volume_of<T>(dims, values, spacing, origin);
      // The same bytes made into a NRRD by teem, to compare data with "unu diff".
      write_bytes(dir / "in.raw", bytes_of(values));
      unu(std::string("make -i ") + sh(dir / "in.raw") + " -t " + teem_type(type) + " -s 5 4 3 -en little -o " +
          sh(dir / "teem.nrrd"));
      for (auto encoding : {NrrdWriteOptions::Encoding::Raw, NrrdWriteOptions::Encoding::Gzip,
                            NrrdWriteOptions::Encoding::Ascii}) {
        for (bool detached : {false, true}) {
          const fs::path file = dir / (detached ? "t.nhdr" : "t.nrrd");
          write_nrrd(v, file.string(), {encoding, detached});
          const std::string what = std::string(scalar_name(type)) + " encoding " +
                                   std::to_string(static_cast<int>(encoding)) + (detached ? " detached" : " attached");
          if (encoding == NrrdWriteOptions::Encoding::Raw) {
            // The data equal those teem made from the same bytes, and minmax agrees with tfwb's range.
            EXPECT_TRUE(contains(unu("diff -od " + sh(file) + " " + sh(dir / "teem.nrrd")), "same")) << what;
            const std::string minmax = unu("minmax " + sh(file));
            ASSERT_TRUE(contains(minmax, "min: ") && contains(minmax, "max: ")) << minmax;
            EXPECT_EQ(std::stod(minmax.substr(minmax.find("min: ") + 5)), v.range().min) << what;
            EXPECT_EQ(std::stod(minmax.substr(minmax.find("max: ") + 5)), v.range().max) << what;
          }
          // teem's ascii print: sizes, spacing, origin and every value.
          const AsciiNrrd printed = split_ascii_nrrd(unu("save -i " + sh(file) + " -f nrrd -e ascii -o -"));
          EXPECT_EQ(printed.field("sizes"), "5 4 3") << what;
          EXPECT_EQ(printed.field("space"), "left-posterior-superior") << what;
          const std::string directions = printed.field("space directions");
          std::istringstream in(directions);
          for (std::size_t a = 0; a < 3; ++a) {
            std::string vector;
            in >> vector;
            const std::vector<double> d = parse_vector(vector);
            ASSERT_EQ(d.size(), 3u) << directions;
            for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(d[c], a == c ? spacing[a] : 0.0) << what;
          }
          EXPECT_EQ(parse_vector(printed.field("space origin")), (std::vector<double>{origin[0], origin[1], origin[2]}))
              << what;
          ASSERT_EQ(printed.values.size(), values.size()) << what;
          for (std::size_t i = 0; i < values.size(); ++i) {
            if constexpr (std::is_same_v<T, float>)
              expect_float_matches_print(values[i], number_as<double>(printed.values[i]), what);
            else if constexpr (std::is_floating_point_v<T>)
              EXPECT_EQ(number_as<T>(printed.values[i]), values[i]) << what << " value " << i;
            else
              EXPECT_EQ(number_as<long long>(printed.values[i]), static_cast<long long>(values[i])) << what << " " << i;
          }
        }
      }
    });
  }
}

TEST(NrrdTeem, TeemKeepsTheValueMappingKeys) {
  TFWB_REQUIRE_TEEM();
  TempDir dir;
  Volume v = volume_of<std::int16_t>({2, 2, 1}, {-1000, 0, 1, 3071});
  v.set_value_mapping(0.5, -1024.0);
  write_nrrd(v, (dir / "ct.nrrd").string());
  // teem passes key/value pairs through: a file teem rewrites still maps the values.
  unu("save -i " + sh(dir / "ct.nrrd") + " -f nrrd -e gzip -o " + sh(dir / "ct2.nrrd"));
  const Volume back = read_nrrd((dir / "ct2.nrrd").string());
  EXPECT_EQ(back.scale(), 0.5);
  EXPECT_EQ(back.offset(), -1024.0);
  EXPECT_TRUE(same_bytes(v, back));
}
