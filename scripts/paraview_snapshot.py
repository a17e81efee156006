# A picture of a `sievelab run --vtk DIR` series in ParaView, without the GUI:
#   xvfb-run -a pvbatch scripts/paraview_snapshot.py DIR/sievelab.pvd out.png [time_s]
# (Debian: apt-get install paraview python3-paraview). Spheres are Point Gaussian splats scaled by
# radius_m and coloured by size_class; the sieve's points (wire poly-lines, bars, beads) in grey.
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, OpenDataFile, SaveScreenshot, Show)

pvd, png = sys.argv[1], sys.argv[2]
series = OpenDataFile(pvd)
view = GetActiveViewOrCreate('RenderView')
view.ViewTime = float(sys.argv[3]) if len(sys.argv) > 3 else series.TimestepValues[-1]
shown = Show(series, view)
shown.SetRepresentationType('Point Gaussian')
shown.ShaderPreset = 'Sphere'
shown.ScaleByArray = 1
shown.SetScaleArray = ['POINTS', 'radius_m']
shown.GaussianRadius = 1.0  # the splat's radius is radius_m itself: identity transfer below
shown.ScaleTransferFunction.Points = [0.0, 0.0, 0.5, 0.0, 1.0, 1.0, 0.5, 0.0]
ColorBy(shown, ('POINTS', 'size_class'))
view.CameraPosition = [0.25, -0.25, 0.2]
view.CameraFocalPoint = [0.0, 0.0, 0.01]
view.CameraViewUp = [0.0, 0.0, 1.0]
SaveScreenshot(png, view, ImageResolution=[900, 600])
print(f'{png}: t = {view.ViewTime} s')
