// render.py's body, README.txt and the 2D TF's boxes for `tfwb export paraview` (scene/paraview_script.h).
#include "scene/paraview_script.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace tfwb {
namespace {

const char* const kScriptHeader = R"PY(# Written by `tfwb export paraview`: draws tfwb's scene with ParaView 5.11's volume
# representation (its GPU ray caster; IceT composites the ranks' parts under MPI).
#   pvbatch render.py [OUTPUT.png]               one process
#   mpiexec -n N pvbatch render.py [OUTPUT.png]  N ranks, the volume split between them
# Writes OUTPUT (default render.png beside this script) over the background, and the same image
# with a transparent background as OUTPUT's name + _rgba.png. See README.txt.
import os
import sys

)PY";

const char* const kScriptBody = R"PY(
# Each rank says which it is, how many there are and which part of the volume it holds.
RANK_SCRIPT = """
from vtkmodules.vtkParallelCore import vtkMultiProcessController
controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId() if controller else 0
ranks = controller.GetNumberOfProcesses() if controller else 1
part = self.GetInputDataObject(0, 0)
self.GetOutputDataObject(0).ShallowCopy(part)
print('render.py: rank %d of %d ranks holds extent %s' % (rank, ranks, list(part.GetExtent())), flush=True)
"""


def main():
    from paraview import servermanager
    from paraview.simple import (AddLight, ColorBy, CreateView, GetColorTransferFunction, GetOpacityTransferFunction,
                                 GetTransferFunction2D, OpenDataFile, ProgrammableFilter, Render, SaveScreenshot, Show)

    here = os.path.dirname(os.path.abspath(__file__))
    output = os.path.abspath(sys.argv[1]) if len(sys.argv) > 1 else os.path.join(here, 'render.png')
    path = DATA_FILE if os.path.isabs(DATA_FILE) else os.path.join(here, DATA_FILE)
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    print('render.py: ParaView %s on %d ranks, reading %s' % (servermanager.vtkSMProxyManager.GetParaViewSourceVersion(),
                                                           ranks, path), flush=True)
    reader = OpenDataFile(path)
    if reader is None:
        sys.exit('render.py: ParaView has no reader for ' + path)
    marker = ProgrammableFilter(Input=reader)
    marker.Script = RANK_SCRIPT
    marker.UpdatePipeline()
    # From here on, this module's sum, min, max, abs, all and any are ParaView's numpy_interface
    # algorithms (the programmable filter imports them into __main__): reductions over all ranks
    # that only this rank would enter, so that MPI waits forever. Plain arithmetic only below.
    array = ARRAY or reader.PointData.keys()[0]

    view = CreateView('RenderView')
    view.ViewSize = SIZE
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = BACKGROUND
    view.UseLight = 0  # no light kit: one light from tfwb's direction
    bounds = reader.GetDataInformation().GetBounds()
    centre = [0.5 * (bounds[2 * a] + bounds[2 * a + 1]) for a in range(3)]
    focal = [c + f for c, f in zip(centre, FOCAL_POINT)]
    light = AddLight(view=view)
    light.Coords = 'Scene'
    light.Type = 'Directional'
    light.FocalPoint = focal
    light.Position = [f + t for f, t in zip(focal, LIGHT_TOWARD)]
    light.Intensity = 1.0

    display = Show(marker, view)
    display.SetRepresentationType('Volume')
    ColorBy(display, ('POINTS', array))
    color = GetColorTransferFunction(array)
    color.AutomaticRescaleRangeMode = 'Never'
    color.ColorSpace = 'RGB'
    color.RGBPoints = RGB_POINTS
    color.ScalarRangeInitialized = 1
    opacity = GetOpacityTransferFunction(array)
    opacity.Points = OPACITY_POINTS
    opacity.ScalarRangeInitialized = 1
    display.ScalarOpacityUnitDistance = L0_MM
    if BOXES_2D:
        tf2d = GetTransferFunction2D(array)
        tf2d.AutomaticRescaleRangeMode = 'Never'
        # VTK's GPU mapper looks the 2D TF up at min(|grad| / (a quarter of the data range), 1), the
        # gradient in data units per voxel of the mean spacing: the gradient axis in data units per
        # mm ends where that reaches 1.
        low, high = reader.PointData[array].GetRange()
        mean_spacing = (SPACING[0] + SPACING[1] + SPACING[2]) / 3.0
        tf2d.Range = [WINDOW[0], WINDOW[1], 0.0, 0.25 * (high - low) / mean_spacing]
        tf2d.OutputDimensions = [256, 128]  # the table's resolution (the default 10 x 10 loses small boxes)
        tf2d.Boxes = BOXES_2D
        tf2d.ScalarRangeInitialized = 1
        display.TransferFunction2D = tf2d
        display.UseGradientForTransfer2D = 1
        display.UseTransfer2D = 1
    display.Shade = 1 if SHADE else 0
    display.Ambient, display.Diffuse, display.Specular, display.SpecularPower = AMBIENT, DIFFUSE, SPECULAR, SHININESS

    camera = view.GetActiveCamera()
    camera.SetPosition(*[c + p for c, p in zip(centre, POSITION)])
    camera.SetFocalPoint(*focal)
    camera.SetViewUp(*VIEW_UP)
    view.CameraParallelProjection = 1 if PROJECTION == 'orthographic' else 0
    if PROJECTION == 'orthographic':
        camera.SetParallelScale(PARALLEL_SCALE)
    else:
        camera.SetViewAngle(VIEW_ANGLE)
    Render(view)
    view.ResetCameraClippingRange() if hasattr(view, 'ResetCameraClippingRange') else None
    SaveScreenshot(output, view, ImageResolution=SIZE)
    SaveScreenshot(os.path.splitext(output)[0] + '_rgba.png', view, ImageResolution=SIZE, TransparentBackground=1)
    print('render.py: wrote %s (%dx%d) on %d ranks' % (output, SIZE[0], SIZE[1], ranks), flush=True)


if __name__ == '__main__' or __name__ == '__vtkconsole__':
    main()
)PY";

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

}  // namespace

std::string paraview_script_text(const std::string& settings) {
  return std::string(kScriptHeader) + settings + kScriptBody;
}

std::string paraview_readme_text(const std::string& volume_line, const std::vector<std::string>& notes) {
  std::ostringstream r;
  r << "tfwb's scene for ParaView 5.11 (written by `tfwb export paraview`).\n\n"
    << "Run (ParaView needs an OpenGL context: a display, or Xvfb, or an EGL/OSMesa build of ParaView):\n"
    << "  pvbatch render.py                    one process\n"
    << "  mpiexec -n N pvbatch render.py       N ranks (add --allow-run-as-root as root)\n"
    << "  pvpython render.py                   the same through the client's built-in server\n"
    << "On a small machine let idle ranks yield and give Mesa's llvmpipe one thread per rank:\n"
    << "  mpiexec --mca mpi_yield_when_idle 1 -x LP_NUM_THREADS=1 -n N pvbatch render.py\n"
    << "Each rank prints 'render.py: rank R of N ranks holds extent ...'. The image is render.png\n"
    << "(over the background) and render_rgba.png (transparent background, premultiplied colour);\n"
    << "give another path as the script's argument.\n\n"
    << "Volume: " << volume_line << "\n\n"
    << "What carries over: the TF (colour and opacity as ParaView's functions over the data values,\n"
    << "opacity per ScalarOpacityUnitDistance = the smallest voxel spacing, tfwb's l0), a 2D TF as\n"
    << "TransferFunction2D boxes over value and gradient magnitude, shading on or off with the same\n"
    << "ambient, diffuse, specular and shininess and one light from the same direction, the camera\n"
    << "(position, focal point, view up, parallel scale or view angle), image size and background.\n\n"
    << "What does not carry over:\n"
    << "- the surface-scalar blend: tfwb weights shading by S = 1 - (1 - g)^2; ParaView shades every\n"
    << "  sample fully and adds white specular light;\n"
    << "- half-angle shadows and translucency (ParaView's volume mapper has neither);\n"
    << "- the rendering modes and slice rate: ParaView ray casts, one sample per voxel of the smallest\n"
    << "  spacing from each ray's entry, and its volume ends at the outer voxel centres (tfwb's box\n"
    << "  reaches half a voxel further).\n";
  for (const std::string& note : notes) r << "- " << note << "\n";
  r << "\nMeasured agreement with tfwb's CPU reference: docs/paraview.md in tfwb's sources.\n";
  return r.str();
}

std::string round_trip_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

ParaViewBoxes paraview_boxes(const TfTable2D& tf, const ValueWindow& window, double g_max) {
  constexpr std::size_t kCellsValue = 64, kCellsGradient = 32;
  ParaViewBoxes out;
  out.fallback_1d.l0 = tf.l0;
  out.fallback_1d.entries.resize(tf.value_bins);
  for (std::size_t i = 0; i < tf.value_bins; ++i) {
    TfSample best = tf.at(i, 0);
    for (std::size_t j = 1; j < tf.gradient_bins; ++j)
      if (tf.at(i, j).alpha > best.alpha) best = tf.at(i, j);
    out.fallback_1d.entries[i] = best;
  }
  const double width = window.hi - window.lo;
  for (std::size_t cj = 0; cj < kCellsGradient; ++cj) {
    for (std::size_t ci = 0; ci < kCellsValue; ++ci) {
      const std::size_t i0 = ci * tf.value_bins / kCellsValue, i1 = (ci + 1) * tf.value_bins / kCellsValue;
      const std::size_t j0 = cj * tf.gradient_bins / kCellsGradient, j1 = (cj + 1) * tf.gradient_bins / kCellsGradient;
      double r = 0, g = 0, b = 0, a = 0;
      for (std::size_t j = j0; j < j1; ++j)
        for (std::size_t i = i0; i < i1; ++i) {
          const TfSample& e = tf.at(i, j);
          r += e.color[0] * e.alpha;
          g += e.color[1] * e.alpha;
          b += e.color[2] * e.alpha;
          a += e.alpha;
        }
      if (!(a > 0.0)) continue;
      const double n = double((i1 - i0) * (j1 - j0));
      const double x0 = window.lo + width * double(ci) / kCellsValue, y0 = g_max * double(cj) / kCellsGradient;
      out.values.insert(out.values.end(), {x0, y0, width / kCellsValue, g_max / kCellsGradient, r / a, g / a, b / a, a / n});
    }
  }
  std::ostringstream boxes;
  for (std::size_t k = 0; k < out.values.size(); k += 8) {
    boxes << "   ";
    for (std::size_t m = k; m < k + 8; ++m) boxes << ' ' << num(out.values[m]) << ',';
    boxes << '\n';
  }
  const std::size_t count = out.values.size() / 8;
  out.python = "BOXES_2D = [\n" + boxes.str() + "]  # x: data value, y: gradient magnitude in data units per mm\n";
  out.notes.push_back("the 2D TF is drawn as " + std::to_string(count) + " TransferFunction2D boxes, the table's mean colour and opacity over cells of 1/" +
                      std::to_string(kCellsValue) + " of the value window by 1/" + std::to_string(kCellsGradient) +
                      " of the gradient range, whatever the widget's kind (every widget kind is approximated the same way)");
  return out;
}

}  // namespace tfwb
