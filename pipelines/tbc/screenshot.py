# ParaView screenshot of a run's .pvd (post vtk), rendered offscreen by pvpython:
# discs as "Point Gaussian" scaled by the radius array (at their true size), coloured by sigma_xx
# (component XX of the 9-component stress array), at one frame, with a colour bar in MPa.
#
#   pvpython screenshot.py out/reference-cell/vtk/run.pvd --time 300 -o out/reference-cell/paraview_sxx_A.png
#
# Used by `make screenshot` (pipelines/tbc/Makefile); needs ParaView's Python (pvpython or pvbatch)
# and, without a display, an X server (scripts/xvfb-exec.sh; scripts/install-deps.sh --with-paraview).
import argparse
import os
import sys

import numpy
from paraview import servermanager
from vtkmodules.util import numpy_support

from paraview.simple import (ColorBy, GetAnimationScene, GetColorTransferFunction, GetScalarBar, OpenDataFile,
                             Render, ResetCamera, SaveScreenshot, Show, CreateView, Calculator, Text)

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument("pvd", help="ParaView collection written by post vtk")
ap.add_argument("-o", "--output", required=True, help="PNG")
ap.add_argument("--time", type=float, default=300.0, help="physical time [s]; the nearest frame is shown (default 300: A)")
ap.add_argument("--size", default="700x1400", help="WIDTHxHEIGHT [px]")
a = ap.parse_args()

if not os.path.isfile(a.pvd):
    sys.exit("screenshot: %s: no such file (run post vtk first)" % a.pvd)
try:
    width, height = (int(v) for v in a.size.split("x"))
except ValueError:
    sys.exit("screenshot: --size '%s': expected WIDTHxHEIGHT, e.g. 700x1400" % a.size)

reader = OpenDataFile(a.pvd)
if reader is None:
    sys.exit("screenshot: %s: ParaView cannot read it" % a.pvd)
times = list(reader.TimestepValues) if hasattr(reader.TimestepValues, "__len__") else [reader.TimestepValues]
if not times:
    sys.exit("screenshot: %s: no time steps" % a.pvd)
t = min(times, key=lambda v: abs(v - a.time))
point_arrays = reader.PointData.keys()
for need in ("radius", "stress"):
    if need not in point_arrays:
        sys.exit("screenshot: %s: no point array '%s' (arrays: %s)" % (a.pvd, need, ", ".join(point_arrays)))

scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
scene.AnimationTime = t

# sigma_xx in MPa as its own array (stress is row-major 3x3: component 0 is XX).
sxx = Calculator(Input=reader, ResultArrayName="sxx_MPa", Function="stress_0/1e6")
sxx.UpdatePipeline(t)
view = CreateView("RenderView")
view.ViewSize = [width, height]
view.ViewTime = t
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
if hasattr(view, "UseColorPaletteForBackground"):
    view.UseColorPaletteForBackground = 0
disp = Show(sxx, view)
disp.SetRepresentationType("Point Gaussian")
disp.ScaleByArray = 1
disp.SetScaleArray = ["POINTS", "radius"]
disp.ScaleTransferFunction.Points = [0.0, 0.0, 0.5, 0.0, 1.0, 1.0, 0.5, 0.0]  # identity: the array is the radius [m]
disp.GaussianRadius = 1.0
disp.ShaderPreset = "Plain circle"
ColorBy(disp, ("POINTS", "sxx_MPa"))
lut = GetColorTransferFunction("sxx_MPa")
lut.ApplyPreset("Cool to Warm", True)
# Colour range as post map: symmetric about 0 (blue compression, red tension) at the 99.5th
# percentile of |sigma_xx|, so that a few single-particle peaks do not wash out the rest.
values = numpy_support.vtk_to_numpy(servermanager.Fetch(sxx).GetPointData().GetArray("sxx_MPa"))
m = float(numpy.percentile(numpy.abs(values), 99.5)) or 1.0
lut.RescaleTransferFunction(-m, m)
disp.SetScalarBarVisibility(view, True)
bar = GetScalarBar(lut, view)
bar.Title = "sigma_xx [MPa]"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0, 0, 0]
# 2D camera on the cell: parallel projection, the cell's height (or width at the view's aspect)
# filling 90 % of the picture, shifted left to leave room for the colour bar on the right.
view.InteractionMode = "2D"
ResetCamera(view)
view.CameraParallelProjection = 1
x0, x1, y0, y1, _, _ = sxx.GetDataInformation().GetBounds()
cx, cy, h, w = 0.5 * (x0 + x1), 0.5 * (y0 + y1), y1 - y0, x1 - x0
scale = 0.5 * max(h, w * 1.35 * height / width) / 0.9
view.CameraFocalPoint = [cx + 0.15 * scale * width / height, cy, 0.0]
view.CameraPosition = [cx + 0.15 * scale * width / height, cy, 10.0 * max(h, w)]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraParallelScale = scale
bar.WindowLocation = "Any Location"
bar.Orientation = "Vertical"
bar.Position = [0.82, 0.25]
bar.ScalarBarLength = 0.5
title = Text(Text="sigma_xx, t = %g s%s (ParaView, Point Gaussian scaled by radius)" % (t, " (%.2f h)" % (t / 3600) if t >= 7200 else ""))
tdisp = Show(title, view)
tdisp.WindowLocation = "Upper Center"
tdisp.FontSize = 14
tdisp.Color = [0, 0, 0]
Render(view)
SaveScreenshot(a.output, view, ImageResolution=[width, height], TransparentBackground=0)
print("screenshot: %s at t = %g s (%d discs) -> %s" % (a.pvd, t, reader.GetDataInformation().GetNumberOfPoints(), a.output))
