"""Reads volumes with ParaView (pvpython) and prints, per file, one JSON line: the reader ParaView
chose, the extent, the point-data array's range and sum, and the image's spacing.

  pvpython paraview_read.py FILE...
"""
import json
import sys

import glob

from paraview import servermanager
from paraview.simple import LoadPlugin, OpenDataFile
from vtkmodules.numpy_interface import dataset_adapter

# ParaView reads .nii with a plugin it does not load by itself.
for plugin in glob.glob("/usr/lib/*/paraview-*/plugins/AnalyzeNIfTIReaderWriter/AnalyzeNIfTIReaderWriter.so"):
    LoadPlugin(plugin, remote=False, ns=globals())
    break

for path in sys.argv[1:]:
    reader = OpenDataFile(path)
    reader.UpdatePipeline()
    image = servermanager.Fetch(reader)
    values = dataset_adapter.WrapDataObject(image).PointData[0]
    print(json.dumps({"file": path, "reader": reader.GetXMLName(), "extent": list(image.GetExtent()),
                      "range": [float(values.min()), float(values.max())], "sum": float(values.astype("float64").sum()),
                      "spacing": list(image.GetSpacing())}))
