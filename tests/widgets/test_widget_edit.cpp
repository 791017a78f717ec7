// The editing model: handles and drag semantics, picking, z-order, selection, control points,
// the actions applied to a document, and the editor's lazy table rebuild.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "widgets/edit_action.h"
#include "widgets/handles.h"
#include "widgets/tf_editor.h"

using namespace tfwb;

namespace {

Widget widget(WidgetId id, WidgetShape shape, double opacity = 0.5) {
  Widget w{id, shape, {}};
  w.style.opacity = opacity;
  return w;
}

void expect_near(Vec2 a, Vec2 b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
}

Vec2 plus(Vec2 a, Vec2 d) { return {a.x + d.x, a.y + d.y}; }

std::vector<WidgetShape> one_of_each() {
  return {Gaussian1D{0.5, 0.1},
          Box1D{0.3, 0.7, 0.2},
          Ramp1D{0.3, 0.6},
          Gaussian2D{0.5, 0.5, 0.1, 0.15, 0.3},
          Triangle2D{0.5, 0.3, 0.2, 0.8, 0.5},
          Ramp2D{0.2, 0.8, 0.1, 0.9, RampAxis::Gradient, false},
          Box2D{0.3, 0.6, 0.2, 0.5, 0.2}};
}

}  // namespace

TEST(WidgetHandles, HandlesFollowThePointerAlongTheirDegreesOfFreedom) {
  const Vec2 d{0.03, 0.02};
  // 2D Gaussian: the centre moves freely; a radius handle dragged along its axis follows it.
  const Widget g = widget(1, Gaussian2D{0.5, 0.5, 0.1, 0.15, 0.0});
  for (HandleKind k : {HandleKind::Center, HandleKind::Body}) {
    const Widget m = dragged(g, k, {0.2, 0.2}, plus({0.2, 0.2}, d));
    expect_near(handle_position(m, HandleKind::Center), plus(handle_position(g, HandleKind::Center), d));
  }
  const Widget rs = dragged(g, HandleKind::RadiusS, {0.6, 0.5}, {0.65, 0.5});
  EXPECT_NEAR(std::get<Gaussian2D>(rs.shape).radius_s, 0.15, 1e-12);
  const Widget rg = dragged(g, HandleKind::RadiusG, {0.5, 0.65}, {0.5, 0.6});
  EXPECT_NEAR(std::get<Gaussian2D>(rg.shape).radius_g, 0.1, 1e-12);
  // Rotation: the handle ends on the ray from the centre through the pointer.
  const Vec2 rot = handle_position(g, HandleKind::Rotation);
  const Widget r = dragged(g, HandleKind::Rotation, rot, {0.5, 0.7});
  const Vec2 after = handle_position(r, HandleKind::Rotation);
  EXPECT_NEAR(std::atan2(after.y - 0.5, after.x - 0.5), M_PI / 2, 1e-12);
  EXPECT_EQ(std::get<Gaussian2D>(r.shape).radius_s, 0.1);  // rotating keeps the radii

  // Triangle: a top corner sets width and height; cut-off and apex move along one axis.
  const Widget t = widget(2, Triangle2D{0.5, 0.3, 0.2, 0.8, 0.5});
  const Vec2 tr = handle_position(t, HandleKind::TopRight);
  expect_near(tr, {0.65, 0.8});
  expect_near(handle_position(dragged(t, HandleKind::TopRight, tr, plus(tr, d)), HandleKind::TopRight), plus(tr, d));
  const Widget tl = dragged(t, HandleKind::TopLeft, {0.35, 0.8}, {0.3, 0.7});
  EXPECT_NEAR(std::get<Triangle2D>(tl.shape).top_width, 0.4, 1e-12);
  EXPECT_NEAR(std::get<Triangle2D>(tl.shape).g_hi, 0.7, 1e-12);
  EXPECT_NEAR(std::get<Triangle2D>(dragged(t, HandleKind::Cutoff, {0.5, 0.2}, {0.6, 0.35}).shape).g_lo, 0.35, 1e-12);
  const Triangle2D moved = std::get<Triangle2D>(dragged(t, HandleKind::Apex, {0.5, 0.0}, {0.55, 0.3}).shape);
  EXPECT_NEAR(moved.apex_s, 0.55, 1e-12);
  EXPECT_EQ(moved.g_lo, 0.2);

  // Box: a corner follows freely, an edge along its normal; the body moves the whole box.
  const Widget b = widget(3, Box2D{0.3, 0.6, 0.2, 0.5, 0.2});
  const Vec2 c11 = handle_position(b, HandleKind::CornerHiHi);
  expect_near(handle_position(dragged(b, HandleKind::CornerHiHi, c11, plus(c11, d)), HandleKind::CornerHiHi),
              plus(c11, d));
  const Box2D e = std::get<Box2D>(dragged(b, HandleKind::EdgeSLo, {0.3, 0.35}, {0.25, 0.9}).shape);
  EXPECT_NEAR(e.s_lo, 0.25, 1e-12);
  EXPECT_EQ(e.g_hi, 0.5);
  const Box2D body = std::get<Box2D>(dragged(b, HandleKind::Body, {0.4, 0.4}, plus({0.4, 0.4}, d)).shape);
  EXPECT_NEAR(body.s_lo, 0.33, 1e-12);
  EXPECT_NEAR(body.g_hi, 0.52, 1e-12);
  EXPECT_NEAR(body.s_hi - body.s_lo, 0.3, 1e-12);

  // The 2D opacity slider: dragging up by a tenth of its span adds 0.1 opacity.
  const Vec2 op = handle_position(b, HandleKind::Opacity);
  EXPECT_NEAR(dragged(b, HandleKind::Opacity, op, {op.x, op.y + 0.1 * kOpacityHandleSpan}).style.opacity, 0.6, 1e-12);
}

TEST(WidgetHandles, OneDHandlesLiveInTheValueOpacityDomain) {
  const Widget g = widget(1, Gaussian1D{0.5, 0.1}, 0.4);
  expect_near(handle_position(g, HandleKind::Center), {0.5, 0.4});
  const Widget c = dragged(g, HandleKind::Center, {0.5, 0.4}, {0.6, 0.7});
  EXPECT_NEAR(std::get<Gaussian1D>(c.shape).center, 0.6, 1e-12);
  EXPECT_NEAR(c.style.opacity, 0.7, 1e-12);  // the peak is the opacity handle
  const Widget w = dragged(g, HandleKind::Width, handle_position(g, HandleKind::Width), {0.75, 0.1});
  EXPECT_NEAR(std::get<Gaussian1D>(w.shape).radius, 0.25, 1e-12);

  const Widget b = widget(2, Box1D{0.3, 0.7, 0.0}, 0.4);
  EXPECT_NEAR(dragged(b, HandleKind::Opacity, {0.5, 0.4}, {0.5, 0.9}).style.opacity, 0.9, 1e-12);
  EXPECT_NEAR(std::get<Box1D>(dragged(b, HandleKind::EdgeSHi, {0.7, 0.2}, {0.8, 0.2}).shape).hi, 0.8, 1e-12);
  const Widget r = widget(3, Ramp1D{0.3, 0.6}, 0.4);
  const Widget re = dragged(r, HandleKind::RampEnd, {0.6, 0.4}, {0.7, 0.8});
  EXPECT_NEAR(std::get<Ramp1D>(re.shape).end, 0.7, 1e-12);
  EXPECT_NEAR(re.style.opacity, 0.8, 1e-12);
}

TEST(WidgetHandles, DraggingNeverMakesAnInvalidWidget) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (const WidgetShape& shape : one_of_each()) {
    const Widget w = widget(1, shape);
    std::vector<HandleKind> kinds{HandleKind::Body};
    for (const Handle& h : handles(w)) kinds.push_back(h.kind);
    for (HandleKind k : kinds)
      for (int trial = 0; trial < 50; ++trial) {
        const Widget m = dragged(w, k, {u(rng), u(rng)}, {u(rng), u(rng)});
        ASSERT_EQ(widget_problem(m), "") << shape_name(shape) << " " << handle_name(k);
      }
  }
  // Edges cannot cross: dragging the low edge past the high one stops just short of it.
  const Box2D b = std::get<Box2D>(dragged(widget(1, Box2D{0.3, 0.6, 0.2, 0.5, 0.0}), HandleKind::EdgeSLo,
                                          {0.3, 0.3}, {0.9, 0.3}).shape);
  EXPECT_NEAR(b.s_lo, 0.6 - kMinWidgetExtent, 1e-12);
  EXPECT_THROW(dragged(widget(1, Box2D{}), HandleKind::Apex, {0, 0}, {1, 1}), std::invalid_argument);
  EXPECT_THROW(handle_position(widget(1, Gaussian1D{}), HandleKind::CornerHiHi), std::invalid_argument);
}

TEST(WidgetHitTest, PicksTheTopmostWidgetsHandleAndHandlesBeatBodies) {
  TfDocument doc;
  apply(doc, AddWidget{widget(0, Gaussian2D{0.5, 0.5, 0.1, 0.1, 0.0})});  // id 1, bottom
  apply(doc, AddWidget{widget(0, Gaussian2D{0.5, 0.5, 0.1, 0.1, 0.0})});  // id 2, top, same handles
  ASSERT_EQ(doc.widgets[1].id, 2u);
  const Vec2 r{0.02, 0.02};
  EXPECT_EQ(hit_test(doc, EditorDomain::ValueGradient, {0.601, 0.5}, r), (Hit{2, HandleKind::RadiusS}));
  EXPECT_EQ(hit_test(doc, EditorDomain::ValueGradient, {0.5, 0.5}, r), (Hit{2, HandleKind::Center}));
  apply(doc, SetZOrder{1, kTop});  // raise the first one
  EXPECT_EQ(hit_test(doc, EditorDomain::ValueGradient, {0.601, 0.5}, r), (Hit{1, HandleKind::RadiusS}));
  EXPECT_EQ(hit_test(doc, EditorDomain::ValueGradient, {0.55, 0.45}, r), (Hit{1, HandleKind::Body}));
  // A handle of a lower widget wins over the body of the one on top.
  apply(doc, AddWidget{widget(0, Box2D{0.0, 1.0, 0.0, 1.0, 0.0})});  // id 3 on top covers everything
  EXPECT_EQ(hit_test(doc, EditorDomain::ValueGradient, {0.5, 0.6}, r), (Hit{1, HandleKind::RadiusG}));
  EXPECT_EQ(hit_test(doc, EditorDomain::ValueGradient, {0.55, 0.45}, r), (Hit{3, HandleKind::Body}));
  // The nearest handle of a widget, and the pick radius per axis.
  EXPECT_EQ(hit_test(doc, EditorDomain::ValueGradient, {0.99, 0.99}, r), (Hit{3, HandleKind::CornerHiHi}));
  EXPECT_EQ(hit_test(doc, EditorDomain::ValueGradient, {0.5, 0.62}, {0.02, 0.01}), (Hit{3, HandleKind::Body}));
  EXPECT_EQ(hit_test(doc, EditorDomain::ValueGradient, {0.5, 0.62}, {0.01, 0.03}), (Hit{1, HandleKind::RadiusG}));
  // 1D widgets are picked in the 1D editor only.
  EXPECT_FALSE(hit_test(doc, EditorDomain::ValueOpacity, {0.5, 0.5}, r));
  apply(doc, AddWidget{widget(0, Gaussian1D{0.3, 0.05}, 0.6)});
  EXPECT_EQ(hit_test(doc, EditorDomain::ValueOpacity, {0.3, 0.59}, r), (Hit{4, HandleKind::Center}));
  EXPECT_EQ(hit_test(doc, EditorDomain::ValueOpacity, {0.31, 0.2}, r), (Hit{4, HandleKind::Body}));
  EXPECT_FALSE(hit_test(doc, EditorDomain::ValueOpacity, {0.31, 0.7}, r));  // above the curve
  EXPECT_THROW(hit_test(doc, EditorDomain::ValueOpacity, {0.3, 0.3}, {0.0, 0.1}), std::invalid_argument);
}

TEST(WidgetHitTest, ControlPoints) {
  TfChannels1D ch;
  ch.opacity = {{0.2, {0.1, 0.1, 0.1}}, {0.25, {0.8, 0.8, 0.8}}};
  ch.color = {{0.5, {1, 0, 0}}};
  EXPECT_EQ(hit_control_point(ch, Channel::Opacity, {0.24, 0.79}, {0.03, 0.03}), 1u);
  EXPECT_EQ(hit_control_point(ch, Channel::Opacity, {0.21, 0.1}, {0.03, 0.03}), 0u);
  EXPECT_FALSE(hit_control_point(ch, Channel::Opacity, {0.22, 0.5}, {0.03, 0.03}));
  EXPECT_EQ(hit_control_point(ch, Channel::Color, {0.51, 0.9}, {0.02, 0.02}), 0u);  // colour strip: y ignored
}

TEST(EditActions, AddRemoveAndZOrderOfWidgets) {
  TfDocument doc;
  const AppliedEdit a = apply(doc, AddWidget{widget(0, Box2D{})});
  EXPECT_EQ(std::get<AddWidget>(a.applied).widget.id, 1u);
  apply(doc, AddWidget{widget(0, Box2D{})});
  apply(doc, AddWidget{widget(0, Box2D{}), 0});  // at the back
  ASSERT_EQ(doc.widgets.size(), 3u);
  EXPECT_EQ(doc.widgets[0].id, 3u);
  EXPECT_EQ(doc.next_widget_id(), 4u);
  EXPECT_THROW(apply(doc, AddWidget{widget(2, Box2D{})}), std::invalid_argument);  // id in use
  apply(doc, raise(doc, 3));
  EXPECT_EQ(*doc.z_index(3), 1u);
  apply(doc, lower(doc, 3));
  apply(doc, lower(doc, 3));  // already at the back
  EXPECT_EQ(*doc.z_index(3), 0u);
  apply(doc, Select{{1, 3, 1}});
  EXPECT_EQ(doc.selection, (std::vector<WidgetId>{1, 3}));  // duplicates dropped
  apply(doc, RemoveWidget{3});
  EXPECT_EQ(doc.selection, (std::vector<WidgetId>{1}));  // removal deselects
  EXPECT_FALSE(doc.find(3));
  const TfDocument before = doc;
  EXPECT_THROW(apply(doc, RemoveWidget{42}), std::invalid_argument);
  EXPECT_THROW(apply(doc, Select{{1, 42}}), std::invalid_argument);
  EXPECT_THROW(apply(doc, Drag{42, HandleKind::Body, {0, 0}, {1, 1}}), std::invalid_argument);
  Widget bad = widget(1, Gaussian2D{});
  std::get<Gaussian2D>(bad.shape).radius_s = NAN;
  EXPECT_THROW(apply(doc, SetWidget{bad}), std::invalid_argument);
  EXPECT_EQ(doc, before);  // failed actions change nothing
}

TEST(EditActions, ParametersAreClampedIntoRangeAndDragsResolveToSetWidget) {
  TfDocument doc;
  Widget w = widget(0, Box2D{0.8, 0.2, -1.0, 3.0, 2.0}, 1.5);
  const AppliedEdit a = apply(doc, AddWidget{w});
  const Box2D b = std::get<Box2D>(doc.widgets[0].shape);
  EXPECT_EQ(b.s_lo, 0.2);  // swapped
  EXPECT_EQ(b.s_hi, 0.8);
  EXPECT_EQ(b.g_lo, 0.0);
  EXPECT_EQ(b.g_hi, 1.0);
  EXPECT_EQ(b.softness, 1.0);
  EXPECT_EQ(doc.widgets[0].style.opacity, 1.0);
  EXPECT_EQ(std::get<AddWidget>(a.applied).widget, doc.widgets[0]);
  const AppliedEdit d = apply(doc, Drag{1, HandleKind::Body, {0.5, 0.5}, {0.6, 0.5}});
  ASSERT_TRUE(std::holds_alternative<SetWidget>(d.applied));
  EXPECT_EQ(std::get<SetWidget>(d.applied).widget, doc.widgets[0]);
  EXPECT_NEAR(std::get<Box2D>(doc.widgets[0].shape).s_lo, 0.3, 1e-12);
}

TEST(EditActions, ControlPointsStaySorted) {
  TfDocument doc;
  apply(doc, AddControlPoint{Channel::Opacity, {0.5, {0.2, 0.9, 0.9}}});  // scalar: canonical value
  EXPECT_EQ(doc.channels.opacity[0].value, (Rgb{0.2, 0.2, 0.2}));
  apply(doc, AddControlPoint{Channel::Opacity, {0.1, {0.0, 0, 0}}});
  apply(doc, AddControlPoint{Channel::Opacity, {0.9, {0.0, 0, 0}}});
  apply(doc, AddControlPoint{Channel::Opacity, {0.5, {0.7, 0, 0}}});  // same s: after the existing one
  ASSERT_EQ(doc.channels.opacity.size(), 4u);
  EXPECT_EQ(doc.channels.opacity[1].value[0], 0.2);
  EXPECT_EQ(doc.channels.opacity[2].value[0], 0.7);
  // A point cannot be dragged past its neighbours.
  apply(doc, MoveControlPoint{Channel::Opacity, 3, {0.2, {0.4, 0.4, 0.4}}});
  EXPECT_EQ(doc.channels.opacity[3].s, 0.5);
  apply(doc, MoveControlPoint{Channel::Opacity, 0, {-1.0, {0.3, 0.3, 0.3}}});
  EXPECT_EQ(doc.channels.opacity[0].s, 0.0);
  EXPECT_EQ(channel_problem(doc.channels.opacity, Channel::Opacity), "");
  apply(doc, RemoveControlPoint{Channel::Opacity, 1});
  EXPECT_EQ(doc.channels.opacity.size(), 3u);
  EXPECT_THROW(apply(doc, RemoveControlPoint{Channel::Opacity, 3}), std::invalid_argument);
  EXPECT_THROW(apply(doc, AddControlPoint{Channel::Opacity, {0.05, {0, 0, 0}}, 2}), std::invalid_argument);
  EXPECT_THROW(apply(doc, AddControlPoint{Channel::Opacity, {NAN, {0, 0, 0}}}), std::invalid_argument);
  apply(doc, SetChannel{Channel::Color, {{0.9, {1, 0, 0}}, {0.1, {0, 0, 1}}, {1.5, {2, 2, 2}}}});
  ASSERT_EQ(doc.channels.color.size(), 3u);
  EXPECT_EQ(doc.channels.color[0].s, 0.1);
  EXPECT_EQ(doc.channels.color[2].value, (Rgb{1, 1, 1}));
  EXPECT_EQ(document_problem(doc), "");
}

TEST(EditActions, DocumentSettings) {
  TfDocument doc;
  apply(doc, SetWindow{ValueWindow{-1000.0, 3000.0}});
  EXPECT_EQ(doc.window->hi, 3000.0);
  EXPECT_THROW(apply(doc, SetWindow{ValueWindow{5.0, 5.0}}), std::invalid_argument);
  apply(doc, SetWindow{std::nullopt});
  EXPECT_FALSE(doc.window);
  EXPECT_THROW(apply(doc, SetResolution{{256, 1, 128}}), std::invalid_argument);
  apply(doc, SetResolution{{1024, 512, 256}});
  EXPECT_EQ(doc.resolution.gradient_bins, 256u);
  RenderSettings rs;
  rs.light_direction = {0.0, 3.0, 4.0};
  rs.mode = RenderMode::Mip;
  rs.phase_g = 5.0;
  apply(doc, SetRenderSettings{rs});
  EXPECT_NEAR(doc.render.light_direction[1], 0.6, 1e-15);
  EXPECT_EQ(doc.render.phase_g, 0.99);
  EXPECT_EQ(doc.render.mode, RenderMode::Mip);
  rs.light_direction = {0, 0, 0};
  EXPECT_THROW(apply(doc, SetRenderSettings{rs}), std::invalid_argument);
  apply(doc, SetFauxShading{true});
  EXPECT_TRUE(doc.faux_shading);
  TfDocument loaded = default_document();
  loaded.widgets.push_back(loaded.widgets[0]);  // duplicate id
  EXPECT_THROW(apply(doc, ReplaceDocument{loaded}), std::invalid_argument);
  apply(doc, ReplaceDocument{default_document()});
  EXPECT_EQ(doc, default_document());
}

TEST(TfEditor, RebuildsTablesOnlyWhenTheDocumentChanged) {
  TfEditor ed;
  const std::uint64_t r0 = ed.document().revision;
  const TfTable2D& t = ed.table_2d();
  EXPECT_EQ(t.value_bins, 256u);
  ed.table_2d();
  ed.table_1d();
  ed.table_1d();
  EXPECT_EQ(ed.table_builds(), 2u);
  ed.apply(Select{{1}});  // selection is editor state: no rebuild
  EXPECT_EQ(ed.document().revision, r0);
  ed.table_2d();
  EXPECT_EQ(ed.table_builds(), 2u);
  ed.apply(AddControlPoint{Channel::Opacity, {0.5, {0.3, 0.3, 0.3}}});
  EXPECT_GT(ed.document().revision, r0);
  EXPECT_NEAR(ed.table_1d().entries[128].alpha, 0.3f, 1e-6);
  EXPECT_EQ(ed.table_builds(), 3u);
  ed.table_2d(0.5);  // another reference length is another table
  EXPECT_DOUBLE_EQ(ed.table_2d(0.5).l0, 0.5);
  EXPECT_EQ(ed.table_builds(), 4u);
}

TEST(TfEditor, AGestureIsOneUndoStep) {
  TfEditor ed(TfDocument{});
  ed.apply(AddWidget{widget(0, Gaussian2D{0.3, 0.3, 0.1, 0.1, 0.0})});
  const TfDocument before_drag = ed.document();
  ed.begin_gesture();
  for (int k = 0; k < 20; ++k) ed.apply(Drag{1, HandleKind::Center, {0.3 + 0.01 * k, 0.3}, {0.31 + 0.01 * k, 0.3}});
  ed.end_gesture();
  const TfDocument after_drag = ed.document();
  EXPECT_NEAR(std::get<Gaussian2D>(after_drag.widgets[0].shape).center_s, 0.5, 1e-12);
  EXPECT_EQ(ed.history().undo_steps(), 2u);
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), before_drag);
  ASSERT_TRUE(ed.redo());
  EXPECT_EQ(ed.document(), after_drag);
  ed.undo();
  ed.undo();
  EXPECT_EQ(ed.document(), TfDocument{});
  EXPECT_FALSE(ed.undo());
}
