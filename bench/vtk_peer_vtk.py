"""bench/vtk_peer.py's VTK side: an exported scene as VTK's pipeline, matched to tfwb's optical
model as far as VTK allows, rendered by either of VTK's ray casters into a float framebuffer and
timed."""

import ctypes
import re
import statistics
import time

import numpy as np
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkLight, vtkRenderWindow, vtkRenderer,
                                         vtkVolume, vtkVolumeProperty)
from vtkmodules.vtkRenderingOpenGL2 import vtkFramebufferPass, vtkRenderStepsPass, vtkTextureObject
from vtkmodules.vtkRenderingVolume import vtkFixedPointVolumeRayCastMapper, vtkGPUVolumeRayCastMapper
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401  (the OpenGL implementation of the GPU mapper)
from vtkmodules.util import numpy_support

from vtk_peer_scene import image_error
from vtk_peer_settings import VTK_THREADS

MAPPERS = {"fixed-point": vtkFixedPointVolumeRayCastMapper, "gpu": vtkGPUVolumeRayCastMapper}

GL_TEXTURE_2D, GL_RGBA, GL_FLOAT = 0x0DE1, 0x1908, 0x1406


def vtk_image(field, camera, exact_box):
    """The field as vtkImageData on tfwb's voxel centres (tfwb's box is centred at the origin).
    VTK's volume ends at the outer voxel centres; tfwb's box reaches half a voxel further, with the
    outer values held (its sampling clamps there). With exact_box the field gets one more layer of
    its edge values all round (VTK's volume then reaches half a voxel beyond tfwb's box), and the
    mappers crop it to tfwb's box (crop_planes)."""
    spacing = camera["spacing_mm"]
    origin = list(camera["first_voxel_centre_mm"])
    if exact_box:
        field = np.pad(field, 1, mode="edge")
        origin = [o - h for o, h in zip(origin, spacing)]
    image = vtkImageData()
    image.SetDimensions(field.shape[2], field.shape[1], field.shape[0])
    image.SetSpacing(*spacing)
    image.SetOrigin(*origin)
    scalars = numpy_support.numpy_to_vtk(np.ascontiguousarray(field).ravel(), deep=1)
    scalars.SetName("s")
    image.GetPointData().SetScalars(scalars)
    return image


def crop_planes(image, box_extent_mm, kind):
    """Cropping planes that cut the padded volume to tfwb's box [-extent/2, extent/2]. The
    fixed-point mapper takes them in world coordinates. VTK 9.1's GPU mapper compares them with
    its samples in texture coordinates, converting the planes over the volume's point extent
    ((n - 1) spacing) while its texture spans the cell extent (n spacing, half a voxel more at
    each end); so the planes are given where that conversion puts them on tfwb's box faces. On a
    homogeneous box both then integrate tfwb's box to within one sample."""
    planes = []
    for a in range(3):
        o, h, n = image.GetOrigin()[a], image.GetSpacing()[a], image.GetDimensions()[a]
        for face in (-0.5 * box_extent_mm[a], 0.5 * box_extent_mm[a]):
            if kind == "gpu":
                planes.append(o + (n - 1) * h * (face - o + 0.5 * h) / (n * h))
            else:
                planes.append(face)
    return planes


def vtk_transfer_functions(tf, unit_mm):
    """Colour and opacity as piecewise-linear functions on tfwb's nodes (midpoint 0.5, sharpness
    0: linear between nodes), the opacity for a length of unit_mm: 1 - (1 - alpha)^(unit / l0)."""
    opacity, color = vtkPiecewiseFunction(), vtkColorTransferFunction()
    color.SetColorSpaceToRGB()
    factor = unit_mm / tf["l0_mm"]
    for s, r, g, b, a in tf["nodes"]:
        opacity.AddPoint(s, a if factor == 1.0 else 1.0 - (1.0 - min(a, 1.0 - 1e-6)) ** factor)
        color.AddRGBPoint(s, r, g, b)
    return opacity, color


def check_transfer_functions(tf, opacity, color):
    """VTK's functions at tfwb's nodes and half-way between them against tfwb's linear table."""
    nodes = np.array(tf["nodes"], dtype=np.float64)
    worst = 0.0
    for i in range(len(nodes)):
        for t in (0.0, 0.5):
            if t > 0.0 and i + 1 == len(nodes):
                continue
            row = nodes[i] if t == 0.0 else 0.5 * (nodes[i] + nodes[i + 1])
            vtk_row = [color.GetColor(row[0])[c] for c in range(3)] + [opacity.GetValue(row[0])]
            worst = max(worst, float(np.max(np.abs(np.array(vtk_row) - row[1:]))))
    return worst


class VtkScene:
    """One exported scene in VTK: a renderer into a float framebuffer object (so that the image is
    read back in float, as tfwb's is, not quantized to the window's 8 bits) and a volume."""

    def __init__(self, camera, tf, field, exact_box=True):
        self.camera, self.tf = camera, tf
        self.width, self.height = camera["width"], camera["height"]
        self.exact_box = exact_box
        self.image = vtk_image(field, camera, exact_box)
        opacity, color = vtk_transfer_functions(tf, tf["l0_mm"])
        self.tf_node_error = check_transfer_functions(tf, opacity, color)

        p = vtkVolumeProperty()
        p.SetColor(color)
        p.SetInterpolationTypeToLinear()
        shading = camera["shading"]
        p.SetShade(1 if shading["enabled"] else 0)
        p.SetAmbient(shading["ambient"])
        p.SetDiffuse(shading["diffuse"])
        p.SetSpecular(shading["specular"])
        p.SetSpecularPower(shading["shininess"])
        self.property = p

        self.renderer = vtkRenderer()
        self.renderer.SetBackground(0.0, 0.0, 0.0)
        self.renderer.SetBackgroundAlpha(0.0)
        self.renderer.AutomaticLightCreationOff()
        self.renderer.SetTwoSidedLighting(1)  # tfwb's Blinn-Phong is two-sided
        light = vtkLight()
        light.SetLightTypeToSceneLight()
        light.SetPositional(0)
        focal = camera["focal_point_mm"]
        toward = shading["light_direction_world"]
        light.SetFocalPoint(*focal)
        light.SetPosition(*[f + t for f, t in zip(focal, toward)])
        light.SetColor(1.0, 1.0, 1.0)
        light.SetIntensity(1.0)
        self.renderer.AddLight(light)

        cam = self.renderer.GetActiveCamera()
        cam.SetPosition(*camera["position_mm"])
        cam.SetFocalPoint(*camera["focal_point_mm"])
        cam.SetViewUp(*camera["view_up"])
        if camera["projection"] == "orthographic":
            cam.ParallelProjectionOn()
            cam.SetParallelScale(camera["parallel_scale_mm"])
        else:
            cam.ParallelProjectionOff()
            cam.SetViewAngle(camera["view_angle_deg"])
        cam.SetClippingRange(0.5 * camera["near_mm"], 2.0 * camera["far_mm"])

        self.framebuffer = vtkFramebufferPass()
        self.framebuffer.SetColorFormat(vtkTextureObject.Float32)
        # The depth attachment must match the window's 32-bit depth, which the GPU mapper copies.
        self.framebuffer.SetDepthFormat(vtkTextureObject.Fixed32)
        self.framebuffer.SetDelegatePass(vtkRenderStepsPass())
        self.renderer.SetPass(self.framebuffer)

        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        self.window.SetAlphaBitPlanes(1)
        self.window.SetSize(self.width, self.height)
        self.window.AddRenderer(self.renderer)
        self.gl = ctypes.CDLL("libGL.so.1")
        self.volume = None

    def close(self):
        """Releases the window (an X server takes only so many open ones)."""
        if self.volume is not None:
            self.renderer.RemoveVolume(self.volume)
        self.window.Finalize()

    def set_mapper(self, kind, sample_voxels, opacity_unit="sample"):
        """opacity_unit "l0": the TF's opacities with ScalarOpacityUnitDistance = l0, as a VTK user
        would set it. "sample": the opacities already corrected to the sample distance, with the
        unit distance = the sample distance. The same optical model, but the second keeps VTK
        from a shortcut: its opacity tables leave entries of at most 1e-4 uncorrected (the GPU
        mapper's vtkOpenGLVolumeOpacityTable skips them), so that faint regions are drawn up to
        l0 / sample times too opaque at fine sample distances."""
        sample_mm = sample_voxels * min(self.camera["spacing_mm"])
        unit_mm = sample_mm if opacity_unit == "sample" else self.tf["l0_mm"]
        opacity, _ = vtk_transfer_functions(self.tf, unit_mm)
        self.property.SetScalarOpacity(opacity)
        self.property.SetScalarOpacityUnitDistance(unit_mm)
        mapper = MAPPERS[kind]()
        mapper.SetInputData(self.image)
        mapper.SetBlendModeToComposite()
        mapper.SetAutoAdjustSampleDistances(0)  # a fixed sample distance, whatever the frame rate
        mapper.SetSampleDistance(sample_mm)
        if kind == "fixed-point":
            mapper.SetImageSampleDistance(1.0)
            mapper.SetNumberOfThreads(VTK_THREADS)
        else:
            # No jittering. The TFs stay tabled over the data's range (the default): the NATIVE
            # range type looks the TFs up wrongly in 9.1 when the data do not span [0, 1].
            mapper.SetUseJittering(0)
        if self.exact_box:
            mapper.CroppingOn()
            mapper.SetCroppingRegionPlanes(*crop_planes(self.image, self.camera["box_extent_mm"], kind))
            mapper.SetCroppingRegionFlagsToSubVolume()
        if self.volume is not None:
            self.renderer.RemoveVolume(self.volume)
        self.volume = vtkVolume()
        self.volume.SetMapper(mapper)
        self.volume.SetProperty(self.property)
        self.renderer.AddVolume(self.volume)
        self.mapper = mapper

    def render(self):
        self.window.Render()
        self.window.MakeCurrent()
        self.gl.glFinish()

    def read(self):
        """The framebuffer's float RGBA, rows from the top (as tfwb's images)."""
        self.window.MakeCurrent()
        texture = self.framebuffer.GetColorTexture()
        if texture.GetWidth() != self.width or texture.GetHeight() != self.height:
            raise SystemExit("VTK's framebuffer is %dx%d, not %dx%d" % (texture.GetWidth(), texture.GetHeight(),
                                                                        self.width, self.height))
        texture.Bind()
        pixels = np.zeros((self.height, self.width, 4), dtype=np.float32)
        self.gl.glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, pixels.ctypes.data_as(ctypes.c_void_p))
        texture.Deactivate()
        return pixels[::-1].copy()  # GL rows run bottom to top

    def measure(self, kind, sample_voxels, frames, reference, opacity_unit="sample"):
        self.set_mapper(kind, sample_voxels, opacity_unit)
        start = time.perf_counter()
        self.render()  # warm-up: uploads, shader compilation, tables
        first_ms = 1e3 * (time.perf_counter() - start)
        times = []
        for _ in range(frames):
            start = time.perf_counter()
            self.render()
            times.append(1e3 * (time.perf_counter() - start))
        start = time.perf_counter()
        image = self.read()
        read_ms = 1e3 * (time.perf_counter() - start)
        result = {"mapper": kind, "sample_voxels": sample_voxels, "opacity_unit": opacity_unit,
                  "exact_box": self.exact_box,
                  "time_ms": statistics.median(times) if times else None, "first_frame_ms": first_ms,
                  "readback_ms": read_ms, "frames": frames}
        result.update(image_error(image, reference))
        result["premultiplied"] = premultiplied_fraction(image)
        return result, image


def premultiplied_fraction(image):
    """Share of pixels whose colour does not exceed their alpha (true of premultiplied colour
    with channels in [0, 1]; straight colour breaks it wherever alpha is small)."""
    covered = image[..., 3] > 1e-3
    if not covered.any():
        return 1.0
    ok = np.all(image[..., :3] <= image[..., 3:4] + 1e-4, axis=2) & covered
    return float(ok.sum() / covered.sum())


def gl_renderer(window):
    caps = window.ReportCapabilities()
    m = re.search(r"OpenGL renderer string:\s*(.*)", caps)
    v = re.search(r"OpenGL version string:\s*(.*)", caps)
    return "%s; %s" % (m.group(1).strip() if m else "?", v.group(1).strip() if v else "?")
