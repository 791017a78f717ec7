#include "classify/io/synthetic_volumes.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <utility>

#include "classify/error.h"
#include "classify/parallel.h"

namespace tfwb {
namespace {

// A field f(x, y, z, N) over [-1, 1]^3 for an N^3 volume.
using Field = double (*)(double, double, double, std::size_t);

// Soft inside indicator of a region with signed distance d (negative inside): a Gaussian-blurred
// step, 1 deep inside, 0 far outside, 1/2 on the boundary. Beyond 9 sigma the step is 1 or 0 to
// within 1e-19 (erfc(6.36) / 2), below any rounding of the stored integers, and erfc, which
// dominated the phantom's cost, is not called: most voxels lie that far from every boundary.
double blurred_inside(double d, double sigma) {
  constexpr double kFlat = 9.0;
  if (d <= -kFlat * sigma) return 1.0;
  if (d >= kFlat * sigma) return 0.0;
  return 0.5 * std::erfc(d / (sigma * std::numbers::sqrt2));
}

// Approximate signed distance to an ellipsoid with radii r (exact for spheres).
double ellipsoid_distance(double x, double y, double z, const double r[3], double scale) {
  const double a = r[0] * scale, b = r[1] * scale, c = r[2] * scale;
  const double k = std::sqrt(x * x / (a * a) + y * y / (b * b) + z * z / (c * c));
  return (k - 1.0) * std::min({a, b, c});
}

double phantom(double x, double y, double z, std::size_t n) {
  using M = PhantomMaterials;
  const double sigma = kPhantomBlurVoxels * 2.0 / static_cast<double>(n);
  const double skin = blurred_inside(ellipsoid_distance(x, y, z, kPhantomSkinRadii, 1.0), sigma);
  const double bone_out = blurred_inside(ellipsoid_distance(x, y, z, kPhantomSkinRadii, kPhantomBoneOuter), sigma);
  const double bone_in = blurred_inside(ellipsoid_distance(x, y, z, kPhantomSkinRadii, kPhantomBoneInner), sigma);
  const double dx = x - kPhantomVesselCentre[0], dy = y - kPhantomVesselCentre[1], dz = z - kPhantomVesselCentre[2];
  const double vessel = blurred_inside(std::sqrt(dx * dx + dy * dy + dz * dz) - kPhantomVesselRadius, sigma);
  return M::air + (M::soft_tissue - M::air) * skin + (M::bone - M::soft_tissue) * (bone_out - bone_in) +
         (M::vessel - M::soft_tissue) * vessel;
}

// Marschner and Lobb (1994): rho(x,y,z) = (1 - sin(pi z / 2) + alpha (1 + rho_r(sqrt(x^2+y^2)))) / (2 (1 + alpha)),
// rho_r(r) = cos(2 pi f_M cos(pi r / 2)), f_M = 6, alpha = 0.25.
double marschner_lobb(double x, double y, double z, std::size_t) {
  constexpr double f_m = 6.0, alpha = 0.25, pi = std::numbers::pi;
  const double r = std::sqrt(x * x + y * y);
  const double rho_r = std::cos(2.0 * pi * f_m * std::cos(pi * r / 2.0));
  return (1.0 - std::sin(pi * z / 2.0) + alpha * (1.0 + rho_r)) / (2.0 * (1.0 + alpha));
}

double sphere(double x, double y, double z, std::size_t) { return 1.0 - std::sqrt(x * x + y * y + z * z); }

double legendre(double x, double y, double z, std::size_t) { return 0.5 + 0.5 * (x * x - y * y) * z; }

// Samples `field` at the voxel centres, in parallel over z. The field is a template argument so
// that it is inlined into the loop (the phantom's cost is per voxel).
template <class T, Field field>
void fill(Volume& volume) {
  const std::size_t n = volume.dims()[0];
  T* out = volume.mutable_voxels<T>().data();
  auto coord = [n](std::size_t i) { return -1.0 + 2.0 * (static_cast<double>(i) + 0.5) / static_cast<double>(n); };
  parallel_for(0, n, [&](std::size_t z0, std::size_t z1) {
    for (std::size_t z = z0; z < z1; ++z)
      for (std::size_t y = 0; y < n; ++y)
        for (std::size_t x = 0; x < n; ++x) {
          const double v = field(coord(x), coord(y), coord(z), n);
          out[x + n * (y + n * z)] = static_cast<T>(std::is_integral_v<T> ? std::lround(v) : v);
        }
  });
}

struct Generator {
  const char* name;
  std::size_t default_size;
  ScalarType type;
  void (*fill)(Volume&);
  Field field;
};

const std::vector<Generator>& generators() {
  static const std::vector<Generator> all = {
      {"phantom", 128, ScalarType::I16, fill<std::int16_t, phantom>, phantom},
      {"marschner-lobb", 41, ScalarType::F32, fill<float, marschner_lobb>, marschner_lobb},
      {"sphere", 64, ScalarType::F32, fill<float, sphere>, sphere},
      {"legendre", 16, ScalarType::F32, fill<float, legendre>, legendre},
  };
  return all;
}

// The generator `spec` names and its size; throws tfwb::Error naming what is wrong.
std::pair<const Generator*, std::size_t> parse_spec(std::string_view spec) {
  const std::string source(spec);
  constexpr std::string_view prefix = "synthetic:";
  if (spec.substr(0, prefix.size()) != prefix)
    throw Error(source, "", "a synthetic volume is named synthetic:NAME[:N]");
  std::string_view rest = spec.substr(prefix.size());
  std::string_view name = rest.substr(0, rest.find(':'));
  const Generator* generator = nullptr;
  for (const auto& g : generators())
    if (name == g.name) generator = &g;
  if (!generator) {
    std::string names;
    for (const auto& g : generators()) names += std::string(names.empty() ? "" : ", ") + g.name;
    throw Error(source, "", "unknown synthetic volume '" + std::string(name) + "'; known: " + names);
  }
  std::size_t n = generator->default_size;
  if (const auto colon = rest.find(':'); colon != std::string_view::npos) {
    const std::string size_text(rest.substr(colon + 1));
    std::size_t used = 0;
    long long parsed = -1;
    try {
      parsed = std::stoll(size_text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != size_text.size() || size_text.empty() || parsed < 2 || parsed > 1024)
      throw Error(source, "", "the size after the name must be an integer from 2 to 1024, got '" + size_text + "'");
    n = static_cast<std::size_t>(parsed);
  }
  return {generator, n};
}

}  // namespace

Volume make_synthetic(std::string_view spec) {
  const auto [generator, n] = parse_spec(spec);
  Volume volume({n, n, n}, generator->type, {1.0, 1.0, 1.0}, {0.0, 0.0, 0.0}, std::string(spec));
  generator->fill(volume);
  return volume;
}

double SyntheticField::operator()(double x, double y, double z) const { return field(x, y, z, n); }

SyntheticField synthetic_field(std::string_view spec) {
  const auto [generator, n] = parse_spec(spec);
  return {generator->field, n};
}

std::vector<std::string> synthetic_names() {
  std::vector<std::string> names;
  for (const auto& g : generators()) names.emplace_back(g.name);
  return names;
}

}  // namespace tfwb
