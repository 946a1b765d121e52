#!/usr/bin/python3
"""Run every scene of prm/ and render one picture of each into doc/gallery/.

    scripts/make_gallery.py [--exe build/sarcomere] [--runs gallery-runs] \\
        [--out doc/gallery] [--render-only] [SCENE ...]

Each scene runs as it is, with only Output/Directory set to RUNS/SCENE (the
solver replaces what an earlier gallery run left there); --render-only
renders the runs already in RUNS. The picture of a scene is its deformed
configuration (the mesh warped by the `displacement` point array) coloured
by the fibre Cauchy stress (`fibre_stress`, point or cell data; the
`active_stress` where the fibre stress is below a tenth of it), over the grey
edges and silhouette of the undeformed boundary, at the output step with the
largest `mean_active_stress` in statistics.csv (the peak of contraction), or
at the last output step when the scene has no active stress (the full load).

Needs VTK (Debian package python3-vtk9) for Debian's /usr/bin/python3.
Debian's VTK renders through X: without a DISPLAY the pictures are rendered
under xvfb-run (packages xvfb and xauth).
"""
import argparse
import csv
import importlib.util
import math
import os
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ElementTree

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WIDTH, HEIGHT = 480, 360
# The colour field: the fibre Cauchy stress, or the active stress where the
# fibre stress is below a tenth of it (a freely shortening body carries
# almost no total stress).
FIELDS = ["fibre_stress", "active_stress"]


def fail(message):
    sys.exit(f"make_gallery.py: {message}")


def run_scene(exe, scene, folder):
    """Runs one scene into folder; returns its wall time [s]."""
    command = [exe, scene, "--set", f"Output/Directory={folder}"]
    start = time.monotonic()
    with open(os.path.join(os.path.dirname(folder),
                           os.path.basename(folder) + ".log"), "w") as log:
        result = subprocess.run(command, stdout=log, stderr=subprocess.STDOUT)
    if result.returncode != 0:
        fail(f"{' '.join(command)} failed (exit {result.returncode}); "
             f"see {folder}.log")
    return time.monotonic() - start


def output_steps(folder):
    """[(time, file)] of the PVD record of a run."""
    pvd = os.path.join(folder, "solution.pvd")
    try:
        records = ElementTree.parse(pvd).getroot().iter("DataSet")
    except (OSError, ElementTree.ParseError) as e:
        fail(f"cannot read {pvd}: {e}")
    steps = [(float(r.get("timestep")), os.path.join(folder, r.get("file")))
             for r in records]
    if not steps:
        fail(f"{pvd} names no output step")
    return steps


def chosen_step(folder):
    """The output step of the picture: largest mean active stress, else last."""
    steps = output_steps(folder)
    path = os.path.join(folder, "statistics.csv")
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        stress = {float(r["time"]): abs(float(r.get("mean_active_stress") or 0))
                  for r in rows}
    except (OSError, KeyError, ValueError) as e:
        fail(f"cannot read the time and mean_active_stress of {path}: {e}")

    def active(step):  # the statistics row nearest the output time
        return stress[min(stress, key=lambda t: abs(t - step[0]))]

    best = max(steps, key=active) if stress else steps[-1]
    return best if stress and active(best) > 0 else steps[-1]


def stress_unit(folder):
    """" [unit]" of the stresses from statistics_columns.csv, if written."""
    path = os.path.join(folder, "statistics_columns.csv")
    if os.path.exists(path):
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                if r.get("column") == "mean_active_stress" and r.get("unit"):
                    return f" [{r['unit']}]"
    return ""


def read_grid(vtk, path):
    reader = (vtk.vtkXMLPUnstructuredGridReader() if path.endswith(".pvtu")
              else vtk.vtkXMLUnstructuredGridReader())
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    if grid.GetNumberOfPoints() == 0:
        fail(f"{path}: no points")
    if grid.GetPointData().GetArray("displacement") is None:
        fail(f"{path}: no point array 'displacement'")
    return grid


def merged(vtk, grid, field):
    """The grid with the coincident vertices of neighbouring cells merged
    (deal.II writes each cell with its own vertices), so that its surface is
    the boundary of the body. A point field that is constant on each cell
    (the cell averages) becomes cell data first: merging keeps one value per
    vertex."""
    import numpy
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

    cells = grid.GetCells()
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    connectivity = vtk_to_numpy(cells.GetConnectivityArray())
    if grid.GetPointData().GetArray(field) is not None:
        values = vtk_to_numpy(grid.GetPointData().GetArray(field))
        cell_values = numpy.add.reduceat(values[connectivity], offsets[:-1],
                                         axis=0)
        counts = numpy.diff(offsets)
        cell_values = cell_values / counts.reshape(
            (-1,) + (1,) * (cell_values.ndim - 1))
        array = numpy_to_vtk(numpy.ascontiguousarray(cell_values), deep=1)
        array.SetName(field)
        grid.GetCellData().AddArray(array)
        grid.GetPointData().RemoveArray(field)

    points = vtk_to_numpy(grid.GetPoints().GetData())
    size = numpy.ptp(points, axis=0).max()
    keys = numpy.round(points / (1e-7 * size)).astype(numpy.int64)
    _, first, inverse = numpy.unique(keys, axis=0, return_index=True,
                                     return_inverse=True)
    result = vtk.vtkUnstructuredGrid()
    new_points = vtk.vtkPoints()
    new_points.SetData(numpy_to_vtk(points[first], deep=1))
    result.SetPoints(new_points)
    new_cells = vtk.vtkCellArray()
    new_cells.SetData(
        numpy_to_vtk(offsets.astype(numpy.int64), deep=1,
                     array_type=vtk.VTK_ID_TYPE),
        numpy_to_vtk(inverse.ravel()[connectivity].astype(numpy.int64),
                     deep=1, array_type=vtk.VTK_ID_TYPE))
    result.SetCells(grid.GetCellTypesArray(), new_cells)
    for i in range(grid.GetPointData().GetNumberOfArrays()):
        old = grid.GetPointData().GetArray(i)
        array = numpy_to_vtk(vtk_to_numpy(old)[first], deep=1)
        array.SetName(old.GetName())
        result.GetPointData().AddArray(array)
    result.GetCellData().ShallowCopy(grid.GetCellData())
    return result


def surface(vtk, data):
    """The boundary surface, curved faces cut into triangles."""
    filter = vtk.vtkDataSetSurfaceFilter()
    filter.SetInputData(data)
    filter.SetNonlinearSubdivisionLevel(2)
    filter.Update()
    return filter.GetOutput()


def colour_field(grid, path):
    """The field of FIELDS to draw (as point or cell data); see FIELDS."""
    largest = {}
    for name in FIELDS:
        for data in (grid.GetPointData(), grid.GetCellData()):
            if data.GetArray(name) is not None:
                low, high = data.GetArray(name).GetRange()
                largest[name] = max(abs(low), abs(high))
    if FIELDS[0] not in largest:
        fail(f"{path}: no point or cell array '{FIELDS[0]}'")
    if largest.get(FIELDS[1], 0) > 10 * largest[FIELDS[0]]:
        return FIELDS[1]
    return FIELDS[0]


def render(scene, folder, png):
    import vtk

    t, path = chosen_step(folder)
    grid = read_grid(vtk, path)
    field = colour_field(grid, path)
    grid = merged(vtk, grid, field)
    undeformed = surface(vtk, grid)
    grid.GetPointData().SetActiveVectors("displacement")
    warp = vtk.vtkWarpVector()
    warp.SetInputData(grid)
    warp.SetScaleFactor(1.0)
    warp.Update()
    deformed = surface(vtk, warp.GetOutput())

    low, high = deformed.GetCellData().GetArray(field).GetRange()
    if high - low <= 1e-3 * max(abs(low), abs(high)):  # a uniform field
        middle, half = (low + high) / 2, max(0.05 * abs(high), 1e-12)
        low, high = middle - half, middle + half
    colours = vtk.vtkColorTransferFunction()
    if low < 0 < high:  # Moreland's diverging map, white at zero
        colours.SetColorSpaceToDiverging()
        bound = max(-low, high)
        low, high = -bound, bound
        colours.AddRGBPoint(low, 0.230, 0.299, 0.754)
        colours.AddRGBPoint(high, 0.706, 0.016, 0.150)
    else:  # viridis, sampled at a fifth of its range
        for i, rgb in enumerate([(0.267, 0.005, 0.329), (0.229, 0.322, 0.546),
                                 (0.128, 0.567, 0.551), (0.369, 0.789, 0.383),
                                 (0.993, 0.906, 0.144)]):
            colours.AddRGBPoint(low + (high - low) * i / 4, *rgb)
    table = vtk.vtkLookupTable()
    table.SetNumberOfTableValues(256)
    for i in range(256):
        r, g, b = colours.GetColor(low + (high - low) * i / 255)
        table.SetTableValue(i, r, g, b, 1.0)
    table.SetTableRange(low, high)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(deformed)
    mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray(field)
    mapper.SetLookupTable(table)
    mapper.SetScalarRange(low, high)
    mapper.ScalarVisibilityOn()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetAmbient(0.3)
    actor.GetProperty().SetDiffuse(0.75)

    edges = vtk.vtkFeatureEdges()  # the undeformed outline
    edges.SetInputData(undeformed)
    edges.BoundaryEdgesOn()
    edges.FeatureEdgesOn()
    edges.SetFeatureAngle(30)
    edges.ManifoldEdgesOff()
    edges.NonManifoldEdgesOff()
    edges.ColoringOff()
    outline_mapper = vtk.vtkPolyDataMapper()
    outline_mapper.SetInputConnection(edges.GetOutputPort())
    outline_mapper.ScalarVisibilityOff()
    outline = vtk.vtkActor()
    outline.SetMapper(outline_mapper)
    outline.GetProperty().SetColor(0.35, 0.35, 0.35)
    silhouette = vtk.vtkPolyDataSilhouette()  # and its silhouette
    silhouette.SetInputData(undeformed)
    silhouette_mapper = vtk.vtkPolyDataMapper()
    silhouette_mapper.SetInputConnection(silhouette.GetOutputPort())
    silhouette_mapper.ScalarVisibilityOff()
    outline_silhouette = vtk.vtkActor()
    outline_silhouette.SetMapper(silhouette_mapper)
    outline_silhouette.GetProperty().SetColor(0.35, 0.35, 0.35)

    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(table)
    bar.SetTitle(field.replace("_", " ") + stress_unit(folder))
    bar.SetNumberOfLabels(5)
    bar.SetLabelFormat("%.4g")
    bar.SetPosition(0.1, 0.08)
    bar.SetWidth(0.8)
    bar.SetHeight(0.8)
    for p in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
        p.SetColor(0, 0, 0)
        p.ItalicOff()
        p.ShadowOff()
        p.BoldOff()
    bar.GetTitleTextProperty().SetFontSize(13)
    bar.GetLabelTextProperty().SetFontSize(11)
    bar.UnconstrainedFontSizeOn()
    text = vtk.vtkTextActor()
    text.SetInput(f"{scene}, t = {t:g}")
    text.GetTextProperty().SetColor(0, 0, 0)
    text.GetTextProperty().SetFontSize(14)
    text.SetPosition(8, 8)

    renderer = vtk.vtkRenderer()
    renderer.SetBackground(1, 1, 1)
    renderer.AddActor(outline)
    renderer.AddActor(outline_silhouette)
    renderer.AddActor(actor)
    renderer.AddActor2D(text)
    renderer.SetViewport(0, 0, 0.8, 1)
    # Oblique view, z up, framing the undeformed and the deformed body.
    box = vtk.vtkBoundingBox(undeformed.GetBounds())
    box.AddBounds(deformed.GetBounds())
    bounds = [0.0] * 6
    box.GetBounds(bounds)
    x0, x1, y0, y1, z0, z1 = bounds
    centre = ((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2)
    size = math.dist((x0, y0, z0), (x1, y1, z1))
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(*centre)
    camera.SetPosition(centre[0] + 0.9 * size, centre[1] - 1.6 * size,
                       centre[2] + 0.8 * size)
    camera.SetViewUp(0, 0, 1)
    renderer.ResetCamera(bounds)
    camera.Zoom(1.05)
    silhouette.SetCamera(camera)

    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    window.SetSize(WIDTH, HEIGHT)
    window.SetMultiSamples(8)
    legend = vtk.vtkRenderer()  # the colour bar, right of the mesh
    legend.SetBackground(1, 1, 1)
    legend.AddActor2D(bar)
    legend.SetViewport(0.8, 0, 1, 1)
    window.AddRenderer(legend)
    window.Render()
    image = vtk.vtkWindowToImageFilter()
    image.SetInput(window)
    image.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(png)
    writer.SetInputConnection(image.GetOutputPort())
    writer.SetCompressionLevel(9)
    writer.Write()
    return t


def main():
    parser = argparse.ArgumentParser(
        description=__doc__.splitlines()[0],
        epilog="\n".join(__doc__.splitlines()[2:]),
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("scenes", nargs="*", metavar="SCENE",
                        help="scene names (default: every prm/*.prm)")
    parser.add_argument("--exe", default=os.path.join(ROOT, "build",
                                                      "sarcomere"))
    parser.add_argument("--runs", default=os.path.join(ROOT, "gallery-runs"),
                        help="folder of the runs (default: gallery-runs)")
    parser.add_argument("--out", default=os.path.join(ROOT, "doc", "gallery"),
                        help="folder of the pictures (default: doc/gallery)")
    parser.add_argument("--render-only", action="store_true",
                        help="render the runs already in --runs")
    args = parser.parse_args()

    prm = os.path.join(ROOT, "prm")
    available = sorted(f[:-4] for f in os.listdir(prm) if f.endswith(".prm"))
    scenes = [s[:-4] if s.endswith(".prm") else s for s in args.scenes]
    for s in scenes:
        if s not in available:
            fail(f"no scene prm/{s}.prm (scenes: {', '.join(available)})")
    scenes = scenes or available
    runs, out = os.path.abspath(args.runs), os.path.abspath(args.out)

    if not args.render_only:
        if not os.access(args.exe, os.X_OK):
            fail(f"no executable {args.exe} (build it: make sarcomere)")
        os.makedirs(runs, exist_ok=True)
        total = 0.0
        for s in scenes:
            seconds = run_scene(os.path.abspath(args.exe),
                                os.path.join(prm, s + ".prm"),
                                os.path.join(runs, s))
            total += seconds
            print(f"{s}: ran in {seconds:.0f} s", flush=True)
        print(f"all scenes: {total:.0f} s", flush=True)

    os.makedirs(out, exist_ok=True)
    if importlib.util.find_spec("vtk") is None:
        fail("VTK is missing: apt-get install python3-vtk9")
    if not os.environ.get("DISPLAY"):
        # Debian's VTK needs an X server: render under a virtual one.
        if shutil.which("xvfb-run") is None:
            fail("no DISPLAY and no xvfb-run: apt-get install xvfb xauth")
        command = ["xvfb-run", "-a", sys.executable, os.path.abspath(__file__),
                   "--render-only", "--runs", runs, "--out", out] + scenes
        sys.exit(subprocess.run(command).returncode)
    for s in scenes:
        png = os.path.join(out, s + ".png")
        t = render(s, os.path.join(runs, s), png)
        print(f"{s}: {os.path.relpath(png)} (t = {t:g}, "
              f"{os.path.getsize(png) // 1024} KB)", flush=True)


if __name__ == "__main__":
    main()
