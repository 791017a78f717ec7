// Undo and redo restore the exact document state: seeded random sequences of hundreds of edits
// of every kind (gestures, paint strokes, failing actions included), checked after every step.
#include <gtest/gtest.h>

#include <random>

#include "widgets/tf_editor.h"

using namespace tfwb;

namespace {

class RandomEdits {
 public:
  explicit RandomEdits(unsigned seed) : rng_(seed) {}

  double u(double lo = 0.0, double hi = 1.0) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  std::size_t pick(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
  bool chance(double p) { return u() < p; }
  Rgb rgb() { return {u(), u(), u()}; }

  WidgetShape shape() {
    switch (pick(7)) {
      case 0: return Gaussian1D{u(), u(0.01, 0.3)};
      case 1: return Box1D{u(), u(), u()};
      case 2: return Ramp1D{u(), u()};
      case 3: return Gaussian2D{u(), u(), u(0.01, 0.3), u(0.01, 0.3), u(-3, 3)};
      case 4: return Triangle2D{u(), u(0.01, 0.8), u(0, 0.5), u(0.5, 1), u()};
      case 5: return Ramp2D{u(), u(), u(), u(), chance(0.5) ? RampAxis::Value : RampAxis::Gradient, chance(0.5)};
      default: return Box2D{u(-0.2, 1.2), u(-0.2, 1.2), u(), u(), u()};  // some out of range: clamped
    }
  }

  Widget widget(WidgetId id) {
    Widget w;
    w.id = id;
    w.shape = shape();
    w.style.color = rgb();
    w.style.opacity = u(0, 1.2);
    w.style.indirect = rgb();
    w.style.shading = u();
    w.style.use_color_map = chance(0.2);
    return w;
  }

  WidgetId some_id(const TfDocument& doc) {
    if (doc.widgets.empty() || chance(0.03)) return 9999;  // a missing widget: the action must fail
    return doc.widgets[pick(doc.widgets.size())].id;
  }

  ControlPoint point() { return {u(-0.1, 1.1), rgb()}; }

  Channel channel() { return kAllChannels[pick(4)]; }

  EditAction action(const TfDocument& doc) {
    switch (pick(18)) {
      case 0:
      case 1: return AddWidget{widget(chance(0.1) ? some_id(doc) : 0), chance(0.5) ? kTop : pick(doc.widgets.size() + 1)};
      case 2: return RemoveWidget{some_id(doc)};
      case 3: {
        const WidgetId id = some_id(doc);
        Widget w = widget(id);
        if (const Widget* old = doc.find(id); old && chance(0.5)) w.shape = old->shape;  // style only
        return SetWidget{w};
      }
      case 4:
      case 5: return drag(doc);
      case 6: return SetZOrder{some_id(doc), pick(doc.widgets.size() + 2)};
      case 7: {
        Select sel;
        for (const Widget& w : doc.widgets)
          if (chance(0.3)) sel.ids.push_back(w.id);
        return sel;
      }
      case 8: return AddControlPoint{channel(), point()};
      case 9: {
        const Channel c = channel();
        const std::size_t n = doc.channels.points(c).size();
        return MoveControlPoint{c, n ? pick(n) : 0, point()};
      }
      case 10: {
        const Channel c = channel();
        const std::size_t n = doc.channels.points(c).size();
        return RemoveControlPoint{c, n ? pick(n) : 0};
      }
      case 11: {
        SetChannel set{channel(), {}};
        for (std::size_t k = pick(5); k > 0; --k) set.points.push_back(point());
        return set;
      }
      case 12:
      case 13: {
        PaintStroke st{Brush{u(0.01, 0.2), u(), chance(0.3), rgb(), u(), rgb(), u()}, {}};
        for (std::size_t k = 1 + pick(4); k > 0; --k) st.points.push_back({u(-0.1, 1.1), u(-0.1, 1.1)});
        return st;
      }
      case 14:
        if (chance(0.2)) return SetWindow{std::nullopt};
        return SetWindow{ValueWindow{u(-1000, 0), chance(0.05) ? -2000.0 : u(1, 1000)}};
      case 15: return SetResolution{{16 + pick(300), 8 + pick(56), 8 + pick(56)}};
      case 16: return SetFauxShading{chance(0.5)};
      default: {
        if (chance(0.1)) return ReplaceDocument{default_document()};
        RenderSettings r;
        r.mode = static_cast<RenderMode>(pick(5));
        r.lighting = static_cast<Lighting>(pick(3));
        r.slices_per_voxel = u(0.5, 4);
        r.light_direction = {u(-1, 1), u(-1, 1), u(0.1, 1)};
        r.light_color = rgb();
        r.phase_g = u(-1.5, 1.5);
        r.blur_angle_deg = u(0, 120);
        r.shading = chance(0.5);
        return SetRenderSettings{r};
      }
    }
  }

  EditAction drag(const TfDocument& doc) {
    const WidgetId id = some_id(doc);
    HandleKind h = HandleKind::Body;
    if (const Widget* w = doc.find(id)) {
      const auto hs = handles(*w);
      if (!chance(0.2)) h = hs[pick(hs.size())].kind;
    }
    const Vec2 from{u(), u()};
    return Drag{id, h, from, {from.x + u(-0.1, 0.1), from.y + u(-0.1, 0.1)}};
  }

 private:
  std::mt19937 rng_;
};

void run_sequence(unsigned seed, int actions) {
  RandomEdits gen(seed);
  TfDocument start;
  start.resolution = {64, 32, 16};  // keeps the paint layer and snapshots small
  TfEditor ed(start);
  std::vector<TfDocument> states{ed.document()};  // the state after every undo step
  int failed = 0;
  for (int k = 0; k < actions; ++k) {
    if (gen.chance(0.08)) {  // a drag gesture of many small moves: one undo step
      ed.begin_gesture();
      const EditAction first = gen.drag(ed.document());
      Drag d = std::get<Drag>(first);
      bool any = false;
      for (int m = 0; m < 10; ++m) {
        try {
          ed.apply(d);
          any = true;
        } catch (const std::invalid_argument&) {
          ++failed;
          break;
        }
        d.from = d.to;
        d.to = {d.to.x + gen.u(-0.02, 0.02), d.to.y + gen.u(-0.02, 0.02)};
      }
      ed.end_gesture();
      if (any) states.push_back(ed.document());
      continue;
    }
    const EditAction a = gen.action(ed.document());
    try {
      ed.apply(a);
      states.push_back(ed.document());
    } catch (const std::invalid_argument&) {
      ++failed;
      ASSERT_EQ(ed.document(), states.back()) << "a failed action changed the document, seed " << seed << " step " << k;
    }
    ASSERT_EQ(document_problem(ed.document()), "") << "seed " << seed << " step " << k;
  }
  ASSERT_EQ(ed.history().undo_steps(), states.size() - 1);
  EXPECT_GT(failed, 0);  // the sequence did exercise failing actions
  const TfDocument final_state = ed.document();

  for (std::size_t k = states.size() - 1; k > 0; --k) {
    ASSERT_TRUE(ed.undo());
    ASSERT_EQ(ed.document(), states[k - 1]) << "undo to state " << k - 1 << ", seed " << seed;
  }
  EXPECT_FALSE(ed.undo());
  EXPECT_EQ(ed.document(), start);
  for (std::size_t k = 1; k < states.size(); ++k) {
    ASSERT_TRUE(ed.redo());
    ASSERT_EQ(ed.document(), states[k]) << "redo to state " << k << ", seed " << seed;
  }
  EXPECT_FALSE(ed.redo());
  EXPECT_EQ(ed.document(), final_state);

  // A new edit after undoing drops the redo steps.
  ed.undo();
  ed.apply(SetFauxShading{!ed.document().faux_shading});
  EXPECT_FALSE(ed.can_redo());
}

}  // namespace

TEST(Undo, RandomEditSequencesUndoAndRedoExactly) {
  for (unsigned seed : {1u, 2u, 3u, 4u}) run_sequence(seed, 400);
}

TEST(Undo, PaintStrokesAreUndoable) {
  TfDocument start;
  start.resolution = {64, 32, 16};
  TfEditor ed(start);
  const Brush brush{0.2, 0.3, false, {1, 0, 0}, 0.9, {0.5, 0.5, 0.5}, 0.2};
  ed.apply(PaintStroke{brush, {{0.5, 0.5}}});  // allocates the layer
  ASSERT_FALSE(ed.document().paint.empty());
  const TfDocument one = ed.document();
  Brush eraser = brush;
  eraser.erase = true;
  ed.apply(PaintStroke{eraser, {{0.4, 0.4}, {0.6, 0.6}}});
  EXPECT_NE(ed.document().paint, one.paint);
  ed.undo();
  EXPECT_EQ(ed.document(), one);
  ed.undo();
  EXPECT_TRUE(ed.document().paint.empty());
  ed.redo();
  ed.redo();
  EXPECT_LT(ed.document().paint.at(16, 8).alpha, one.paint.at(16, 8).alpha);
  EXPECT_GT(one.paint.at(16, 8).alpha, 0.5f);
}
