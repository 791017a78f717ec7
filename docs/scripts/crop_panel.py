#!/usr/bin/python3
"""Crops a workbench screenshot to one panel, as the workbench's state dump placed it.

  crop_panel.py SCREENSHOT.png STATE.json PANEL OUT.png [MARGIN_TOP_PX]

PANEL is a key of the state's "panels" (render_view, editor_2d, editor_1d: their drawing areas);
MARGIN_TOP_PX more pixels above it (default 30: the panel's title and toolbar). Uses VTK's PNG
reader and writer (vtkmodules), which count rows from the bottom.
"""
import json
import sys

from vtkmodules.vtkImagingCore import vtkExtractVOI
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter


def main():
    shot, state_path, panel, out = sys.argv[1:5]
    margin = int(sys.argv[5]) if len(sys.argv) > 5 else 30
    with open(state_path) as f:
        x0, y0, x1, y1 = json.load(f)["panels"][panel]
    reader = vtkPNGReader()
    reader.SetFileName(shot)
    reader.Update()
    height = reader.GetOutput().GetDimensions()[1]
    top = max(0, int(y0) - margin)
    voi = vtkExtractVOI()
    voi.SetInputConnection(reader.GetOutputPort())
    voi.SetVOI(int(x0) - 4, int(x1) + 3, height - int(y1) - 20, height - 1 - top, 0, 0)
    writer = vtkPNGWriter()
    writer.SetFileName(out)
    writer.SetInputConnection(voi.GetOutputPort())
    writer.Write()


if __name__ == "__main__":
    main()
