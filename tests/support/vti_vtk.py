#!/usr/bin/python3
"""VTK's own reader and writer of .vti files, as an independent check of tfwb's.

    vti_vtk.py write FOLDER   writes FOLDER/NAME.vti in every encoding vtkXMLImageDataWriter has
                              and FOLDER/NAME.txt with what VTK reads back; FOLDER/cases.txt
                              lists "NAME ARRAY" (ARRAY: the array to read, '-' for the default)
    vti_vtk.py dump FILE.vti ARRAY OUT.txt
                              what vtkXMLImageDataReader reads from FILE.vti (ARRAY or '-')

A dump holds "dims X Y Z", "type NAME", "first X Y Z" (the world position of the extent's first
point), "step0/1/2 X Y Z" (the world step along each index axis), then "values" and one value a
line, x fastest. Exits 77 when vtkmodules cannot be imported.
"""
import sys

try:
    from vtkmodules.vtkCommonCore import vtkTypeInt8Array, vtkTypeUInt8Array, vtkTypeInt16Array, \
        vtkTypeUInt16Array, vtkTypeInt32Array, vtkTypeUInt32Array, vtkTypeFloat32Array, vtkTypeFloat64Array
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLImageDataWriter
    from vtkmodules.vtkIOCore import vtkZLibDataCompressor, vtkLZ4DataCompressor, vtkLZMADataCompressor
    from vtkmodules.vtkImagingCore import vtkRTAnalyticSource
except ImportError as e:
    print('vtkmodules not importable: %s' % e)
    sys.exit(77)

TYPES = [  # VTK name, array class, smallest, largest
    ('UInt8', vtkTypeUInt8Array, 0, 255), ('Int8', vtkTypeInt8Array, -128, 127),
    ('UInt16', vtkTypeUInt16Array, 0, 65535), ('Int16', vtkTypeInt16Array, -32768, 32767),
    ('UInt32', vtkTypeUInt32Array, 0, 4294967295), ('Int32', vtkTypeInt32Array, -2147483648, 2147483647),
    ('Float32', vtkTypeFloat32Array, -3.4e38, 3.4e38), ('Float64', vtkTypeFloat64Array, -1.7e308, 1.7e308),
]
DIMS = (7, 5, 3)


def values(lo, hi, floating, n, seed):
    out = []
    state = seed
    for i in range(n):
        state = (state * 1103515245 + 12345) % 2147483648
        if i == 0:
            out.append(lo)
        elif i == 1:
            out.append(hi)
        elif floating:
            out.append((state / 2147483648.0 - 0.5) * 1000.0 + i / 7.0)
        else:
            out.append(lo + state % (hi - lo + 1))
    return out


def make_array(type_index, name, seed):
    _, cls, lo, hi = TYPES[type_index]
    array = cls()
    array.SetName(name)
    n = DIMS[0] * DIMS[1] * DIMS[2]
    array.SetNumberOfTuples(n)
    for i, v in enumerate(values(lo, hi, TYPES[type_index][0].startswith('Float'), n, seed)):
        array.SetValue(i, v)
    return array


def make_image(type_index, extent_start=(0, 0, 0), direction=None):
    image = vtkImageData()
    x, y, z = extent_start
    image.SetExtent(x, x + DIMS[0] - 1, y, y + DIMS[1] - 1, z, z + DIMS[2] - 1)
    image.SetOrigin(1.5, -2.0, 0.25)
    image.SetSpacing(0.5, 1.25, 2.0)
    if direction:
        image.SetDirectionMatrix(direction)
    image.GetPointData().SetScalars(make_array(type_index, 'values', 7 + type_index))
    return image


def dump(image, array_name, out_path):
    data = image.GetPointData()
    array = data.GetArray(array_name) if array_name != '-' else data.GetScalars()
    e = image.GetExtent()
    lines = ['dims %d %d %d' % image.GetDimensions(), 'type %s' % array.GetDataTypeAsString()]
    first = [0.0] * 3
    image.TransformIndexToPhysicalPoint(e[0], e[2], e[4], first)
    lines.append('first %r %r %r' % tuple(first))
    for axis in range(3):
        index = [e[0], e[2], e[4]]
        index[axis] += 1
        p = [0.0] * 3
        image.TransformIndexToPhysicalPoint(index[0], index[1], index[2], p)
        lines.append('step%d %r %r %r' % (axis, p[0] - first[0], p[1] - first[1], p[2] - first[2]))
    lines.append('values')
    lines += [repr(array.GetValue(i)) for i in range(array.GetNumberOfTuples())]
    with open(out_path, 'w') as f:
        f.write('\n'.join(lines) + '\n')


def read(path):
    reader = vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def write(image, path, mode, compressor, header, big_endian=False, pieces=1):
    writer = vtkXMLImageDataWriter()
    writer.SetFileName(path)
    if isinstance(image, vtkImageData):
        writer.SetInputData(image)
    else:
        writer.SetInputConnection(image.GetOutputPort())
    if mode == 'ascii':
        writer.SetDataModeToAscii()
    elif mode == 'binary':
        writer.SetDataModeToBinary()
    else:
        writer.SetDataModeToAppended()
        writer.SetEncodeAppendedData(mode == 'base64')
    compressors = {'none': None, 'zlib': vtkZLibDataCompressor, 'lz4': vtkLZ4DataCompressor,
                   'lzma': vtkLZMADataCompressor}
    if compressors[compressor]:
        writer.SetCompressor(compressors[compressor]())
        writer.SetBlockSize(256)  # several blocks, the last one partial
    else:
        writer.SetCompressorTypeToNone()
    if header == 64:
        writer.SetHeaderTypeToUInt64()
    else:
        writer.SetHeaderTypeToUInt32()
    if big_endian:
        writer.SetByteOrderToBigEndian()
    writer.SetNumberOfPieces(pieces)
    if not writer.Write():
        raise SystemExit('VTK failed to write ' + path)


def write_all(folder):
    cases = []

    def case(name, image, array='-', **kw):
        path = '%s/%s.vti' % (folder, name)
        write(image, path, **kw)
        dump(read(path), array, '%s/%s.txt' % (folder, name))
        cases.append('%s %s' % (name, array))

    for t in range(len(TYPES)):
        image = make_image(t)
        case('ascii_%s' % TYPES[t][0], image, mode='ascii', compressor='none', header=32)
        for mode in ('binary', 'raw', 'base64'):
            for compressor in ('none', 'zlib', 'lz4', 'lzma'):
                for header in (32, 64):
                    case('%s_%s_%d_%s' % (mode, compressor, header, TYPES[t][0]), image, mode=mode,
                         compressor=compressor, header=header)
        case('bigendian_raw_zlib_%s' % TYPES[t][0], image, mode='raw', compressor='zlib', header=64, big_endian=True)
        case('bigendian_binary_%s' % TYPES[t][0], image, mode='binary', compressor='none', header=32, big_endian=True)
    rotated = make_image(6, extent_start=(2, -3, 5), direction=(0, -1, 0, 1, 0, 0, 0, 0, 1))
    case('rotated_extent', rotated, mode='raw', compressor='none', header=64)
    two = make_image(3)
    two.GetPointData().AddArray(make_array(7, 'second', 99))
    case('two_arrays_default', two, mode='raw', compressor='zlib', header=32)
    case('two_arrays_second', two, 'second', mode='raw', compressor='zlib', header=32)
    # Without a pipeline VTK writes the whole extent in every piece: three overlapping pieces.
    case('three_pieces', make_image(4), mode='base64', compressor='lz4', header=64, pieces=3)
    # A source that streams: each of the four pieces has its own part of the extent.
    wavelet = vtkRTAnalyticSource()
    wavelet.SetWholeExtent(-3, 4, 0, 5, 1, 6)
    case('four_wavelet_pieces', wavelet, mode='raw', compressor='zlib', header=32, pieces=4)
    with open(folder + '/cases.txt', 'w') as f:
        f.write('\n'.join(cases) + '\n')


if sys.argv[1] == 'write':
    write_all(sys.argv[2])
elif sys.argv[1] == 'dump':
    dump(read(sys.argv[2]), sys.argv[3], sys.argv[4])
