# Prints what VTK's own NIfTI reader (vtkNIFTIImageReader, which tfwb did not write) reads from a
# file, one "name: values" line each: the dimensions, the spacing, qfac, the header's transform
# fields, the rescaling, the sform and qform matrices VTK builds, and every voxel value.
# Run with /usr/bin/python3 (VTK's Python modules): vtk_nifti_dump.py FILE
import sys

from vtkmodules.vtkIOImage import vtkNIFTIImageReader


def numbers(values):
    return " ".join(repr(float(v)) for v in values)


def matrix_rows(m):
    return numbers(m.GetElement(r, c) for r in range(3) for c in range(4))


reader = vtkNIFTIImageReader()
reader.SetFileName(sys.argv[1])
reader.Update()
image = reader.GetOutput()
header = reader.GetNIFTIHeader()
print("dims:", " ".join(str(d) for d in image.GetDimensions()))
print("spacing:", numbers(image.GetSpacing()))
print("qfac:", numbers([reader.GetQFac()]))
print("codes:", header.GetQFormCode(), header.GetSFormCode())
print("quatern:", numbers([header.GetQuaternB(), header.GetQuaternC(), header.GetQuaternD()]))
print("qoffset:", numbers([header.GetQOffsetX(), header.GetQOffsetY(), header.GetQOffsetZ()]))
srow = []
for row in (header.GetSRowX, header.GetSRowY, header.GetSRowZ):
    srow += list(row())
print("srow:", numbers(srow))
print("slope:", numbers([reader.GetRescaleSlope(), reader.GetRescaleIntercept()]))
print("units:", header.GetXYZTUnits(), "magic:", header.GetMagic(), "vox_offset:", int(header.GetVoxOffset()))
if reader.GetSFormMatrix() is not None:
    print("sform:", matrix_rows(reader.GetSFormMatrix()))
if reader.GetQFormMatrix() is not None:
    print("qform:", matrix_rows(reader.GetQFormMatrix()))
scalars = image.GetPointData().GetScalars()
print("type:", scalars.GetDataTypeAsString())
print("values:", " ".join(repr(scalars.GetValue(i)) for i in range(scalars.GetNumberOfValues())))
