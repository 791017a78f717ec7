// ParaView 5.11 state holding one array's colour, opacity and 2D transfer functions (scene/paraview_state.h).
// The proxies and properties are those ParaView 5.11 writes itself for them (File > Save State);
// properties left out keep ParaView's defaults when the state is loaded.
#include "scene/paraview_state.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "scene/paraview_script.h"

namespace tfwb {
namespace {

std::string num(double v) { return round_trip_number(v); }  // scene/paraview_script.h

// Proxy ids of the state (any distinct numbers; ParaView maps them to its own on loading).
constexpr int kOpacityId = 1, kLookupId = 2, kTransfer2dId = 3;

// XML attribute text: the five characters XML reserves, escaped.
std::string attribute(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

class StateWriter {
 public:
  void begin_proxy(const char* group, const char* type, int id) {
    id_ = id;
    out_ << "    <Proxy group=\"" << group << "\" type=\"" << type << "\" id=\"" << id << "\" servers=\"21\">\n";
  }
  void end_proxy() { out_ << "    </Proxy>\n"; }
  void values(const char* name, const std::vector<double>& v) {
    out_ << "      <Property name=\"" << name << "\" id=\"" << id_ << '.' << name << "\" number_of_elements=\""
         << v.size() << "\">\n";
    for (std::size_t i = 0; i < v.size(); ++i)
      out_ << "        <Element index=\"" << i << "\" value=\"" << num(v[i]) << "\"/>\n";
    out_ << "      </Property>\n";
  }
  void value(const char* name, double v) { values(name, {v}); }
  void proxy(const char* name, int target) {
    out_ << "      <Property name=\"" << name << "\" id=\"" << id_ << '.' << name << "\" number_of_elements=\"1\">\n"
         << "        <Proxy value=\"" << target << "\"/>\n      </Property>\n";
  }
  void collection(const char* name, int id, const std::string& item) {
    out_ << "    <ProxyCollection name=\"" << name << "\">\n      <Item id=\"" << id << "\" name=\""
         << attribute(item) << "\"/>\n    </ProxyCollection>\n";
  }
  std::ostringstream& out() { return out_; }

 private:
  std::ostringstream out_;
  int id_ = 0;
};

void require_tuples(const std::vector<double>& v, std::size_t n, const char* what) {
  if (v.size() % n != 0) throw std::invalid_argument(std::string("ParaView state: ") + what + " is not a list of tuples");
}

}  // namespace

std::string paraview_tf_state_text(const ParaViewTfState& s) {
  if (s.array.empty()) throw std::invalid_argument("ParaView state: no array name");
  require_tuples(s.rgb_points, 4, "RGBPoints");
  require_tuples(s.opacity_points, 4, "Points");
  require_tuples(s.boxes, 8, "Boxes");
  constexpr double kNever = -1;  // AutomaticRescaleRangeMode "Never": the ranges stay as written
  StateWriter w;
  w.out() << "<?xml version=\"1.0\"?>\n"
          << "<!-- Written by tfwb: the transfer functions of the array \"" << attribute(s.array)
          << "\" (colour, opacity, 2D). ParaView 5.11: File > Load State. -->\n"
          << "<GenericParaViewApplication>\n  <ServerManagerState version=\"5.11.0\">\n";
  w.begin_proxy("piecewise_functions", "PiecewiseFunction", kOpacityId);
  w.values("Points", s.opacity_points);
  w.value("ScalarRangeInitialized", 1);
  w.end_proxy();
  w.begin_proxy("lookup_tables", "PVLookupTable", kLookupId);
  w.value("AutomaticRescaleRangeMode", kNever);
  w.value("ColorSpace", 0);  // RGB
  w.values("RGBPoints", s.rgb_points);
  w.proxy("ScalarOpacityFunction", kOpacityId);
  w.value("ScalarRangeInitialized", 1);
  w.proxy("TransferFunction2D", kTransfer2dId);
  w.value("Use2DTransferFunction", 1);
  w.end_proxy();
  w.begin_proxy("transfer_2d_functions", "TransferFunction2D", kTransfer2dId);
  w.value("AutomaticRescaleRangeMode", kNever);
  w.values("Boxes", s.boxes);
  w.values("OutputDimensions", {double(s.table_size[0]), double(s.table_size[1])});
  w.values("Range", {s.range[0], s.range[1], s.range[2], s.range[3]});
  w.value("ScalarRangeInitialized", 1);
  w.end_proxy();
  w.collection("lookup_tables", kLookupId, s.array + ".PVLookupTable");
  w.collection("piecewise_functions", kOpacityId, s.array + ".PiecewiseFunction");
  w.collection("transfer_2d_functions", kTransfer2dId, s.array + ".TransferFunction2D");
  w.out() << "  </ServerManagerState>\n</GenericParaViewApplication>\n";
  return w.out().str();
}

}  // namespace tfwb
