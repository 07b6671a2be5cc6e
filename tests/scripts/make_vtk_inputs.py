#!/usr/bin/python3
"""Rewrites a legacy .vtk tetrahedral mesh with VTK itself: an ASCII .vtu and
an ASCII legacy file of VTK's current version (5.1), with a 'region' array.
usage: make_vtk_inputs.py IN.vtk OUT.vtu OUT.vtk"""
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
