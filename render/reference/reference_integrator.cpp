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
#include "render/reference/adaptive_ray.h"
#include "render/reference/cubic_sampler.h"
#include "render/reference/reference_image.h"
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
  // A cubic filter's taps: the B-spline's coefficients, or (Catmull-Rom) the field's samples;
  // empty for trilinear.
  ReconstructionFilter filter = ReconstructionFilter::Trilinear;
  std::span<const float> filter_values;
  bool continuous = false;  // s from cubic_at: a cubic filter or the analytic field
  ShaderGradients gradient_scale;  // what turns its derivative into grad f / g_max
  bool preclassified = false;
  std::vector<std::array<float, 4>> classified;
  double l0 = 1.0;
  // Lighting: the light's view (where the light map lies) and the point light's position.
  bool lit = false;
  bool translucent = false;
  bool point_light = false;
  glm::dvec3 light_position{0.0};
  // Local shading's extra lights and environment (render/optics.h unshadowed_shading).
  UnshadowedLights unshadowed;
  bool unshadowed_on = false;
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
    unshadowed = unshadowed_lights(frame, settings.camera, settings.local_shading);
    unshadowed_on = !unshadowed.directions.empty() || settings.local_shading.environment;
    max_step_mm = options.step_voxels * scene.volume->min_spacing_mm();
    preclassified = mode == RenderMode::Preclass && options.integrate_preclassified;
    if (preclassified) classified = preclassify(scene);
    set_filter(needs);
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

  void set_filter(const SceneNeeds& needs) {
    filter = frame_filter(settings);
    continuous = is_cubic(filter) || options.analytic;
    if (!continuous) return;
    // The gradients' scale: the scene's ShaderGradients, else its texels' g_max over the field's window.
    const ValueWindow& window = scene.volume->view_window;
    if (scene.shader_gradients) gradient_scale = *scene.shader_gradients;
    else if (scene.gradients && window.hi > window.lo) gradient_scale = ShaderGradients::for_window(scene.gradients->g_max, window);
    else if (use_gradient)
      throw std::invalid_argument(std::string("reference: the ") + (options.analytic ? "analytic field" : filter_name(filter)) +
                                  "'s gradients need the scene's ShaderGradients (their scale)");
    if (options.analytic) {
      if (preclassified) throw std::invalid_argument("reference: the analytic field cannot be pre-classified");
      return;
    }
    if (!needs.bspline_coefficients) {
      filter_values = field_samples;
      return;
    }
    if (!scene.bspline_coefficients || scene.bspline_coefficients->dims != scene.volume->dims)
      throw std::invalid_argument("reference: the bspline filter needs the volume's B-spline coefficients");
    filter_values = scene.bspline_coefficients->s;
  }

  // s at p from the analytic field or the cubic filter and, with `grad`, (grad f / g_max, g)
  // from its derivative, scaled and shortened as the shaders' gradients are (ShaderGradients).
  double continuous_at(const glm::dvec3& p, std::array<double, 4>* grad) const {
    const ScalarField& f = *scene.volume;
    if (options.analytic) {
      const double s = options.analytic(p);
      if (!grad) return s;
      const double e = 1e-4 * f.min_spacing_mm();
      glm::dvec3 d;  // per voxel
      for (int a = 0; a < 3; ++a) {
        glm::dvec3 o(0.0);
        o[a] = e;
        d[a] = (options.analytic(p + o) - options.analytic(p - o)) / (2.0 * e) * f.spacing_mm[a];
      }
      return finish_gradient(s, d, grad);
    }
    const CubicCell cell = cubic_cell(filter, f.dims, f.spacing_mm, p);
    if (!grad) return cell.sample(filter_values.data());
    glm::dvec3 d(0.0);
    const double s = cell.sample(filter_values.data(), &d);
    return finish_gradient(s, d, grad);
  }

  // `grad` from d (ds per voxel along each axis); returns s.
  double finish_gradient(double s, glm::dvec3 d, std::array<double, 4>* grad) const {
    d *= 2.0 * gradient_scale.factor(scene.volume->spacing_mm);  // per voxel -> grad f / g_max
    const double length = glm::length(d);
    const glm::dvec3 n = d / std::max(length, 1.0);
    *grad = {n.x, n.y, n.z, std::min(length, 1.0)};
    return s;
  }

  // (grad f / g_max, g) at p (whose cell is `cell`): the cubic filter's derivative, the
  // texels', else the shaders' formula.
  std::array<double, 4> gradient(const TrilinearCell& cell, const glm::dvec3& p) const {
    if (continuous) {
      std::array<double, 4> g{};
      continuous_at(p, &g);
      return g;
    }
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
    std::array<double, 4> grad{};
    const bool g_axis = scene.tf_2d && !scene.y_axis;
    const double s = continuous ? continuous_at(p, g_axis ? &grad : nullptr) : cell.sample(field_samples.data());
    if (g_axis && !continuous) grad = gradient(cell, p);
    const double g = !scene.tf_2d ? 0.0 : scene.y_axis ? tf_y(cell, {}) : grad[3];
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
  // shadow ray from p to where it leaves the box, integrated in fixed midpoint sub-steps of the
  // largest length. Fixed eye rays cut it into equal sub-steps; adaptive ones (a tolerance) need
  // the light continuous along them, so its sub-steps are anchored at the far end and the first
  // is the remainder. Shadows: I_d = L T. Translucent: P I_d + max(I_i - I_d, 0) with
  // I_i = L T_i through the indirect extinction, unblurred (the renderer's blur is not modelled).
  glm::dvec3 light_at(const glm::dvec3& p, const glm::dvec3& l, const glm::dvec3& view_dir) const {
    const glm::dvec2 range = clipped(box_interval({p, l}, extent), p, l);
    const double start = std::max(range.x, 0.0), length = std::max(range.y - start, 0.0);
    const ShadowSteps steps(length, max_step_mm, options.tolerance > 0.0);
    double depth = 0.0;
    glm::dvec3 depth_indirect(0.0);
    for (std::size_t i = 0; i < steps.count; ++i) {
      const auto [a, len] = steps.step(i);
      double tau = 0.0;
      glm::dvec3 tau_i(0.0);
      extinctions(p + (start + a + 0.5 * len) * l, tau, tau_i);
      depth += tau * len;
      depth_indirect += tau_i * len;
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
    double s = 0.0;
    if (continuous) {
      s = continuous_at(p, use_gradient ? &grad : nullptr);
    } else {
      if (use_gradient) grad = gradient(cell, p);
      if (!preclassified) s = cell.sample(field_samples.data());
    }
    double shading_weight = 1.0, alpha = 0.0;
    if (preclassified) {
      const auto v = cell.sample(classified.data());
      alpha = v[3];
      color = alpha > 0.0 ? glm::dvec3(v[0], v[1], v[2]) / alpha : glm::dvec3(0.0);
    } else {
      const TfSample t = scene.tf_2d ? scene.tf_2d->lookup(s, tf_y(cell, grad)) : scene.tf_1d->lookup(s);
      alpha = t.alpha;
      color = {t.color[0], t.color[1], t.color[2]};
      shading_weight = t.shading;
    }
    tau = extinction_from_alpha(alpha, l0);
    const glm::dvec3 base = color;
    double S = 0.0;
    if (settings.shading) {
      S = shading_weight * (settings.surface_scalar ? surface_scalar(grad[3]) : 1.0);
      color *= (1.0 - S) + blinn_phong({grad[0], grad[1], grad[2]}, dir, light_toward(p), settings.local_shading) * S;
    }
    if (lit && tau > 0.0) color *= light_at(p, light_toward(p), dir);
    // The extra lights and the environment, which no shadow attenuates.
    if (S > 0.0 && unshadowed_on)
      color += base * S * unshadowed_shading({grad[0], grad[1], grad[2]}, dir, unshadowed, settings.local_shading);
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
    if (continuous) return continuous_at(p, nullptr);
    const ScalarField& f = *scene.volume;
    return trilinear_cell(f.dims, f.spacing_mm, p).sample(field_samples.data());
  }

  // The pixel's colour; `error` and `segments` get its estimated error and sub-step count (0 and
  // the fixed count where it estimates none).
  Rgbaf pixel(int x, int y, const TfSlopeJumps& jumps, double& error, std::size_t& segments) const {
    const Ray ray = frame.ray(x + 0.5, y + 0.5);
    error = 0.0, segments = 0;
    glm::dvec2 range = clipped(box_interval(ray, extent), ray.origin, ray.direction);
    range.x = std::max(range.x, 0.0);  // the ray starts at the eye, which may be inside the box
    if (!(range.y > range.x)) return {0.f, 0.f, 0.f, 0.f};
    const double length = range.y - range.x;
    const auto n = static_cast<std::size_t>(std::ceil(length / max_step_mm));
    const double h = length / static_cast<double>(std::max<std::size_t>(n, 1));
    segments = n;
    switch (settings.mode) {  // every mode listed, so that -Wswitch names a new one
      case RenderMode::Post:
      case RenderMode::Preint:
      case RenderMode::Preclass:
        if (options.tolerance > 0.0) return dvr_adaptive(ray, range.x, length, jumps, error, segments);
        return dvr(ray, range.x, h, n);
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

  // The emission-absorption integral refined to the tolerance (render/reference/adaptive_ray.h),
  // from segments within one trilinear cell each of at most four sub-steps of step_voxels,
  // sampled at their ends and quarters. s is sampled only where the TF has slope jumps to bound.
  Rgbaf dvr_adaptive(const Ray& ray, double t0, double length, const TfSlopeJumps& jumps, double& error,
                     std::size_t& segments) const {
    const AdaptiveRayLimits limits{options.tolerance, options.min_step_voxels * scene.volume->min_spacing_mm()};
    const auto sample = [&](double t) {
      RaySample r;
      optics(ray.origin + t * ray.direction, ray.direction, r.color, r.tau);
      r.s = jumps.empty() ? 0.0 : scalar(ray.origin + t * ray.direction);
      return r;
    };
    const ScalarField& f = *scene.volume;
    const auto breaks = cell_breaks(f.dims, f.spacing_mm, ray.origin, ray.direction, t0, t0 + length);
    const AdaptiveRayResult r = integrate_adaptive(sample, jumps, breaks, 4.0 * max_step_mm, limits);
    error = r.error_estimate, segments = 4 * r.segments;
    return {float(r.color.x), float(r.color.y), float(r.color.z), float(1.0 - r.transmittance)};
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
  // trilinear interpolant is a bilinear blend of the cell's edge differences along that axis
  // (a cubic filter: CubicCell::slope_bound over its taps).
  double slope_bound(const glm::dvec3& p, const glm::dvec3& dir) const {
    const ScalarField& f = *scene.volume;
    // The analytic field: no bound (only crossings that change the sign between steps are found).
    if (options.analytic) return 0.0;
    if (is_cubic(filter)) {
      const glm::dvec3 b = cubic_cell(filter, f.dims, f.spacing_mm, p).slope_bound(filter, filter_values.data());
      return glm::dot(glm::abs(dir), b / f.spacing_mm);
    }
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
        glm::dvec3 c = settings.iso_color * blinn_phong({g[0], g[1], g[2]}, ray.direction, light, settings.local_shading);
        if (unshadowed_on)
          c += settings.iso_color * unshadowed_shading({g[0], g[1], g[2]}, ray.direction, unshadowed, settings.local_shading);
        return {float(c.x), float(c.y), float(c.z), 1.f};
      }
      ta = tb, da = db;
    }
    return {0.f, 0.f, 0.f, 0.f};
  }
};

}  // namespace

RgbaImage render_reference(const SceneData& scene, const FrameSettings& settings, const ReferenceOptions& options) {
  return render_reference_estimated(scene, settings, options).image;
}

ReferenceResult render_reference_estimated(const SceneData& scene, const FrameSettings& settings,
                                           const ReferenceOptions& options) {
  if (!(options.tolerance >= 0.0 && options.min_step_voxels > 0.0))
    throw std::invalid_argument("reference: the tolerance must not be negative, the minimum step positive");
  const Integrator integrator(scene, settings, options);
  // The TF's slope jumps, which the adaptive quadrature bounds where its samples cannot see them.
  const bool tf_jumps = options.tolerance > 0.0 && classifies(settings.mode) && !integrator.preclassified;
  const TfSlopeJumps jumps = tf_jumps ? TfSlopeJumps::of(scene.tf_1d, scene.tf_2d) : TfSlopeJumps();
  return integrate_image(settings.width, settings.height, options.progress,
                         [&](int x, int y, double& error, std::size_t& segments) { return integrator.pixel(x, y, jumps, error, segments); });
}

}  // namespace tfwb
