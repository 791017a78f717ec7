"""Loads a state written by `tfwb preset convert --to paraview` into ParaView (pvpython) and prints
one JSON line: what ParaView now has for ARRAY (the colour map's RGBPoints, the opacity Points,
the 2D function's Boxes and Range, whether the colour map uses that 2D function), next to what
`tfwb export paraview` draws for the same preset and volume (render.py's BOXES_2D, and its 2D
range as render.py sets it from the volume it reads).

  pvpython paraview_state_check.py STATE.pvsm ARRAY EXPORT_DIR
"""
import importlib.util
import json
import os
import sys

from paraview.simple import (GetColorTransferFunction, GetOpacityTransferFunction, GetTransferFunction2D, LoadState,
                             OpenDataFile)

state, array, export_dir = sys.argv[1:4]
LoadState(state)
lut = GetColorTransferFunction(array)
pwf = GetOpacityTransferFunction(array)
tf2d = GetTransferFunction2D(array)

spec = importlib.util.spec_from_file_location("exported_render", os.path.join(export_dir, "render.py"))
render = importlib.util.module_from_spec(spec)
spec.loader.exec_module(render)  # the settings only: main() runs under pvbatch's __main__
reader = OpenDataFile(os.path.join(export_dir, render.DATA_FILE))
low, high = reader.PointData[reader.PointData.keys()[0]].GetRange()
mean_spacing = (render.SPACING[0] + render.SPACING[1] + render.SPACING[2]) / 3.0

print(json.dumps({
    "rgb_points": list(lut.RGBPoints),
    "opacity_points": list(pwf.Points),
    "boxes": list(tf2d.Boxes),
    "range": list(tf2d.Range),
    "output_dimensions": list(tf2d.OutputDimensions),
    "lut_uses_this_2d": lut.TransferFunction2D is not None and lut.TransferFunction2D.GetGlobalID() == tf2d.GetGlobalID(),
    "use_2d": int(lut.Use2DTransferFunction),
    "export_boxes": list(render.BOXES_2D),
    "export_range": [render.WINDOW[0], render.WINDOW[1], 0.0, 0.25 * (high - low) / mean_spacing],
}))
