# Renders the last frame of our .pvd in ParaView with the Point Gaussian representation (run under
# xvfb-run) and checks that the picture is not empty: enough pixels differ from the background.
# Usage: pvpython render_frame.py DIR OUT.png
import os
import sys
from paraview.simple import (OpenDataFile, Show, GetActiveViewOrCreate, ResetCamera, Render,
                             SaveScreenshot, ColorBy)
from vtkmodules.vtkIOImage import vtkPNGReader

directory, image = sys.argv[1], sys.argv[2]
series = OpenDataFile(directory + "/vtk/fluid.pvd")
series.UpdatePipelineInformation()
view = GetActiveViewOrCreate("RenderView")
view.ViewTime = series.TimestepValues[-1]
view.Background = [1.0, 1.0, 1.0]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
display = Show(series, view)
display.SetRepresentationType("Point Gaussian")
display.GaussianRadius = 0.02
ColorBy(display, ("POINTS", "density"))
ResetCamera(view)
Render(view)
SaveScreenshot(image, view, ImageResolution=[320, 240])

reader = vtkPNGReader()
reader.SetFileName(image)
reader.Update()
pixels = reader.GetOutput().GetPointData().GetScalars()
n = pixels.GetNumberOfTuples()
drawn = 0
for i in range(n):
    r, g, b = pixels.GetTuple(i)[:3]
    if r < 250 or g < 250 or b < 250:
        drawn += 1
share = drawn / float(n)
# The particle block spans a good part of the view after ResetCamera; 1 % is far below what a
# rendered block covers and far above an empty (all-background) picture.
print("non-background pixels: %.1f %%" % (100 * share))
sys.stdout.flush()
# os._exit skips ParaView's OpenGL teardown, which under Xvfb can raise a GLXBadContext X error
# after the picture has been saved; the verdict is already decided.
os._exit(0 if share > 0.01 else 1)
