"""Random-case driver over the VTK classes through the Python wrapping, and over `vg render`.

Each case is decided by its seed alone (random.Random(seed)): a small volume of a random VTK
scalar type (1 ... 16 voxels per axis, NaN, +-Inf, denormal and huge values, spacing, origin,
direction matrix), a vtkVolumeProperty (random, sometimes hostile, transfer functions, shading
and iso values), random setter values (NaN and huge included), a camera (around, inside, far,
degenerate), cropping and clipping, run through one of vtkVGRayCastMapper, vtkVGSplatMapper,
vtkVGReferenceMapper (RenderToImage), vtkVGClassifier, vtkVGLabelClassifier, or a `vgRender`
command line with random options on a small, sometimes hostile, file.

Checks (docs/fuzzing.md): no crash, no hang; every pixel finite and in [0, 1], premultiplied
colour at most alpha; the image has the size asked for; a refused frame (RenderToImage
returned 0) comes with an error message and is transparent; and no silent blank: a case built
to be certainly visible (see `visible` below) that renders transparent without an error
fails. `vg render` exits 0 (and writes the PNG), or 1 or 2 with a `vg render: error:` line.

usage (inside `./vg python`, i.e. pvpython with the build's package on the path):
  vg_fuzz_driver.py --seed S --cases N [--timeout SEC] [--vgrender PATH] [--batch K]
      runs cases S ... S+N-1, K per child process; a child that crashes or hangs is charged to
      the case it was running, and the rest go on in a new child. Prints a summary and, for
      each failure, its seed and a reproducer; exit status 1 if any case failed.
  vg_fuzz_driver.py --case S [--vgrender PATH] [--verbose]
      runs one case in this process (the reproducer).
"""
import json
import math
import os
import random
import select
import shutil
import subprocess
import sys
import tempfile
import time

HOSTILE = [float("nan"), float("inf"), float("-inf"), 5e-324, 1e-311, 1.7976931348623157e308,
           -1.7976931348623157e308, -0.0, 3.4028234663852886e38, 2.2250738585072014e-308]


def hostile_or(rng, lo, hi, one_in=10):
    return rng.choice(HOSTILE) if rng.randrange(one_in) == 0 else rng.uniform(lo, hi)


# --- one case, in this process ------------------------------------------------------------

class Messages:
    """Collects the error and warning events of the objects it observes."""

    def __init__(self):
        self.errors = []
        self.warnings = []

    def observe(self, obj):
        from vtkmodules.vtkCommonCore import vtkCommand
        obj.AddObserver(vtkCommand.ErrorEvent, self._error)
        obj.AddObserver(vtkCommand.WarningEvent, self._warning)

    def _error(self, obj, event, data=None):
        self.errors.append(str(data))

    def _warning(self, obj, event, data=None):
        self.warnings.append(str(data))

    # The message text arrives as `data` (VTK_STRING call data).
    _error.CallDataType = 13
    _warning.CallDataType = 13


def make_volume(rng, case, visible):
    import numpy as np
    from vtkmodules.util import numpy_support
    from vtkmodules.vtkCommonDataModel import vtkImageData
    types = ["uint8", "int8", "int16", "uint16", "int32", "uint32", "int64", "float32", "float64"]
    dtype = rng.choice(types) if not visible else rng.choice(["uint8", "int16", "float32"])
    # Visible cases too may be flat (one point along an axis): the ray caster and the
    # reference must refuse them with a message, the splatter draws them.
    lo_dim = 1 if not visible or rng.randrange(6) == 0 else 2
    dims = [rng.randint(lo_dim, 16) for _ in range(3)]
    n = dims[0] * dims[1] * dims[2]
    style = rng.randrange(4)
    if dtype.startswith("float"):
        scale = 10 ** rng.uniform(-300, 30) if rng.randrange(4) == 0 else rng.uniform(0.1, 1000)
        values = np.array([rng.uniform(-1, 1) * scale for _ in range(n)], dtype=np.float64)
        if style == 1 and not visible:
            for k in rng.sample(range(n), rng.randint(1, n)):
                values[k] = rng.choice(HOSTILE)
        values = values.astype(dtype)
    else:
        info = np.iinfo(dtype)
        if style == 2 and not visible:
            values = np.full(n, rng.choice([info.min, info.max, 0]), dtype=dtype)
        else:
            lo = rng.randint(int(info.min), int(info.max))
            hi = rng.randint(lo, int(info.max))
            values = np.array([rng.randint(lo, hi) for _ in range(n)], dtype=dtype)
    image = vtkImageData()
    image.SetDimensions(*dims)
    if visible:
        spacing = [rng.uniform(0.5, 2) for _ in range(3)]
    else:
        spacing = [rng.choice([1.0, rng.uniform(0.001, 10), -rng.uniform(0.1, 2),
                               hostile_or(rng, 0.1, 2, 4)]) for _ in range(3)]
    image.SetSpacing(*spacing)
    image.SetOrigin(*[rng.uniform(-100, 100) for _ in range(3)])
    if rng.randrange(3) == 0:
        m = [rng.uniform(-1, 1) + (1.0 if r == c else 0.0) for r in range(3) for c in range(3)]
        if not visible and rng.randrange(8) == 0:
            m = [0.0] * 9  # singular: refused
        image.SetDirectionMatrix(*m)
    array = numpy_support.numpy_to_vtk(values, deep=1)
    array.SetName("scalars")
    image.GetPointData().SetScalars(array)
    case["volume"] = dict(dims=dims, dtype=dtype, style=style, spacing=spacing)
    finite = values[np.isfinite(values.astype(np.float64))].astype(np.float64)
    rmin, rmax = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0)
    return image, (rmin, rmax), finite.size == n


def make_property(rng, case, data_range, visible):
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction
    from vtkmodules.vtkRenderingCore import vtkVolumeProperty
    lo, hi = data_range
    width = (hi - lo) or 1.0
    color = vtkColorTransferFunction()
    opacity = vtkPiecewiseFunction()
    nodes = rng.randint(1, 5)
    for k in range(nodes):
        x = lo + rng.uniform(-0.5, 1.5) * width
        if not visible and rng.randrange(20) == 0:
            x = rng.choice(HOSTILE)
        color.AddRGBPoint(x, rng.random(), rng.random(), rng.random())
        a = rng.uniform(0.2, 1.0) if visible else hostile_or(rng, -0.5, 1.5, 20)
        opacity.AddPoint(x, a)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    unit = rng.uniform(0.1, 10) if visible else hostile_or(rng, 0.01, 10, 12)
    prop.SetScalarOpacityUnitDistance(unit)
    prop.SetInterpolationType(rng.randrange(2))
    shade = rng.randrange(3) == 0
    prop.SetShade(shade)
    if shade:
        prop.SetAmbient(hostile_or(rng, -0.5, 1.5, 12))
        prop.SetDiffuse(hostile_or(rng, -0.5, 1.5, 12))
        prop.SetSpecular(hostile_or(rng, -0.5, 1.5, 12))
        prop.SetSpecularPower(hostile_or(rng, 0, 200, 12))
    if rng.randrange(6) == 0 and not visible:
        from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction as PF
        g = PF()
        for k in range(rng.randint(1, 3)):
            g.AddPoint(hostile_or(rng, 0, width, 10), rng.random())
        prop.SetGradientOpacity(g)
        prop.SetDisableGradientOpacity(False)
    iso = prop.GetIsoSurfaceValues()
    iso.SetNumberOfContours(rng.randint(0, 3))
    for k in range(iso.GetNumberOfContours()):
        iso.SetValue(k, lo + hostile_or(rng, -0.2, 1.2, 10) * width)
    case["property"] = dict(nodes=nodes, unit=unit, shade=shade)
    return prop


def set_camera(rng, case, renderer, volume, visible):
    camera = renderer.GetActiveCamera()
    renderer.ResetCamera()
    b = volume.GetBounds()
    centre = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    radius = max(math.hypot(*[b[2 * a + 1] - b[2 * a] for a in range(3)]) / 2, 1e-3)
    if not math.isfinite(radius):
        radius = 1.0
    where = "around" if visible else rng.choice(["around", "around", "inside", "far", "degenerate",
                                                 "reset"])
    d = [rng.uniform(-1, 1) for _ in range(3)]
    norm = math.sqrt(sum(x * x for x in d)) or 1.0
    d = [x / norm for x in d]
    dist = {"around": rng.uniform(2, 5), "inside": rng.uniform(0, 0.5),
            "far": 10 ** rng.uniform(2, 8), "degenerate": 0.0, "reset": 3.0}[where] * radius
    if where != "reset":
        camera.SetFocalPoint(*centre)
        camera.SetPosition(*[centre[a] + dist * d[a] for a in range(3)])
        up = [rng.uniform(-1, 1) for _ in range(3)]
        if where == "degenerate" and rng.randrange(2):
            up = d
        camera.SetViewUp(*up)
        if where != "degenerate":
            camera.OrthogonalizeViewUp()
    camera.SetParallelProjection(rng.randrange(3) == 0)
    camera.SetParallelScale(radius * rng.uniform(0.8, 2) if visible else hostile_or(rng, 0.01, 10, 10))
    camera.SetViewAngle(rng.uniform(20, 60) if visible else rng.uniform(1, 179))
    renderer.ResetCameraClippingRange()
    if not visible and rng.randrange(6) == 0:
        camera.SetClippingRange(rng.uniform(0.001, 10), rng.uniform(10, 1e4))
    case["camera"] = where


def apply_mapper_settings(rng, case, mapper, kind, visible):
    settings = {}

    def maybe(name, lo, hi):
        if rng.randrange(3) == 0:
            v = rng.uniform(lo, hi) if visible else hostile_or(rng, lo, hi, 6)
            getattr(mapper, "Set" + name)(v)
            settings[name] = v

    if kind == "raycast":
        maybe("SampleDistance", 0.0, 2.0)
        maybe("EarlyRayTerminationOpacity", 0.5, 1.0)
        for flag in ["SpaceLeaping", "ExactExtremum", "ClassifyBeforeInterpolation"]:
            if rng.randrange(2):
                getattr(mapper, "Set" + flag)(bool(rng.randrange(2)))
        mapper.SetExtremumRefinement(rng.randint(-2, 20))
        mapper.SetCompositeOrder(rng.randrange(2))
        mapper.SetOpacityModel(rng.randrange(2))
    elif kind == "splat":
        maybe("KernelRadius", 0.5, 4)
        maybe("KernelSigma", 0.3, 2)
        maybe("OpacityThreshold", 0.0, 0.1)
        maybe("SheetSpacing", 0.3, 2)
        maybe("LowPassVariance", 0.0, 4)
        maybe("EarlySplatTerminationOpacity", 0.9, 1.0)
        mapper.SetSplatMode(rng.randrange(3))
        mapper.SetFootprintResolution(rng.choice([2, 16, 1024]))
    else:
        maybe("Tolerance", 1e-3, 1e-1)
        maybe("InitialStepVoxels", 1.0 / 64, 1.0 / 16)
    mapper.SetNumberOfThreads(rng.randint(1, 2))
    if not visible and rng.randrange(5) == 0:
        p = [rng.uniform(-2, 18) for _ in range(6)]
        mapper.SetCroppingRegionPlanes(*p)
        mapper.SetCropping(True)
        mapper.SetCroppingRegionFlags(rng.choice([0x0002000, 0x7ffdfff, rng.randrange(1 << 27)]))
        settings["cropping"] = p
    if not visible and rng.randrange(5) == 0:
        from vtkmodules.vtkCommonDataModel import vtkPlane, vtkPlaneCollection
        planes = vtkPlaneCollection()
        for k in range(rng.randint(1, 3)):
            plane = vtkPlane()
            plane.SetOrigin(*[rng.uniform(-50, 50) for _ in range(3)])
            plane.SetNormal(*[hostile_or(rng, -1, 1, 10) for _ in range(3)])
            planes.AddItem(plane)
        mapper.SetClippingPlanes(planes)
        settings["clipping"] = True
    if not visible and rng.randrange(8) == 0:
        mapper.SetAverageIPScalarRange(hostile_or(rng, -1e3, 1e3, 4), hostile_or(rng, -1e3, 1e3, 4))
    case["settings"] = settings


def check_image(out, w, h, problems):
    from vtkmodules.util import numpy_support
    import numpy as np
    dims = out.GetDimensions()
    scalars = out.GetPointData().GetScalars()
    if scalars is None:
        problems.append("output image has no scalars")
        return None
    if (dims[0], dims[1]) != (w, h) or scalars.GetNumberOfComponents() != 4:
        problems.append("output is %s x %d components, asked %dx%d RGBA"
                        % (dims, scalars.GetNumberOfComponents(), w, h))
    a = numpy_support.vtk_to_numpy(scalars).astype(np.float64).reshape(-1, 4)
    if not np.all(np.isfinite(a)):
        problems.append("non-finite pixel")
    elif a.min() < 0 or a.max() > 1:
        problems.append("pixel outside [0, 1]: %g ... %g" % (a.min(), a.max()))
    elif np.any(a[:, :3] > a[:, 3:4] + 1e-6):
        problems.append("premultiplied colour above alpha")
    return a


def covers_a_pixel_centre(image, renderer, w, h, margin=0.25):
    """True when the data's box (the parallelepiped of its index box under origin, spacing and
    direction) projects onto a region that holds a pixel centre at least `margin` pixels inside
    its edges: the ray of that pixel then crosses the box over a positive length, so a
    certainly visible case must show something there. A thin box seen edge on, or a small one,
    can fall between pixel centres and be blank rightly (found at 20 000 cases: a 2-voxel slab
    edge on in a 22 x 12 image). False when a corner is not in front of the eye."""
    m = renderer.GetActiveCamera().GetCompositeProjectionTransformMatrix(w / h, -1, 1)
    dims = image.GetDimensions()
    points = []
    for i in (0, dims[0] - 1):
        for j in (0, dims[1] - 1):
            for k in (0, dims[2] - 1):
                p = [0.0, 0.0, 0.0]
                image.TransformIndexToPhysicalPoint(i, j, k, p)
                c = [sum(m.GetElement(r, q) * p[q] for q in range(3)) + m.GetElement(r, 3)
                     for r in range(4)]
                if not c[3] > 0:
                    return False
                points.append(((c[0] / c[3] + 1) * 0.5 * w, (c[1] / c[3] + 1) * 0.5 * h))
    # Convex hull, counter-clockwise (Andrew's monotone chain).
    points = sorted(set(points))

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    lower, upper = [], []
    for q in points:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], q) <= 0:
            lower.pop()
        lower.append(q)
    for q in reversed(points):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], q) <= 0:
            upper.pop()
        upper.append(q)
    hull = lower[:-1] + upper[:-1]
    if len(hull) < 3:
        return False
    edges = [(hull[e], hull[(e + 1) % len(hull)]) for e in range(len(hull))]
    for y in range(h):
        for x in range(w):
            centre = (x + 0.5, y + 0.5)
            if all(cross(a, b, centre) >= margin * math.hypot(b[0] - a[0], b[1] - a[1])
                   for a, b in edges):
                return True
    return False


def run_mapper_case(rng, case, kind, visible):
    import volumegraphics as vg
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkRenderingCore import vtkRenderer, vtkVolume
    image, data_range, all_finite = make_volume(rng, case, visible)
    prop = make_property(rng, case, data_range, visible)
    mapper = {"raycast": vg.vtkVGRayCastMapper, "splat": vg.vtkVGSplatMapper,
              "reference": vg.vtkVGReferenceMapper}[kind]()
    messages = Messages()
    messages.observe(mapper)
    mapper.SetInputData(image)
    modes = [0, 1, 2, 3, 4, 5] if not visible else [0, 1, 2]
    if kind == "splat" and visible:
        modes = [0, 1]
    mode = rng.choice(modes)
    if visible and mode == 2 and kind != "raycast":
        mode = 0
    mapper.SetBlendMode(mode)
    case["mode"] = mode
    apply_mapper_settings(rng, case, mapper, kind, visible)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    set_camera(rng, case, renderer, volume, visible)
    side = 16 if kind == "reference" else 40
    w, h = (rng.randint(8, side), rng.randint(8, side)) if visible else \
        (rng.randint(1, side), rng.randint(1, side))
    out = vtkImageData()
    ok = mapper.RenderToImage(renderer, volume, w, h, out)
    problems = []
    a = check_image(out, w, h, problems)
    blank = a is not None and a.size > 0 and not a.any()
    if not ok:
        if not messages.errors:
            problems.append("RenderToImage refused without an error message")
        if a is not None and a.any():
            problems.append("a refused frame is not transparent")
    elif blank and visible and not messages.errors and covers_a_pixel_centre(image, renderer, w, h):
        problems.append("silent blank: a certainly visible case rendered transparent")
    case.update(returned=int(ok), blank=bool(blank), errors=messages.errors[:3],
                warnings=len(messages.warnings))
    return problems


def run_classifier_case(rng, case, visible):
    import numpy as np
    import volumegraphics as vg
    from vtkmodules.util import numpy_support
    image, data_range, _ = make_volume(rng, case, False)
    prop = make_property(rng, case, data_range, False)
    f = vg.vtkVGClassifier()
    messages = Messages()
    messages.observe(f)
    f.SetInputData(image)
    f.SetVolumeProperty(prop)
    if rng.randrange(2):
        f.SetOutputScalarTypeToFloat()
    else:
        f.SetOutputScalarTypeToUnsignedChar()
    f.Update()
    problems = []
    out = f.GetOutput()
    s = out.GetPointData().GetScalars() if out else None
    if s is None:
        if not messages.errors:
            problems.append("classifier produced nothing without an error message")
    else:
        a = numpy_support.vtk_to_numpy(s).astype(np.float64)
        if s.GetDataType() != 3:  # float output: in [0, 1]
            if not np.all(np.isfinite(a)) or a.min() < 0 or a.max() > 1:
                problems.append("classifier float output not finite in [0, 1]")
        if s.GetNumberOfComponents() != 4:
            problems.append("classifier output has %d components" % s.GetNumberOfComponents())
    case.update(errors=messages.errors[:3])
    return problems


def run_label_case(rng, case):
    import numpy as np
    import volumegraphics as vg
    from vtkmodules.util import numpy_support
    from vtkmodules.vtkCommonCore import vtkLookupTable
    image, data_range, _ = make_volume(rng, case, False)
    lut = vtkLookupTable()
    lut.IndexedLookupOn()
    n = rng.randint(0, 6)
    lut.SetNumberOfTableValues(n)
    for k in range(n):
        lut.SetTableValue(k, rng.random(), rng.random(), rng.random(), rng.random())
        lut.SetAnnotation(k if rng.randrange(4) else rng.randint(-300, 300), str(k))
    f = vg.vtkVGLabelClassifier()
    messages = Messages()
    messages.observe(f)
    f.SetInputData(image)
    f.SetLookupTable(lut)
    f.Update()
    problems = []
    s = f.GetOutput().GetPointData().GetScalars()
    if s is None and not messages.errors:
        problems.append("label classifier produced nothing without an error message")
    case.update(errors=messages.errors[:3])
    return problems


def hostile_file(rng, folder):
    """A small MetaImage, NRRD or VTI file, sometimes with a lying header."""
    kind = rng.choice(["mhd", "mhd", "nrrd", "vti"])
    dims = [rng.randint(1, 12) for _ in range(3)]
    claim = list(dims)
    if rng.randrange(4) == 0:
        claim[rng.randrange(3)] = rng.choice([-5, 0, 100000, 2 ** 31, 3])
    etype = rng.choice([("MET_UCHAR", "uint8", 1), ("MET_SHORT", "int16", 2),
                        ("MET_FLOAT", "float", 4), ("MET_DOUBLE", "double", 8)])
    n = dims[0] * dims[1] * dims[2] * etype[2]
    payload = bytes(rng.randrange(256) for _ in range(n if rng.randrange(5) else rng.randint(0, n)))
    path = os.path.join(folder, "volume." + kind)
    if kind == "mhd":
        with open(os.path.join(folder, "volume.raw"), "wb") as f:
            f.write(payload)
        with open(path, "w") as f:
            f.write("ObjectType = Image\nNDims = 3\nDimSize = %d %d %d\nElementType = %s\n"
                    "ElementSpacing = %g %g %g\nElementDataFile = volume.raw\n"
                    % (claim[0], claim[1], claim[2], etype[0], *(hostile_or(rng, 0.1, 3, 6)
                                                                   for _ in range(3))))
    elif kind == "nrrd":
        with open(path, "wb") as f:
            f.write(("NRRD0004\ntype: %s\ndimension: 3\nsizes: %d %d %d\nencoding: raw\n"
                     "endian: little\n\n" % (etype[1], *claim)).encode())
            f.write(payload)
    else:
        with open(path, "w") as f:
            f.write('<?xml version="1.0"?>\n<VTKFile type="ImageData" version="0.1">\n'
                    '<ImageData WholeExtent="0 %d 0 %d 0 %d" Origin="0 0 0" Spacing="1 1 1">\n'
                    '<Piece Extent="0 %d 0 %d 0 %d"><PointData Scalars="s">\n'
                    '<DataArray type="Float32" Name="s" format="ascii">%s</DataArray>\n'
                    '</PointData></Piece></ImageData></VTKFile>\n'
                    % (claim[0] - 1, claim[1] - 1, claim[2] - 1, claim[0] - 1, claim[1] - 1,
                       claim[2] - 1, " ".join(str(rng.choice([rng.random(), "nan", "inf", "1e38"]))
                                              for _ in range(dims[0] * dims[1] * dims[2]))))
    return path


def run_vgrender_case(rng, case, vgrender, timeout):
    folder = tempfile.mkdtemp(prefix="vgfuzz-")
    try:
        path = hostile_file(rng, folder)
        out = os.path.join(folder, "out.png")
        args = [vgrender, path, "-o", out]
        options = {
            "--technique": lambda: rng.choice(["raycast", "splat", "bogus"]),
            "--mode": lambda: rng.choice(["composite", "mip", "minip", "average", "additive",
                                          "iso", "x"]),
            "--size": lambda: rng.choice(["%dx%d" % (rng.randint(1, 48), rng.randint(1, 48)),
                                          "0x5", "abc", "99999x2"]),
            "--azimuth": lambda: str(hostile_or(rng, -360, 360, 8)),
            "--elevation": lambda: str(hostile_or(rng, -90, 90, 8)),
            "--zoom": lambda: str(hostile_or(rng, 0.1, 5, 8)),
            "--iso": lambda: str(hostile_or(rng, -1, 300, 8)),
            "--sample-distance": lambda: str(hostile_or(rng, 0, 2, 8)),
            "--refine": lambda: str(rng.randint(-1, 17)),
            "--threads": lambda: str(rng.randint(0, 3)),
            "--tf-range": lambda: rng.choice(["auto", "data", "preset"]),
            "--background": lambda: rng.choice(["0,0,0", "1,1,1", "2,0,0", "x"]),
        }
        for name in rng.sample(sorted(options), rng.randint(0, 5)):
            args += [name, options[name]()]
        for flag in ["--parallel", "--shade", "--exact-extremum"]:
            if rng.randrange(3) == 0:
                args.append(flag)
        if "--size" not in args:
            args += ["--size", "32x32"]
        case["argv"] = args[1:]
        try:
            p = subprocess.run(args, capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return ["vg render hung (over %g s)" % timeout]
        problems = []
        err = p.stderr.strip().splitlines()
        case.update(status=p.returncode, stderr=err[-2:])
        if p.returncode < 0:
            problems.append("vg render died of signal %d" % -p.returncode)
        elif p.returncode == 0:
            if not os.path.exists(out) or os.path.getsize(out) == 0:
                problems.append("vg render exited 0 without writing the image")
        elif p.returncode in (1, 2):
            if not any(line.startswith("vg render: error: ") for line in err):
                problems.append("vg render failed without a 'vg render: error:' line")
        else:
            problems.append("vg render exited %d" % p.returncode)
        return problems
    finally:
        for name in os.listdir(folder):
            os.remove(os.path.join(folder, name))
        os.rmdir(folder)


def run_case(seed, vgrender, timeout):
    rng = random.Random(seed)
    case = {"seed": seed}
    roll = rng.randrange(100)
    visible = rng.randrange(4) == 0
    if roll < 40:
        kind = "raycast"
    elif roll < 60:
        kind = "splat"
    elif roll < 68:
        kind = "reference"
    elif roll < 78:
        kind = "classifier"
    elif roll < 83:
        kind = "label"
    else:
        kind = "vgrender" if vgrender else "raycast"
    case["kind"] = kind
    case["visible"] = visible
    if kind in ("raycast", "splat", "reference"):
        problems = run_mapper_case(rng, case, kind, visible)
    elif kind == "classifier":
        problems = run_classifier_case(rng, case, visible)
    elif kind == "label":
        problems = run_label_case(rng, case)
    else:
        problems = run_vgrender_case(rng, case, vgrender, timeout)
    return case, problems


def child(first, count, vgrender, timeout):
    """Runs cases first ... first+count-1; one JSON line per case on stdout."""
    for seed in range(first, first + count):
        sys.stdout.write(json.dumps({"begin": seed}) + "\n")
        sys.stdout.flush()
        try:
            case, problems = run_case(seed, vgrender, timeout)
        except Exception as e:  # a Python exception in the driver or the wrapping
            case, problems = {"seed": seed}, ["exception: %r" % (e,)]
        sys.stdout.write(json.dumps({"end": seed, "problems": problems, "case": case}) + "\n")
        sys.stdout.flush()


def campaign(args):
    first, total = args.seed, args.cases
    failures, done, kinds, blanks, refusals = [], 0, {}, 0, 0
    start = time.time()
    seed = first
    while seed < first + total:
        count = min(args.batch, first + total - seed)
        # pvpython's sys.executable names its inner interpreter, which cannot run alone.
        python = os.environ.get("VG_PVPYTHON") or shutil.which("pvpython") or sys.executable
        cmd = [python, os.path.abspath(__file__), "--child", str(seed), str(count),
               "--timeout", str(args.timeout)]
        if args.vgrender:
            cmd += ["--vgrender", args.vgrender]
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                             bufsize=1)
        current = None
        deadline = time.time() + args.timeout + 30  # the child's start-up included
        while True:
            ready, _, _ = select.select([p.stdout], [], [], max(deadline - time.time(), 0))
            if not ready:
                p.kill()
                p.wait()
                failures.append((current if current is not None else seed,
                                 ["hang: no answer within %g s" % args.timeout]))
                done += 1
                break
            line = p.stdout.readline()
            if not line:
                rc = p.wait()
                if current is not None:
                    failures.append((current, ["crash: the child exited %d in this case" % rc]))
                    done += 1
                elif rc != 0 and seed < first + total:
                    failures.append((seed, ["crash: the child exited %d before a case" % rc]))
                    current = seed
                    done += 1
                break
            msg = json.loads(line)
            if "begin" in msg:
                current = msg["begin"]
                deadline = time.time() + args.timeout
            else:
                done += 1
                c = msg["case"]
                kinds[c.get("kind", "?")] = kinds.get(c.get("kind", "?"), 0) + 1
                blanks += 1 if c.get("blank") else 0
                refusals += 1 if c.get("returned") == 0 else 0
                if msg["problems"]:
                    failures.append((msg["end"], msg["problems"]))
                current = None
                seed = msg["end"] + 1
        if current is not None:
            seed = current + 1  # go on after the case that crashed or hung
    elapsed = time.time() - start
    print("vg fuzz driver: %d cases (seeds %d..%d) in %.0f s: %s; %d blank, %d refused; "
          "%d failed" % (done, first, first + total - 1, elapsed,
                         ", ".join("%s %d" % kv for kv in sorted(kinds.items())), blanks, refusals,
                         len(failures)))
    for seed, problems in failures:
        print("FAIL seed %d: %s" % (seed, "; ".join(problems)))
        print("  reproduce: ./vg python Testing/Fuzz/vg_fuzz_driver.py --case %d%s --verbose"
              % (seed, " --vgrender " + args.vgrender if args.vgrender else ""))
    return 1 if failures else 0


def main():
    import argparse
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--cases", type=int, default=200)
    parser.add_argument("--batch", type=int, default=50)
    parser.add_argument("--timeout", type=float, default=60.0)
    parser.add_argument("--vgrender", default="")
    parser.add_argument("--case", type=int)
    parser.add_argument("--verbose", action="store_true")
    parser.add_argument("--child", type=int, nargs=2)
    args = parser.parse_args()
    if args.child:
        child(args.child[0], args.child[1], args.vgrender, args.timeout)
        return 0
    if args.case is not None:
        case, problems = run_case(args.case, args.vgrender, args.timeout)
        print(json.dumps(case, indent=1 if args.verbose else None, default=str))
        print("problems: %s" % ("; ".join(problems) if problems else "none"))
        return 1 if problems else 0
    return campaign(args)


if __name__ == "__main__":
    sys.exit(main())
