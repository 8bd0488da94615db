# Sources of symmat/io: mesh readers, VTK writers, atomic file output.
target_sources(symmat PRIVATE
  atomic_file.cc
  base64.cc
  read_file.cc
  read_gmsh.cc
  read_medit.cc
  read_mesh.cc
  read_tetgen.cc
  read_vtu.cc
  text_scanner.cc
  write_pvd.cc
  write_vtu.cc
  xml_text.cc)
