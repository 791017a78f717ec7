#include "render/reference/reference_integrator.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "classify/parallel.h"
#include "classify/render_mode.h"
#include "classify/tf/optical_model.h"
#include "render/optics.h"
#include "render/clip.h"
#include "render/reference/trilinear_sampler.h"
#include "render/slicer/half_angle.h"
#include "render/slicer/preclassification.h"

namespace tfwb {
namespace {

// Entry and exit of the ray through the box [-extent/2, extent/2] (slab method); t0 >= t1 when
// it misses.
glm::dvec2 box_interval(const Ray& ray, const glm::dvec3& extent) {
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double h = 0.5 * extent[a];
    if (ray.direction[a] == 0.0) {
      if (std::abs(ray.origin[a]) > h) return {1.0, 0.0};
      continue;
    }
    double lo = (-h - ray.origin[a]) / ray.direction[a], hi = (h - ray.origin[a]) / ray.direction[a];
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
  }
  return {t0, t1};
}

// The gradient texels (16-bit snorm) trilinearly at `cell`, decoded as the texture is.
std::array<double, 4> gradient_at(const GradientVolume& gradients, const TrilinearCell& cell) {
  std::array<double, 4> g = cell.sample(gradients.texels.data());
  for (double& c : g) c *= GradientVolume::kSnormStep;
  return g;
}

// ShaderGradients at p: the shaders' formula (render/slicer/shaders/slice/sampling.glsl
// gradient_at) on the trilinear field, whose sampler clamps to the edge voxels as the texture does.
std::array<double, 4> shader_gradient_at(const ScalarField& f, std::span<const float> samples, const ShaderGradients& sg,
                                         const glm::dvec3& p) {
  const glm::dvec3 factor = sg.factor(f.spacing_mm);
  glm::dvec3 d(0.0);
  for (int a = 0; a < 3; ++a) {
    glm::dvec3 offset(0.0);
    offset[a] = f.spacing_mm[a];
    d[a] = (trilinear_cell(f.dims, f.spacing_mm, p + offset).sample(samples.data()) -
            trilinear_cell(f.dims, f.spacing_mm, p - offset).sample(samples.data())) * factor[a];
  }
  const double length = glm::length(d);
  const glm::dvec3 n = d / std::max(length, 1.0);
  return {n.x, n.y, n.z, std::min(length, 1.0)};
}

struct Integrator {
  const SceneData& scene;
  const FrameSettings& settings;
  const ReferenceOptions& options;
  CameraFrame frame;
  glm::dvec3 extent{0.0};
  glm::dvec3 light{0.0};
  double max_step_mm = 1.0;
  // The field's samples: its own, or (a view) a copy made for this image.
  std::vector<float> field_storage;
  std::span<const float> field_samples;
  std::vector<float> y_storage;  // the y axis' samples, the same way (empty without a y axis)
  std::span<const float> y_samples;
  bool use_gradient = false;
  bool preclassified = false;
  std::vector<std::array<float, 4>> classified;
  double l0 = 1.0;
  // Lighting: the light's view (where the light map lies) and the point light's position.
  bool lit = false;
  bool translucent = false;
  bool point_light = false;
  glm::dvec3 light_position{0.0};
  CameraFrame light_frame;

  Integrator(const SceneData& sc, const FrameSettings& se, const ReferenceOptions& op)
      : scene(sc), settings(se), options(op) {
    if (!scene.volume) throw std::invalid_argument("reference: the scene has no volume");
    field_samples = scene.volume->samples(field_storage);
    if (scene.y_axis) {
      if (scene.y_axis->dims != scene.volume->dims)
        throw std::invalid_argument("reference: the y axis' dims differ from the volume's");
      y_samples = scene.y_axis->samples(y_storage);
    }
    const RenderMode mode = settings.mode;
    if (classifies(mode) && !scene.tf_1d && !scene.tf_2d) throw std::invalid_argument("reference: the scene has no transfer function");
    const SceneNeeds needs = scene_needs(settings, scene.tf_2d != nullptr);
    use_gradient = needs.gradients;
    if (use_gradient && !scene.has_gradients()) throw std::invalid_argument("reference: this mode needs gradients");
    if (!(options.step_voxels > 0.0)) throw std::invalid_argument("reference: the step must be positive");
    extent = scene.volume->extent_mm();
    frame = make_camera_frame(settings.camera, extent, scene.volume->spacing_mm, settings.width, settings.height);
    light = light_direction(frame, settings.local_shading);
    max_step_mm = options.step_voxels * scene.volume->min_spacing_mm();
    preclassified = mode == RenderMode::Preclass && options.integrate_preclassified;
    if (preclassified) classified = preclassify(scene);
    l0 = scene.tf_2d ? scene.tf_2d->l0 : scene.tf_1d ? scene.tf_1d->l0 : 1.0;
    lit = settings.global_light.enabled();
    if (lit) {
      if (!lightable(mode))
        throw std::invalid_argument("reference: lighting works in the " + mode_names("and", lightable) +
                                    " modes, not in " + mode_name(mode));
      translucent = settings.global_light.model == LightingModel::Translucent;
      point_light = settings.global_light.point_distance_mm > 0.0;
      light_position = light * settings.global_light.point_distance_mm;
      light_frame = light_camera_frame(light, settings.global_light.point_distance_mm, extent, light_buffer_size(settings));
    }
  }

  // (grad f / g_max, g) at p (whose cell is `cell`): the texels', else the shaders' formula.
  std::array<double, 4> gradient(const TrilinearCell& cell, const glm::dvec3& p) const {
    if (scene.gradients) return gradient_at(*scene.gradients, cell);
    return shader_gradient_at(*scene.volume, field_samples, *scene.shader_gradients, p);
  }

  // A 2D TF's second coordinate at p: y where the scene has a y axis (trilinear, as its texture
  // is sampled), else g of `grad` (the gradient at p).
  double tf_y(const TrilinearCell& cell, const std::array<double, 4>& grad) const {
    return y_samples.empty() ? grad[3] : cell.sample(y_samples.data());
  }

  // The TF's extinction and the indirect light's per-channel extinction at p.
  void extinctions(const glm::dvec3& p, double& tau, glm::dvec3& tau_indirect) const {
    const ScalarField& f = *scene.volume;
    const TrilinearCell cell = trilinear_cell(f.dims, f.spacing_mm, p);
    const double s = cell.sample(field_samples.data());
    const double g = !scene.tf_2d ? 0.0 : scene.y_axis ? tf_y(cell, {}) : gradient(cell, p)[3];
    const TfSample t = scene.tf_2d ? scene.tf_2d->lookup(s, g) : scene.tf_1d->lookup(s);
    tau = extinction_from_alpha(t.alpha, l0);
    if (translucent)
      for (int c = 0; c < 3; ++c) tau_indirect[c] = extinction_from_alpha(t.indirect[c], l0);
  }

  // The light map's value where p falls in the light's view, bilinear on its pixel centres and
  // clamped at its edges as GL_LINEAR + GL_CLAMP_TO_EDGE samples it (row 0 at the view's top).
  glm::dvec3 light_map_at(const glm::dvec3& p) const {
    const RgbaImage& map = *settings.global_light.light_map;
    const glm::dvec4 clip = light_frame.projection_matrix() * light_frame.view() * glm::dvec4(p, 1.0);
    const double u = 0.5 * clip.x / clip.w + 0.5, v = 0.5 * clip.y / clip.w + 0.5;
    const double x = std::clamp(u * map.width - 0.5, 0.0, map.width - 1.0);
    const double y = std::clamp((1.0 - v) * map.height - 0.5, 0.0, map.height - 1.0);
    const int x0 = std::min(static_cast<int>(x), std::max(map.width - 2, 0)), y0 = std::min(static_cast<int>(y), std::max(map.height - 2, 0));
    const int x1 = std::min(x0 + 1, map.width - 1), y1 = std::min(y0 + 1, map.height - 1);
    const double fx = x - x0, fy = y - y0;
    glm::dvec3 out(0.0);
    for (int c = 0; c < 3; ++c)
      out[c] = (1 - fy) * ((1 - fx) * map.pixel(x0, y0)[c] + fx * map.pixel(x1, y0)[c]) +
               fy * ((1 - fx) * map.pixel(x0, y1)[c] + fx * map.pixel(x1, y1)[c]);
    return out;
  }

  // The light reaching p (single scattering toward the light, docs/rendering.md "Lighting"): the
  // shadow ray from p to where it leaves the box, integrated with the same midpoint sub-steps
  // as the eye's rays. Shadows: I_d = L T. Translucent: P I_d + max(I_i - I_d, 0) with
  // I_i = L T_i through the indirect extinction, unblurred (the renderer's blur is not modelled).
  glm::dvec3 light_at(const glm::dvec3& p, const glm::dvec3& l, const glm::dvec3& view_dir) const {
    const glm::dvec2 range = clipped(box_interval({p, l}, extent), p, l);
    const double start = std::max(range.x, 0.0), length = std::max(range.y - start, 0.0);
    const auto n = static_cast<std::size_t>(std::ceil(length / max_step_mm));
    const double h = n > 0 ? length / static_cast<double>(n) : 0.0;
    double depth = 0.0;
    glm::dvec3 depth_indirect(0.0);
    for (std::size_t i = 0; i < n; ++i) {
      double tau = 0.0;
      glm::dvec3 tau_i(0.0);
      extinctions(p + (start + (static_cast<double>(i) + 0.5) * h) * l, tau, tau_i);
      depth += tau * h;
      depth_indirect += tau_i * h;
      if (depth > 30.0 && (!translucent || std::min({depth_indirect.x, depth_indirect.y, depth_indirect.z}) > 30.0)) break;
    }
    glm::dvec3 source = settings.global_light.color;
    if (settings.global_light.light_map) source *= light_map_at(p);
    const glm::dvec3 direct = source * std::exp(-depth);
    if (!translucent) return direct;
    const glm::dvec3 indirect = source * glm::exp(-depth_indirect);
    return henyey_greenstein_peak1(glm::dot(l, view_dir), settings.global_light.phase_g) * direct +
           glm::max(indirect - direct, glm::dvec3(0.0));
  }

  // Emission (non-associated colour after shading) and extinction at p for direction dir.
  void optics(const glm::dvec3& p, const glm::dvec3& dir, glm::dvec3& color, double& tau) const {
    const ScalarField& f = *scene.volume;
    const TrilinearCell cell = trilinear_cell(f.dims, f.spacing_mm, p);
    std::array<double, 4> grad{};
    if (use_gradient) grad = gradient(cell, p);
    double shading_weight = 1.0, alpha = 0.0;
    if (preclassified) {
      const auto v = cell.sample(classified.data());
      alpha = v[3];
      color = alpha > 0.0 ? glm::dvec3(v[0], v[1], v[2]) / alpha : glm::dvec3(0.0);
    } else {
      const double s = cell.sample(field_samples.data());
      const TfSample t = scene.tf_2d ? scene.tf_2d->lookup(s, tf_y(cell, grad)) : scene.tf_1d->lookup(s);
      alpha = t.alpha;
      color = {t.color[0], t.color[1], t.color[2]};
      shading_weight = t.shading;
    }
    tau = extinction_from_alpha(alpha, l0);
    if (settings.shading) {
      const double S = shading_weight * (settings.surface_scalar ? surface_scalar(grad[3]) : 1.0);
      color *= (1.0 - S) + blinn_phong({grad[0], grad[1], grad[2]}, dir, light_toward(p), settings.local_shading) * S;
    }
    if (lit && tau > 0.0) color *= light_at(p, light_toward(p), dir);
  }

  // `range` cut to the clip region (FrameSettings::clip), for the ray origin + t dir.
  glm::dvec2 clipped(glm::dvec2 range, const glm::dvec3& origin, const glm::dvec3& dir) const {
    if (!settings.clip.enabled()) return range;
    const glm::dvec2 keep = clip_interval(settings.clip, origin, dir);
    return {std::max(range.x, keep.x), std::min(range.y, keep.y)};
  }

  glm::dvec3 light_toward(const glm::dvec3& p) const {
    return point_light ? glm::normalize(light_position - p) : light;
  }

  double scalar(const glm::dvec3& p) const {
    const ScalarField& f = *scene.volume;
    return trilinear_cell(f.dims, f.spacing_mm, p).sample(field_samples.data());
  }

  Rgbaf pixel(int x, int y) const {
    const Ray ray = frame.ray(x + 0.5, y + 0.5);
    glm::dvec2 range = clipped(box_interval(ray, extent), ray.origin, ray.direction);
    range.x = std::max(range.x, 0.0);  // the ray starts at the eye, which may be inside the box
    if (!(range.y > range.x)) return {0.f, 0.f, 0.f, 0.f};
    const double length = range.y - range.x;
    const auto n = static_cast<std::size_t>(std::ceil(length / max_step_mm));
    const double h = length / static_cast<double>(std::max<std::size_t>(n, 1));
    switch (settings.mode) {  // every mode listed, so that -Wswitch names a new one
      case RenderMode::Post:
      case RenderMode::Preint:
      case RenderMode::Preclass: return dvr(ray, range.x, h, n);
      case RenderMode::Mip: return mip(ray, range.x, h, n);
      case RenderMode::Iso: return iso(ray, range.x, h, n);
    }
    throw std::logic_error("reference: a render mode without its integrator");
  }

  Rgbaf dvr(const Ray& ray, double t0, double h, std::size_t n) const {
    glm::dvec3 C(0.0);
    double T = 1.0;  // transmittance from the eye
    for (std::size_t i = 0; i < n && T > 1e-9; ++i) {
      const glm::dvec3 p = ray.origin + (t0 + (static_cast<double>(i) + 0.5) * h) * ray.direction;
      glm::dvec3 c;
      double tau = 0.0;
      optics(p, ray.direction, c, tau);
      const double alpha = alpha_from_extinction(tau, h);
      C += T * alpha * c;  // front to back, seed eq. 2.12-2.13
      T *= 1.0 - alpha;
    }
    return {float(C.x), float(C.y), float(C.z), float(1.0 - T)};
  }

  // The maximum of s: samples every h, and each local maximum refined by golden-section search
  // over its two neighbouring steps, so the result does not depend on h once h resolves the
  // field's extrema.
  Rgbaf mip(const Ray& ray, double t0, double h, std::size_t n) const {
    auto at = [&](double t) { return scalar(ray.origin + t * ray.direction); };
    double best = 0.0, before = at(t0), here = n > 0 ? at(t0 + h) : before;
    best = std::max(before, here);
    for (std::size_t i = 1; i <= n; ++i) {
      const double after = i < n ? at(t0 + h * static_cast<double>(i + 1)) : -1.0;
      // A local maximum (not a plateau, where the samples already hold the value).
      if (here >= before && here >= after && (here > before || here > after)) {
        const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
        double a = t0 + h * static_cast<double>(i - 1), b = std::min(t0 + h * static_cast<double>(i + 1), t0 + h * n);
        double c = b - phi * (b - a), d = a + phi * (b - a), fc = at(c), fd = at(d);
        for (int k = 0; k < 30; ++k) {
          if (fc > fd) b = d, d = c, fd = fc, c = b - phi * (b - a), fc = at(c);
          else a = c, c = d, fc = fd, d = a + phi * (b - a), fd = at(d);
        }
        best = std::max({best, fc, fd});
      }
      before = here;
      here = after;
    }
    const auto m = static_cast<float>(best);
    return {m, m, m, m};
  }

  // A bound on |ds/dt| along dir in the trilinear cell around p: each partial derivative of a
  // trilinear interpolant is a bilinear blend of the cell's edge differences along that axis.
  double slope_bound(const glm::dvec3& p, const glm::dvec3& dir) const {
    const ScalarField& f = *scene.volume;
    const TrilinearCell cell = trilinear_cell(f.dims, f.spacing_mm, p);
    double bound = 0.0;
    for (int a = 0; a < 3; ++a) {
      double edge = 0.0;
      for (int k = 0; k < 8; ++k)
        if (!(k & (1 << a))) edge = std::max(edge, std::abs(double(field_samples[cell.index[k | (1 << a)]]) - field_samples[cell.index[k]]));
      bound += std::abs(dir[a]) * edge / f.spacing_mm[a];
    }
    return bound;
  }

  // The first t in [ta, tb] where s - iso changes sign. Between samples a crossing pair can hide
  // only where |d_a| + |d_b| <= slope (t_b - t_a); such intervals are split down to 1e-4 of a
  // step, so no crossing deeper than that is missed (seed 2.4: the surface is s = iso exactly).
  template <class F>
  std::optional<double> first_crossing(const F& at, double ta, double da, double tb, double db, double slope,
                                       double min_length) const {
    const bool crosses = !((da > 0 && db > 0) || (da < 0 && db < 0) || da == db);
    if (crosses) {
      double lo = ta, hi = tb, dlo = da;
      for (int k = 0; k < 48 && hi - lo > 1e-12 * (1.0 + std::abs(hi)); ++k) {
        const double mid = 0.5 * (lo + hi), dm = at(mid);
        if ((dm > 0) == (dlo > 0) && dm != 0.0) lo = mid, dlo = dm;
        else hi = mid;
      }
      return 0.5 * (lo + hi);
    }
    if (std::abs(da) + std::abs(db) > slope * (tb - ta) || tb - ta < min_length) return std::nullopt;
    const double mid = 0.5 * (ta + tb), dm = at(mid);
    if (auto t = first_crossing(at, ta, da, mid, dm, slope, min_length)) return t;
    return first_crossing(at, mid, dm, tb, db, slope, min_length);
  }

  Rgbaf iso(const Ray& ray, double t0, double h, std::size_t n) const {
    const double iso_value = settings.iso_value;
    auto at = [&](double t) { return scalar(ray.origin + t * ray.direction) - iso_value; };
    double ta = t0, da = at(ta);
    for (std::size_t i = 1; i <= n; ++i) {
      const double tb = t0 + h * static_cast<double>(i), db = at(tb);
      // The step lies in at most a few cells; bound the slope by those at its ends and middle.
      const double slope = std::max({slope_bound(ray.origin + ta * ray.direction, ray.direction),
                                     slope_bound(ray.origin + (0.5 * (ta + tb)) * ray.direction, ray.direction),
                                     slope_bound(ray.origin + tb * ray.direction, ray.direction)});
      if (const auto t = first_crossing(at, ta, da, tb, db, slope, 1e-4 * h)) {
        const glm::dvec3 hit = ray.origin + *t * ray.direction;
        const ScalarField& f = *scene.volume;
        const auto g = gradient(trilinear_cell(f.dims, f.spacing_mm, hit), hit);
        const glm::dvec3 c = settings.iso_color * blinn_phong({g[0], g[1], g[2]}, ray.direction, light, settings.local_shading);
        return {float(c.x), float(c.y), float(c.z), 1.f};
      }
      ta = tb, da = db;
    }
    return {0.f, 0.f, 0.f, 0.f};
  }
};

}  // namespace

RgbaImage render_reference(const SceneData& scene, const FrameSettings& settings, const ReferenceOptions& options) {
  const Integrator integrator(scene, settings, options);
  RgbaImage image(settings.width, settings.height);
  std::atomic<std::size_t> rows_done{0};
  const auto height = static_cast<std::size_t>(settings.height);
  parallel_for(0, height, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t y = lo; y < hi; ++y) {
      for (int x = 0; x < settings.width; ++x) {
        const Rgbaf c = integrator.pixel(x, static_cast<int>(y));
        std::copy(c.begin(), c.end(), image.pixel(x, static_cast<int>(y)));
      }
      const std::size_t done = ++rows_done;
      if (options.progress) options.progress(static_cast<double>(done) / static_cast<double>(height));
    }
  });
  return image;
}

}  // namespace tfwb
