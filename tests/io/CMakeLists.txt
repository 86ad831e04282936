# libio: the gmsh and .vtu readers (meshes made in the test, written and read back) and the VTK
# series writer (read back by VTK's own readers).
evtol_catch_test(io_tests SOURCES gmsh_mesh_reader_test.cpp vtu_mesh_reader_test.cpp vtk_series_test.cpp
                 LIBS evtol::io Gmsh::Gmsh VTK::CommonCore VTK::CommonDataModel VTK::IOXML LABELS unit)
