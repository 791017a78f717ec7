// Orthographic frames in three passes (render/slicer/slab_passes.h): the interior of each slice holds
// exactly the rays whose slab is the whole cell, the exit ring, the entry ring and the interior
// each cover their part of every polygon, and the image equals that of the shader that clips
// every slab, in every mode that uses the passes, back to front and front to back (early ray
// termination); frames the passes do not fit (or whole slices) draw as before.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "classify/preintegration/preintegration_2d.h"
#include "classify/preintegration/preintegration_table.h"
#include "render/camera.h"
#include "render/reference/reference_integrator.h"
#include "render/slicer/slab_passes.h"
#include "render/slicer/slice_renderer.h"
#include "support/gl_test_fixture.h"
#include "support/render_test_scenes.h"

namespace tfwb {
namespace {

const glm::dvec3 kExtent{32.0, 24.0, 40.0};

bool inside_box(const glm::dvec3& p, double slack = 0.0) {
  return glm::all(glm::lessThanEqual(glm::abs(p), 0.5 * kExtent + slack));
}

// Is p (in the plane of the convex polygon, seen along `axis`) inside it, by more than `margin`
// (margin < 0: within -margin outside it)?
bool in_convex(const std::vector<glm::dvec3>& polygon, const glm::dvec3& axis, const glm::dvec3& p, double margin = 0.0) {
  if (polygon.size() < 3) return false;
  glm::dvec3 centre(0.0);
  for (const auto& q : polygon) centre += q;
  centre /= static_cast<double>(polygon.size());
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec3 &a = polygon[i], &b = polygon[(i + 1) % polygon.size()];
    glm::dvec3 inward = glm::normalize(glm::cross(axis, b - a));
    if (glm::dot(inward, centre - a) < 0.0) inward = -inward;
    if (glm::dot(inward, p - a) < margin) return false;
  }
  return true;
}

// Triangles (x y z per vertex) covering p, seen along `axis`.
int covering_triangles(const std::vector<float>& xyz, const glm::dvec3& axis, const glm::dvec3& p) {
  int n = 0;
  for (std::size_t t = 0; t + 9 <= xyz.size(); t += 9) {
    const std::vector<glm::dvec3> tri{{xyz[t], xyz[t + 1], xyz[t + 2]}, {xyz[t + 3], xyz[t + 4], xyz[t + 5]},
                                      {xyz[t + 6], xyz[t + 7], xyz[t + 8]}};
    if (std::abs(glm::dot(tri[0], axis) - glm::dot(p, axis)) < 1e-3 && in_convex(tri, axis, p)) ++n;
  }
  return n;
}

glm::dvec3 random_axis(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
}

// A basis of the plane perpendicular to `axis`.
std::pair<glm::dvec3, glm::dvec3> plane_basis(const glm::dvec3& axis) {
  const glm::dvec3 u = glm::normalize(glm::cross(axis, std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
  return {u, glm::cross(axis, u)};
}

TEST(SlabPasses, TheInteriorHoldsExactlyTheRaysWhoseSlabIsTheWholeCell) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int inside = 0, outside = 0;
  for (int view = 0; view < 12; ++view) {
    const glm::dvec3 axis = random_axis(rng);
    const SliceStack stack = view_aligned_slices(kExtent, axis, 1.7);
    const auto [u, v] = plane_basis(axis);
    ASSERT_GT(stack.depths.size(), 4u);
    EXPECT_TRUE(slab_interior(kExtent, stack, 0).empty()) << "the extreme cells reach to the faces";
    EXPECT_TRUE(slab_interior(kExtent, stack, stack.depths.size() - 1).empty());
    for (std::size_t k = 1; k + 1 < stack.depths.size(); ++k) {
      const std::vector<glm::dvec3> interior = slab_interior(kExtent, stack, k);
      const double h = 0.5 * stack.spacing_mm;
      for (int i = 0; i < 60; ++i) {
        const glm::dvec3 p = stack.depths[k] * axis + 30.0 * (unit(rng) * u + unit(rng) * v);
        const bool whole = inside_box(p - h * axis) && inside_box(p + h * axis);
        // Points within 1e-9 mm of the interior's edge may go either way.
        if (in_convex(interior, axis, p, 1e-9)) {
          EXPECT_TRUE(whole) << "view " << view << " slice " << k;
          ++inside;
        } else if (!in_convex(interior, axis, p, -1e-9)) {
          EXPECT_FALSE(whole) << "view " << view << " slice " << k;
          ++outside;
        }
      }
    }
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(outside, 1000);
}

TEST(SlabPasses, CellCrossSectionsAreWhereTheRaysAreInTheBox) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int inside = 0, outside = 0;
  for (int view = 0; view < 8; ++view) {
    const glm::dvec3 axis = random_axis(rng);
    const SliceStack stack = view_aligned_slices(kExtent, axis, 2.9);
    const auto [u, v] = plane_basis(axis);
    for (std::size_t k = 0; k < stack.depths.size(); ++k)
      for (const double offset : {-0.5 * stack.spacing_mm, 0.5 * stack.spacing_mm}) {
        const std::vector<glm::dvec3> section = cell_cross_section(kExtent, stack, k, offset);
        for (int i = 0; i < 40; ++i) {
          const glm::dvec3 p = stack.depths[k] * axis + 30.0 * (unit(rng) * u + unit(rng) * v);
          if (in_convex(section, axis, p, 1e-9)) {
            EXPECT_TRUE(inside_box(p + offset * axis, 1e-9)) << "view " << view << " slice " << k;
            ++inside;
          } else if (!in_convex(section, axis, p, -1e-9)) {
            EXPECT_FALSE(inside_box(p + offset * axis, -1e-9)) << "view " << view << " slice " << k;
            ++outside;
          }
        }
      }
  }
  EXPECT_GT(inside, 500);
  EXPECT_GT(outside, 500);
}

// The faces toward the eye and those away from it each cover the box's silhouette once: their
// triangles' areas seen along the rays add up to the silhouette's (|forward . n| per face), all
// facing one way; seen along an axis, one face each.
TEST(SlabPasses, TheBoxFacesTowardAndAwayFromTheEyeEachCoverItsSilhouetteOnce) {
  const glm::dvec3 extent{32.0, 24.0, 40.0};
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<glm::dvec3> directions{{0.0, 0.0, -1.0}, {1.0, 0.0, 0.0}};
  for (int i = 0; i < 20; ++i) directions.push_back(glm::normalize(glm::dvec3(n(rng), n(rng), n(rng))));
  for (const glm::dvec3& forward : directions) {
    const glm::dvec3 a = glm::abs(forward);
    const double silhouette = a.x * extent.y * extent.z + a.y * extent.x * extent.z + a.z * extent.x * extent.y;
    for (const bool toward : {true, false}) {
      const std::vector<float> xyz = box_face_triangles(extent, forward, toward);
      double area = 0.0;
      for (std::size_t t = 0; t + 9 <= xyz.size(); t += 9) {
        const glm::dvec3 p0(xyz[t], xyz[t + 1], xyz[t + 2]), p1(xyz[t + 3], xyz[t + 4], xyz[t + 5]),
            p2(xyz[t + 6], xyz[t + 7], xyz[t + 8]);
        const glm::dvec3 normal = glm::cross(p1 - p0, p2 - p0);
        const double seen = glm::dot(normal, forward);
        area += 0.5 * std::abs(seen);
        // The triangle's face, whose outward normal points against the rays (toward) or along them.
        const glm::dvec3 centre = (p0 + p1 + p2) / 3.0;
        const glm::dvec3 outward = glm::dvec3(glm::greaterThan(glm::abs(centre), 0.5 * extent - 1e-3)) * glm::sign(centre);
        EXPECT_EQ(glm::dot(outward, forward) < 0.0, toward);
      }
      EXPECT_NEAR(area, silhouette, 1e-3 * silhouette) << toward;
      if (forward == directions[0] || forward == directions[1]) {
        EXPECT_EQ(xyz.size(), 18u) << "seen along an axis: one face, two triangles";
      }
    }
  }
}

TEST(SlabPasses, ExitRingEntryRingAndInteriorEachCoverTheirPartOfEveryPolygonOnce) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  constexpr double kOverlap = 0.05;
  int counted[3] = {0, 0, 0};
  for (int view = 0; view < 6; ++view) {
    const glm::dvec3 axis = random_axis(rng);
    const SliceStack stack = view_aligned_slices(kExtent, axis, 2.3);
    const auto [u, v] = plane_basis(axis);
    const std::size_t n = stack.depths.size();
    const double h = 0.5 * stack.spacing_mm;
    // Each slice: its own cross-section and a smaller square overlapping its edge (as skipping's
    // brick polygons do).
    SlicePolygons slices(n);
    for (std::size_t k = 0; k < n; ++k) {
      slices[k].push_back(stack.polygons[k]);
      const glm::dvec3 c = stack.depths[k] * axis + 9.0 * u;
      slices[k].push_back({c - 6.0 * u - 6.0 * v, c + 6.0 * u - 6.0 * v, c + 6.0 * u + 6.0 * v, c - 6.0 * u + 6.0 * v});
    }
    for (const std::size_t k : {std::size_t{0}, std::size_t{1}, n / 2, n - 2, n - 1}) {
      SlicePolygons only_k(n);
      only_k[k] = slices[k];
      const SlabPassTriangles passes = split_slab_passes(kExtent, stack, only_k, kOverlap);
      // The extreme cells reach to the faces: the back-most is all exit, the front-most has no
      // interior.
      const std::vector<glm::dvec3> back = k == 0 ? std::vector<glm::dvec3>{} : cell_cross_section(kExtent, stack, k, -h);
      const std::vector<glm::dvec3> front = k + 1 == n ? std::vector<glm::dvec3>{} : cell_cross_section(kExtent, stack, k, h);
      for (int i = 0; i < 1000; ++i) {
        const glm::dvec3 p = stack.depths[k] * axis + 30.0 * (unit(rng) * u + unit(rng) * v);
        int in_polygons = 0;
        for (const auto& polygon : only_k[k]) in_polygons += in_convex(polygon, axis, p, 1e-6) ? 1 : 0;
        if (!in_polygons) continue;
        const int exit = covering_triangles(passes.exit_ring, axis, p);
        const int entry = covering_triangles(passes.entry_ring, axis, p);
        const int inner = covering_triangles(passes.interior, axis, p);
        const double band = kOverlap + 1e-6;
        // Away from the edges the pieces were cut along (by more than the overlap), one pass
        // only, the interior as often as polygons cover the point, a ring at least that often
        // (its pieces, cut along successive edges, overlap near the section's corners); near
        // the edges, at least one.
        const bool outside_back = !in_convex(back, axis, p, -band), inside_back = in_convex(back, axis, p, band);
        const bool outside_front = !in_convex(front, axis, p, -band), inside_front = in_convex(front, axis, p, band);
        if (outside_back) {
          EXPECT_GE(exit, in_polygons) << "slice " << k;
          EXPECT_EQ(entry + inner, 0) << "slice " << k;
          ++counted[0];
        } else if (inside_back && outside_front) {
          EXPECT_GE(entry, in_polygons) << "slice " << k;
          EXPECT_EQ(exit + inner, 0) << "slice " << k;
          ++counted[1];
        } else if (inside_back && inside_front) {
          EXPECT_EQ(inner, in_polygons) << "slice " << k;
          EXPECT_EQ(exit + entry, 0) << "slice " << k;
          ++counted[2];
        } else {
          EXPECT_GE(exit + entry + inner, in_polygons) << "slice " << k;
        }
      }
    }
  }
  for (int c : counted) EXPECT_GT(c, 200);
}

class SlabPassRender : public test::GlContextTest {};

// The largest difference between the three passes and the clipping shader for `settings`,
// which must use the passes.
double passes_difference(SliceRenderer& renderer, FrameSettings settings) {
  // The same slabs, each corrected per fragment: the corrected TF table, which the interiors
  // alone read, errs by its own tolerance (test_render_corrected_tf.cpp).
  settings.corrected_tf_table = false;
  settings.interior_slabs = false;
  EXPECT_FALSE(renderer.draw(settings).interior_slab_passes);
  const RgbaImage clipped = renderer.read();
  settings.interior_slabs = true;
  EXPECT_TRUE(renderer.draw(settings).interior_slab_passes);
  const RgbaImage passes = renderer.read();
  double peak = 0.0;
  for (float v : clipped.pixels) peak = std::max(peak, double(v));
  EXPECT_GT(peak, 0.05) << "the frame must show something";
  return compare_images(passes, clipped).max_abs;
}

// Float rounding of the same slabs: the image is the same.
constexpr double kSameImage = 2e-5;

TEST_F(SlabPassRender, AHomogeneousBoxFromEveryDirectionEqualsClippingEverySlab) {
  // Every pixel of the box's silhouette and its faces seen at grazing angles: the cases where
  // rays enter or leave the box near a cell's face.
  const ScalarField field = test::homogeneous_field({32, 24, 40}, 0.5);
  const TfTable1D tf = test::constant_tf(0.03f, {0.8f, 0.6f, 0.4f});
  SliceRenderer renderer(context());
  load_scene(renderer, {.volume = &field, .tf_1d = &tf}, FrameSettings{});
  for (double azimuth : {0.0, 35.0, 90.0, 12.5, 271.0})
    for (double elevation : {0.0, 25.0, -60.0, 89.0, 7.0})
      for (double rate : {1.0, 0.7, 2.0}) {
        FrameSettings s;
        s.width = s.height = 64;
        s.camera.azimuth_deg = azimuth;
        s.camera.elevation_deg = elevation;
        s.slices_per_voxel = rate;
        s.skipping = EmptySpaceSkipping::On;  // every brick visible: the box drawn as one
        EXPECT_LT(passes_difference(renderer, s), kSameImage)
            << "azimuth " << azimuth << " elevation " << elevation << " rate " << rate;
      }
  // One to three slices: the extreme cells, all ring, hold every slab or nearly.
  for (int slices : {1, 2, 3}) {
    FrameSettings s;
    s.width = s.height = 64;
    s.camera.azimuth_deg = 35.0;
    s.camera.elevation_deg = 25.0;
    s.slice_count = slices;
    s.skipping = EmptySpaceSkipping::On;
    EXPECT_LT(passes_difference(renderer, s), kSameImage) << slices << " slices";
  }
  // ... and the reference's image of the box.
  FrameSettings s;
  s.width = s.height = 64;
  s.camera.azimuth_deg = 35.0;
  s.camera.elevation_deg = 25.0;
  EXPECT_LT(compare_images(renderer.render(s), render_reference({.volume = &field, .tf_1d = &tf}, s)).max_abs, kSameImage);
}

struct BlobScene {
  ScalarField field = test::blob_field(64);
  GradientVolume gradients = GradientVolume::from_vectors(field.dims, test::blob_gradient(64), 0.05);
  TfTable1D tf = test::sparse_peak_tf(0.55, 0.08, 0.5f, 256);
};

FrameSettings blob_view(RenderMode mode, bool shading, double rate, EmptySpaceSkipping skipping) {
  FrameSettings s = test::oblique_view(mode, shading, rate);
  s.skipping = skipping;
  return s;
}

TEST_F(SlabPassRender, PostPreintAndPreclassEqualClippingEverySlab) {
  const BlobScene b;
  const EmptySpaceSkipping on = EmptySpaceSkipping::On;
  SliceRenderer renderer(context());
  load_scene(renderer, {.volume = &b.field, .gradients = &b.gradients, .tf_1d = &b.tf}, blob_view(RenderMode::Preclass, true, 1.0, on));
  EXPECT_LT(passes_difference(renderer, blob_view(RenderMode::Post, false, 1.0, on)), kSameImage);
  EXPECT_LT(passes_difference(renderer, blob_view(RenderMode::Post, true, 0.6, on)), kSameImage);
  EXPECT_LT(passes_difference(renderer, blob_view(RenderMode::Preclass, true, 1.0, on)), kSameImage);
  for (double rate : {0.4, 1.0, 2.5}) {
    const FrameSettings s = blob_view(RenderMode::Preint, rate > 1.0, rate, on);
    const double spacing = slice_spacing_mm(s, b.field.extent_mm(), b.field.spacing_mm);
    renderer.set_preintegration(PreintegrationTexture::from_table(build_preintegration_table(b.tf, spacing)));
    EXPECT_LT(passes_difference(renderer, s), kSameImage) << "preint at rate " << rate;
  }
}

// With every brick visible the rings come from the box's faces (render/slicer/slab_passes.h
// box_face_triangles): each ray's entry and exit slab found from the face point, over a field
// that varies, from oblique, grazing and axis-aligned directions, back to front and front to
// back; a TF that leaves bricks out keeps the slices' rings.
TEST_F(SlabPassRender, RingsFromTheBoxFacesEqualClippingEverySlab) {
  const BlobScene b;
  TfTable1D everywhere;  // no brick without opacity: 0.05 + 0.4 s, colour along s
  everywhere.entries.resize(64);
  for (std::size_t i = 0; i < everywhere.entries.size(); ++i) {
    const float x = static_cast<float>(i) / 63.0f;
    everywhere.entries[i].alpha = 0.05f + 0.4f * x;
    everywhere.entries[i].color = {x, 1.0f - x, 0.5f};
  }
  SliceRenderer renderer(context());
  load_scene(renderer, {.volume = &b.field, .gradients = &b.gradients, .tf_1d = &everywhere},
             blob_view(RenderMode::Post, false, 1.0, EmptySpaceSkipping::On));
  for (const double azimuth : {30.0, 0.0, 90.0, 12.5})
    for (const double elevation : {20.0, 0.0, -60.0, 89.0})
      for (const RenderMode mode : {RenderMode::Post, RenderMode::Preint})
        for (const bool early : {false, true}) {
          FrameSettings s = blob_view(mode, false, 0.7, EmptySpaceSkipping::On);
          s.camera.azimuth_deg = azimuth;
          s.camera.elevation_deg = elevation;
          s.samples_per_slab = 4;
          // Front to back, masking at opacity 1, which these rays never reach: the same image.
          if (early) s.early_termination = EarlyRayTermination{.enabled = true, .opacity = 1.0, .check_every_samples = 4};
          if (mode == RenderMode::Preint) {
            const double spacing = slice_spacing_mm(s, b.field.extent_mm(), b.field.spacing_mm) / s.samples_per_slab;
            renderer.set_preintegration(PreintegrationTexture::from_table(build_preintegration_table(everywhere, spacing)));
          }
          const FrameInfo info = renderer.draw(s);
          ASSERT_EQ(info.visible_brick_fraction, 1.0);
          EXPECT_TRUE(info.rings_from_box_faces);
          EXPECT_EQ(info.termination_checks > 0, early);
          EXPECT_LT(passes_difference(renderer, s), kSameImage)
              << mode_name(mode) << (early ? " early" : "") << " azimuth " << azimuth << " elevation " << elevation;
        }
  renderer.set_transfer_function(b.tf);  // a peak: most bricks out
  const FrameInfo sparse = renderer.draw(blob_view(RenderMode::Post, false, 0.7, EmptySpaceSkipping::On));
  EXPECT_TRUE(sparse.interior_slab_passes);
  EXPECT_LT(sparse.visible_brick_fraction, 1.0);
  EXPECT_FALSE(sparse.rings_from_box_faces);
}

TEST_F(SlabPassRender, TwoDimensionalTfsEqualClippingEverySlab) {
  const BlobScene b;
  const TfTable2D tf = test::boundary_tf_2d(128, 32, 0.5f);
  SliceRenderer renderer(context());
  load_scene(renderer, {.volume = &b.field, .gradients = &b.gradients, .tf_2d = &tf},
             blob_view(RenderMode::Post, true, 1.0, EmptySpaceSkipping::On));
  EXPECT_LT(passes_difference(renderer, blob_view(RenderMode::Post, true, 1.0, EmptySpaceSkipping::On)), kSameImage);
  const FrameSettings s = blob_view(RenderMode::Preint, false, 0.5, EmptySpaceSkipping::On);
  const double spacing = slice_spacing_mm(s, b.field.extent_mm(), b.field.spacing_mm);
  renderer.set_preintegration(PreintegrationTexture::from_table(build_preintegration_table_2d(tf, spacing, 16)));
  // The 2D table is steep in s at this rate: the last float bits of a fragment's position show
  // up to twice as much here (as for skipping, test_render_skipping.cpp).
  EXPECT_LT(passes_difference(renderer, s), 2 * kSameImage);
}

TEST_F(SlabPassRender, EarlyTerminatedFramesDrawThePassesFrontToBack) {
  // Opacity 1 is never reached here: nothing is masked, so the entry ring, the interiors nearest
  // first and the exit ring under the "under" operator give the back-to-front passes' image, and
  // that of front-to-back slices clipping every slab.
  const ScalarField field = test::homogeneous_field({32, 24, 40}, 0.5);
  const TfTable1D tf = test::constant_tf(0.03f, {0.8f, 0.6f, 0.4f});
  SliceRenderer renderer(context());
  load_scene(renderer, {.volume = &field, .tf_1d = &tf}, FrameSettings{});
  for (double azimuth : {0.0, 35.0, 271.0})
    for (double elevation : {0.0, 25.0, -60.0})
      for (int samples_per_slab : {1, 3}) {
        FrameSettings s;
        s.width = s.height = 64;
        s.camera.azimuth_deg = azimuth;
        s.camera.elevation_deg = elevation;
        s.slices_per_voxel = 0.7 * samples_per_slab;
        s.samples_per_slab = samples_per_slab;
        s.skipping = EmptySpaceSkipping::On;
        const RgbaImage back_to_front = renderer.render(s);
        s.early_termination = {.enabled = true, .opacity = 1.0, .check_every_samples = 2};
        const FrameInfo info = renderer.draw(s);
        EXPECT_TRUE(info.interior_slab_passes);
        EXPECT_GT(info.termination_checks, 3);
        EXPECT_LT(compare_images(renderer.read(), back_to_front).max_abs, kSameImage)
            << "azimuth " << azimuth << " elevation " << elevation << " samples per slab " << samples_per_slab;
        EXPECT_LT(passes_difference(renderer, s), kSameImage);
      }
  // The blob in post (the interiors' corrected table), preint and with a 2D TF.
  const BlobScene b;
  const TfTable2D tf_2d = test::boundary_tf_2d(128, 32, 0.5f);
  const FrameSettings post = blob_view(RenderMode::Post, false, 1.0, EmptySpaceSkipping::On);
  load_scene(renderer, {.volume = &b.field, .gradients = &b.gradients, .tf_1d = &b.tf}, post);
  const EarlyRayTermination never{.enabled = true, .opacity = 1.0, .check_every_samples = 4};
  FrameSettings s = post;
  s.early_termination = never;
  EXPECT_GT(renderer.draw(s).corrected_tf_entries, 0u);
  EXPECT_LT(passes_difference(renderer, s), kSameImage);
  s = blob_view(RenderMode::Preint, false, 0.5, EmptySpaceSkipping::On);
  s.samples_per_slab = 4;
  s.early_termination = never;
  const double spacing = slice_spacing_mm(s, b.field.extent_mm(), b.field.spacing_mm) / s.samples_per_slab;
  renderer.set_preintegration(PreintegrationTexture::from_table(build_preintegration_table(b.tf, spacing)));
  EXPECT_LT(passes_difference(renderer, s), kSameImage);
  load_scene(renderer, {.volume = &b.field, .gradients = &b.gradients, .tf_2d = &tf_2d}, post);
  s = blob_view(RenderMode::Post, true, 1.0, EmptySpaceSkipping::On);
  s.early_termination = never;
  EXPECT_LT(passes_difference(renderer, s), kSameImage);
}

TEST_F(SlabPassRender, PerspectiveLitAndWholeSliceFramesClipEverySlab) {
  const BlobScene b;
  SliceRenderer renderer(context());
  const FrameSettings base = blob_view(RenderMode::Post, true, 1.0, EmptySpaceSkipping::Auto);
  load_scene(renderer, {.volume = &b.field, .gradients = &b.gradients, .tf_1d = &b.tf}, base);
  EXPECT_TRUE(renderer.draw(base).interior_slab_passes);
  FrameSettings perspective = base;
  perspective.camera.projection = Projection::Perspective;
  EXPECT_FALSE(renderer.draw(perspective).interior_slab_passes);
  FrameSettings lit = base;
  lit.global_light.model = LightingModel::Shadows;
  EXPECT_FALSE(renderer.draw(lit).interior_slab_passes);
  FrameSettings mip = base;
  mip.mode = RenderMode::Mip;
  EXPECT_FALSE(renderer.draw(mip).interior_slab_passes);
  FrameSettings whole = base;
  whole.skipping = EmptySpaceSkipping::Off;
  EXPECT_FALSE(renderer.draw(whole).interior_slab_passes);
}

}  // namespace
}  // namespace tfwb
