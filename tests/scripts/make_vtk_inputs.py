#!/usr/bin/python3
"""Rewrites a legacy .vtk tetrahedral mesh with VTK itself: an ASCII .vtu and
an ASCII legacy file of VTK's current version (5.1), with a 'region' array;
with PREFIX, also the binary encodings VTK writes: PREFIX-NAME.vtu for NAME in
appended-raw-zlib (VTK's default), appended-raw, appended-base64-zlib,
appended-base64, inline-base64-zlib, inline-base64 and inline-base64-uint32.
usage: make_vtk_inputs.py IN.vtk OUT.vtu OUT.vtk [PREFIX]"""
import sys
import vtk

reader = vtk.vtkUnstructuredGridReader()
reader.SetFileName(sys.argv[1])
reader.Update()
grid = reader.GetOutput()
region = vtk.vtkIntArray()
region.SetName("region")
for c in range(grid.GetNumberOfCells()):
    region.InsertNextValue(5 if grid.GetCell(c).GetCellType() == vtk.VTK_TETRA else 0)
grid.GetCellData().AddArray(region)
xml = vtk.vtkXMLUnstructuredGridWriter()
xml.SetFileName(sys.argv[2])
xml.SetInputData(grid)
xml.SetDataModeToAscii()
xml.Write()
legacy = vtk.vtkUnstructuredGridWriter()
legacy.SetFileName(sys.argv[3])
legacy.SetInputData(grid)
legacy.SetFileTypeToASCII()
legacy.Write()

if len(sys.argv) > 4:
    variants = {
        "appended-raw-zlib": ("appended", True, True, 64),
        "appended-raw": ("appended", True, False, 64),
        "appended-base64-zlib": ("appended", False, True, 64),
        "appended-base64": ("appended", False, False, 64),
        "inline-base64-zlib": ("binary", False, True, 64),
        "inline-base64": ("binary", False, False, 64),
        "inline-base64-uint32": ("binary", False, False, 32),
    }
    for name, (mode, raw, zlib, header) in variants.items():
        w = vtk.vtkXMLUnstructuredGridWriter()
        w.SetFileName(f"{sys.argv[4]}-{name}.vtu")
        w.SetInputData(grid)
        if mode == "appended":
            w.SetDataModeToAppended()
            w.SetEncodeAppendedData(not raw)
        else:
            w.SetDataModeToBinary()
        if zlib:
            w.SetCompressorTypeToZLib()
            w.SetBlockSize(256)  # several blocks, the last one partial
        else:
            w.SetCompressorTypeToNone()
        w.SetHeaderTypeToUInt64() if header == 64 else w.SetHeaderTypeToUInt32()
        w.Write()
