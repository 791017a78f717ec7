#pragma once
// The shading tests' scene: a 32^3 Gaussian blob with its analytic gradients and a ramp TF, drawn
// by the slice renderer (render_scene_image) in the suite's GL context, and its reference.
#include "support/gl_test_fixture.h"
#include "support/render_scene_image.h"
#include "support/render_test_scenes.h"

namespace tfwb::test {

class ShadedBlobTest : public GlContextTest {
 protected:
  ScalarField field = blob_field(32);
  TfTable1D tf = ramp_tf(0.2, 0.9, 0.4);
  GradientVolume gradients = GradientVolume::from_vectors(field.dims, blob_gradient(32), 0.1);
  SceneData scene() const { return {.volume = &field, .gradients = &gradients, .tf_1d = &tf}; }
  RgbaImage render(const FrameSettings& s) const { return render_scene_image(context(), scene(), s); }
};

}  // namespace tfwb::test
