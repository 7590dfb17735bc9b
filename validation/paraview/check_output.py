# Opens our output in ParaView (pvpython): the .pvd as a time series with the expected times and
# arrays, and run.h5 through the H5Part reader with the same arrays. Usage:
#   pvpython check_output.py DIR NFRAMES TIME_LAST
import sys
from paraview.simple import OpenDataFile, H5PartReader, servermanager

directory, frames, time_last = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
failures = []

def expect(condition, message):
    if not condition:
        failures.append(message)

def arrays_of(data):
    pd = data.GetPointData()
    return {pd.GetArrayName(i): pd.GetArray(i) for i in range(pd.GetNumberOfArrays())}

series = OpenDataFile(directory + "/vtk/fluid.pvd")
series.UpdatePipelineInformation()
times = list(series.TimestepValues)
expect(len(times) == frames, "pvd: %d time steps, expected %d" % (len(times), frames))
expect(abs(times[-1] - time_last) <= 1e-12 * max(1.0, time_last), "pvd: last time %r" % times[-1])
series.UpdatePipeline(times[-1])
data = servermanager.Fetch(series)
arrays = arrays_of(data)
for name, components in [("velocity", 3), ("density", 1), ("pressure", 1), ("density_error", 1),
                         ("id", 1), ("opacity", 1), ("colour", 3), ("covariance", 9),
                         ("covariance_sqrt", 9), ("scale_axis_0", 3)]:
    expect(name in arrays, "pvd: missing array " + name)
    if name in arrays:
        expect(arrays[name].GetNumberOfComponents() == components,
               "pvd: %s has %d components" % (name, arrays[name].GetNumberOfComponents()))
if "density" in arrays:
    lo, hi = arrays["density"].GetRange()
    expect(900 <= lo <= hi <= 1100, "pvd: density range %r..%r outside [900, 1100]" % (lo, hi))
if "opacity" in arrays:
    lo, hi = arrays["opacity"].GetRange()
    expect(0 <= lo <= hi <= 1, "pvd: opacity range %r..%r" % (lo, hi))
n_points = data.GetNumberOfPoints()
expect(n_points > 0, "pvd: no points")

archive = H5PartReader(FileName=directory + "/run.h5")
archive.UpdatePipelineInformation()
h5_times = list(archive.TimestepValues)
expect(len(h5_times) == frames, "run.h5: %d time steps, expected %d" % (len(h5_times), frames))
expect(max(abs(a - b) for a, b in zip(h5_times, times)) <= 1e-12 if h5_times else False,
       "run.h5: times %r differ from the pvd's %r" % (h5_times, times))
archive.UpdatePipeline(h5_times[-1] if h5_times else 0)
h5_data = servermanager.Fetch(archive)
h5_arrays = arrays_of(h5_data)
expect(h5_data.GetNumberOfPoints() == n_points,
       "run.h5: %d points, pvd %d" % (h5_data.GetNumberOfPoints(), n_points))
for name, components in [("velocity", 3), ("density", 1), ("pressure", 1), ("opacity", 1),
                         ("covariance", 9), ("id", 1)]:
    expect(name in h5_arrays, "run.h5: missing array %s (has %s)" % (name, sorted(h5_arrays)))
    if name in h5_arrays:
        expect(h5_arrays[name].GetNumberOfComponents() == components,
               "run.h5: %s has %d components" % (name, h5_arrays[name].GetNumberOfComponents()))
if "density" in h5_arrays and "density" in arrays:
    expect(h5_arrays["density"].GetRange() == arrays["density"].GetRange(),
           "run.h5 and pvd density ranges differ")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("ParaView opened %d frames of %d points from the .pvd and run.h5" % (frames, n_points))
