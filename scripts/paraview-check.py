# Opens a dmls-study ParaView folder (DIR/paraview, or a point's paraview/) the way a user would,
# with ParaView's own readers, prints what each file holds and renders the last snapshot, the
# walls and the scan path to paraview-check.png in the folder:
#
#   pvbatch --force-offscreen-rendering scripts/paraview-check.py DIR/paraview
#
# It fails (non-zero exit) when a file does not load, a field is missing, or the time series is
# not the .pvd's. Not a test: ParaView is a large install, so CI checks the files with xmllint.
import os
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, Glyph, PVDReader, Render,
                             ResetCamera, SaveScreenshot, Show, XMLPolyDataReader)

FIELDS = ["radius", "temperature", "heat_flow", "velocity", "id", "stage"]


def fail(message):
    print("paraview-check: " + message)
    sys.exit(1)


folder = sys.argv[1]
series = PVDReader(FileName=os.path.join(folder, "particles.pvd"))
series.UpdatePipelineInformation()
times = list(series.TimestepValues)
if not times:
    fail("particles.pvd has no time steps")
for time in times:
    series.UpdatePipeline(time)
    points = series.GetDataInformation().GetNumberOfPoints()
    fields = list(series.PointData.keys())
    missing = [f for f in FIELDS if f not in fields]
    if points == 0 or missing:
        fail("t = %g s: %d particles, missing fields %s" % (time, points, missing))
    low, high = series.PointData["temperature"].GetRange()
    print("t = %.6g s: %d particles, fields %s, temperature %.1f to %.1f K"
          % (time, points, ", ".join(fields), low, high))

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1200, 700]
view.ViewTime = times[-1]
spheres = Glyph(Input=series, GlyphType="Sphere")
spheres.ScaleArray = ["POINTS", "radius"]
spheres.ScaleFactor = 2.0
spheres.GlyphMode = "All Points"
shown = Show(spheres, view)
ColorBy(shown, ("POINTS", "temperature"))
shown.SetScalarBarVisibility(view, True)
for name in sorted(os.listdir(folder)):
    if name.endswith(".vtp") and not name.startswith("particles_"):
        reader = XMLPolyDataReader(FileName=os.path.join(folder, name))
        reader.UpdatePipeline()
        info = reader.GetDataInformation()
        print("%s: %d points, %d cells" % (name, info.GetNumberOfPoints(),
                                          info.GetNumberOfCells()))
        if info.GetNumberOfPoints() == 0:
            fail(name + " is empty")
        Show(reader, view).Opacity = 0.3 if name.startswith("walls") else 1.0
view.CameraPosition = [0.0, -1.0, 1.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
ResetCamera(view)
Render(view)
SaveScreenshot(os.path.join(folder, "paraview-check.png"), view)
print("paraview-check: %d time steps read; picture in %s" % (len(times), folder))
