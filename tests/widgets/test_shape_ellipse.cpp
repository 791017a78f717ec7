// The Ellipse2D shape (values at the centre, inside, in its soft band and outside; its
// rasterization; a preset round trip; its handles) and every registered shape's descriptor: a
// default, a label, a unique script name, a non-empty outline, handles that keep it valid, and a
// preset round trip of its default.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <string>

#include "classify/error.h"
#include "widgets/handles.h"
#include "widgets/preset_json.h"
#include "widgets/rasterize.h"

using namespace tfwb;

namespace {

Widget widget(WidgetId id, WidgetShape shape, double opacity = 0.5) {
  Widget w{id, shape, {}};
  w.style.opacity = opacity;
  return w;
}

Preset with_widget(const Widget& w) {
  Preset p;
  p.name = "one widget";
  p.document.widgets.push_back(w);
  return p;
}

// centre (0.5, 0.4), semi-axes 0.2 along s and 0.1 along g, band over the outer 25 % of the radius.
constexpr Ellipse2D kEllipse{.center_s = 0.5, .center_g = 0.4, .radius_s = 0.2, .radius_g = 0.1, .rotation_rad = 0.0,
                             .softness = 0.25};

}  // namespace

TEST(Ellipse2D, IsOneInsideFallsLinearlyOverTheBandAndIsZeroOutside) {
  const WidgetShape e = kEllipse;
  EXPECT_EQ(shape_value(e, 0.5, 0.4), 1.0) << "centre";
  EXPECT_EQ(shape_value(e, 0.5 + 0.1, 0.4), 1.0) << "half way out along s";
  EXPECT_EQ(shape_value(e, 0.5, 0.4 + 0.07), 1.0) << "just inside the band along g";
  // In the band, r = 0.875 along s and g: f = (1 - r) / softness = 0.5.
  EXPECT_NEAR(shape_value(e, 0.5 + 0.875 * 0.2, 0.4), 0.5, 1e-12);
  EXPECT_NEAR(shape_value(e, 0.5, 0.4 - 0.875 * 0.1), 0.5, 1e-12);
  EXPECT_NEAR(shape_value(e, 0.5 + 0.95 * 0.2, 0.4), 0.2, 1e-12);
  EXPECT_EQ(shape_value(e, 0.5 + 0.201, 0.4), 0.0) << "just outside the edge";
  EXPECT_EQ(shape_value(e, 0.5 + 0.15, 0.4 + 0.08), 0.0) << "outside diagonally (r^2 = 0.5625 + 0.64)";
  EXPECT_EQ(shape_value(e, 0.9, 0.9), 0.0);

  Ellipse2D hard = kEllipse;
  hard.softness = 0.0;
  EXPECT_EQ(shape_value(hard, 0.5 + 0.1999, 0.4), 1.0) << "softness 0: 1 up to the edge";
  EXPECT_EQ(shape_value(hard, 0.5 + 0.2001, 0.4), 0.0);

  // Rotated a quarter turn, the s semi-axis points along g.
  Ellipse2D turned = kEllipse;
  turned.rotation_rad = std::numbers::pi / 2;
  EXPECT_NEAR(shape_value(turned, 0.5, 0.4 + 0.875 * 0.2), 0.5, 1e-9);
  EXPECT_EQ(shape_value(turned, 0.5 + 0.15, 0.4), 0.0);

  const DomainRect r = support(e);
  EXPECT_NEAR(r.s_lo, 0.3, 1e-12);
  EXPECT_NEAR(r.s_hi, 0.7, 1e-12);
  EXPECT_NEAR(r.g_lo, 0.3, 1e-12);
  EXPECT_NEAR(r.g_hi, 0.5, 1e-12);
  EXPECT_EQ(shape_name(e), std::string("ellipse"));
  EXPECT_FALSE(is_1d(e));
}

TEST(Ellipse2D, RasterizesToItsValueAtEveryCell) {
  TfDocument doc;
  Ellipse2D e = kEllipse;
  e.rotation_rad = 0.4;
  WidgetStyle st;
  st.opacity = 1.0;
  st.indirect = {0, 0, 0};
  doc.widgets.push_back({1, e, st});
  ASSERT_TRUE(needs_2d_table(doc));
  const std::size_t ns = 101, ng = 81;
  const TfTable2D t = rasterize_2d(doc, ns, ng);
  int inside = 0;
  for (std::size_t j = 0; j < ng; ++j)
    for (std::size_t i = 0; i < ns; ++i) {
      const double f = shape_value(e, static_cast<double>(i) / (ns - 1), static_cast<double>(j) / (ng - 1));
      ASSERT_NEAR(t.at(i, j).alpha, f, 1e-6) << i << ", " << j;
      inside += f == 1.0;
    }
  EXPECT_GT(inside, 100);
}

TEST(Ellipse2D, RoundTripsThroughPresetsWithItsOwnKeys) {
  const Widget w = widget(4, Ellipse2D{0.3, 0.6, 0.12, 0.07, -1.25, 0.35}, 0.7);
  const std::string text = preset_to_json(with_widget(w));
  for (const char* key : {"\"kind\": \"ellipse\"", "\"center_s\"", "\"radius_g\"", "\"rotation_rad\"", "\"softness\""})
    EXPECT_NE(text.find(key), std::string::npos) << key << " in\n" << text;
  const Preset back = preset_from_json(text, "ellipse.json");
  ASSERT_EQ(back.document.widgets.size(), 1u);
  EXPECT_EQ(back.document.widgets[0], w);
  EXPECT_EQ(preset_to_json(back), text);

  // Its fields are checked like every shape's: a radius out of range, a missing key.
  const auto error_of = [](const std::string& t) -> std::string {
    try {
      preset_from_json(t, "bad.json");
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  std::string bad = text;
  bad.replace(bad.find("\"radius_s\": 0.12"), 16, "\"radius_s\": 5.00");
  EXPECT_NE(error_of(bad).find("/widgets/0/shape/radius_s"), std::string::npos) << error_of(bad);
  std::string missing = text;
  missing.replace(missing.find("\"softness\""), 10, "\"softnes\"");
  EXPECT_NE(error_of(missing).find("softness"), std::string::npos) << error_of(missing);
}

TEST(Ellipse2D, HandlesDragTheRadiiRotateMoveAndPick) {
  const Widget w = widget(1, kEllipse);
  const Vec2 rs = handle_position(w, HandleKind::RadiusS);
  EXPECT_NEAR(rs.x, 0.7, 1e-12);
  EXPECT_NEAR(rs.y, 0.4, 1e-12);
  // Dragging the s radius handle out by 0.05 widens the ellipse to 0.25 and keeps the rest.
  const Widget wider = dragged(w, HandleKind::RadiusS, rs, {rs.x + 0.05, rs.y + 0.01});
  const auto& e = std::get<Ellipse2D>(wider.shape);
  EXPECT_NEAR(e.radius_s, 0.25, 1e-12);
  EXPECT_EQ(e.radius_g, kEllipse.radius_g);
  EXPECT_EQ(e.center_s, kEllipse.center_s);
  EXPECT_EQ(e.softness, kEllipse.softness);
  // The g radius handle, dragged down through the centre, keeps a positive radius.
  const Vec2 rg = handle_position(w, HandleKind::RadiusG);
  const Widget thin = dragged(w, HandleKind::RadiusG, rg, {rg.x, 0.4 + 0.03});
  EXPECT_NEAR(std::get<Ellipse2D>(thin.shape).radius_g, 0.03, 1e-12);
  // Body drags move the centre; the opacity slider sets the opacity.
  const Widget moved = dragged(w, HandleKind::Body, {0.5, 0.4}, {0.55, 0.45});
  EXPECT_NEAR(std::get<Ellipse2D>(moved.shape).center_s, 0.55, 1e-12);
  EXPECT_NEAR(std::get<Ellipse2D>(moved.shape).center_g, 0.45, 1e-12);
  const Vec2 op = handle_position(w, HandleKind::Opacity);
  EXPECT_NEAR(dragged(w, HandleKind::Opacity, op, {op.x, op.y + 0.02}).style.opacity, 0.6, 1e-12);
  // Rotating by the rotation handle turns it.
  const Vec2 rot = handle_position(w, HandleKind::Rotation);
  EXPECT_NE(std::get<Ellipse2D>(dragged(w, HandleKind::Rotation, rot, {rot.x - 0.1, rot.y + 0.1}).shape).rotation_rad, 0.0);
  EXPECT_THROW(dragged(w, HandleKind::Apex, {0, 0}, {1, 1}), std::invalid_argument);

  TfDocument doc;
  doc.widgets.push_back(w);
  const auto hit = hit_test(doc, EditorDomain::ValueGradient, {0.7, 0.401}, {0.01, 0.01});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->handle, HandleKind::RadiusS);
  const auto body = hit_test(doc, EditorDomain::ValueGradient, {0.42, 0.37}, {0.01, 0.01});
  ASSERT_TRUE(body);
  EXPECT_EQ(body->handle, HandleKind::Body);
  EXPECT_FALSE(hit_test(doc, EditorDomain::ValueGradient, {0.9, 0.9}, {0.01, 0.01}));
  EXPECT_FALSE(hit_test(doc, EditorDomain::ValueOpacity, {0.5, 0.4}, {0.01, 0.01}));
}

TEST(ShapeRegistry, EveryShapeHasADefaultALabelAUniqueNameAnOutlineAndRoundTrips) {
  std::set<std::string> names;
  ASSERT_EQ(registered_shapes().size(), std::variant_size_v<WidgetShape>);
  for (const ShapeInfo& info : registered_shapes()) {
    SCOPED_TRACE(info.name);
    ASSERT_NE(info.name, nullptr);
    ASSERT_NE(info.label, nullptr);
    EXPECT_FALSE(std::string(info.name).empty());
    EXPECT_FALSE(std::string(info.label).empty());
    EXPECT_TRUE(names.insert(info.name).second) << "the script name is used twice";
    EXPECT_TRUE(info.dimensions == 1 || info.dimensions == 2);
    EXPECT_EQ(info.from_drag != nullptr, info.dimensions == 2);

    const WidgetShape shape = info.make_default();
    EXPECT_EQ(shape_name(shape), std::string(info.name));
    EXPECT_EQ(shape_label(shape), std::string(info.label));
    EXPECT_EQ(is_1d(shape), info.dimensions == 1);
    ASSERT_TRUE(default_shape(info.name));
    EXPECT_EQ(*default_shape(info.name), shape);
    const Widget w = widget(1, shape);
    EXPECT_EQ(widget_problem(w), "") << "the default is valid";
    EXPECT_EQ(sanitized(w), w) << "the default needs no fixing";

    // Something to draw, to grab and to rasterize.
    const auto outline = widget_outline(w);
    ASSERT_FALSE(outline.empty());
    for (const ShapeOutline& o : outline) EXPECT_GE(o.points.size(), 2u);
    EXPECT_FALSE(handles(w).empty());
    // No drag of any of its handles makes it invalid.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    std::vector<HandleKind> kinds{HandleKind::Body};
    for (const Handle& h : handles(w)) kinds.push_back(h.kind);
    for (HandleKind k : kinds)
      for (int trial = 0; trial < 20; ++trial)
        ASSERT_EQ(widget_problem(dragged(w, k, {u(rng), u(rng)}, {u(rng), u(rng)})), "") << handle_name(k);
    const Vec2 c = handle_position(w, HandleKind::Body);
    EXPECT_GT(shape_value(shape, c.x, info.dimensions == 2 ? c.y : 0.0), 0.0) << "f > 0 at its centre";
    if (info.dimensions == 2) {
      EXPECT_TRUE(body_contains(w, c));
      const WidgetShape made = info.from_drag({0.4, 0.4}, {0.5, 0.6});
      EXPECT_EQ(shape_name(made), std::string(info.name));
      EXPECT_EQ(widget_problem(widget(1, made)), "");
    }

    // The default through a preset and back, byte for byte.
    const std::string text = preset_to_json(with_widget(w));
    const Preset back = preset_from_json(text, std::string(info.name) + ".json");
    ASSERT_EQ(back.document.widgets.size(), 1u);
    EXPECT_EQ(back.document.widgets[0], w);
    EXPECT_EQ(preset_to_json(back), text);
  }
  EXPECT_TRUE(names.count("ellipse"));
  EXPECT_FALSE(find_shape("banana"));
  EXPECT_FALSE(default_shape("banana"));
}
