"""bench/scale.py's VTK peer: one raw volume read by vtkImageReader2 and drawn once by VTK's
fixed-point ray caster (vtkFixedPointVolumeRayCastMapper) at 512x512, unshaded, a ramp TF over the
volume's range. Prints one JSON line: the VTK version, the read time and the first frame's time in
seconds (peak RSS is measured around this process by /usr/bin/time).

    xvfb-run -a /usr/bin/python3 bench/vtk_scale_peer.py FILE.raw X,Y,Z i16|u16 [--size 512]
"""

import argparse
import json
import time

from vtkmodules.vtkCommonCore import vtkVersion
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkIOImage import vtkImageReader2
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderWindow, vtkRenderer, vtkVolume,
                                         vtkVolumeProperty)
from vtkmodules.vtkRenderingVolume import vtkFixedPointVolumeRayCastMapper
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the window's OpenGL implementation)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401  (the ray caster's image display helper)

SCALAR_TYPES = {"i16": "SetDataScalarTypeToShort", "u16": "SetDataScalarTypeToUnsignedShort"}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("file")
    parser.add_argument("dims")
    parser.add_argument("type", choices=sorted(SCALAR_TYPES))
    parser.add_argument("--size", type=int, default=512)
    args = parser.parse_args()
    dims = [int(v) for v in args.dims.split(",")]

    start = time.perf_counter()
    reader = vtkImageReader2()
    reader.SetFileName(args.file)
    reader.SetFileDimensionality(3)
    reader.SetDataExtent(0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1)
    reader.SetDataSpacing(1.0, 1.0, 1.0)
    reader.SetDataByteOrderToLittleEndian()
    reader.SetNumberOfScalarComponents(1)
    getattr(reader, SCALAR_TYPES[args.type])()
    reader.Update()
    lo, hi = reader.GetOutput().GetScalarRange()
    read_s = time.perf_counter() - start

    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(lo, 0.0)
    opacity.AddPoint(hi, 0.05)
    colour = vtkColorTransferFunction()
    colour.AddRGBPoint(lo, 0.0, 0.0, 0.0)
    colour.AddRGBPoint(hi, 1.0, 1.0, 1.0)
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetColor(colour)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOff()
    mapper = vtkFixedPointVolumeRayCastMapper()
    mapper.SetInputConnection(reader.GetOutputPort())
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetSampleDistance(1.0)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    renderer.ResetCamera()
    renderer.GetActiveCamera().Azimuth(30)
    renderer.GetActiveCamera().Elevation(20)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(args.size, args.size)
    window.AddRenderer(renderer)

    start = time.perf_counter()
    window.Render()
    frame_s = time.perf_counter() - start
    print(json.dumps({"vtk": vtkVersion.GetVTKVersion(), "read_s": read_s, "first_frame_s": frame_s,
                      "threads": mapper.GetNumberOfThreads()}))


if __name__ == "__main__":
    main()
