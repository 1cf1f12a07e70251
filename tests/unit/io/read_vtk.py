#!/usr/bin/python3
# SPDX-License-Identifier: MIT
## @file
## @brief A real client: opens a d3plot.pvd series through python3-vtk9 and checks its arrays.
"""Opens a d3plot.pvd series through Debian's python3-vtk9, as a user's script would.

Usage: read_vtk.py DIR   (DIR holds d3plot.pvd and its state files). Exit status 0 when every
state opens and carries the promised arrays, 1 otherwise.
"""
import os
import sys
import xml.etree.ElementTree as ET

import vtk

POINT_ARRAYS = ["displacement", "velocity", "acceleration"]
CELL_ARRAYS = ["stress", "von_mises", "pressure", "effective_plastic_strain", "density",
               "internal_energy", "part_id", "eroded"]
SPH_ARRAYS = ["velocity", "pressure", "density", "smoothing_length", "mass", "internal_energy",
              "part_id", "active"]


def fail(msg):
    print("read_vtk.py: FAIL: " + msg)
    sys.exit(1)


def read(path):
    ext = os.path.splitext(path)[1]
    reader = {".vtm": vtk.vtkXMLMultiBlockDataReader, ".vtu": vtk.vtkXMLUnstructuredGridReader,
              ".vtp": vtk.vtkXMLPolyDataReader}[ext]()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutputDataObject(0)


def check_block(name, ds, time):
    if ds is None:
        fail("block %s missing" % name)
    if name == "sph":
        for a in SPH_ARRAYS:
            if ds.GetPointData().GetArray(a) is None:
                fail("sph array %s missing" % a)
        if ds.GetNumberOfVerts() != ds.GetNumberOfPoints():
            fail("sph block must have one vertex per particle")
    else:
        for a in POINT_ARRAYS:
            arr = ds.GetPointData().GetArray(a)
            if arr is None or arr.GetNumberOfComponents() != 3:
                fail("point array %s missing or not a vector" % a)
        for a in CELL_ARRAYS:
            if ds.GetCellData().GetArray(a) is None:
                fail("cell array %s missing" % a)
        if ds.GetCellData().GetArray("stress").GetNumberOfComponents() != 6:
            fail("stress must have 6 components")
        if ds.GetNumberOfCells() == 0:
            fail("no cells")
    tv = ds.GetFieldData().GetArray("TimeValue")
    if tv is None or abs(tv.GetValue(0) - time) > 1e-12 * max(1.0, abs(time)):
        fail("TimeValue of %s does not match the index" % name)


def main():
    if len(sys.argv) != 2:
        fail("usage: read_vtk.py DIR")
    d = sys.argv[1]
    root = ET.parse(os.path.join(d, "d3plot.pvd")).getroot()
    sets = root.find("Collection").findall("DataSet")
    if len(sets) == 0:
        fail("empty index")
    times = [float(s.get("timestep")) for s in sets]
    if times != sorted(times):
        fail("index times not increasing")
    for s in sets:
        t = float(s.get("timestep"))
        obj = read(os.path.join(d, s.get("file")))
        if obj.IsA("vtkMultiBlockDataSet"):
            for i in range(obj.GetNumberOfBlocks()):
                name = obj.GetMetaData(i).Get(vtk.vtkCompositeDataSet.NAME())
                check_block(name, obj.GetBlock(i), t)
        else:
            check_block("sph" if obj.IsA("vtkPolyData") else "solids", obj, t)
    print("read_vtk.py: %d states read through vtk %s" % (len(sets), vtk.vtkVersion.GetVTKVersion()))


if __name__ == "__main__":
    main()
