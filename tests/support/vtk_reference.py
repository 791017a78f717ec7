"""VTK itself as the independent reader and writer for tfwb's legacy VTK and SLC tests.

  vtk_reference.py dump legacy|slc IN OUT [ARRAY]
      reads IN with vtkStructuredPointsReader (all scalars and fields) or vtkSLCReader and
      writes OUT.bin (the array's values, little-endian, x fastest) and OUT.txt (dims, spacing,
      origin, numpy dtype, number of components), the active scalars unless ARRAY names one.
  vtk_reference.py write DIR
      writes with vtkStructuredPointsWriter, for each type and for ASCII and BINARY,
      DIR/TYPE_ascii.vtk and DIR/TYPE_binary.vtk: 5 x 4 x 3 points, two one-component arrays
      'first' (the active scalars, the type's extremes among them) and 'second' (a FIELD array);
      then reads each back with vtkStructuredPointsReader into DIR/TYPE_MODE.first and .second
      (.bin and .txt, as dump writes them).

Imports VTK's submodules only (no `import vtk`), so ParaView's VTK runs it too.
"""
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkSLCReader
from vtkmodules.vtkIOLegacy import vtkStructuredPointsReader, vtkStructuredPointsWriter

TYPES = {"u8": np.uint8, "i16": np.int16, "u16": np.uint16, "i32": np.int32, "f32": np.float32, "f64": np.float64}
DIMS = (5, 4, 3)


def dump(kind, path, out, array=None):
    reader = vtkSLCReader() if kind == "slc" else vtkStructuredPointsReader()
    reader.SetFileName(path)
    if kind == "legacy":
        reader.ReadAllScalarsOn()
        reader.ReadAllFieldsOn()
    reader.Update()
    image = reader.GetOutput()
    data = image.GetPointData()
    values = data.GetArray(array) if array else data.GetScalars()
    if values is None:
        sys.exit("no array %r in %s" % (array, path))
    numbers = vtk_to_numpy(values)
    numbers.astype(numbers.dtype.newbyteorder("<")).tofile(out + ".bin")
    with open(out + ".txt", "w") as f:
        f.write("dims %d %d %d\n" % image.GetDimensions())
        f.write("spacing %r %r %r\n" % image.GetSpacing())
        f.write("origin %r %r %r\n" % image.GetOrigin())
        f.write("dtype %s\n" % numbers.dtype.name)
        f.write("components %d\n" % values.GetNumberOfComponents())


def array_of(dtype, count, second):
    if np.issubdtype(dtype, np.integer):
        info = np.iinfo(dtype)
        values = (np.arange(count, dtype=np.int64) * (7 if second else 3) + info.min // 2) % 100
        values = values.astype(dtype)
        values[0], values[1] = info.min, info.max
    else:
        values = (np.arange(count, dtype=np.float64) * (0.75 if second else -1.5) + 0.125).astype(dtype)
        big = 3.0e38 if dtype == np.float32 else 1.0e300
        values[0], values[1], values[2] = -big, big, 1.0e-30
    return values


def write(folder):
    count = DIMS[0] * DIMS[1] * DIMS[2]
    for name, dtype in TYPES.items():
        image = vtkImageData()
        image.SetDimensions(*DIMS)
        image.SetSpacing(0.5, 1.25, 2.0)
        image.SetOrigin(-1.0, 2.5, 3.0)
        first = numpy_to_vtk(array_of(dtype, count, False), deep=1)
        first.SetName("first")
        second = numpy_to_vtk(array_of(dtype, count, True), deep=1)
        second.SetName("second")
        image.GetPointData().SetScalars(first)
        image.GetPointData().AddArray(second)
        for mode in ("ascii", "binary"):
            writer = vtkStructuredPointsWriter()
            writer.SetInputData(image)
            if mode == "binary":
                writer.SetFileTypeToBinary()
            path = "%s/%s_%s.vtk" % (folder, name, mode)
            writer.SetFileName(path)
            if not writer.Write():
                sys.exit("vtkStructuredPointsWriter failed on %s %s" % (name, mode))
            # What VTK's reader makes of the file, as `dump` would write it.
            dump("legacy", path, path[:-4] + ".first")
            dump("legacy", path, path[:-4] + ".second", "second")


if __name__ == "__main__":
    if sys.argv[1] == "dump":
        dump(sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5] if len(sys.argv) > 5 else None)
    elif sys.argv[1] == "write":
        write(sys.argv[2])
    else:
        sys.exit("usage: vtk_reference.py dump legacy|slc IN OUT [ARRAY] | write DIR")
